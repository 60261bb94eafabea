// bt::Diagnostic::format: `FILE:LINE: PATH: message`, leaving out the unknown parts.
#include "bt/diagnostic.h"

#include <gtest/gtest.h>

namespace swarmbt {
namespace {

using bt::Diagnostic;

TEST(DiagnosticTest, FormatsAllParts) {
  const Diagnostic d{"tree.xml", 12, "/BehaviorTree/ReactiveSequence/Mulav",
                     "arg2 must be a real number, got \"{vprox}\""};
  EXPECT_EQ(d.format(),
            "tree.xml:12: /BehaviorTree/ReactiveSequence/Mulav: arg2 must be a real number, got \"{vprox}\"");
}

TEST(DiagnosticTest, LeavesOutTheUnknownParts) {
  EXPECT_EQ((Diagnostic{"tree.xml", 0, "/BehaviorTree/Mulav", "bad"}).format(), "tree.xml: /BehaviorTree/Mulav: bad");
  EXPECT_EQ((Diagnostic{"tree.xml", 3, "", "bad"}).format(), "tree.xml:3: bad");
  EXPECT_EQ((Diagnostic{"tree.xml", 0, "", "bad"}).format(), "tree.xml: bad");
  EXPECT_EQ((Diagnostic{"", 0, "/BehaviorTree/Ifsect", "bad"}).format(), "/BehaviorTree/Ifsect: bad");
  EXPECT_EQ((Diagnostic{"", 7, "/BehaviorTree", "bad"}).format(), "line 7: /BehaviorTree: bad");
  EXPECT_EQ((Diagnostic{"", 7, "", "bad"}).format(), "line 7: bad");
  EXPECT_EQ((Diagnostic{"", 0, "", "bad"}).format(), "bad");
}

TEST(DiagnosticTest, FormatAllWritesOneLineEach) {
  const bt::Diagnostics all{{"a.xml", 1, "/x", "first"}, {"b.xml", 2, "", "second"}};
  EXPECT_EQ(bt::formatAll(all), "a.xml:1: /x: first\nb.xml:2: second\n");
  EXPECT_EQ(bt::formatAll({}), "");
}

}  // namespace
}  // namespace swarmbt
