// --resume reads state.xml with the checker of `swarmbt check` and the one number rule
// (issue 10): an unknown node, a garbage argument, a NaN fitness or an absurd generation is
// an error naming the file and line, never carried into the next generation.
#include <gtest/gtest.h>

#include <regex>

#include "bt/limits.h"
#include "gp/config.h"
#include "gp/run.h"
#include "gp_fixture.h"

namespace swarmbt {
namespace {

namespace fs = std::filesystem;
using test_support::freshDir;
using test_support::readFile;
using test_support::writeFile;

gp::GpConfig tinyConfig(int generations) {
  gp::GpConfig c = gp::thesisConfig();
  c.generations = generations;
  c.population = 4;
  c.evals = 1;
  c.threads = 1;
  c.seed = 5;
  c.elite = 1;
  c.init_depth_min = 1;
  c.init_depth_max = 2;
  return c;
}

/// A finished two-generation run whose state.xml has had `from` replaced by `to` once.
gp::RunOutcome resumeTampered(const std::string& name, const std::regex& from, const std::string& to) {
  const fs::path dir = freshDir(name);
  EXPECT_TRUE(test_support::runWithStub(dir, tinyConfig(2), false).ok);
  const std::string state = readFile(dir / "state.xml");
  const std::string tampered = std::regex_replace(state, from, to, std::regex_constants::format_first_only);
  EXPECT_NE(tampered, state) << "the pattern matched nothing";
  writeFile(dir / "state.xml", tampered);
  return test_support::runWithStub(dir, tinyConfig(3), true);
}

TEST(HostileStateTest, AnUnknownNodeInAGenomeIsAnError) {
  const auto out = resumeTampered("unknown_node", std::regex("<(Mulav|Mulas|Movcs|Movcv|Movpv|Rotav|Ifsect|Ifprob) "),
                                  "<Bogus ");
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(std::regex_search(out.error, std::regex("state\\.xml:[0-9]+: ")));
  EXPECT_NE(out.error.find("unknown node <Bogus>"), std::string::npos) << out.error;
}

TEST(HostileStateTest, AGarbageArgumentIsAnError) {
  const auto out = resumeTampered("garbage_arg", std::regex("arg([0-9])=\"[^\"{]*\""), "arg$1=\"garbage\"");
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("got \"garbage\""), std::string::npos) << out.error;
}

TEST(HostileStateTest, ANanFitnessIsAnError) {
  const auto out = resumeTampered("nan_fitness", std::regex("<individual ([^>]*)fitness=\"[^\"]*\""),
                                  "<individual $1fitness=\"nan\"");
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(std::regex_search(out.error, std::regex("state\\.xml:[0-9]+: a malformed <individual>"))) << out.error;
}

TEST(HostileStateTest, AnAbsurdGenerationIsAnErrorNotAnOverflow) {
  const auto out = resumeTampered("huge_generation", std::regex("generation=\"1\""), "generation=\"2147483647\"");
  EXPECT_FALSE(out.ok);
  EXPECT_NE(out.error.find("malformed <evolution_state> attributes"), std::string::npos) << out.error;
}

TEST(HostileConfigTest, AFanOutThatAllowsGigabyteTreesIsRefused) {
  bt::Diagnostics out;
  const auto c = gp::readConfigText("<evolution>\n<depth init_min=\"1\" init_max=\"3\" max=\"4\"/>\n"
                                    "<primitives max_children=\"1000\"/>\n</evolution>",
                                    "c.xml", "", out);
  EXPECT_FALSE(c);
  bool found = false;
  for (const auto& d : out)
    found = found || d.message == "a tree of depth max 4 with max_children 1000 may have more than 2000000 nodes (the "
                                  "limit; --max-gp-nodes raises it): lower max or max_children";
  EXPECT_TRUE(found) << bt::formatAll(out);
  // The thesis' own configuration (fan-out 4, depth 10: 1398101 nodes at most) is within it.
  bt::Diagnostics none;
  EXPECT_TRUE(gp::checkConfig(gp::thesisConfig(), none, "t.xml")) << bt::formatAll(none);
}

}  // namespace
}  // namespace swarmbt
