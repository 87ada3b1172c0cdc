#include "pipeline/io/json.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace surfcap {
namespace {

double NumberOf(const std::string& text) {
  return ParseJson("{\"x\": " + text + "}").object.at(0).second.number;
}

bool Refused(const std::string& text) {
  try {
    ParseJson(text);
    return false;
  } catch (const std::runtime_error&) {
    return true;
  }
}

// RFC 8259's number grammar, exactly: what it allows reads as the double it denotes; what it does not
// (leading zeros, a bare '.', '+', hexadecimal, infinities) is refused.
TEST(Json, NumbersAsRfc8259) {
  EXPECT_EQ(NumberOf("0"), 0);
  EXPECT_EQ(NumberOf("-0.5"), -0.5);
  EXPECT_EQ(NumberOf("284.5"), 284.5);
  EXPECT_EQ(NumberOf("1e-3"), 1e-3);
  EXPECT_EQ(NumberOf("2E+2"), 200);
  EXPECT_EQ(NumberOf("0.28450000000000003"), 0.28450000000000003);
  for (const char* bad :
       {"01", "1.", "-.5", ".5", "+1", "1e", "1e+", "--1", "0x10", "1.5.2", "1e400", "-", "00"}) {
    EXPECT_TRUE(Refused(std::string("{\"x\": ") + bad + "}")) << bad;
  }
}

TEST(Json, StringsAsRfc8259) {
  EXPECT_EQ(ParseJson("\"a\\u00e9\\u20ac\"").string, "a\xc3\xa9\xe2\x82\xac");
  EXPECT_EQ(ParseJson("\"\\ud83d\\ude00\"").string, "\xf0\x9f\x98\x80");  // a surrogate pair: U+1F600
  EXPECT_EQ(ParseJson("\"tab\\tquote\\\"\"").string, "tab\tquote\"");
  EXPECT_TRUE(Refused("\"raw\ttab\""));
  EXPECT_TRUE(Refused(std::string("\"nul\0\"", 6)));
  EXPECT_TRUE(Refused("\"\\ud83d\""));         // a high surrogate alone
  EXPECT_TRUE(Refused("\"\\ude00\""));         // a low surrogate alone
  EXPECT_TRUE(Refused("\"\\ud83d\\u0041\""));  // high surrogate, then not a low one
  EXPECT_TRUE(Refused("\"\\u12g4\""));
  EXPECT_TRUE(Refused("\"\\x41\""));
}

TEST(Json, StructureAndComments) {
  const JsonValue v = ParseJson("// a comment\n{\"a\": [1, true, null],\n \"b\": {\"c\": \"d\"}}");
  ASSERT_EQ(v.object.size(), 2u);
  EXPECT_EQ(v.object[0].second.array.size(), 3u);
  EXPECT_EQ(v.object[1].second.line, 3);  // the comment is line 1
  EXPECT_TRUE(Refused("{\"a\": 1,}"));
  EXPECT_TRUE(Refused("[1, 2] 3"));
  EXPECT_TRUE(Refused("{\"a\": 1}\f"));  // form feed is not JSON whitespace
}

}  // namespace
}  // namespace surfcap
