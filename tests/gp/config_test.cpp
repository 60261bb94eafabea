// The evolution configuration file: the shipped thesis setup, the round trip of the written
// file, errors with file, line and element, and seed trees.
#include "gp/config.h"

#include <gtest/gtest.h>

#include "gp_fixture.h"
#include "xml/builder.h"

namespace swarmbt {
namespace {

using test_support::library;

const std::string kSource = SWARMBT_SOURCE_DIR;

void expectSame(const gp::GpConfig& a, const gp::GpConfig& b) {
  EXPECT_EQ(a.generations, b.generations);
  EXPECT_EQ(a.population, b.population);
  EXPECT_EQ(a.evals, b.evals);
  EXPECT_EQ(a.threads, b.threads);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.elite, b.elite);
  EXPECT_EQ(a.crossover_fraction, b.crossover_fraction);
  EXPECT_EQ(a.p_inner, b.p_inner);
  EXPECT_EQ(a.p_param, b.p_param);
  EXPECT_EQ(a.p_point, b.p_point);
  EXPECT_EQ(a.p_subtree, b.p_subtree);
  EXPECT_EQ(a.init_depth_min, b.init_depth_min);
  EXPECT_EQ(a.init_depth_max, b.init_depth_max);
  EXPECT_EQ(a.max_depth, b.max_depth);
  EXPECT_EQ(a.subtree_depth_max, b.subtree_depth_max);
  EXPECT_EQ(a.scenario_file, b.scenario_file);
  EXPECT_EQ(a.t_sim_s, b.t_sim_s);
  EXPECT_EQ(a.t_explore_s, b.t_explore_s);
  EXPECT_EQ(a.primitives.functions, b.primitives.functions);
  EXPECT_EQ(a.primitives.terminals, b.primitives.terminals);
  EXPECT_EQ(a.primitives.entries, b.primitives.entries);
  EXPECT_EQ(a.primitives.max_children, b.primitives.max_children);
  EXPECT_EQ(a.libraries, b.libraries);
  EXPECT_EQ(a.p_insert, b.p_insert);
  EXPECT_EQ(a.p_delete, b.p_delete);
  EXPECT_EQ(a.distinct, b.distinct);
  EXPECT_EQ(a.simplify, b.simplify);
  EXPECT_EQ(a.insert, b.insert);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.parsimony, b.parsimony);
  EXPECT_EQ(a.max_size, b.max_size);
  EXPECT_EQ(a.validation_top, b.validation_top);
  EXPECT_EQ(a.validation_seeds, b.validation_seeds);
  ASSERT_EQ(a.seed_tree.has_value(), b.seed_tree.has_value());
  if (a.seed_tree) {
    EXPECT_EQ(a.seed_tree->text(library()), b.seed_tree->text(library()));
  }
}

TEST(ConfigTest, ShippedThesisFileIsTheBuiltInDefault) {
  bt::Diagnostics out;
  const auto c = gp::readConfigFile(kSource + "/examples/gp/thesis.xml", out);
  ASSERT_TRUE(c) << bt::formatAll(out);
  gp::GpConfig expected = gp::thesisConfig();
  expected.t_sim_s = 120.0;
  expected.t_explore_s = 10.0;
  expectSame(*c, expected);
  // Table 9.1 with the depths of §10.
  EXPECT_EQ(c->generations, 200);
  EXPECT_EQ(c->population, 20);
  EXPECT_EQ(c->evals, 4);
  EXPECT_EQ(c->elite, 3);
  EXPECT_EQ(c->crossover_fraction, 0.7);
  EXPECT_EQ(c->p_inner, 0.9);
  EXPECT_EQ(c->init_depth_min, 1);
  EXPECT_EQ(c->init_depth_max, 5);
  EXPECT_TRUE(gp::PrimitiveSet::make(c->primitives, library(), out)) << bt::formatAll(out);
}

TEST(ConfigTest, AnEmptyEvolutionElementIsTheThesisSetup) {
  bt::Diagnostics out;
  const auto c = gp::readConfigText("<evolution/>", "c.xml", "", out);
  ASSERT_TRUE(c) << bt::formatAll(out);
  expectSame(*c, gp::thesisConfig());
}

TEST(ConfigTest, WrittenFileReadsBackExactly) {
  gp::GpConfig c = gp::thesisConfig();
  c.generations = 7;
  c.population = 9;
  c.evals = 2;
  c.threads = 3;
  c.seed = 18446744073709551615ULL;
  c.elite = 1;
  c.crossover_fraction = 0.123456789;
  c.p_inner = 1.0 / 3.0;
  c.p_param = 0.0;
  c.p_subtree = 1.0;
  c.init_depth_min = 0;
  c.init_depth_max = 2;
  c.max_depth = 6;
  c.subtree_depth_max = 1;
  c.scenario_file = "/tmp/scenario & co.xml";
  c.t_sim_s = 12.5;
  c.primitives.terminals = {"Stop", "Home", "Pick"};
  c.primitives.max_children = 3;
  c.libraries = {"/tmp/mine.xml"};
  c.p_insert = 0.25;
  c.p_delete = 0.125;
  c.distinct = true;
  c.simplify = true;
  c.insert = "rule";
  c.objective = "task";
  c.parsimony = "none";
  c.max_size = 33;
  c.validation_top = 2;
  c.validation_seeds = 7;
  std::string error;
  c.seed_tree = *gp::Genome::parse("<Sequence><Home/><Nest arg0=\"1.000\"/></Sequence>", &error);
  const std::string text = gp::writeConfigText(c, library());
  bt::Diagnostics out;
  const auto back = gp::readConfigText(text, "config.xml", "/elsewhere", out);
  ASSERT_TRUE(back) << bt::formatAll(out) << text;
  expectSame(*back, c);
  EXPECT_EQ(gp::writeConfigText(*back, library()), text);
  EXPECT_NE(text.find("  <seed_tree>\n    <Sequence>\n      <Home/>\n"), std::string::npos) << text;
}

TEST(ConfigTest, RelativePathsAreResolvedAgainstTheConfigFolder) {
  bt::Diagnostics out;
  const auto c = gp::readConfigText(
      "<evolution><scenario file=\"../s/a.xml\"/><library file=\"lib.xml\"/><seed_tree file=\"/abs/seed.xml\"/></evolution>",
      "cfg/c.xml", "cfg/sub", out);
  ASSERT_TRUE(c) << bt::formatAll(out);
  EXPECT_EQ(c->scenario_file, "cfg/s/a.xml");
  EXPECT_EQ(c->libraries, std::vector<std::string>{"cfg/sub/lib.xml"});
  EXPECT_EQ(c->seed_tree_file, "/abs/seed.xml");
  EXPECT_FALSE(c->seed_tree);
}

TEST(ConfigTest, ErrorsNameFileLineElementAndWhatWasExpected) {
  const char* text =
      "<evolution>\n"
      "  <run generations=\"ten\" population=\"20\" evals=\"0\"/>\n"
      "  <breeding p_inner=\"1.5\" elitism=\"3\"/>\n"
      "  <depth init_min=\"2\"/>\n"
      "  <mutation/>\n"
      "  <run/>\n"
      "  <primitives><functions>Sequence</functions><extras/></primitives>\n"
      "</evolution>\n";
  bt::Diagnostics out;
  EXPECT_FALSE(gp::readConfigText(text, "c.xml", "", out));
  std::vector<std::string> messages;
  for (const auto& d : out) messages.push_back(d.format());
  EXPECT_EQ(messages,
            (std::vector<std::string>{
                "c.xml:2: /evolution/run: generations must be an integer in 1..1000000, got \"ten\"",
                "c.xml:2: /evolution/run: evals must be an integer in 1..1000000, got \"0\"",
                "c.xml:3: /evolution/breeding: p_inner must be a number in [0.000, 1.000], got \"1.5\"",
                "c.xml:3: /evolution/breeding: unknown attribute elitism (expected elite, crossover_fraction, "
                "p_inner, p_param, p_point, p_subtree, p_insert, p_delete, insert, distinct, simplify)",
                "c.xml:5: /evolution/mutation: unexpected element <mutation> (expected run, evaluation, objective, "
                "scenario, breeding, bloat, depth, primitives, validation, final_validation, library, seed_tree)",
                "c.xml:6: /evolution/run: <run> appears twice",
                "c.xml:7: /evolution/primitives/extras: unexpected element <extras> (expected <functions>, "
                "<terminals>, <entries>)",
            }));
}

TEST(ConfigTest, PhaseTimesHaveTheScenariosLimitAndTheConfigurationsLine) {
  // A configuration that reads is never refused later by the scenario it makes (that error
  // named no file).
  bt::Diagnostics out;
  EXPECT_FALSE(gp::readConfigText("<evolution>\n  <scenario t_sim=\"1e6\" t_explore=\"100001\"/>\n</evolution>\n", "c.xml",
                                  "", out));
  std::vector<std::string> messages;
  for (const auto& d : out) messages.push_back(d.format());
  EXPECT_EQ(messages, (std::vector<std::string>{
                          "c.xml:2: /evolution/scenario: t_sim must be a number in [0.100, 100000.000], got \"1e6\"",
                          "c.xml:2: /evolution/scenario: t_explore must be a number in [0.000, 100000.000], got \"100001\"",
                      }));
  out.clear();
  EXPECT_TRUE(gp::readConfigText("<evolution><scenario t_sim=\"100000\"/></evolution>", "c.xml", "", out));
}

TEST(ConfigTest, TheObjectiveBloatAndValidationSettingsAreChecked) {
  const char* text =
      "<evolution>\n"
      "  <objective name=\"deliveries\"/>\n"
      "  <bloat parsimony=\"lexicographic\" max_size=\"-1\"/>\n"
      "  <breeding distinct=\"yes\" p_insert=\"2\" simplify=\"1\"/>\n"
      "  <validation top=\"3\"/>\n"
      "</evolution>\n";
  bt::Diagnostics out;
  EXPECT_FALSE(gp::readConfigText(text, "c.xml", "", out));
  std::vector<std::string> messages;
  for (const auto& d : out) messages.push_back(d.format());
  EXPECT_EQ(messages, (std::vector<std::string>{
                          "c.xml:2: /evolution/objective: name must be one of thesis, task, got \"deliveries\"",
                          "c.xml:3: /evolution/bloat: parsimony must be one of covariant, none, got \"lexicographic\"",
                          "c.xml:3: /evolution/bloat: max_size must be an integer in 0..1000000, got \"-1\"",
                          "c.xml:4: /evolution/breeding: p_insert must be a number in [0.000, 1.000], got \"2\"",
                          "c.xml:4: /evolution/breeding: distinct must be true or false, got \"yes\"",
                          "c.xml:4: /evolution/breeding: simplify must be true or false, got \"1\"",
                      }));
  out.clear();
  EXPECT_FALSE(gp::readConfigText("<evolution><validation top=\"3\"/></evolution>", "c.xml", "", out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].format(),
            "c.xml: validation needs both top and seeds above 0 (or both 0: no validation), got top 3 and seeds 0");
  // Left out, each is the thesis' choice: the objective F, covariant parsimony, no validation.
  out.clear();
  const auto c = gp::readConfigText("<evolution/>", "c.xml", "", out);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->objective, "thesis");
  EXPECT_EQ(c->parsimony, "covariant");
  EXPECT_EQ(c->max_size, 0);
  EXPECT_EQ(c->validation_top, 0);
  EXPECT_FALSE(c->distinct);
  EXPECT_FALSE(c->simplify);
  EXPECT_EQ(c->p_insert, 0.0);
}

TEST(ConfigTest, InconsistentNumbersAreReported) {
  bt::Diagnostics out;
  EXPECT_FALSE(gp::readConfigText(
      "<evolution><run population=\"2\"/><depth init_min=\"4\" init_max=\"3\" max=\"2\"/></evolution>", "c.xml", "",
      out));
  std::vector<std::string> messages;
  for (const auto& d : out) messages.push_back(d.format());
  EXPECT_EQ(messages, (std::vector<std::string>{
                          "c.xml: elite must be in 0..population (2), got 3",
                          "c.xml: the initial depth range [4, 3] must have 0 <= init_min <= init_max",
                          "c.xml: init_max (3) must not exceed the maximum depth max (2)",
                      }));
}

TEST(ConfigTest, NotAConfigurationFile) {
  bt::Diagnostics out;
  EXPECT_FALSE(gp::readConfigText("<root/>", "c.xml", "", out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].format(), "c.xml:1: expected <evolution> as the document element, got <root>");
  out.clear();
  EXPECT_FALSE(gp::readConfigFile("/nonexistent/c.xml", out));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].format(), "/nonexistent/c.xml: cannot read the configuration: No such file or directory");
}

TEST(SeedTreeTest, AFramedControllerLosesItsFrame) {
  bt::Diagnostics out;
  const auto seed = gp::readSeedTree(kSource + "/examples/gp/seed.xml", library(), out);
  ASSERT_TRUE(seed) << bt::formatAll(out);
  EXPECT_STREQ(seed->top().Name(), "ReactiveFallback");
  EXPECT_EQ(test_support::countElements(seed->top(), "Avoidance"), 0);
  EXPECT_EQ(seed->size(), 15);
  EXPECT_TRUE(gp::checkSeedTree(*seed, gp::thesisConfig(), library(), out)) << bt::formatAll(out);
}

TEST(SeedTreeTest, AFrameWithSeveralNodesAfterAvoidanceIsRecognised) {
  // ReactiveFallback(Avoidance, a, b) ticks like ReactiveFallback(Avoidance, ReactiveFallback(a, b)):
  // the genome is the inner fallback, and no second Avoidance is evolved.
  const char* text =
      "<root><BehaviorTree ID=\"Main\"><ReactiveFallback><Avoidance name=\"safe\"/>"
      "<ReactiveSequence><Item arg0=\"2\"/><Position/></ReactiveSequence><Exploration/></ReactiveFallback>"
      "</BehaviorTree></root>\n";
  bt::Diagnostics out;
  const auto doc = xml::readTreeText(text, "s.xml", library(), out);
  ASSERT_TRUE(doc) << bt::formatAll(out);
  const gp::Genome seed = gp::prepareSeedTree(*doc->mainBody(), library());
  EXPECT_EQ(seed.text(library()),
            "<ReactiveFallback>\n"
            "  <ReactiveSequence>\n"
            "    <Item arg0=\"2.000\"/>\n"
            "    <Position/>\n"
            "  </ReactiveSequence>\n"
            "  <Exploration/>\n"
            "</ReactiveFallback>\n");
  // Avoidance with a child, or not first, is no frame: the tree is kept whole.
  const auto other = xml::readTreeText(
      "<root><BehaviorTree ID=\"Main\"><ReactiveFallback><Stop/><Avoidance/><Home/></ReactiveFallback>"
      "</BehaviorTree></root>\n",
      "t.xml", library(), out);
  ASSERT_TRUE(other) << bt::formatAll(out);
  EXPECT_EQ(test_support::countElements(gp::prepareSeedTree(*other->mainBody(), library()).top(), "Avoidance"), 1);
}

TEST(SeedTreeTest, NodesOutsideThePrimitiveSetAreNamedOnceInOrder) {
  bt::Diagnostics out;
  auto config = gp::readConfigFile(kSource + "/examples/gp/deliver.xml", out);
  ASSERT_TRUE(config) << bt::formatAll(out);
  const auto set = gp::PrimitiveSet::make(config->primitives, library(), out);
  ASSERT_TRUE(set) << bt::formatAll(out);
  const auto reference = gp::readSeedTree(kSource + "/examples/controllers/transport.xml", library(), out);
  ASSERT_TRUE(reference) << bt::formatAll(out);
  EXPECT_EQ(gp::outsidePrimitives(*reference, *set),
            (std::vector<std::string>{"Ifprob", "Mulav", "Ifsect", "Sequence", "Repeat"}));
  const auto seed = gp::readSeedTree(kSource + "/examples/gp/seed.xml", library(), out);
  ASSERT_TRUE(seed) << bt::formatAll(out);
  EXPECT_TRUE(gp::outsidePrimitives(*seed, *set).empty());
}

TEST(SeedTreeTest, ABareTreeIsKeptAndSubTreesAreInlined) {
  const char* text =
      "<root main_tree_to_execute=\"Main\">\n"
      "  <BehaviorTree ID=\"Main\"><Sequence><!-- note --><SubTree ID=\"Go\"/><Stop/></Sequence></BehaviorTree>\n"
      "  <BehaviorTree ID=\"Go\"><Fallback><Nest arg0=\"2\"/><Home/></Fallback></BehaviorTree>\n"
      "</root>\n";
  bt::Diagnostics out;
  const auto doc = xml::readTreeText(text, "s.xml", library(), out);
  ASSERT_TRUE(doc) << bt::formatAll(out);
  const gp::Genome seed = gp::prepareSeedTree(*doc->mainBody(), library());
  EXPECT_EQ(seed.text(library()),
            "<Sequence>\n"
            "  <Fallback>\n"
            "    <Nest arg0=\"2.000\"/>\n"
            "    <Home/>\n"
            "  </Fallback>\n"
            "  <Stop/>\n"
            "</Sequence>\n");
}

TEST(SeedTreeTest, ASeedDeeperThanTheLimitIsRefused) {
  std::string error;
  const auto seed = gp::Genome::parse("<Inverter><Inverter><Inverter><Stop/></Inverter></Inverter></Inverter>", &error);
  gp::GpConfig c = gp::thesisConfig();
  c.max_depth = 2;
  c.init_depth_max = 2;
  bt::Diagnostics out;
  EXPECT_FALSE(gp::checkSeedTree(*seed, c, library(), out, "seed.xml"));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].format(),
            "seed.xml: the seed tree has depth 3 (without the frame), more than the maximum depth 2");
}

TEST(SeedTreeTest, ABadEmbeddedSeedIsReportedWithItsPath) {
  std::string error;
  const auto seed = gp::Genome::parse("<Sequence><Mulav arg0=\"{vprox}\"/></Sequence>", &error);
  bt::Diagnostics out;
  EXPECT_FALSE(gp::checkSeedTree(*seed, gp::thesisConfig(), library(), out, "config.xml"));
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out[0].path, "/Sequence/Mulav");
}

}  // namespace
}  // namespace swarmbt
