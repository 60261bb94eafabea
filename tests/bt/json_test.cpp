// bt/json.h: the numbers and texts every JSON output of swarmbt is made of.
#include "bt/json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace swarmbt::bt {
namespace {

TEST(JsonNumber, WholeNumbersHaveNoPointAndEveryNumberReadsBackExactly) {
  EXPECT_EQ(jsonText(jsonNumber(2.0)), "2");
  EXPECT_EQ(jsonText(jsonNumber(-3.0)), "-3");
  EXPECT_EQ(jsonText(jsonNumber(-0.0)), "0");
  EXPECT_EQ(jsonText(jsonNumber(0.1)), "0.1");
  EXPECT_EQ(jsonText(jsonNumber(1e-7)), "1e-07");
  EXPECT_EQ(jsonText(jsonNumber(2.801281533405742)), "2.801281533405742");
  EXPECT_EQ(jsonText(jsonNumber(std::nan(""))), "0");
  EXPECT_EQ(jsonText(jsonNumber(std::numeric_limits<double>::infinity())), "0");
  EXPECT_EQ(jsonText(jsonNumber(1e300)), "1e+300");
  for (const double v : {0.1, 1.0 / 3.0, -2.9415926535897934, 1.7376540899276733, 123456.789e-12}) {
    std::string error;
    const Json back = parseJson(jsonText(jsonNumber(v)), &error);
    ASSERT_FALSE(back.is_discarded()) << error;
    EXPECT_EQ(back.get<double>(), v);
  }
}

TEST(JsonNumber, RoundedAsTheTraceFormatSays) {
  EXPECT_EQ(jsonText(jsonRounded(1.57079632, 4)), "1.5708");
  EXPECT_EQ(jsonText(jsonRounded(2.5, 4)), "2.5");
  EXPECT_EQ(jsonText(jsonRounded(-0.00001, 4)), "0");
  EXPECT_EQ(jsonText(jsonRounded(-1.23456, 4)), "-1.2346");
  EXPECT_EQ(jsonText(jsonRounded(10.0, 4)), "10");
  EXPECT_EQ(jsonText(jsonRounded(0.00049, 4)), "0.0005");
  EXPECT_EQ(jsonText(jsonRounded(0.18515, 2)), "0.19");
}

TEST(JsonText, EscapesAndStaysOneLine) {
  EXPECT_EQ(jsonText(Json("a\"b\\c\nd\x01")), R"("a\"b\\c\nd\u0001")");
  EXPECT_EQ(jsonText(Json(std::string("bad \xff byte"))), "\"bad \xef\xbf\xbd byte\"");
  EXPECT_EQ(jsonText(Json{{"b", 1}, {"a", Json::array({1, 2})}}), R"({"b":1,"a":[1,2]})");
  EXPECT_EQ(jsonTextForHtml(Json("</script><!--&")), R"("\u003c/script\u003e\u003c!--\u0026")");
  const Json back = parseJson(jsonTextForHtml(Json("</script> & \"x\"")), nullptr);
  EXPECT_EQ(back, "</script> & \"x\"");
}

TEST(ParseJson, SaysWhereTheTextIsWrong) {
  std::string error;
  EXPECT_TRUE(parseJson("{\"a\": tru}", &error).is_discarded());
  EXPECT_EQ(error, "column 10: syntax error while parsing value - invalid literal; last read: '\"a\": tru}'");
  EXPECT_TRUE(parseJson("[1,2", &error).is_discarded());
  EXPECT_EQ(error, "column 5: syntax error while parsing array - unexpected end of input; expected ']'");
  EXPECT_TRUE(parseJson("1e999", &error).is_discarded());
  EXPECT_EQ(error.rfind("column 1: number overflow", 0), 0u) << error;
  EXPECT_TRUE(parseJson("{} x", &error).is_discarded());
  EXPECT_EQ(error.rfind("column 4: ", 0), 0u) << error;
  const Json ok = parseJson(R"( {"a":1.5,"b":[true,null],"c":"\u00e9"} )", &error);
  ASSERT_FALSE(ok.is_discarded());
  EXPECT_EQ(ok["a"].get<double>(), 1.5);
  EXPECT_EQ(ok["c"], "\xc3\xa9");
}

}  // namespace
}  // namespace swarmbt::bt
