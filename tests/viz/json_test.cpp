#include "viz/json.h"

#include <gtest/gtest.h>

namespace swarmbt::viz {
namespace {

std::string errorOf(std::string_view text) {
  std::string error;
  EXPECT_FALSE(parseJson(text, &error).has_value()) << text;
  return error;
}

TEST(JsonReader, ParsesEveryKindOfValue) {
  std::string error;
  const auto v = parseJson(R"( {"a":1.5,"b":[true,false,null],"c":"x\"y\\z\n","d":{"e":-2e-3},"f":[]} )", &error);
  ASSERT_TRUE(v.has_value()) << error;
  ASSERT_TRUE(v->isObject());
  EXPECT_DOUBLE_EQ(v->find("a")->number, 1.5);
  const JsonValue& b = *v->find("b");
  ASSERT_EQ(b.array.size(), 3u);
  EXPECT_EQ(b.array[0].kind, JsonValue::Kind::Bool);
  EXPECT_TRUE(b.array[0].boolean);
  EXPECT_FALSE(b.array[1].boolean);
  EXPECT_EQ(b.array[2].kind, JsonValue::Kind::Null);
  EXPECT_EQ(v->find("c")->string, "x\"y\\z\n");
  EXPECT_DOUBLE_EQ(v->find("d")->find("e")->number, -0.002);
  EXPECT_TRUE(v->find("f")->isArray());
  EXPECT_TRUE(v->find("f")->array.empty());
  EXPECT_EQ(v->find("missing"), nullptr);
}

TEST(JsonReader, DecodesUnicodeEscapes) {
  const auto v = parseJson(R"(["\u00e9\u20ac\ud83d\ude00\/"])", nullptr);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->array[0].string, "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80/");
}

TEST(JsonReader, ReportsTheColumnOfAnError) {
  EXPECT_EQ(errorOf("[1,2"), "column 5: expected ',' or ']' in an array");
  EXPECT_EQ(errorOf(R"({"a" 1})"), "column 6: expected ':' after a member name");
  EXPECT_EQ(errorOf("[1,]"), "column 4: unexpected character ']', expected a JSON value");
  EXPECT_EQ(errorOf("{} x"), "column 4: unexpected text after the JSON value");
  EXPECT_EQ(errorOf(""), "column 1: unexpected end of line, expected a JSON value");
  EXPECT_EQ(errorOf(R"(["abc)"), "column 6: unterminated string");
  EXPECT_EQ(errorOf(R"(["\q"])"), "column 4: unknown escape '\\q' in a string");
  EXPECT_EQ(errorOf("[\"\\\x01\"]"), "column 4: unknown escape: '\\' followed by byte 0x01 in a string");
  EXPECT_EQ(errorOf(std::string("[\0]", 3)), "column 2: unexpected byte 0x00, expected a JSON value");
  EXPECT_EQ(errorOf("[\xC3\xA9]"), "column 2: unexpected byte 0xc3, expected a JSON value");
  EXPECT_EQ(errorOf(R"(["\ud800x"])"), "column 9: unpaired surrogate in \\u escape");
  EXPECT_EQ(errorOf("[tru]"), "column 2: expected a JSON value");
}

TEST(JsonReader, RejectsWhatJsonDoesNotAllow) {
  EXPECT_EQ(errorOf("[01]"), "column 3: expected ',' or ']' in an array");
  EXPECT_EQ(errorOf("[1.]"), "column 4: expected digits after '.' in a number");
  EXPECT_EQ(errorOf("[-]"), "column 3: expected digits in a number");
  EXPECT_EQ(errorOf("[1e]"), "column 4: expected digits in a number's exponent");
  EXPECT_EQ(errorOf("[inf]"), "column 2: unexpected character 'i', expected a JSON value");
  EXPECT_EQ(errorOf("[1e999]"), "column 2: number out of range");
  EXPECT_EQ(errorOf("[\"a\tb\"]"), "column 4: control character in a string");
}

TEST(JsonReader, RefusesDeepNestingInsteadOfOverflowingTheStack) {
  std::string deep(64, '[');
  deep += std::string(64, ']');
  EXPECT_TRUE(parseJson(deep, nullptr).has_value());
  std::string deeper(100000, '[');
  EXPECT_EQ(errorOf(deeper), "column 65: nested deeper than 64 levels");
}

TEST(JsonReader, QuotesStringsSafelyForScriptElements) {
  EXPECT_EQ(jsonQuote("a\"b\\c\n"), R"("a\"b\\c\n")");
  EXPECT_EQ(jsonQuote("</script><!--&"), R"("\u003c/script\u003e\u003c!--\u0026")");
  EXPECT_EQ(jsonQuote(std::string("\x01", 1)), R"("\u0001")");
  const auto back = parseJson(jsonQuote("</script> & \"x\""), nullptr);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->string, "</script> & \"x\"");
}

}  // namespace
}  // namespace swarmbt::viz
