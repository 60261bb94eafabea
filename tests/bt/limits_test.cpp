// Work and size limits (bt/limits.h) and the per-file cap on diagnostics (issue 10).
#include "bt/limits.h"

#include <gtest/gtest.h>

#include "bt/diagnostic_cap.h"

namespace swarmbt {
namespace {

TEST(LimitsTest, ShortValuesAreQuotedWholeLongOnesByTheirStartAndLength) {
  EXPECT_EQ(bt::quoted("{vprox}"), "{vprox}");
  const std::string exact(80, 'a');
  EXPECT_EQ(bt::quoted(exact), exact);
  EXPECT_EQ(bt::quoted(std::string(10485760, 'b')), std::string(80, 'b') + "... (10485760 bytes)");
}

TEST(LimitsTest, QuotingNeverCutsAUtf8Character) {
  const std::string text = std::string(79, 'a') + "\xc3\xa9" + "zzz";  // 'é' spans bytes 80 and 81
  EXPECT_EQ(bt::quoted(text), std::string(79, 'a') + "... (84 bytes)");
}

TEST(LimitsTest, DiagnosticsBeyondTheLimitAreCountedInOneLine) {
  bt::Diagnostics out{{"other.xml", 1, "", "before"}};
  bt::DiagnosticCap cap(out);
  for (int k = 0; k < 1000000; ++k) {
    if (cap.full()) cap.drop(); else cap.add({"f.xml", k + 1, "/P", "bad"});
  }
  EXPECT_EQ(cap.problems(), 1000000u);
  cap.finish("f.xml");
  ASSERT_EQ(out.size(), 102u);
  EXPECT_EQ(out[100].line, 100);
  EXPECT_EQ(out[101].format(), "f.xml: 999900 more problems not shown (the first 100 are; --max-diagnostics shows more)");
}

TEST(LimitsTest, TheLimitIsAnOption) {
  bt::Limits two;
  two.max_diagnostics = 2;
  bt::setLimits(two);
  bt::Diagnostics out;
  bt::DiagnosticCap cap(out);
  for (int k = 0; k < 3; ++k) cap.add({"f.xml", k + 1, "", "bad"});
  cap.finish("f.xml");
  bt::setLimits({});
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[2].message, "1 more problem not shown (the first 2 are; --max-diagnostics shows more)");
}

}  // namespace
}  // namespace swarmbt
