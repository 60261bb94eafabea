// The typed arguments of SPEC §3.1: codes, ranges, the angle8 encoding, and the literal
// checks with their messages.
#include "nodes/arg_types.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

namespace swarmbt {
namespace {

using nodes::ArgType;

/// checkLiteral's problem as one text, "expected; hint" (the hint left out when empty), or
/// nullopt for a legal literal.
std::optional<std::string> problemText(ArgType type, double value) {
  const auto problem = nodes::checkLiteral(type, value);
  if (!problem) return std::nullopt;
  return problem->hint.empty() ? problem->expected : problem->expected + "; " + problem->hint;
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const std::optional<std::string> kOk = std::nullopt;

TEST(ArgTypesTest, CodesRoundTrip) {
  const std::pair<ArgType, const char*> codes[] = {
      {ArgType::I8, "i8"},          {ArgType::Angle8, "angle8"},     {ArgType::Fx53, "fx53"},
      {ArgType::F32, "f32"},        {ArgType::F5, "f5"},             {ArgType::N100, "n100"},
      {ArgType::ScalarRead, "S"},   {ArgType::VectorRead, "V"},      {ArgType::ScalarWrite, "S!"},
      {ArgType::VectorWrite, "V!"},
  };
  for (const auto& [type, code] : codes) {
    EXPECT_EQ(nodes::info(type).type, type) << code;
    EXPECT_EQ(nodes::info(type).code, code);
    EXPECT_EQ(nodes::argTypeFromCode(code), type) << code;
  }
  EXPECT_EQ(nodes::argTypeFromCode("int"), std::nullopt);
  EXPECT_EQ(nodes::argTypeFromCode("s"), std::nullopt);
  EXPECT_EQ(nodes::argTypeFromCode(""), std::nullopt);
}

TEST(ArgTypesTest, FactsOfEachType) {
  const auto& i8 = nodes::info(ArgType::I8);
  EXPECT_TRUE(i8.integer);
  EXPECT_FALSE(i8.entry);
  EXPECT_EQ(i8.min, -128);
  EXPECT_EQ(i8.max, 127);
  EXPECT_EQ(i8.groot_type, "int");
  const auto& fx = nodes::info(ArgType::Fx53);
  EXPECT_FALSE(fx.integer);
  EXPECT_EQ(fx.min, -16.0);
  EXPECT_EQ(fx.max, 15.875);
  EXPECT_EQ(fx.step, 0.125);
  EXPECT_EQ(fx.groot_type, "double");
  const auto& f32 = nodes::info(ArgType::F32);
  EXPECT_EQ(f32.gp_min, -32);
  EXPECT_EQ(f32.gp_max, 32);
  EXPECT_EQ(f32.step, 0);
  const auto& f5 = nodes::info(ArgType::F5);
  EXPECT_EQ(f5.min, -5);
  EXPECT_EQ(f5.max, 5);
  const auto& n100 = nodes::info(ArgType::N100);
  EXPECT_TRUE(n100.integer);
  EXPECT_EQ(n100.min, 1);
  EXPECT_EQ(n100.max, 100);
  EXPECT_EQ(nodes::info(ArgType::Angle8).groot_type, "int");
  // Entries.
  for (ArgType t : {ArgType::ScalarRead, ArgType::VectorRead, ArgType::ScalarWrite, ArgType::VectorWrite})
    EXPECT_TRUE(nodes::info(t).entry);
  EXPECT_FALSE(nodes::info(ArgType::ScalarRead).vector);
  EXPECT_TRUE(nodes::info(ArgType::VectorRead).vector);
  EXPECT_FALSE(nodes::info(ArgType::VectorRead).write);
  EXPECT_TRUE(nodes::info(ArgType::ScalarWrite).write);
  EXPECT_TRUE(nodes::info(ArgType::VectorWrite).write);
  EXPECT_TRUE(nodes::info(ArgType::VectorWrite).vector);
  EXPECT_EQ(nodes::info(ArgType::VectorRead).groot_type, "Vector");
  EXPECT_EQ(nodes::info(ArgType::ScalarWrite).groot_type, "double");
}

TEST(ArgTypesTest, Angle8IsPiTimesIOver128) {
  EXPECT_EQ(nodes::angle8ToRadians(-128), -std::numbers::pi);
  EXPECT_EQ(nodes::angle8ToRadians(0), 0.0);
  EXPECT_NEAR(nodes::angle8ToRadians(64), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(nodes::angle8ToRadians(127), std::numbers::pi * 127 / 128, 1e-15);
  EXPECT_NEAR(nodes::angle8ToRadians(-1), -std::numbers::pi / 128, 1e-15);
}

TEST(CheckLiteralTest, I8AndAngle8) {
  for (ArgType t : {ArgType::I8, ArgType::Angle8}) {
    SCOPED_TRACE(nodes::info(t).code);
    EXPECT_EQ(problemText(t, -128), kOk);
    EXPECT_EQ(problemText(t, 0), kOk);
    EXPECT_EQ(problemText(t, 127), kOk);
    EXPECT_EQ(problemText(t, 128), "an integer in -128..127");
    EXPECT_EQ(problemText(t, -129), "an integer in -128..127");
    EXPECT_EQ(problemText(t, 1.5), "an integer in -128..127");
    EXPECT_EQ(problemText(t, -0.001), "an integer in -128..127");
    EXPECT_EQ(problemText(t, 1000.5), "an integer in -128..127");
    EXPECT_EQ(problemText(t, kNaN), "a finite number");
    EXPECT_EQ(problemText(t, kInf), "a finite number");
  }
}

TEST(CheckLiteralTest, Fx53NamesTheNearestLegalValues) {
  EXPECT_EQ(problemText(ArgType::Fx53, 0.25), kOk);
  EXPECT_EQ(problemText(ArgType::Fx53, 0.0), kOk);
  EXPECT_EQ(problemText(ArgType::Fx53, -16.0), kOk);
  EXPECT_EQ(problemText(ArgType::Fx53, 15.875), kOk);
  EXPECT_EQ(problemText(ArgType::Fx53, -0.25), kOk);
  EXPECT_EQ(problemText(ArgType::Fx53, 15.0), kOk);
  EXPECT_EQ(problemText(ArgType::Fx53, 0.3),
            "a multiple of 0.125 (5.3 fixed point); the nearest legal values are 0.250 and 0.375");
  EXPECT_EQ(problemText(ArgType::Fx53, -0.3),
            "a multiple of 0.125 (5.3 fixed point); the nearest legal values are -0.375 and -0.250");
  EXPECT_EQ(problemText(ArgType::Fx53, 0.01),
            "a multiple of 0.125 (5.3 fixed point); the nearest legal values are 0.000 and 0.125");
  EXPECT_EQ(problemText(ArgType::Fx53, 15.8),
            "a multiple of 0.125 (5.3 fixed point); the nearest legal values are 15.750 and 15.875");
}

TEST(CheckLiteralTest, Fx53OutOfRangeNamesTheNearestLegalValue) {
  EXPECT_EQ(problemText(ArgType::Fx53, 16.0),
            "in -16.000..15.875 (5.3 fixed point); the nearest legal value is 15.875");
  EXPECT_EQ(problemText(ArgType::Fx53, 15.9),
            "in -16.000..15.875 (5.3 fixed point); the nearest legal value is 15.875");
  EXPECT_EQ(problemText(ArgType::Fx53, 100.0),
            "in -16.000..15.875 (5.3 fixed point); the nearest legal value is 15.875");
  EXPECT_EQ(problemText(ArgType::Fx53, -16.125),
            "in -16.000..15.875 (5.3 fixed point); the nearest legal value is -16.000");
  EXPECT_EQ(problemText(ArgType::Fx53, -1e9),
            "in -16.000..15.875 (5.3 fixed point); the nearest legal value is -16.000");
  EXPECT_EQ(problemText(ArgType::Fx53, kNaN), "a finite number");
  EXPECT_EQ(problemText(ArgType::Fx53, -kInf), "a finite number");
}

TEST(CheckLiteralTest, TheProblemSplitsIntoWhatIsExpectedAndAHint) {
  const auto multiple = nodes::checkLiteral(ArgType::Fx53, 0.3);
  ASSERT_TRUE(multiple.has_value());
  EXPECT_EQ(multiple->expected, "a multiple of 0.125 (5.3 fixed point)");
  EXPECT_EQ(multiple->hint, "the nearest legal values are 0.250 and 0.375");
  const auto range = nodes::checkLiteral(ArgType::Fx53, 20.0);
  ASSERT_TRUE(range.has_value());
  EXPECT_EQ(range->expected, "in -16.000..15.875 (5.3 fixed point)");
  EXPECT_EQ(range->hint, "the nearest legal value is 15.875");
  const auto integer = nodes::checkLiteral(ArgType::I8, 200);
  ASSERT_TRUE(integer.has_value());
  EXPECT_EQ(integer->expected, "an integer in -128..127");
  EXPECT_EQ(integer->hint, "");
  EXPECT_FALSE(nodes::checkLiteral(ArgType::I8, 100).has_value());
}

TEST(CheckLiteralTest, N100) {
  EXPECT_EQ(problemText(ArgType::N100, 1), kOk);
  EXPECT_EQ(problemText(ArgType::N100, 100), kOk);
  EXPECT_EQ(problemText(ArgType::N100, 0), "an integer in 1..100");
  EXPECT_EQ(problemText(ArgType::N100, -3), "an integer in 1..100");
  EXPECT_EQ(problemText(ArgType::N100, 101), "an integer in 1..100");
  EXPECT_EQ(problemText(ArgType::N100, 2.5), "an integer in 1..100");
}

TEST(CheckLiteralTest, F5AndF32) {
  EXPECT_EQ(problemText(ArgType::F5, -5), kOk);
  EXPECT_EQ(problemText(ArgType::F5, 5), kOk);
  EXPECT_EQ(problemText(ArgType::F5, 0.123456), kOk);
  EXPECT_EQ(problemText(ArgType::F5, 5.001), "a real number in [-5.000, 5.000]");
  EXPECT_EQ(problemText(ArgType::F5, -5.5), "a real number in [-5.000, 5.000]");
  EXPECT_EQ(problemText(ArgType::F5, kNaN), "a finite number");
  EXPECT_EQ(problemText(ArgType::F32, 1e308), kOk);
  EXPECT_EQ(problemText(ArgType::F32, -1e308), kOk);
  EXPECT_EQ(problemText(ArgType::F32, 0.1), kOk);
  EXPECT_EQ(problemText(ArgType::F32, kInf), "a finite number");
  EXPECT_EQ(problemText(ArgType::F32, kNaN), "a finite number");
}

TEST(CheckLiteralTest, EntriesHaveNoLiteralToCheck) {
  for (ArgType t : {ArgType::ScalarRead, ArgType::VectorRead, ArgType::ScalarWrite, ArgType::VectorWrite})
    EXPECT_EQ(problemText(t, 1.5), kOk);
}

}  // namespace
}  // namespace swarmbt
