// The primitive set: made from the manifest, the behaviour library and the configuration;
// arguments drawn from each type's range.
#include "gp/primitive_set.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "gp_fixture.h"
#include "xml/values.h"

namespace swarmbt {
namespace {

using nodes::ArgType;
using test_support::library;
using test_support::thesisSet;

std::vector<std::string> names(const std::vector<gp::Primitive>& ps) {
  std::vector<std::string> out;
  for (const auto& p : ps) out.push_back(p.name);
  return out;
}

TEST(PrimitiveSetTest, ThesisSetHasTheControlNodesAndTheTerminalsWithoutRecruitment) {
  const gp::PrimitiveSet& set = thesisSet();
  EXPECT_EQ(names(set.functions()), (std::vector<std::string>{"ReactiveSequence", "ReactiveFallback", "Sequence",
                                                               "Fallback", "Inverter", "ForceSuccess", "ForceFailure",
                                                               "Repeat"}));
  EXPECT_EQ(set.terminals().size(), 21u);
  const auto t = names(set.terminals());
  EXPECT_EQ(std::count(t.begin(), t.end(), "Recruitment"), 0);
  EXPECT_EQ(std::count(t.begin(), t.end(), "RecruiterCount"), 0);
  EXPECT_EQ(std::count(t.begin(), t.end(), "Avoidance"), 0);
  EXPECT_EQ(std::count(t.begin(), t.end(), "Attraction"), 1);
  for (const auto& f : set.functions()) {
    EXPECT_EQ(f.min_children, 1) << f.name;
    const bool decorator = f.name == "Inverter" || f.name == "ForceSuccess" || f.name == "ForceFailure" || f.name == "Repeat";
    EXPECT_EQ(f.max_children, decorator ? 1 : 4) << f.name;
  }
  EXPECT_EQ(set.functions()[7].args, std::vector<ArgType>{ArgType::N100});  // Repeat's n
  EXPECT_EQ(set.entries(ArgType::ScalarWrite), (std::vector<std::string>{"pvote", "sscr"}));
  EXPECT_EQ(set.entries(ArgType::VectorWrite), (std::vector<std::string>{"vvote", "vscr"}));
  EXPECT_EQ(set.entries(ArgType::ScalarRead), (std::vector<std::string>{"sn", "sp", "pvote", "szero", "sscr"}));
  EXPECT_EQ(set.entries(ArgType::VectorRead),
            (std::vector<std::string>{"vprox", "vattr", "vhome", "vlift", "vvote", "vzero", "vscr"}));
  EXPECT_TRUE(set.entries(ArgType::F32).empty());
}

TEST(PrimitiveSetTest, ArgumentTypesOfAnyKnownNode) {
  const gp::PrimitiveSet& set = thesisSet();
  EXPECT_EQ(set.argTypes("Mulav"),
            (std::vector<ArgType>{ArgType::VectorWrite, ArgType::VectorRead, ArgType::F32, ArgType::VectorRead}));
  EXPECT_EQ(set.argTypes("NeighbourCount"), (std::vector<ArgType>{ArgType::Fx53, ArgType::Fx53}));
  EXPECT_EQ(set.argTypes("Recruitment"), std::vector<ArgType>{ArgType::F5});  // known, though not in the set
  EXPECT_EQ(set.argTypes("Sequence"), std::vector<ArgType>{});
  EXPECT_FALSE(set.argTypes("Nope"));
}

TEST(PrimitiveSetTest, DrawnArgumentsStayInTheirTypesRangesAndGrids) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng rng(7);
  std::map<ArgType, std::pair<double, double>> seenRange;
  std::map<ArgType, std::set<std::string>> seenEntries;
  for (int i = 0; i < 20000; ++i) {
    for (ArgType t : {ArgType::I8, ArgType::Angle8, ArgType::Fx53, ArgType::F32, ArgType::F5, ArgType::N100}) {
      const std::string text = set.drawArgument(t, rng);
      std::string why;
      const auto parsed = xml::parseArgText(text, &why);
      ASSERT_TRUE(parsed) << text;
      const double v = std::get<double>(*parsed);
      EXPECT_FALSE(nodes::checkLiteral(t, v)) << text;
      EXPECT_EQ(text, xml::formatLiteral(t, v));  // canonical already
      if (!nodes::info(t).integer) {
        EXPECT_EQ(text.size() - text.find('.'), 4u) << text;  // three decimals, exact
      }
      auto& r = seenRange.try_emplace(t, v, v).first->second;
      r.first = std::min(r.first, v);
      r.second = std::max(r.second, v);
    }
    for (ArgType t : {ArgType::ScalarRead, ArgType::VectorRead, ArgType::ScalarWrite, ArgType::VectorWrite})
      seenEntries[t].insert(set.drawArgument(t, rng));
  }
  EXPECT_EQ(seenRange[ArgType::I8], std::make_pair(-128.0, 127.0));
  EXPECT_EQ(seenRange[ArgType::Angle8], std::make_pair(-128.0, 127.0));
  EXPECT_EQ(seenRange[ArgType::Fx53], std::make_pair(-16.0, 15.875));
  EXPECT_EQ(seenRange[ArgType::N100], std::make_pair(1.0, 100.0));
  EXPECT_GE(seenRange[ArgType::F32].first, -32.0);
  EXPECT_LT(seenRange[ArgType::F32].first, -31.9);
  EXPECT_LE(seenRange[ArgType::F32].second, 32.0);
  EXPECT_GT(seenRange[ArgType::F32].second, 31.9);
  EXPECT_GE(seenRange[ArgType::F5].first, -5.0);
  EXPECT_LE(seenRange[ArgType::F5].second, 5.0);
  EXPECT_EQ(seenEntries[ArgType::ScalarWrite], (std::set<std::string>{"{pvote}", "{sscr}"}));
  EXPECT_EQ(seenEntries[ArgType::VectorWrite], (std::set<std::string>{"{vvote}", "{vscr}"}));
  EXPECT_EQ(seenEntries[ArgType::ScalarRead], (std::set<std::string>{"{sn}", "{sp}", "{pvote}", "{szero}", "{sscr}"}));
  EXPECT_EQ(seenEntries[ArgType::VectorRead].size(), 7u);
  EXPECT_EQ(seenEntries[ArgType::VectorRead].count("{vrecr}"), 0u);
}

TEST(PrimitiveSetTest, TheSameSeedDrawsTheSameArguments) {
  const gp::PrimitiveSet& set = thesisSet();
  bt::Rng a(99), b(99);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(set.drawArgument(ArgType::F32, a), set.drawArgument(ArgType::F32, b));
}

TEST(PrimitiveSetTest, MaxChildrenLimitsSequencesAndFallbacks) {
  gp::PrimitiveSelection sel = gp::thesisConfig().primitives;
  sel.max_children = 2;
  bt::Diagnostics out;
  const auto set = gp::PrimitiveSet::make(sel, library(), out);
  ASSERT_TRUE(set) << bt::formatAll(out);
  EXPECT_EQ(set->functions()[0].max_children, 2);
  EXPECT_EQ(set->functions()[4].max_children, 1);
}

TEST(PrimitiveSetTest, OptionalBehavioursMayBeListed) {
  gp::PrimitiveSelection sel = gp::thesisConfig().primitives;
  sel.terminals.push_back("Pick");
  sel.terminals.push_back("Recruitment");
  sel.entries.push_back("vrecr");
  bt::Diagnostics out;
  const auto set = gp::PrimitiveSet::make(sel, library(), out);
  ASSERT_TRUE(set) << bt::formatAll(out);
  EXPECT_EQ(set->terminals().back().name, "Recruitment");
  EXPECT_EQ(set->entries(ArgType::VectorRead).back(), "vrecr");
}

TEST(PrimitiveSetTest, TheGroupShareIsAnEntryOnlyWhenListed) {
  // sg (issue 15) is not in the thesis' entries, so existing configurations draw as before.
  gp::PrimitiveSelection sel = gp::thesisConfig().primitives;
  EXPECT_EQ(std::count(sel.entries.begin(), sel.entries.end(), "sg"), 0);
  sel.entries.push_back("sg");
  bt::Diagnostics out;
  const auto set = gp::PrimitiveSet::make(sel, library(), out);
  ASSERT_TRUE(set) << bt::formatAll(out);
  EXPECT_EQ(set->entries(ArgType::ScalarRead).back(), "sg");
  EXPECT_EQ(std::count(set->entries(ArgType::ScalarWrite).begin(), set->entries(ArgType::ScalarWrite).end(), "sg"), 0);
}

TEST(PrimitiveSetTest, ReportsEveryProblemOfASelection) {
  gp::PrimitiveSelection sel;
  sel.functions = {"Sequence", "Mulav", "Parallel", "Sequence"};
  sel.terminals = {"Avoidance", "Fallback", "Mulas", "Attraktion"};
  sel.entries = {"vvote", "vprox", "nothing"};
  sel.line = 12;
  bt::Diagnostics out;
  EXPECT_FALSE(gp::PrimitiveSet::make(sel, library(), out, "cfg.xml"));
  std::vector<std::string> messages;
  for (const auto& d : out) messages.push_back(d.format());
  EXPECT_EQ(messages,
            (std::vector<std::string>{
                "cfg.xml:12: /evolution/primitives: functions: Mulav is an execution node; list it under terminals",
                "cfg.xml:12: /evolution/primitives: functions: unknown control node Parallel",
                "cfg.xml:12: /evolution/primitives: Sequence is listed twice",
                "cfg.xml:12: /evolution/primitives: terminals: behaviour Avoidance is never a GP primitive (it is part "
                "of the fixed frame)",
                "cfg.xml:12: /evolution/primitives: terminals: Fallback is a control node; list it under functions",
                "cfg.xml:12: /evolution/primitives: terminals: unknown node or behaviour Attraktion",
                "cfg.xml:12: /evolution/primitives: entries: unknown blackboard entry nothing",
                "cfg.xml:12: /evolution/primitives: Mulas needs a S! entry (scalar blackboard entry (written)), but "
                "none of the listed entries is one",
            }));
}

}  // namespace
}  // namespace swarmbt
