// The progress line of the commands: its text for given figures, widths and colour, and when
// it is drawn, redrawn and erased, on a fake terminal with a fake clock.
#include "fapgen/fap/utf8.hpp"
#include "progress.hpp"

#include <chrono>
#include <gtest/gtest.h>
#include <regex>
#include <sstream>
#include <string>

namespace fapgen::cli {
namespace {

using namespace std::chrono_literals;

constexpr std::uint64_t kFrames = 900000;

ProgressFigures frames_at_half() {
    return {"out.fap", 450000, kFrames, ProgressUnit::frames, 750000.0};
}

// The line as the terminal shows it: without SGR escapes.
std::string visible(const std::string& line) {
    return std::regex_replace(line, std::regex("\x1b\\[[0-9;]*m"), "");
}

TEST(ProgressLine, FramesWithTotal) {
    EXPECT_EQ(format_progress_line(frames_at_half(), 80, false),
              "out.fap  50%  450000/900000 frames  750k frames/s  1 s left");
}

TEST(ProgressLine, BytesWithTotalInMegabytes) {
    ProgressFigures f{"big.fap", 45'200'000, 107'600'000, ProgressUnit::bytes, 98'300'000.0};
    EXPECT_EQ(format_progress_line(f, 80, false),
              "big.fap  42%  45.2/107.6 MB  98.3 MB/s  1 s left");
}

TEST(ProgressLine, WithoutTotalDoneAndRateOnly) {
    ProgressFigures bytes{"<stdin>", 12'345'678, std::nullopt, ProgressUnit::bytes, 4'500'000.0};
    EXPECT_EQ(format_progress_line(bytes, 80, false), "<stdin>  12.3 MB  4.5 MB/s");
    ProgressFigures frames{"<stdout>", 1234, std::nullopt, ProgressUnit::frames, 1'800'000.0};
    EXPECT_EQ(format_progress_line(frames, 80, false), "<stdout>  1234 frames  1.8M frames/s");
}

TEST(ProgressLine, UtterancesOfABatch) {
    ProgressFigures f{"corpus.txt", 12, 200, ProgressUnit::utterances, 4.0};
    EXPECT_EQ(format_progress_line(f, 80, false),
              "corpus.txt  6%  12/200 utterances  4.0 utterances/s  47 s left");
    f.rate = 0.4;
    EXPECT_EQ(format_progress_line(f, 80, false),
              "corpus.txt  6%  12/200 utterances  0.4 utterances/s  7:50 left");
    f.rate = 1600.0;
    EXPECT_EQ(format_progress_line(f, 80, false),
              "corpus.txt  6%  12/200 utterances  2k utterances/s  1 s left");
}

TEST(ProgressLine, WithoutRateNoTimeLeft) {
    ProgressFigures f{"x.fap", 10, 100, ProgressUnit::frames, std::nullopt};
    EXPECT_EQ(format_progress_line(f, 80, false), "x.fap  10%  10/100 frames");
}

TEST(ProgressLine, TimeLeftInMinutesAndHours) {
    ProgressFigures hours{"x.fap", 0, 900000, ProgressUnit::frames, 100.0};
    EXPECT_EQ(format_progress_line(hours, 80, false),
              "x.fap  0%  0/900000 frames  100 frames/s  2:30:00 left");
    ProgressFigures minutes{"x.fap", 400, 100000, ProgressUnit::frames, 500.0};
    EXPECT_EQ(format_progress_line(minutes, 80, false),
              "x.fap  0%  400/100000 frames  500 frames/s  3:20 left");
}

TEST(ProgressLine, DoneNeverPastTotal) {
    ProgressFigures over{"x.fap", 120, 100, ProgressUnit::frames, 50.0};
    EXPECT_EQ(format_progress_line(over, 80, false), "x.fap  100%  100/100 frames  50 frames/s");
    ProgressFigures empty{"x.fap", 0, 0, ProgressUnit::bytes, std::nullopt};
    EXPECT_EQ(format_progress_line(empty, 80, false), "x.fap  100%  0.0/0.0 MB");
}

TEST(ProgressLine, FieldsDroppedFromTheRightToFit) {
    // 59 columns in all: it fits in 60, whose last column stays free, and not in 59.
    EXPECT_EQ(format_progress_line(frames_at_half(), 60, false),
              "out.fap  50%  450000/900000 frames  750k frames/s  1 s left");
    EXPECT_EQ(format_progress_line(frames_at_half(), 59, false),
              "out.fap  50%  450000/900000 frames  750k frames/s");
    EXPECT_EQ(format_progress_line(frames_at_half(), 40, false),
              "out.fap  50%  450000/900000 frames");
    EXPECT_EQ(format_progress_line(frames_at_half(), 20, false), "out.fap  50%");
    EXPECT_EQ(format_progress_line(frames_at_half(), 5, false), "50%");
    EXPECT_EQ(format_progress_line(frames_at_half(), 3, false), "");
    EXPECT_EQ(format_progress_line(frames_at_half(), 0, false), "");
}

TEST(ProgressLine, LongLabelKeepsItsEnd) {
    ProgressFigures f = frames_at_half();
    f.label = "streams/a-long-name.fap";
    // 69 columns: 50 of figures, 2 of gap, 17 of label.
    EXPECT_EQ(format_progress_line(f, 70, false),
              "...-long-name.fap  50%  450000/900000 frames  750k frames/s  1 s left");
}

TEST(ProgressLine, NeverWiderThanTheTerminal) {
    ProgressFigures f = frames_at_half();
    f.label = "a/very/long/path/to/a/stream/that/is/nowhere/near/short/enough.fap";
    for (bool colour : {false, true})
        for (std::size_t width = 0; width <= 200; ++width) {
            const std::string line = visible(format_progress_line(f, width, colour));
            EXPECT_LE(line.size(), width == 0 ? 0 : width - 1) << width << ": " << line;
            if (width >= 5) {
                EXPECT_NE(line.find("50%"), std::string::npos) << width;
            }
        }
}

TEST(ProgressLine, WideCharactersTakeTwoColumns) {
    EXPECT_EQ(fap::utf8::display_width("\xe7\xb6\xad\xe5\xa4\x9a\xe5\x88\xa9\xe4\xba\x9e.fap"),
              12u); // 維多利亞
    ProgressFigures f = frames_at_half();
    // 維多利亞山頂站.fap: 18 columns, which do not fit beside 50 of figures in 69; 17 do, as
    // "..." and 14 columns of its end: 5 wide characters and ".fap".
    f.label =
        "\xe7\xb6\xad\xe5\xa4\x9a\xe5\x88\xa9\xe4\xba\x9e\xe5\xb1\xb1\xe9\xa0\x82\xe7\xab\x99.fap";
    EXPECT_EQ(
        format_progress_line(f, 70, false),
        "...\xe5\x88\xa9\xe4\xba\x9e\xe5\xb1\xb1\xe9\xa0\x82\xe7\xab\x99.fap  50%  450000/900000 "
        "frames  750k frames/s  1 s left");
}

TEST(ProgressLine, ControlCharactersInTheLabelAreNotSent) {
    ProgressFigures f{"a\x1b[2Jb\nc.fap", 1, 2, ProgressUnit::frames, std::nullopt};
    EXPECT_EQ(format_progress_line(f, 80, false), "a?[2Jb?c.fap  50%  1/2 frames");
    ProgressFigures bad{"\xff.fap", 1, 2, ProgressUnit::frames, std::nullopt};
    EXPECT_EQ(format_progress_line(bad, 80, false), "?.fap  50%  1/2 frames");
}

TEST(ProgressLine, ColourIsABoldLabelAndAColouredPercent) {
    EXPECT_EQ(format_progress_line(frames_at_half(), 80, true),
              "\x1b[1mout.fap\x1b[0m  \x1b[36m50%\x1b[0m  450000/900000 frames  750k frames/s  "
              "1 s left");
    EXPECT_EQ(format_progress_line(frames_at_half(), 80, false).find('\x1b'), std::string::npos);
}

TEST(ProgressColour, NoColorSetAndNonEmptyDisablesIt) {
    EXPECT_TRUE(colour_allowed(nullptr));
    EXPECT_TRUE(colour_allowed(""));
    EXPECT_FALSE(colour_allowed("1"));
    EXPECT_FALSE(colour_allowed("0"));
}

// A terminal that records what is written to it, and a clock the test moves.
struct FakeTerminal {
    ProgressOutput::Clock::time_point now{};
    std::string written;
    std::size_t columns = 80;

    ProgressOutput output(bool enabled = true, bool colour = false) {
        return {enabled, colour, [this] { return columns; },
                [this](std::string_view s) { written += s; }, [this] { return now; }};
    }
};

// Renders `frames` more frames: update() once a frame, the clock moving `step` before each.
void render(Progress& p, FakeTerminal& t, std::uint64_t frames,
            ProgressOutput::Clock::duration step) {
    for (std::uint64_t i = 0; i < frames; ++i) {
        t.now += step;
        p.update(p.done() + 1);
    }
}

TEST(Progress, QuickRunDrawsNothing) {
    FakeTerminal t;
    {
        Progress p("x.fap", 1000, ProgressUnit::frames, t.output());
        render(p, t, 1000, 250us); // 0.25 s in all
        p.finish();
    }
    EXPECT_EQ(t.written, "");
}

TEST(Progress, FirstLineAfterTheDelay) {
    FakeTerminal t;
    Progress p("x.fap", 100000, ProgressUnit::frames, t.output());
    // One frame every 0.5 ms: the clock is looked at every 64 frames (32 ms), first at 32 ms
    // (64 frames, where the rate is measured from), and first past 0.3 s at 320 ms: 640 frames,
    // 576 in 0.288 s, 2000 a second, 49.68 s left.
    render(p, t, 639, 500us);
    EXPECT_EQ(t.written, "");
    render(p, t, 1, 500us);
    EXPECT_EQ(t.written, "\rx.fap  0%  640/100000 frames  2k frames/s  50 s left\x1b[K");
}

TEST(Progress, RedrawnAtMostTenTimesASecond) {
    FakeTerminal t;
    Progress p("x.fap", 1'000'000, ProgressUnit::frames, t.output());
    render(p, t, 200000, 10us); // 2 s
    const auto draws = std::count(t.written.begin(), t.written.end(), '\r');
    // From 0.3 s to 2 s, one draw per 0.1 s at most, at the clock's 0.64 ms checks.
    EXPECT_GE(draws, 15);
    EXPECT_LE(draws, 18);
}

TEST(Progress, FinishErasesTheLineAndDrawsNoMore) {
    FakeTerminal t;
    Progress p("x.fap", 100000, ProgressUnit::frames, t.output());
    render(p, t, 1000, 1ms);
    ASSERT_NE(t.written, "");
    p.finish();
    EXPECT_TRUE(t.written.ends_with("\x1b[K\r\x1b[K")) << t.written;
    const std::string at_finish = t.written;
    render(p, t, 1000, 1ms);
    p.finish();
    EXPECT_EQ(t.written, at_finish);
}

TEST(Progress, DestructionErasesTheLine) {
    FakeTerminal t;
    try {
        Progress p("x.fap", 100000, ProgressUnit::frames, t.output());
        render(p, t, 1000, 1ms);
        throw std::runtime_error("bad input");
    } catch (const std::runtime_error&) {
        EXPECT_TRUE(t.written.ends_with("\r\x1b[K")) << t.written;
    }
}

TEST(Progress, ClearedLineComesBackAtTheNextRedraw) {
    FakeTerminal t;
    Progress p("x.fap", 100000, ProgressUnit::frames, t.output());
    render(p, t, 1000, 1ms);
    p.clear();
    EXPECT_TRUE(t.written.ends_with("\r\x1b[K"));
    p.clear(); // nothing drawn since: nothing to erase
    EXPECT_FALSE(t.written.ends_with("\r\x1b[K\r\x1b[K"));
    render(p, t, 200, 1ms);
    EXPECT_TRUE(t.written.ends_with(" left\x1b[K")) << t.written;
}

TEST(Progress, DisabledDrawsNothing) {
    FakeTerminal t;
    {
        Progress p("x.fap", 100000, ProgressUnit::frames, t.output(false));
        render(p, t, 10000, 1ms);
    }
    EXPECT_EQ(t.written, "");
}

TEST(Progress, AdvanceLooksAtTheClockEachCall) {
    FakeTerminal t;
    Progress p("in.fap", 10'000'000, ProgressUnit::bytes, t.output(true, true));
    for (int i = 0; i < 3; ++i) {
        t.now += 100ms;
        p.advance(1'000'000);
    }
    // First seen at 0.1 s with 1 MB; drawn at 0.3 s: 2 MB more in 0.2 s, 7 MB left.
    EXPECT_EQ(t.written, "\r\x1b[1min.fap\x1b[0m  \x1b[36m30%\x1b[0m  3.0/10.0 MB  10.0 MB/s  "
                         "1 s left\x1b[K");
}

TEST(Progress, WidthAskedAtEachRedraw) {
    FakeTerminal t;
    Progress p("x.fap", 100000, ProgressUnit::frames, t.output());
    render(p, t, 400, 1ms);
    t.columns = 20;
    t.written.clear();
    render(p, t, 200, 1ms);
    ASSERT_NE(t.written, "");
    std::istringstream draws(t.written);
    std::string draw;
    while (std::getline(draws, draw, '\r'))
        if (!draw.empty()) {
            EXPECT_LE(draw.size() - 3, 19u) << draw; // less the erase escape
        }
}

TEST(Progress, TotalLearnedLate) {
    FakeTerminal t;
    Progress p("<stdout>", std::nullopt, ProgressUnit::frames, t.output());
    t.now += 1s; // reading the input
    p.set_total(1000);
    render(p, t, 128, 1ms);
    // Drawn at the first look at the clock, 64 frames in, too early for a rate.
    EXPECT_EQ(t.written, "\r<stdout>  6%  64/1000 frames\x1b[K");
}

} // namespace
} // namespace fapgen::cli
