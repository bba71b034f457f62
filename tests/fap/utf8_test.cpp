// fap::utf8: well-formed sequences, each kind of fault and where it is, replacement, encoding
// and UTF-16. Expected bytes and values are worked out by hand from RFC 3629 and RFC 2781.
#include "fapgen/fap/utf8.hpp"

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fapgen::fap::utf8 {
namespace {

using namespace std::string_view_literals;

TEST(Utf8, DecodesOneToFourByteSequences) {
    Sequence a = decode_first("a!");
    EXPECT_EQ(a.code_point, U'a');
    EXPECT_EQ(a.length, 1u);
    EXPECT_EQ(a.fault, Fault::none);
    Sequence e = decode_first("\xC3\xA9x"); // é U+00E9: 110 00011, 10 101001
    EXPECT_EQ(e.code_point, 0xE9u);
    EXPECT_EQ(e.length, 2u);
    Sequence tai = decode_first("\xE5\xA4\xAA"); // 太 U+592A
    EXPECT_EQ(tai.code_point, 0x592Au);
    EXPECT_EQ(tai.length, 3u);
    Sequence ext = decode_first("\xF0\xAA\x9A\xA5"); // U+2A6A5, CJK extension B
    EXPECT_EQ(ext.code_point, 0x2A6A5u);
    EXPECT_EQ(ext.length, 4u);
    Sequence top = decode_first("\xF4\x8F\xBF\xBF"); // U+10FFFF, the last code point
    EXPECT_EQ(top.code_point, 0x10FFFFu);
    EXPECT_EQ(top.fault, Fault::none);
    EXPECT_EQ(decode_first("").length, 0u);
}

TEST(Utf8, BadLeadBytes) {
    for (std::string_view s : {"\x80"sv, "\xBF"sv, "\xF8\x80\x80\x80\x80"sv, "\xFF"sv}) {
        Sequence q = decode_first(s);
        EXPECT_EQ(q.fault, Fault::bad_lead);
        EXPECT_EQ(q.length, 1u);
        EXPECT_EQ(q.code_point, static_cast<unsigned char>(s[0]));
    }
}

TEST(Utf8, OverlongForms) {
    Sequence slash = decode_first("\xC0\xAF"); // '/' in two bytes
    EXPECT_EQ(slash.fault, Fault::overlong);
    EXPECT_EQ(slash.code_point, U'/');
    EXPECT_EQ(slash.length, 2u);
    EXPECT_EQ(decode_first("\xC1\xBF").fault, Fault::overlong);         // U+007F
    EXPECT_EQ(decode_first("\xE0\x80\xAF").fault, Fault::overlong);     // '/' in three
    EXPECT_EQ(decode_first("\xE0\x9F\xBF").fault, Fault::overlong);     // U+07FF in three
    EXPECT_EQ(decode_first("\xF0\x8F\xBF\xBF").fault, Fault::overlong); // U+FFFF in four
    EXPECT_EQ(decode_first("\xE0\xA0\x80").fault, Fault::none);         // U+0800, shortest
}

TEST(Utf8, Surrogates) {
    Sequence high = decode_first("\xED\xA0\x80");
    EXPECT_EQ(high.fault, Fault::surrogate);
    EXPECT_EQ(high.code_point, 0xD800u);
    EXPECT_EQ(decode_first("\xED\xBF\xBF").code_point, 0xDFFFu);
    EXPECT_EQ(decode_first("\xED\xBF\xBF").fault, Fault::surrogate);
    EXPECT_EQ(decode_first("\xED\x9F\xBF").fault, Fault::none); // U+D7FF, just below
    EXPECT_EQ(decode_first("\xEE\x80\x80").fault, Fault::none); // U+E000, just above
}

TEST(Utf8, AboveU10FFFF) {
    Sequence q = decode_first("\xF4\x90\x80\x80");
    EXPECT_EQ(q.fault, Fault::too_large);
    EXPECT_EQ(q.code_point, 0x110000u);
    EXPECT_EQ(decode_first("\xF7\xBF\xBF\xBF").code_point, 0x1FFFFFu);
    EXPECT_EQ(decode_first("\xF7\xBF\xBF\xBF").fault, Fault::too_large);
}

TEST(Utf8, TruncatedAndInterruptedSequences) {
    Sequence end = decode_first("\xE5\xA4");
    EXPECT_EQ(end.fault, Fault::truncated);
    EXPECT_EQ(end.length, 3u);
    EXPECT_EQ(end.fault_offset, 0u);
    EXPECT_EQ(decode_first("\xC3").fault, Fault::truncated);
    EXPECT_EQ(decode_first("\xF0\xAA\x9A").fault, Fault::truncated);
    Sequence cut = decode_first("\xE5z\xAA");
    EXPECT_EQ(cut.fault, Fault::not_continuation);
    EXPECT_EQ(cut.fault_offset, 1u);
    EXPECT_EQ(decode_first("\xF0\xAA\x9Az").fault_offset, 3u);
}

TEST(Utf8, ValidityAndValidPrefix) {
    EXPECT_TRUE(is_valid(""));
    EXPECT_TRUE(is_valid("caf\xC3\xA9 \xE5\xA4\xAA"));
    EXPECT_FALSE(is_valid("\xC0\x80"));
    EXPECT_FALSE(is_valid("\xED\xA0\x80"));
    EXPECT_FALSE(is_valid("ab\xE5\xA4"));
    EXPECT_EQ(valid_prefix("ab\xE5\xA4"), 2u);
    EXPECT_EQ(valid_prefix("\xC3\xA9\xFF"), 2u);
    EXPECT_EQ(valid_prefix("abc"), 3u);
}

TEST(Utf8, FirstInvalidSaysWhereAndWhat) {
    using fap::utf8::first_invalid;
    EXPECT_FALSE(first_invalid("a\u592a\U0002A6A5").has_value());
    const auto at = [](std::string_view text) { return first_invalid(text).value(); };
    EXPECT_EQ(at("ab\xFF").offset, 2u);
    EXPECT_EQ(at("ab\xFF").message, "expected UTF-8 text, found byte 0xFF");
    EXPECT_EQ(at("\x80").message,
              "expected UTF-8 text, found byte 0x80 (a continuation byte without a lead)");
    // The byte that is not a continuation is at fault...
    EXPECT_EQ(at("\xE5\xA4z").offset, 2u);
    EXPECT_EQ(at("\xE5\xA4z").message, "expected a UTF-8 continuation byte, found 0x7A");
    // ... unless a line ends there: then the sequence is cut, at its lead.
    EXPECT_EQ(at("x\xE5\xA4\ny").offset, 1u);
    EXPECT_EQ(at("x\xE5\xA4\ny").message,
              "expected 3 bytes of UTF-8 from byte 0xE5, found the end of the line");
    EXPECT_EQ(at("x\xE5").message,
              "expected 3 bytes of UTF-8 from byte 0xE5, found the end of the text");
    EXPECT_NE(at("\xC0\xAF").message.find("overlong encoding of U+002F"), std::string::npos);
    EXPECT_NE(at("\xED\xA0\x80").message.find("surrogate U+D800"), std::string::npos);
    EXPECT_NE(at("\xF4\x90\x80\x80").message.find("U+110000"), std::string::npos);
}

TEST(Utf8, SplitKeepsInvalidBytesAlone) {
    std::vector<std::string_view> expected{"a", "\xE5\xA4\xAA", "\xC3\xA9"};
    EXPECT_EQ(split("a\xE5\xA4\xAA\xC3\xA9"), expected);
    // A truncated 太, a stray continuation byte and an overlong '/' stand byte by byte.
    expected = {"\xE5", "\xA4", "x", "\x80", "\xC0", "\xAF"};
    EXPECT_EQ(split("\xE5\xA4x\x80\xC0\xAF"), expected);
    EXPECT_TRUE(split("").empty());
}

TEST(Utf8, ReplaceInvalidOnePerByte) {
    EXPECT_EQ(replace_invalid("a\xFF"
                              "b",
                              "?"),
              "a?b");
    EXPECT_EQ(replace_invalid("\xC0\x80", "?"), "??");
    EXPECT_EQ(replace_invalid("\xED\xA0\x80", "?"), "???");
    EXPECT_EQ(replace_invalid("\xF4\x90\x80\x80", "?"), "????");
    EXPECT_EQ(replace_invalid("\xE5\xA4\xAA\xE5\xA4", "<>"), "\xE5\xA4\xAA<><>");
}

TEST(Utf8, AppendEncodesScalarValuesAndReplacesTheRest) {
    std::string out;
    append(out, U'/');
    append(out, 0xE9);
    append(out, 0x592A);
    append(out, 0x2A6A5);
    EXPECT_EQ(out, "/\xC3\xA9\xE5\xA4\xAA\xF0\xAA\x9A\xA5");
    out.clear();
    append(out, 0xD800);
    append(out, 0x110000);
    EXPECT_EQ(out, "\xEF\xBF\xBD\xEF\xBF\xBD"); // U+FFFD twice
}

TEST(Utf16, UnitsAndSurrogatePairs) {
    // "a太" then U+2A6A5 as the pair D869 DEA5: (0x2A6A5 - 0x10000) = 0x1A6A5 splits into
    // 0x069 << 10 | 0x2A5.
    const std::string le("a\0\x2A\x59\x69\xD8\xA5\xDE", 8);
    const std::string be("\0a\x59\x2A\xD8\x69\xDE\xA5", 8);
    const std::string utf8 = "a\xE5\xA4\xAA\xF0\xAA\x9A\xA5";
    EXPECT_EQ(from_utf16(le, ByteOrder::little_endian), utf8);
    EXPECT_EQ(from_utf16(be, ByteOrder::big_endian), utf8);
}

TEST(Utf16, UnpairedSurrogatesBecomeReplacementCharacters) {
    const std::string replacement = "\xEF\xBF\xBD";
    // A high surrogate before 'b', a low one alone, a high one at the end.
    EXPECT_EQ(from_utf16(std::string("\xD8\x69\0b\xDE\xA5\xD8\x00", 8), ByteOrder::big_endian),
              replacement + "b" + replacement + replacement);
    EXPECT_EQ(from_utf16(std::string("a\0b", 3), ByteOrder::little_endian), "a"); // odd byte
    EXPECT_EQ(from_utf16("", ByteOrder::little_endian), "");
}

} // namespace
} // namespace fapgen::fap::utf8
