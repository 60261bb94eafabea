// libFuzzer target: the scenario generators (<LoadGrid>, <LoadScatter>) with every porter count,
// through the scenario reader's properties (fuzz/fuzz_checks.h).
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_checks.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  swarmbt::fuzz::setFuzzLimits();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const auto failure = swarmbt::fuzz::checkGeneratorInput(bytes)) {
    std::fprintf(stderr, "broken property: %s\n", failure->c_str());
    std::abort();
  }
  return 0;
}
