// Results of the existing scenarios did not change when the simulator got its spatial index
// (issue 14): tests/data/golden/seed3/ holds `simulate --json` outputs of the binary of commit
// 321a55f (before the index), made by the commands of tests/data/golden/README.md, for two
// trees on every shipped scenario and six seeds each. The outputs must stay byte-identical.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

namespace swarmbt {
namespace {

namespace fs = std::filesystem;

const std::string kSource = SWARMBT_SOURCE_DIR;
const std::string kExe = SWARMBT_EXE;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in) << "cannot read " << p;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string run(const std::string& args) {
  const std::string command = "cd '" + kSource + "' && '" + kExe + "' " + args + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return {};
  std::string out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command;
  return out;
}

struct Case {
  const char* golden;
  const char* tree;
  const char* scenario;  // "" for the built-in one
  friend void PrintTo(const Case& c, std::ostream* os) { *os << c.golden; }
};

class ScenarioGolden : public ::testing::TestWithParam<Case> {};

TEST_P(ScenarioGolden, SimulateJsonIsByteIdentical) {
  const Case c = GetParam();
  const std::string scenario = *c.scenario ? std::string(" --scenario ") + c.scenario : "";
  const bool large = std::string(c.golden).find("x16") != std::string::npos;
  const std::string got =
      run(std::string("simulate ") + c.tree + scenario + " --runs " + (large ? "2" : "6") + " --seed 3 --threads 2 --json");
  const std::string want = slurp(fs::path(kSource) / "tests/data/golden/seed3" / c.golden);
  ASSERT_GT(want.size(), 500u);
  EXPECT_EQ(got, want);
}

INSTANTIATE_TEST_SUITE_P(
    Issue14, ScenarioGolden,
    ::testing::Values(Case{"transport_builtin.json", "examples/controllers/transport.xml", ""},
                      Case{"transport_mixed.json", "examples/controllers/transport.xml", "examples/scenarios/mixed.xml"},
                      Case{"transport_one_load.json", "examples/controllers/transport.xml",
                           "examples/scenarios/one_load.xml"},
                      Case{"transport_thesis.json", "examples/controllers/transport.xml", "examples/scenarios/thesis.xml"},
                      Case{"seed_builtin.json", "examples/gp/seed.xml", ""},
                      Case{"seed_mixed.json", "examples/gp/seed.xml", "examples/scenarios/mixed.xml"},
                      Case{"seed_one_load.json", "examples/gp/seed.xml", "examples/scenarios/one_load.xml"},
                      Case{"seed_thesis.json", "examples/gp/seed.xml", "examples/scenarios/thesis.xml"},
                      // 256 robots and 48 loads in a 20 m arena (the most the binary before allowed),
                      // written with <Marker> and <Load> lines only: the index at a size where it matters.
                      Case{"transport_thesis_x16.json", "examples/controllers/transport.xml",
                           "tests/data/golden/seed3/thesis_x16.xml"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string name = info.param.golden;
      return name.substr(0, name.find('.'));
    });

}  // namespace
}  // namespace swarmbt
