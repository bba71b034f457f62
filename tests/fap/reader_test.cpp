// The reader: every dialect real players write, and errors that name the place.
#include "fapgen/fap/utf8.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <random>
#include <set>
#include <sstream>

namespace fapgen::fap {
namespace {

using test::codes;
using test::mask_line;
using test::read_error;
using test::read_text;
using Codes = std::vector<std::string>;

const std::string M48 = mask_line({48});
const std::string M348 = mask_line({3, 48});

// A two-frame stream in the most compatible form, with `header` as its first line.
std::string two_frames(const std::string& header = "2.1 test 25 2") {
    return header + "\n" + M348 + "\n0 120 -5200\n" + M348 + "\n1 140 -7000\n";
}

TEST(Reader, MostCompatibleFormHasNoDiagnostics) {
    const auto r = read_text(two_frames());
    EXPECT_TRUE(r.diagnostics.empty());
    EXPECT_EQ(r.header.version, "2.1");
    EXPECT_EQ(r.header.name, "test");
    EXPECT_EQ(r.header.frame_rate, 25);
    EXPECT_EQ(r.header.frame_count, 2);
    EXPECT_DOUBLE_EQ(r.header.duration_seconds(), 0.08);
    ASSERT_EQ(r.frames.size(), 2u);
    EXPECT_EQ(r.frames[0].index, 0);
    EXPECT_EQ(r.frames[1].index, 1);
    EXPECT_EQ(r.frames[0].mask.count(), 2u);
    EXPECT_TRUE(r.frames[0].mask.test(3));
    EXPECT_TRUE(r.frames[0].mask.test(48));
    EXPECT_EQ(r.frames[0].value(3), 120);
    EXPECT_EQ(r.frames[0].value(48), -5200);
    EXPECT_EQ(r.frames[1].value(48), -7000);
}

TEST(Reader, EmptyStream) {
    const auto r = read_text("2.1 empty 25 0\n");
    EXPECT_TRUE(r.diagnostics.empty());
    EXPECT_TRUE(r.frames.empty());
    EXPECT_EQ(r.header.frame_count, 0);
}

TEST(Reader, CommentsBeforeAndAfterTheHeader) {
    const auto r = read_text("# one\n  # two\n2.1 c 25 1\n# three\n" + M48 + "\n# four\n0 5\n#");
    EXPECT_EQ(codes(r.diagnostics),
              (Codes{"comment-before-header", "comment-after-header", "no-final-newline"}));
    EXPECT_EQ(r.diagnostics[0].where.line, 1u);
    EXPECT_EQ(r.diagnostics[1].where.line, 4u);
    ASSERT_EQ(r.frames.size(), 1u);
    EXPECT_EQ(r.frames[0].value(48), 5);
}

TEST(Reader, CrlfIsANote) {
    std::string text = two_frames();
    std::string crlf;
    for (char c : text)
        crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const auto r = read_text(crlf);
    ASSERT_EQ(codes(r.diagnostics), Codes{"crlf"});
    EXPECT_EQ(r.diagnostics[0].severity, Severity::note);
    EXPECT_EQ(r.diagnostics[0].where.column, 14u);
    EXPECT_EQ(r.frames.at(1).value(48), -7000);
}

TEST(Reader, TabsAreAWarningForVreng) {
    const auto r = read_text("2.1 t 25 1\n" + M348 + "\n0\t57\t-5200\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"tab-separator"});
    EXPECT_EQ(r.diagnostics[0].severity, Severity::warning);
    EXPECT_NE(r.diagnostics[0].message.find("VREng"), std::string::npos);
    EXPECT_EQ(r.frames.at(0).value(3), 57);
    EXPECT_EQ(r.frames.at(0).value(48), -5200);
}

TEST(Reader, NameWithSpaces) {
    const auto r = read_text("2.1 AU Interpolation_1111.fap 25 1\n" + M48 + "\n0 5\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"name-with-spaces"});
    EXPECT_EQ(r.header.name, "AU Interpolation_1111.fap");
    EXPECT_EQ(r.header.frame_rate, 25);
    EXPECT_EQ(r.diagnostics[0].where.column, 5u);
    EXPECT_EQ(r.diagnostics[0].span, 25u);
}

TEST(Reader, SixtyNineTokenMasks) {
    const auto r = read_text("2.1 g 25 1\n" + mask_line({19, 20, 21, 22}, 69) + "\n0 1 2 3 4\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"mask-69-tokens"});
    EXPECT_NE(r.diagnostics[0].message.find("Xface and visage"), std::string::npos);
    EXPECT_EQ(r.diagnostics[0].where.column, 137u);
    const Frame& f = r.frames.at(0);
    EXPECT_EQ(f.mask.count(), 4u);
    EXPECT_EQ(f.value(19), 1);
    EXPECT_EQ(f.value(22), 4);
    // The 69th token is ignored, whatever it is.
    const auto r1 = read_text("2.1 g 25 1\n" + mask_line({48}) + " 1\n0 5\n");
    EXPECT_EQ(r1.frames.at(0).mask.count(), 1u);
}

TEST(Reader, Versions) {
    auto version_codes = [](const std::string& v) {
        return codes(read_text(two_frames(v + " test 25 2")).diagnostics);
    };
    EXPECT_EQ(version_codes("2.1"), Codes{});
    EXPECT_EQ(version_codes("2.0"), Codes{"version-2.0"});
    EXPECT_EQ(version_codes("2"), Codes{"version-2.0"});
    EXPECT_EQ(version_codes("2.2"), Codes{"version-other"});
    EXPECT_EQ(version_codes("1"), Codes{"version-other"});
    const auto r = read_text(two_frames("2.0 test 25 2"));
    EXPECT_EQ(r.header.version, "2.0");         // kept as written
    EXPECT_EQ(r.frames.at(0).value(48), -5200); // values are not divided by 20
}

TEST(Reader, VersionTwoPointZeroIsScaledByVrengAlone) {
    EXPECT_TRUE(is_version_2_0("2.0"));
    EXPECT_TRUE(is_version_2_0("2"));
    EXPECT_TRUE(is_version_2_0("2.00"));
    EXPECT_FALSE(is_version_2_0("2.1"));
    EXPECT_FALSE(is_version_2_0("20"));
    Header h;
    h.version = "2.0";
    for (const PlayerInfo& p : player_table())
        EXPECT_EQ(shown_scale(h, p.player), p.player == Player::vreng ? 0.05 : 1.0) << p.key;
    h.version = "2.1";
    EXPECT_EQ(shown_scale(h, Player::vreng), 1.0);
}

// The header line of `bytes` bytes before its line ending, a name of 'n's padding it.
std::string header_of(std::size_t bytes) {
    return "2.1 " + std::string(bytes - 9, 'n') + " 25 2";
}

TEST(Reader, HeaderLinesLongerThanVrengReads) {
    EXPECT_EQ(header_of(78).size(), 78u);
    EXPECT_EQ(codes(read_text(two_frames(header_of(78))).diagnostics), Codes{});
    const auto r = read_text(two_frames(header_of(79)));
    ASSERT_EQ(codes(r.diagnostics), Codes{"long-header"});
    EXPECT_EQ(r.diagnostics[0].where.column, 79u);
    EXPECT_NE(r.diagnostics[0].message.find("(79 bytes)"), std::string::npos);
    // VREng reads bytes: a carriage return and a byte-order mark count.
    std::string crlf = two_frames(header_of(78));
    crlf.insert(78, "\r");
    EXPECT_EQ(codes(read_text(crlf).diagnostics), (Codes{"crlf", "long-header"}));
    EXPECT_EQ(
        codes(read_text(std::string(utf8::kByteOrderMark) + two_frames(header_of(76))).diagnostics),
        (Codes{"byte-order-mark", "long-header"}));
}

TEST(Reader, NamesLongerThanXfaceReads) {
    const std::string name254(254, 'n');
    EXPECT_EQ(codes(read_text(two_frames("2.1 " + name254 + " 25 2")).diagnostics),
              Codes{"long-header"});
    const auto r = read_text(two_frames("2.1 " + name254 + "n 25 2"));
    EXPECT_EQ(codes(r.diagnostics), (Codes{"long-name", "long-header"}));
    EXPECT_EQ(r.diagnostics[0].where.column, 5u);
    EXPECT_EQ(r.diagnostics[0].span, 255u);
}

TEST(Reader, FrameCountsVrengCannotStore) {
    // A header announcing the frames the file skips: only the count is at stake.
    auto count_codes = [](std::int64_t count) {
        const std::string text =
            fmt::format("2.1 c 25 {}\n{}\n0 1\n{}\n{} 2\n", count, M48, M48, count - 1);
        return read_text(text).diagnostics;
    };
    EXPECT_EQ(codes(count_codes(65535)), Codes{"skipped-frames"});
    const auto over = count_codes(65537);
    ASSERT_EQ(codes(over), (Codes{"frame-count-over-65535", "skipped-frames"}));
    EXPECT_EQ(over[0].where.column, 10u);
    EXPECT_NE(over[0].message.find("VREng reads 65537 as 1"), std::string::npos);
}

TEST(Reader, FapsOneAndTwoPastGretasArrays) {
    const std::string m1 = mask_line({1});
    std::string text = fmt::format("2.1 v 25 {}\n", kGretaHighLevelFrames + 1);
    for (std::int64_t i = 0; i <= kGretaHighLevelFrames; ++i)
        text += fmt::format("{}\n{} 4 10 63 0\n", m1, i);
    const auto r = read_text(text);
    ASSERT_EQ(codes(r.diagnostics), (Codes{"high-level-fap", "high-level-past-frame-8000"}));
    EXPECT_EQ(r.diagnostics[1].where.line, static_cast<std::size_t>(2 * kGretaHighLevelFrames + 3));
    // Frame 8000 without FAP 1 is fine.
    text = fmt::format("2.1 v 25 {}\n{}\n0 4 10 63 0\n{}\n{} 100\n", kGretaHighLevelFrames + 1, m1,
                       M48, kGretaHighLevelFrames);
    EXPECT_EQ(codes(read_text(text).diagnostics), (Codes{"high-level-fap", "skipped-frames"}));
}

TEST(Reader, FramesNumberedFromOne) {
    const auto r = read_text("2.1 one 25 2\n" + M48 + "\n1 10\n" + M48 + "\n2 20\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"numbered-from-1"});
    ASSERT_EQ(r.frames.size(), 2u);
    EXPECT_EQ(r.frames[0].index, 0);
    EXPECT_EQ(r.frames[1].index, 1);
    EXPECT_EQ(r.frames[1].value(48), 20);
}

TEST(Reader, SkippedFramesKeepTheirIndex) {
    const auto r =
        read_text("2.1 gaps 25 6\n" + M48 + "\n0 10\n" + M48 + "\n3 30\n" + M48 + "\n5 50\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"skipped-frames"});
    EXPECT_EQ(r.diagnostics[0].where.line, 5u);
    ASSERT_EQ(r.frames.size(), 3u);
    EXPECT_EQ(r.frames[1].index, 3);
    EXPECT_EQ(r.frames[2].index, 5);
}

TEST(Reader, DecimalValues) {
    const auto r =
        read_text("2.1 d 25 1\n" + mask_line({3, 4, 5, 6, 48}) + "\n0 1.5 -0.25 1e2 .5 7\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"decimal-value"});
    const Frame& f = r.frames.at(0);
    EXPECT_DOUBLE_EQ(f.value(3), 1.5);
    EXPECT_DOUBLE_EQ(f.value(4), -0.25);
    EXPECT_DOUBLE_EQ(f.value(5), 100);
    EXPECT_DOUBLE_EQ(f.value(6), 0.5);
    EXPECT_DOUBLE_EQ(f.value(48), 7);
}

TEST(Reader, IntegersWithAPlusSignAreIntegers) {
    const auto r = read_text("2.1 p 25 1\n" + M48 + "\n+0 +5\n");
    EXPECT_TRUE(r.diagnostics.empty());
    EXPECT_EQ(r.frames.at(0).value(48), 5);
}

TEST(Reader, VisemeAndExpressionFields) {
    const auto r = read_text("2.1 h 25 1\n" + mask_line({1, 2, 3, 48}) +
                             "\n0 4 10 63 1 1 40 2 20 1 0 120 -5200\n");
    ASSERT_EQ(codes(r.diagnostics), (Codes{"high-level-fap", "high-level-with-low-level"}));
    const Frame& f = r.frames.at(0);
    EXPECT_EQ(f.viseme, (Viseme{4, 10, 63, 1}));
    EXPECT_EQ(f.expression, (Expression{1, 40, 2, 20, 1, 0}));
    EXPECT_EQ(f.value(3), 120);
    EXPECT_EQ(f.value(48), -5200);
}

TEST(Reader, VisemesAloneInAFrameShowOnXface) {
    // FAP 1 alone: Xface shows it; only the one-token readers misread it.
    const auto r = read_text("2.1 h 25 2\n" + mask_line({1}) + "\n0 4 10 63 0\n" +
                             mask_line({3, 48}) + "\n1 120 -5200\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"high-level-fap"});
}

TEST(Reader, VisemeAndExpressionAsOneTokenEach) {
    const auto r = read_text("2.1 h 25 1\n" + mask_line({1, 2, 3, 48}) + "\n0 4 1 120 -5200\n");
    ASSERT_EQ(codes(r.diagnostics), (Codes{"high-level-one-token", "high-level-with-low-level"}));
    const Frame& f = r.frames.at(0);
    EXPECT_EQ(f.viseme, (Viseme{4, 0, 0, 0}));
    EXPECT_EQ(f.expression, (Expression{1, 0, 0, 0, 0, 0}));
    EXPECT_EQ(f.value(3), 120);
    EXPECT_EQ(f.value(48), -5200);
}

TEST(Reader, BlankLinesAnywhere) {
    const auto r = read_text("\n2.1 b 25 1\n  \n" + M48 + "\n\t\n0 5\n\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"blank-line"});
    EXPECT_EQ(r.diagnostics[0].where.line, 1u);
    EXPECT_EQ(r.frames.at(0).value(48), 5);
}

TEST(Reader, NoFinalNewline) {
    const auto r = read_text("2.1 n 25 1\n" + M48 + "\n0 5");
    ASSERT_EQ(codes(r.diagnostics), Codes{"no-final-newline"});
    EXPECT_EQ(r.diagnostics[0].where.line, 3u);
    EXPECT_EQ(r.diagnostics[0].where.column, 4u);
    EXPECT_EQ(r.frames.at(0).value(48), 5);
}

TEST(Reader, ByteOrderMark) {
    const auto r = read_text("\xEF\xBB\xBF" + two_frames());
    ASSERT_EQ(codes(r.diagnostics), Codes{"byte-order-mark"});
    EXPECT_EQ(r.header.version, "2.1");
    EXPECT_EQ(r.diagnostics[0].span, 3u);
    // Before a comment, the mark is not part of the comment line.
    const auto c = read_text("\xEF\xBB\xBF# c\n" + two_frames());
    EXPECT_EQ(codes(c.diagnostics), (Codes{"byte-order-mark", "comment-before-header"}));
}

TEST(Reader, IrregularSpacingIsANote) {
    const auto r = read_text(" 2.1  s 25 1 \n" + M48 + "  \n0   5\n");
    ASSERT_EQ(codes(r.diagnostics), Codes{"irregular-spacing"});
    EXPECT_EQ(r.diagnostics[0].severity, Severity::note);
    EXPECT_EQ(r.diagnostics[0].where.column, 1u);
    EXPECT_EQ(r.header.name, "s");
    EXPECT_EQ(r.frames.at(0).value(48), 5);
}

TEST(Reader, EachDeviationIsReportedOnceAndCounted) {
    std::istringstream in("2.1 d 25 3\n" + M48 + "\n0 1.5\n" + M48 + "\n1 2.5\n" + M48 + "\n2 3\n");
    std::vector<Diagnostic> seen;
    Reader reader(in, "d.fap", [&](const Diagnostic& d) { seen.push_back(d); });
    while (reader.next()) {
    }
    ASSERT_EQ(seen.size(), 1u);
    const DeviationSeen& s =
        reader.deviations()[static_cast<std::size_t>(Deviation::decimal_value)];
    EXPECT_EQ(s.count, 2u);
    EXPECT_EQ(s.first.line, 3u);
    EXPECT_EQ(s.first.column, 3u);
    EXPECT_EQ(s.first.file, "d.fap");
    EXPECT_EQ(reader.file_name(), "d.fap");
    EXPECT_EQ(reader.next(), std::nullopt); // stays at the end
}

TEST(Reader, WorksWithoutASink) {
    std::istringstream in("# c\r\n2.0 x y 25 1\r\n" + M48 + "\r\n1 5.5");
    Reader reader(in, "x.fap");
    EXPECT_TRUE(reader.next().has_value());
    EXPECT_FALSE(reader.next().has_value());
    EXPECT_EQ(reader.deviations()[static_cast<std::size_t>(Deviation::crlf)].count, 3u);
}

TEST(DeviationTable, KeysPlayersAndSeverities) {
    std::set<std::string_view> keys;
    for (std::size_t i = 0; i < kDeviationCount; ++i) {
        const DeviationInfo& info = deviation_table()[i];
        EXPECT_EQ(static_cast<std::size_t>(info.deviation), i);
        EXPECT_TRUE(keys.insert(info.key).second) << info.key;
        EXPECT_FALSE(info.consequence.empty());
        // A warning names the players that fail in its message.
        if (info.players == PlayerSet::all()) {
            EXPECT_NE(info.consequence.find("every known player"), std::string_view::npos);
            continue;
        }
        for (const PlayerInfo& p : player_table()) {
            if (!info.players.contains(p.player)) continue;
            EXPECT_NE(info.consequence.find(p.display), std::string_view::npos)
                << info.key << " should name " << p.display;
        }
    }
    EXPECT_TRUE(deviation_info(Deviation::crlf).players.empty());
    EXPECT_TRUE(deviation_info(Deviation::irregular_spacing).players.empty());
    EXPECT_EQ(deviation_info(Deviation::mask_69_tokens).players,
              (PlayerSet{Player::xface, Player::visage}));
    EXPECT_EQ(deviation_info(Deviation::name_with_spaces).key, "name-with-spaces");
}

// ------------------------------------------------------------------------------ errors

struct ErrorCase {
    const char* what;
    std::string text;
    const char* code;
    std::size_t line;
    std::size_t column;
};

TEST(ReaderErrors, CodesAndLocations) {
    const std::string H = "2.1 bad 25 2\n";
    const std::vector<ErrorCase> cases{
        {"empty file", "", "empty-file", 1, 1},
        {"only comments", "# a\n# b\n", "missing-header", 3, 1},
        {"only blank lines", "\n \n", "missing-header", 3, 1},
        {"header fields", "2.1 a 25\n", "header-fields", 1, 9},
        {"header version", "x a 25 1\n", "header-version", 1, 1},
        {"frame rate 0", "2.1 a 0 1\n", "header-frame-rate", 1, 7},
        {"frame rate < 0", "2.1 a -1 1\n", "header-frame-rate", 1, 7},
        {"frame rate > 1000", "2.1 a 1000.5 1\n", "header-frame-rate", 1, 7},
        {"frame rate inf", "2.1 a inf 1\n", "header-frame-rate", 1, 7},
        {"frame count < 0", "2.1 a 25 -2\n", "header-frame-count", 1, 10},
        {"frame count text", "2.1 a 25 many\n", "header-frame-count", 1, 10},
        {"frame count overflow", "2.1 a 25 99999999999999999999\n", "header-frame-count", 1, 10},
        {"mask token", H + "0 2" + M48.substr(3) + "\n0 5\n", "mask-token", 2, 3},
        {"mask short", H + "0 0 0\n0\n", "mask-length", 2, 6},
        {"mask long", H + mask_line({}, 71) + "\n0\n", "mask-length", 2, 139},
        {"too few", H + M348 + "\n0 1\n", "too-few-values", 3, 4},
        {"too many", H + M348 + "\n0 1 2 3 4\n", "too-many-values", 3, 7},
        {"value", H + M348 + "\n0 1 x\n", "value", 3, 5},
        {"nan", H + M348 + "\n0 NaN 1\n", "value", 3, 3},
        {"two signs", H + M348 + "\n0 ++1 1\n", "value", 3, 3},
        {"range", H + M348 + "\n0 1 -2147483648\n", "value-range", 3, 5},
        {"field", H + mask_line({1}) + "\n0 1 2 3 x\n", "field-value", 3, 9},
        {"field range", H + mask_line({2}) + "\n0 1 2 3 4 5 9999999999\n", "field-value", 3, 13},
        {"frame number", H + M48 + "\n1.0 5\n", "frame-number", 3, 1},
        {"frame number sign", H + M48 + "\n+-1 5\n", "frame-number", 3, 1},
        {"frame order", H + M48 + "\n1 5\n" + M48 + "\n0 5\n", "frame-order", 5, 1},
        {"beyond", H + M48 + "\n0 5\n" + M48 + "\n2 5\n", "frame-beyond-count", 5, 1},
        {"truncated mask", H + M48 + "\n", "truncated", 3, 1},
        {"truncated count", H + M48 + "\n0 5\n", "truncated", 4, 1},
        {"truncated no newline", H + M48 + "\n0 5", "truncated", 3, 4},
    };
    for (const ErrorCase& c : cases) {
        SCOPED_TRACE(c.what);
        const Diagnostic d = read_error(c.text, "bad.fap");
        EXPECT_EQ(d.code, c.code) << d.message;
        EXPECT_EQ(d.severity, Severity::error);
        EXPECT_EQ(d.where.file, "bad.fap");
        EXPECT_EQ(d.where.line, c.line) << d.message;
        EXPECT_EQ(d.where.column, c.column) << d.message;
        EXPECT_NE(d.message.find("expected"), std::string::npos) << d.message;
        EXPECT_NE(d.message.find("found"), std::string::npos) << d.message;
    }
}

TEST(ReaderErrors, RenderedWithSourceLineAndCaret) {
    const std::string text = "2.1 bad 25 1\n" + M348 + "\n0 120 abc\n";
    try {
        read_text(text, "bad.fap");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        const std::string expected = "bad.fap:3:7: error: expected a number for FAP 48 "
                                     "(head_pitch), found 'abc'\n"
                                     "    0 120 abc\n"
                                     "          ^~~";
        EXPECT_EQ(render(e.diagnostic()), expected);
        EXPECT_EQ(std::string(e.what()), expected);
        EXPECT_EQ(e.diagnostic().source_line, "0 120 abc");
        EXPECT_EQ(e.diagnostic().span, 3u);
    }
}

TEST(ReaderErrors, CaretKeepsTabsAligned) {
    const std::string text = "2.1 bad 25 1\n" + M348 + "\n0\t120\tabc\n";
    const Diagnostic d = read_error(text, "t.fap");
    EXPECT_EQ(render(d), "t.fap:3:7: error: expected a number for FAP 48 (head_pitch), found "
                         "'abc'\n    0\t120\tabc\n     \t   \t^~~");
}

TEST(ReaderErrors, CaretCountsTheColumnsOfWideCharacters) {
    // "最受歡迎 1 1 zeoi3": four characters of two columns each, then the syllable at byte 18.
    Diagnostic d;
    d.where = {"x.pw", 1, 18};
    d.source_line = "最受歡迎 1 1 zeoi3";
    d.span = 5;
    d.message = "m";
    EXPECT_EQ(render(d),
              "x.pw:1:18: error: m\n    最受歡迎 1 1 zeoi3\n" + std::string(4 + 13, ' ') + "^~~~~");
    // A caret under a wide character spans its two columns.
    d.where.column = 4;
    d.span = 3;
    EXPECT_EQ(render(d), "x.pw:1:4: error: m\n    最受歡迎 1 1 zeoi3\n      ^~");
}

TEST(ReaderErrors, LongLinesAreCutBetweenCharacters) {
    // 400 three-byte characters: the excerpt around the caret starts and ends on character
    // boundaries, whatever the byte offsets the cut would fall on.
    std::string line;
    for (int i = 0; i < 400; ++i)
        line += "最";
    for (std::size_t column : {301u, 302u, 303u, 600u, 1199u}) {
        Diagnostic d;
        d.where = {"x.pw", 1, column};
        d.source_line = line;
        d.message = "m";
        const std::string shown = render(d);
        const std::string excerpt = shown.substr(shown.find("\n    ") + 5);
        const std::string first_line = excerpt.substr(0, excerpt.find('\n'));
        EXPECT_TRUE(utf8::is_valid(first_line)) << "column " << column;
        EXPECT_FALSE(first_line.empty());
    }
}

TEST(ReaderErrors, MessagesSayWhatWasExpectedAndFound) {
    EXPECT_EQ(read_error("2.1 a 25 1\n0 0 0\n0\n").message,
              "expected a mask of 68 tokens, found 3");
    const auto few = read_error("2.1 a 25 1\n" + M348 + "\n0 1\n");
    EXPECT_EQ(few.message, "expected 2 values for the 2 FAPs masked on line 2, found 1");
    const auto order = read_error("2.1 a 25 3\n" + M48 + "\n1 5\n" + M48 + "\n0 5\n");
    EXPECT_EQ(order.message, "expected a frame number after 1 (line 3), found 0");
    const auto beyond = read_error("2.1 a 25 2\n" + M48 + "\n0 5\n" + M48 + "\n2 5\n");
    EXPECT_EQ(beyond.message,
              "expected at most frame 1, as the header (line 1) announces 2 frames, found frame 2");
    const auto zero = read_error("2.1 a 25 0\n" + M48 + "\n0 5\n");
    EXPECT_EQ(zero.message,
              "expected no frame, as the header (line 1) announces 0 frames, found frame 0");
    const auto truncated = read_error("2.1 a 25 3\n" + M48 + "\n0 5\n");
    EXPECT_EQ(truncated.message, "expected 3 frames as the header (line 1) announces, found the "
                                 "end of the file after frame 0: the file is truncated");
}

TEST(ReaderErrors, BinaryTokensAreShownPrintably) {
    const auto d = read_error(std::string("2.1 a 25 1\n\x01\x02\xff") + M48.substr(1) + "\n0 5\n");
    EXPECT_EQ(d.code, "mask-token");
    EXPECT_EQ(d.message, "expected mask token 1 to be 0 or 1, found '\?\?\?'");
    const std::string shown = render(d);
    for (char c : shown)
        EXPECT_TRUE(c == '\n' || c == '\t' || static_cast<unsigned char>(c) >= 0x20);
}

TEST(ReaderErrors, LongLinesAreCutAroundTheCaret) {
    std::string values;
    for (int i = 0; i < 66; ++i)
        values += " 123456";
    const std::string text = "2.1 a 25 1\n" + mask_line({}) + "\n0" + values + " oops\n";
    const Diagnostic d = read_error(text);
    EXPECT_EQ(d.code, "too-many-values");
    const std::string shown = render(d);
    const auto lines = shown.substr(shown.find('\n') + 1);
    EXPECT_LE(lines.find('\n'), 4u + 200u); // the shown source line is at most 200 bytes
}

TEST(ReaderLimits, LineOfOneMebibyteIsAccepted) {
    // A comment line of exactly kMaxLineLength bytes is fine.
    std::string text = "#" + std::string(kMaxLineLength - 1, 'x') + "\n" + two_frames();
    const auto r = read_text(text);
    EXPECT_EQ(r.frames.size(), 2u);
}

TEST(ReaderLimits, LongerLineIsAnError) {
    const std::string text =
        "2.1 a 25 1\n" + M48 + "\n0 " + std::string(kMaxLineLength, '1') + "\n";
    const Diagnostic d = read_error(text, "long.fap");
    EXPECT_EQ(d.code, "line-too-long");
    EXPECT_EQ(d.where.line, 3u);
    EXPECT_EQ(d.where.column, kMaxLineLength + 1);
    EXPECT_NE(d.message.find("1048576"), std::string::npos);
    EXPECT_LT(render(d).size(), 1000u); // the report does not print the whole line
}

// An endless line: the reader must give up at the limit instead of reading forever.
class EndlessLine : public std::streambuf {
public:
    std::size_t served = 0;

protected:
    int_type underflow() override {
        buffer_.assign(4096, '7');
        if (served == 0) buffer_.replace(0, 11, "2.1 a 25 1\n");
        served += buffer_.size();
        setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size());
        return traits_type::to_int_type(buffer_[0]);
    }

private:
    std::string buffer_;
};

TEST(ReaderLimits, EndlessLineStopsAtTheLimit) {
    EndlessLine buf;
    std::istream in(&buf);
    Reader reader(in, "endless.fap");
    try {
        reader.next();
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "line-too-long");
        EXPECT_EQ(e.diagnostic().where.line, 2u);
    }
    EXPECT_LT(buf.served, kMaxLineLength + 3 * 4096);
}

// Data lines spelled every way a writer might: whole numbers with and without '-', '+' or
// leading zeros, -0, decimals, exponents, the largest accepted magnitude and one past it, 15-
// and 16-digit numbers; single, double and tab separators, trailing blanks. What the reader
// makes of each is checked against strtod of the token and the spelling rules of
// docs/fap-format.md, whichever way the reader takes through it.
TEST(ReaderSpellings, ValuesAndDeviationsFollowTheTokens) {
    const std::vector<std::string> spellings = {"0",
                                                "7",
                                                "-7",
                                                "+7",
                                                "007",
                                                "-0",
                                                "12.5",
                                                "-0.25",
                                                "1e3",
                                                "2147483647",
                                                "-2147483647",
                                                "2147483648",
                                                "-2147483648",
                                                "123456789012345",
                                                "1234567890123456",
                                                "0000000000000001",
                                                "-00",
                                                "99999999999999999999",
                                                "-12345678901234567890123"};
    const std::vector<std::string> separators = {" ", "  ", "\t"};
    std::mt19937 rng(7);
    Mask mask;
    for (int fap : {3, 4, 48, 60})
        mask.set(fap);
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<std::string> tokens;
        for (int i = 0; i < 4; ++i)
            tokens.push_back(spellings[rng() % spellings.size()]);
        std::string data = "0";
        bool irregular = false, tab = false, decimal = false, out_of_range = false;
        for (const std::string& t : tokens) {
            const std::string& sep = rng() % 6 == 0 ? separators[1 + rng() % 2] : separators[0];
            irregular |= sep == "  ";
            tab |= sep == "\t";
            data += sep + t;
            const std::string digits = t[0] == '-' || t[0] == '+' ? t.substr(1) : t;
            decimal |= digits.find_first_not_of("0123456789") != std::string::npos;
            out_of_range |= std::abs(std::strtod(t.c_str(), nullptr)) > kMaxValue;
        }
        if (rng() % 8 == 0) {
            data += " ";
            irregular = true;
        }
        const std::string text = "2.1 s 25 1\n" + test::mask_line(mask) + "\n" + data + "\n";
        SCOPED_TRACE(data);
        if (out_of_range) {
            const Diagnostic d = test::read_error(text);
            EXPECT_EQ(d.code, "value-range");
            EXPECT_EQ(d.where.line, 3u);
            continue;
        }
        const auto r = test::read_text(text);
        ASSERT_EQ(r.frames.size(), 1u);
        int k = 0;
        for (int fap : {3, 4, 48, 60}) {
            const double want = std::strtod(tokens[static_cast<std::size_t>(k++)].c_str(), nullptr);
            EXPECT_EQ(r.frames[0].value(fap), want) << "FAP " << fap;
            EXPECT_EQ(std::signbit(r.frames[0].value(fap)), std::signbit(want)) << "FAP " << fap;
        }
        const auto codes = test::codes(r.diagnostics);
        const auto has = [&](std::string_view code) {
            return std::find(codes.begin(), codes.end(), code) != codes.end();
        };
        EXPECT_EQ(has("irregular-spacing"), irregular);
        EXPECT_EQ(has("tab-separator"), tab);
        EXPECT_EQ(has("decimal-value"), decimal);
    }
}

} // namespace
} // namespace fapgen::fap
