// libFuzzer target: the whole command line (app/program.h) with its properties
// (fuzz/cli_checks.h), from argument vectors made mostly of the program's own words
// (fuzz/cli_arguments.h), in a scratch folder of the process (fuzz/cli_sandbox.h).
#include <cstdio>
#include <cstdlib>

#include "fuzz/cli_checks.h"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  swarmbt::fuzz::prepareCliSandbox();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  if (const auto failure = swarmbt::fuzz::checkCliInput(bytes)) {
    std::fprintf(stderr, "broken property: %s\n", failure->c_str());
    std::abort();
  }
  return 0;
}
