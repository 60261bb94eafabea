// The one number reader of every input (issue 10): the same rules for tree arguments,
// scenarios, the GP configuration, state files and command-line values.
#include "bt/number_reader.h"

#include <gtest/gtest.h>

#include <limits>

namespace swarmbt {
namespace {

TEST(NumberReaderTest, RealsAsPeopleWriteThem) {
  EXPECT_EQ(bt::readReal("2.5"), 2.5);
  EXPECT_EQ(bt::readReal("-3.140"), -3.14);
  EXPECT_EQ(bt::readReal("+1"), 1.0);
  EXPECT_EQ(bt::readReal(" 1e-3\n"), 1e-3);
  EXPECT_EQ(bt::readReal(".5"), 0.5);
  EXPECT_EQ(bt::readReal("-0"), 0.0);
}

TEST(NumberReaderTest, NoHexNoInfinityNoNanNoSecondSignNoTrailingText) {
  for (const char* bad : {"", " ", "+-1", "-+1", "--1", "++1", "+", "-", "0x1p3", "0x10", "inf", "-inf", "nan",
                          "infinity", "1e999", "-1e999", "1.5x", "1 2", "1,5", "e5", "+e5", "1e", "\xef\xbc\x91"})
    EXPECT_FALSE(bt::readReal(bad)) << '"' << bad << '"';
}

TEST(NumberReaderTest, IntegersAreNeverNarrowed) {
  EXPECT_EQ(bt::readInteger("16", 0, 256), 16);
  EXPECT_EQ(bt::readInteger("+16", 0, 256), 16);
  EXPECT_EQ(bt::readInteger("-128", -128, 127), -128);
  EXPECT_FALSE(bt::readInteger("4294967312", 0, std::numeric_limits<int>::max()));  // 2^32 + 16
  EXPECT_FALSE(bt::readInteger("99999999999999999999", 0, std::numeric_limits<std::int64_t>::max()));
  EXPECT_FALSE(bt::readInteger("1.0", 0, 10));
  EXPECT_FALSE(bt::readInteger("1e2", 0, 1000));
  EXPECT_FALSE(bt::readInteger("-1", 0, 10));
  EXPECT_FALSE(bt::readInteger("+-1", -10, 10));
  EXPECT_FALSE(bt::readInteger("0x10", 0, 100));
}

TEST(NumberReaderTest, SeedsUseTheWholeUnsignedRangeAndNothingElse) {
  EXPECT_EQ(bt::readUnsigned("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(bt::readUnsigned("0"), 0u);
  EXPECT_FALSE(bt::readUnsigned("18446744073709551616"));  // 2^64
  EXPECT_FALSE(bt::readUnsigned("-1"));
  EXPECT_FALSE(bt::readUnsigned(""));
  EXPECT_FALSE(bt::readUnsigned("1 "  "x"));
}

TEST(NumberReaderTest, IntegerText) {
  EXPECT_TRUE(bt::isIntegerText("5"));
  EXPECT_TRUE(bt::isIntegerText("-128"));
  EXPECT_TRUE(bt::isIntegerText(" +7 "));
  EXPECT_FALSE(bt::isIntegerText("+-7"));
  EXPECT_FALSE(bt::isIntegerText("5.0"));
  EXPECT_FALSE(bt::isIntegerText("-"));
}

}  // namespace
}  // namespace swarmbt
