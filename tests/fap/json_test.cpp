// The JSON writer of the reports and the preview.
#include "fapgen/fap/json.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>

namespace fapgen::fap {
namespace {

TEST(JsonWriter, NestedContainersAndSeparators) {
    JsonWriter j;
    j.begin_object().key("a").value(1).key("b").begin_array();
    j.value("x").value(true).null().begin_object().end_object().end_array();
    j.key("c").value(2.5).end_object();
    EXPECT_EQ(j.str(), "{\"a\":1,\"b\":[\"x\",true,null,{}],\"c\":2.5}\n");
}

TEST(JsonWriter, NumbersOfEveryKind) {
    JsonWriter j;
    j.begin_array().value(std::int64_t{-5200}).value(std::size_t{3}).value(0.1);
    j.value(std::numeric_limits<double>::quiet_NaN())
        .value(std::numeric_limits<double>::infinity());
    j.value(false).end_array();
    EXPECT_EQ(j.str(), "[-5200,3,0.1,null,null,false]\n");
}

TEST(JsonWriter, QuotesAndEscapes) {
    EXPECT_EQ(json_quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(json_quote("\n\r\t"), "\"\\n\\r\\t\"");
    EXPECT_EQ(json_quote(std::string_view("\x01\x7f", 2)), "\"\\u0001\\u007f\"");
    EXPECT_EQ(json_quote("C:\\Users"), "\"C:\\\\Users\"");
    EXPECT_EQ(json_quote("caf\xC3\xA9"), "\"caf\xC3\xA9\""); // valid UTF-8 kept
    EXPECT_EQ(json_quote("\xEF\xBB\xBF"), "\"\xEF\xBB\xBF\"");
}

TEST(JsonWriter, InvalidUtf8IsReplaced) {
    EXPECT_EQ(json_quote("a\xff"
                         "b"),
              "\"a\\ufffdb\"");
    EXPECT_EQ(json_quote("\xC3"), "\"\\ufffd\"");   // truncated sequence
    EXPECT_EQ(json_quote("\x80x"), "\"\\ufffdx\""); // stray continuation byte
    // Overlong forms, surrogates and code points above U+10FFFF are not UTF-8 either.
    EXPECT_EQ(json_quote("\xC0\x80"), "\"\\ufffd\\ufffd\"");
    EXPECT_EQ(json_quote("\xED\xA0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");
    EXPECT_EQ(json_quote("\xF4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");
    EXPECT_EQ(json_quote("\xE5\xA4\xAA"), "\"\xE5\xA4\xAA\""); // 太 stays as it is
}

} // namespace
} // namespace fapgen::fap
