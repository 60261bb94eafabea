// Argument texts (xml/values.h): what parseArgText accepts and the reasons it gives, and the
// canonical text of reals, integers and [r;θ] vectors.
#include "xml/values.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace swarmbt {
namespace {

using xml::ArgText;
using xml::EntryRef;
using xml::parseArgText;
using xml::PolarLiteral;

double number(const std::string& text) {
  std::string why;
  const auto v = parseArgText(text, &why);
  EXPECT_TRUE(v.has_value()) << text << ": " << why;
  const double* d = v ? std::get_if<double>(&*v) : nullptr;
  EXPECT_NE(d, nullptr) << text;
  return d ? *d : NAN;
}

std::string whyNot(const std::string& text) {
  std::string why = "(no reason)";
  const auto v = parseArgText(text, &why);
  EXPECT_FALSE(v.has_value()) << text;
  return why;
}

TEST(ValuesTest, ParsesNumbers) {
  EXPECT_EQ(number("5"), 5.0);
  EXPECT_EQ(number("-128"), -128.0);
  EXPECT_EQ(number("+7"), 7.0);
  EXPECT_EQ(number("-3.140"), -3.14);
  EXPECT_EQ(number("  0.0995\t"), 0.0995);
  EXPECT_EQ(number("1e3"), 1000.0);
  EXPECT_EQ(number("2.5E-1"), 0.25);
  EXPECT_EQ(number(".5"), 0.5);
  EXPECT_EQ(number("-0"), 0.0);
}

TEST(ValuesTest, ParsesVectors) {
  std::string why;
  const auto v = parseArgText("[1.2;3.4]", &why);
  ASSERT_TRUE(v);
  const auto* p = std::get_if<PolarLiteral>(&*v);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->r, 1.2);
  EXPECT_EQ(p->theta, 3.4);
  const auto w = parseArgText(" [ 0 ; -7 ] ", &why);  // θ as written, not wrapped
  ASSERT_TRUE(w);
  EXPECT_EQ(std::get<PolarLiteral>(*w).r, 0.0);
  EXPECT_EQ(std::get<PolarLiteral>(*w).theta, -7.0);
  const bt::Vec2 c = PolarLiteral{2.0, std::acos(-1.0) / 2}.cartesian();
  EXPECT_NEAR(c.x, 0.0, 1e-12);
  EXPECT_NEAR(c.y, 2.0, 1e-12);
}

TEST(ValuesTest, ParsesEntries) {
  std::string why;
  for (const char* text : {"{vprox}", " {vprox} ", "{ vprox }"}) {
    const auto v = parseArgText(text, &why);
    ASSERT_TRUE(v) << text;
    ASSERT_NE(std::get_if<EntryRef>(&*v), nullptr) << text;
    EXPECT_EQ(std::get<EntryRef>(*v).name, "vprox");
  }
  const auto u = parseArgText("{my_entry2}", &why);
  ASSERT_TRUE(u);
  EXPECT_EQ(std::get<EntryRef>(*u).name, "my_entry2");  // unknown names are the builder's business
}

TEST(ValuesTest, SaysWhyATextIsNoValue) {
  EXPECT_EQ(whyNot(""), "an empty value");
  EXPECT_EQ(whyNot("   "), "an empty value");
  EXPECT_EQ(whyNot("{vprox"), "a '{' without its '}'");
  EXPECT_EQ(whyNot("{}"), "a blackboard name that is not a plain identifier");
  EXPECT_EQ(whyNot("{v prox}"), "a blackboard name that is not a plain identifier");
  EXPECT_EQ(whyNot("{v-x}"), "a blackboard name that is not a plain identifier");
  EXPECT_EQ(whyNot("[1;2"), "a '[' without its ']'");
  EXPECT_EQ(whyNot("[12]"), "a vector that is not [r,theta]");
  EXPECT_EQ(whyNot("[]"), "a vector that is not [r,theta]");
  EXPECT_EQ(whyNot("[a;2]"), "a vector whose parts are not both numbers");
  EXPECT_EQ(whyNot("[1;]"), "a vector whose parts are not both numbers");
  EXPECT_EQ(whyNot("[1;2;3]"), "a vector whose parts are not both numbers");
  EXPECT_EQ(whyNot("[-1;0]"), "a vector with a negative length");
  for (const char* text : {"abc", "inf", "-inf", "nan", "NaN", "0x10", "1.5.2", "1e999", "--5", "5-", "1e", "$arg0",
                           "5 6", "e5", "+"})
    EXPECT_EQ(whyNot(text), "not a number, [r,theta] vector or {entry}") << text;
}

TEST(ValuesTest, AcceptsANullReasonPointer) {
  EXPECT_FALSE(parseArgText("abc", nullptr));
  EXPECT_TRUE(parseArgText("1", nullptr));
}

TEST(ValuesTest, TellsIntegerTexts) {
  for (const char* text : {"5", "-128", "+7", "007", " 3 "}) EXPECT_TRUE(xml::isIntegerText(text)) << text;
  for (const char* text : {"5.0", "1e3", "", "-", "+", "abc", "5.", ".5", "{sn}", "1 2"})
    EXPECT_FALSE(xml::isIntegerText(text)) << text;
}

TEST(ValuesTest, FormatsRealsWithThreeDecimalsOrExactly) {
  EXPECT_EQ(xml::formatReal(2.5), "2.500");
  EXPECT_EQ(xml::formatReal(-5), "-5.000");
  EXPECT_EQ(xml::formatReal(0), "0.000");
  EXPECT_EQ(xml::formatReal(-0.0), "0.000");
  EXPECT_EQ(xml::formatReal(0.1), "0.100");
  EXPECT_EQ(xml::formatReal(15.875), "15.875");
  EXPECT_EQ(xml::formatReal(0.0995), "0.0995");  // kept exact: formatting never changes a tree
  EXPECT_EQ(xml::formatReal(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(xml::formatReal(-1e-4), "-0.0001");
  EXPECT_EQ(xml::formatReal(1e6), "1000000.000");
  EXPECT_EQ(xml::formatReal(123456.789), "123456.789");
}

TEST(ValuesTest, FormattedRealsReadBackExactly) {
  for (double v : {2.5, 0.0995, 1.0 / 3.0, -1e-300, 1e300, 4.9e-324, 1.7976931348623157e308, -2.0 / 7.0, 0.001}) {
    const std::string text = xml::formatReal(v);
    EXPECT_EQ(number(text), v) << text;
  }
}

TEST(ValuesTest, FormatsIntegersAndVectors) {
  EXPECT_EQ(xml::formatInteger(5), "5");
  EXPECT_EQ(xml::formatInteger(-128), "-128");
  EXPECT_EQ(xml::formatInteger(-0.0), "0");
  EXPECT_EQ(xml::formatPolar({1.2, 3.4}), "[1.200;3.400]");
  EXPECT_EQ(xml::formatPolar({0.0, -0.0}), "[0.000;0.000]");
  EXPECT_EQ(xml::formatPolar({0.5, 3.14159}), "[0.500;3.14159]");
}

TEST(ValuesTest, FormatsALiteralByItsArgumentType) {
  using nodes::ArgType;
  EXPECT_EQ(xml::formatLiteral(ArgType::I8, 5), "5");
  EXPECT_EQ(xml::formatLiteral(ArgType::Angle8, -128), "-128");
  EXPECT_EQ(xml::formatLiteral(ArgType::N100, 3), "3");
  EXPECT_EQ(xml::formatLiteral(ArgType::F32, 5), "5.000");
  EXPECT_EQ(xml::formatLiteral(ArgType::F5, -2.5), "-2.500");
  EXPECT_EQ(xml::formatLiteral(ArgType::Fx53, 0.125), "0.125");
}

}  // namespace
}  // namespace swarmbt
