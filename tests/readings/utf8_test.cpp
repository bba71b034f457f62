// UTF-8 decoding of a PW's text: code points, their columns, and errors at the bad byte.
#include "fapgen/synth/readings.hpp"

#include <gtest/gtest.h>
#include <string>

namespace fapgen::synth {
namespace {

const SourceLocation kAt{"x.pw", 4, 3}; // the text starts in column 3 of line 4

Diagnostic decode_error(std::string_view text) {
    try {
        decode_utf8(text, kAt, std::string("  ") + std::string(text));
    } catch (const Error& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "expected a decoding error";
    return {};
}

TEST(DecodeUtf8, CodePointsAndColumns) {
    std::vector<DecodedCharacter> c = decode_utf8("a太\U0002A6A5é", kAt);
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c[0].code_point, U'a');
    EXPECT_EQ(c[1].code_point, U'太');
    EXPECT_EQ(c[2].code_point, U'\U0002A6A5');
    EXPECT_EQ(c[3].code_point, U'é');
    EXPECT_EQ(c[0].column, 3u);
    EXPECT_EQ(c[1].column, 4u);
    EXPECT_EQ(c[2].column, 7u);
    EXPECT_EQ(c[3].column, 11u);
    EXPECT_EQ(c[2].length, 4u);
}

TEST(DecodeUtf8, EmptyTextIsEmpty) {
    EXPECT_TRUE(decode_utf8("", kAt).empty());
}

TEST(DecodeUtf8, StrayContinuationByteNamesItsColumn) {
    Diagnostic d = decode_error("太\x80");
    EXPECT_EQ(d.code, "bad-utf8");
    EXPECT_EQ(d.where.file, "x.pw");
    EXPECT_EQ(d.where.line, 4u);
    EXPECT_EQ(d.where.column, 6u);
    EXPECT_NE(d.message.find("0x80"), std::string::npos);
}

TEST(DecodeUtf8, InvalidLeadByte) {
    EXPECT_EQ(decode_error("ab\xFF").where.column, 5u);
}

TEST(DecodeUtf8, TruncatedSequenceAtTheEnd) {
    Diagnostic d = decode_error("a\xE5\xA4");
    EXPECT_EQ(d.where.column, 4u);
    EXPECT_NE(d.message.find("end of the text"), std::string::npos);
}

TEST(DecodeUtf8, MissingContinuationNamesTheByteThatIsNot) {
    EXPECT_EQ(decode_error("\xE5\xA4z").where.column, 5u);
}

TEST(DecodeUtf8, OverlongSurrogateAndTooLarge) {
    EXPECT_NE(decode_error("\xC0\xAF").message.find("overlong"), std::string::npos);
    EXPECT_NE(decode_error("\xE0\x80\xAF").message.find("overlong"), std::string::npos);
    EXPECT_NE(decode_error("\xED\xA0\x80").message.find("surrogate"), std::string::npos);
    EXPECT_NE(decode_error("\xF4\x90\x80\x80").message.find("U+10FFFF"), std::string::npos);
}

TEST(DecodeUtf8, ErrorCarriesTheSourceLine) {
    Diagnostic d = decode_error("x\xFF");
    EXPECT_EQ(d.source_line, "  x\xFF");
    EXPECT_EQ(d.span, 1u);
}

} // namespace
} // namespace fapgen::synth
