// The writer: the exact bytes of the most compatible form, and what it changes to reach it.
#include "support.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::fap {
namespace {

using test::mask_line;
using test::read_text;
using test::write_text;

Header header(std::int64_t frames, std::string name = "test", double fps = 25) {
    Header h;
    h.name = std::move(name);
    h.frame_rate = fps;
    h.frame_count = frames;
    return h;
}

Frame head_frame(std::int64_t index, double jaw, double pitch) {
    Frame f;
    f.index = index;
    f.animate(3, jaw);
    f.animate(kHeadPitchFap, pitch);
    return f;
}

Frame high_level_frame(std::int64_t index) {
    Frame f;
    f.index = index;
    f.mask.set(kVisemeFap);
    f.viseme = {4, 10, 63, 1};
    f.mask.set(kExpressionFap);
    f.expression = {1, 40, 2, 20, 1, 0};
    f.animate(kHeadPitchFap, -5200);
    return f;
}

TEST(Writer, MostCompatibleFormExactBytes) {
    const std::string text =
        write_text(header(2, "clean"), {head_frame(0, 120, -5200), head_frame(1, 140, -7000)});
    const std::string expected = "2.1 clean 25 2\n" + mask_line({3, 48}) + "\n0 120 -5200\n" +
                                 mask_line({3, 48}) + "\n1 140 -7000\n";
    EXPECT_EQ(text, expected);
    // 68 single-spaced tokens: 135 bytes.
    EXPECT_EQ(mask_line({}).size(), 135u);
}

TEST(Writer, EmptyStreamIsTheHeaderAlone) {
    EXPECT_EQ(write_text(header(0, "empty"), {}), "2.1 empty 25 0\n");
}

TEST(Writer, FrameRateWrittenWithoutNeedlessDecimals) {
    EXPECT_EQ(write_text(header(0, "a", 30), {}), "2.1 a 30 0\n");
    EXPECT_EQ(write_text(header(0, "a", 29.97), {}), "2.1 a 29.97 0\n");
    EXPECT_EQ(write_text(header(0, "a", 0.5), {}), "2.1 a 0.5 0\n");
}

TEST(Writer, OutputReadsBackWithoutAnyDiagnostic) {
    std::vector<Frame> frames;
    for (int i = 0; i < 50; ++i)
        frames.push_back(head_frame(i, i * 3, -100 * i));
    const auto r = read_text(write_text(header(50), frames));
    EXPECT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().message;
    ASSERT_EQ(r.frames.size(), 50u);
    for (int i = 0; i < 50; ++i)
        EXPECT_TRUE(test::same_animation(r.frames[i], frames[i]));
}

TEST(Writer, IsDeterministic) {
    std::vector<Frame> frames{high_level_frame(0), head_frame(2, 1.5, -3.25)};
    const std::string a = write_text(header(4), frames);
    const std::string b = write_text(header(4), frames);
    EXPECT_EQ(a, b);
}

TEST(Writer, FillsGapsWithEmptyFrames) {
    WriteReport report;
    const std::string text =
        write_text(header(5), {head_frame(0, 1, 2), head_frame(3, 4, 5)}, {}, &report);
    const std::string m = mask_line({3, 48});
    const std::string none = mask_line({});
    EXPECT_EQ(text, "2.1 test 25 5\n" + m + "\n0 1 2\n" + none + "\n1\n" + none + "\n2\n" + m +
                        "\n3 4 5\n" + none + "\n4\n");
    EXPECT_EQ(report.frames_filled, 3);
}

TEST(Writer, RoundsDecimalsToTheNearestInteger) {
    Frame f;
    f.animate(3, 1.5);
    f.animate(4, -1.5);
    f.animate(5, 2.4);
    f.animate(6, -2.6);
    f.animate(7, 7.0);
    WriteReport report;
    const std::string text = write_text(header(1), {f}, {}, &report);
    EXPECT_EQ(text, "2.1 test 25 1\n" + mask_line({3, 4, 5, 6, 7}) + "\n0 2 -2 2 -3 7\n");
    EXPECT_EQ(report.values_rounded, 4);
}

TEST(Writer, HighLevelFapsInTheStandardLayoutForXfaceGretaAndVisage) {
    for (Player p : {Player::xface, Player::greta, Player::visage}) {
        WriteReport report;
        const std::string text = write_text(header(1), {high_level_frame(0)}, {p}, &report);
        EXPECT_EQ(text, "2.1 test 25 1\n" + mask_line({1, 2, 48}) +
                            "\n0 4 10 63 1 1 40 2 20 1 0 -5200\n");
        EXPECT_EQ(report.high_level_dropped, 0);
        EXPECT_EQ(report.high_level_narrowed, 0);
    }
}

TEST(Writer, OneTokenHighLevelFapsForVrengAndGretaJava) {
    for (Player p : {Player::vreng, Player::greta_java}) {
        WriteReport report;
        const std::string text = write_text(header(1), {high_level_frame(0)}, {p}, &report);
        EXPECT_EQ(text, "2.1 test 25 1\n" + mask_line({1, 2, 48}) + "\n0 4 1 -5200\n");
        EXPECT_EQ(report.high_level_narrowed, 1);
        const auto r = read_text(text);
        EXPECT_EQ(test::codes(r.diagnostics),
                  (std::vector<std::string>{"high-level-one-token", "high-level-with-low-level"}));
        EXPECT_EQ(r.frames.at(0).viseme.select1, 4);
        EXPECT_EQ(r.frames.at(0).expression.select1, 1);
    }
}

TEST(Writer, KeepsHighLevelFapsInTheStandardLayoutWhenAsked) {
    WriteOptions options;
    options.keep_high_level = true;
    WriteReport report;
    const std::string text = write_text(header(1), {high_level_frame(0)}, options, &report);
    EXPECT_EQ(text,
              "2.1 test 25 1\n" + mask_line({1, 2, 48}) + "\n0 4 10 63 1 1 40 2 20 1 0 -5200\n");
    EXPECT_EQ(report.high_level_dropped, 0);
    EXPECT_EQ(report.high_level_narrowed, 0);
}

TEST(Writer, HighLevelFapsMaskedOffByDefault) {
    WriteReport report;
    std::vector<Frame> frames{high_level_frame(0), head_frame(1, 5, 6)};
    const std::string text = write_text(header(2), frames, {}, &report);
    EXPECT_EQ(text, "2.1 test 25 2\n" + mask_line({48}) + "\n0 -5200\n" + mask_line({3, 48}) +
                        "\n1 5 6\n");
    EXPECT_EQ(report.high_level_dropped, 1);
    EXPECT_TRUE(read_text(text).diagnostics.empty());
}

TEST(Writer, SanitisesTheNameAndVersion) {
    Header h = header(0, "AU Interpolation_1111.fap");
    h.version = "2.0";
    WriteReport report;
    EXPECT_EQ(write_text(h, {}, {}, &report), "2.1 AU_Interpolation_1111.fap 25 0\n");
    EXPECT_TRUE(report.name_changed);
    EXPECT_TRUE(report.version_changed);

    EXPECT_EQ(compatible_name("a\tb c\rd"), "a_b_c_d");
    EXPECT_EQ(compatible_name(""), "fapgen");
    EXPECT_EQ(compatible_name("D:\\takes\\nod"), "D:\\takes\\nod");

    write_text(header(0, "plain"), {}, {}, &report);
    EXPECT_FALSE(report.name_changed);
    EXPECT_FALSE(report.version_changed);
}

TEST(Writer, VersionTwoPointZeroKeepsTheReadingAskedFor) {
    Header h = header(1);
    h.version = "2.0";
    Frame f = head_frame(0, 54, -7716);
    WriteReport report;
    // As written: the numbers Xface, Greta, Greta Java and visage show.
    EXPECT_EQ(write_text(h, {f}, {}, &report),
              "2.1 test 25 1\n" + mask_line({3, 48}) + "\n0 54 -7716\n");
    EXPECT_FALSE(report.values_divided);
    // VREng's reading: 54 / 20 = 2.7 and -7716 / 20 = -385.8, rounded.
    WriteOptions vreng;
    vreng.version_2_0 = Version20Reading::vreng;
    EXPECT_EQ(write_text(h, {f}, vreng, &report),
              "2.1 test 25 1\n" + mask_line({3, 48}) + "\n0 3 -386\n");
    EXPECT_TRUE(report.values_divided);
    // A 2.1 stream's values are never divided.
    EXPECT_EQ(write_text(header(1), {f}, vreng, &report),
              "2.1 test 25 1\n" + mask_line({3, 48}) + "\n0 54 -7716\n");
    EXPECT_FALSE(report.values_divided);
}

TEST(Writer, HeaderFitsWhatEveryPlayerReads) {
    // "2.1 " + name + " 25 " + up to 10 digits within 78 bytes: 60 bytes of name at 25 fps.
    EXPECT_EQ(max_name_length(25), 60u);
    EXPECT_EQ(max_name_length(29.97), 57u);
    const std::string long_name(73, 'n');
    WriteReport report;
    const std::string text = write_text(header(0, long_name), {}, {}, &report);
    EXPECT_EQ(text, "2.1 " + std::string(60, 'n') + " 25 0\n");
    EXPECT_TRUE(report.name_shortened);
    Header live = header(kMaxFrameCount, long_name);
    EXPECT_EQ(header_line(live).size(), kMaxHeaderLength + 1); // the newline
    // Cut between characters: 21 three-byte characters take 63 bytes, 20 fit.
    std::string wide;
    for (int i = 0; i < 21; ++i)
        wide += "\u9ede";
    EXPECT_EQ(compatible_name(wide, 25), wide.substr(0, 60));
    EXPECT_EQ(compatible_name(wide + "x", 1000), wide.substr(0, 57)); // 58 bytes: 19 characters
    write_text(header(0, "plain"), {}, {}, &report);
    EXPECT_FALSE(report.name_shortened);
}

TEST(Writer, GretaTargetKeepsFapsOneAndTwoWithinItsArrays) {
    const std::int64_t n = kGretaHighLevelFrames + 2;
    std::vector<Frame> frames;
    for (std::int64_t i = 0; i < n; ++i)
        frames.push_back(high_level_frame(i));
    WriteReport report;
    const std::string text = write_text(header(n), frames, {Player::greta}, &report);
    EXPECT_EQ(report.high_level_past_limit, 2);
    const auto r = read_text(text);
    ASSERT_EQ(r.frames.size(), static_cast<std::size_t>(n));
    EXPECT_TRUE(r.frames[kGretaHighLevelFrames - 1].mask.test(kVisemeFap));
    EXPECT_FALSE(r.frames[kGretaHighLevelFrames].mask.test(kVisemeFap));
    EXPECT_FALSE(r.frames[kGretaHighLevelFrames].mask.test(kExpressionFap));
    EXPECT_EQ(r.frames[kGretaHighLevelFrames].value(kHeadPitchFap), -5200); // kept
    const std::vector<std::string> seen = test::codes(r.diagnostics);
    EXPECT_EQ(std::count(seen.begin(), seen.end(), "high-level-past-frame-8000"), 0);
    // Other targets keep them.
    write_text(header(n), frames, {Player::xface}, &report);
    EXPECT_EQ(report.high_level_past_limit, 0);
}

TEST(Writer, HeaderReportsWhatIsWritten) {
    std::ostringstream out;
    Header h = header(3, "two words");
    h.version = "2.2";
    Writer writer(out, h);
    EXPECT_EQ(writer.header().name, "two_words");
    EXPECT_EQ(writer.header().version, "2.1");
    EXPECT_EQ(writer.header().frame_count, 3);
}

TEST(Writer, RejectsFramesOutOfOrderOrBeyondTheCount) {
    std::ostringstream out;
    Writer writer(out, header(3));
    writer.write(head_frame(1, 0, 0));
    EXPECT_THROW(writer.write(head_frame(1, 0, 0)), std::invalid_argument);
    EXPECT_THROW(writer.write(head_frame(0, 0, 0)), std::invalid_argument);
    EXPECT_THROW(writer.write(head_frame(3, 0, 0)), std::invalid_argument);
    writer.finish();
    EXPECT_THROW(writer.write(head_frame(2, 0, 0)), std::logic_error);
}

TEST(Writer, KeepsToWhatTheReaderAccepts) {
    std::ostringstream out;
    EXPECT_THROW(Writer(out, header(-1)), std::invalid_argument);
    EXPECT_THROW(Writer(out, header(kMaxFrameCount + 1)), std::invalid_argument);
    Header fast = header(1);
    fast.frame_rate = 1001;
    EXPECT_THROW(Writer(out, fast), std::invalid_argument);
    EXPECT_TRUE(out.str().empty()); // nothing written before the header is known to be good

    Writer writer(out, header(2));
    writer.write(head_frame(0, 0, 2147483647.0));
    EXPECT_THROW(writer.write(head_frame(1, 0, 2147483648.0)), std::invalid_argument);
}

TEST(Writer, FinishThrowsWhenTheStreamFails) {
    std::ostringstream out;
    Writer writer(out, header(2));
    out.setstate(std::ios::badbit);
    EXPECT_THROW(writer.finish(), std::runtime_error);
}

} // namespace
} // namespace fapgen::fap
