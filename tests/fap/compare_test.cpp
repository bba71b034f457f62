// fap::compare_streams and StreamComparer: per-FAP max, RMS and first frame beyond tolerance,
// mask and header differences, sample and hold across frame rates. Expected values are worked
// out by hand from the frames written in each test.
#include "fapgen/fap/compare.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <sstream>
#include <streambuf>

namespace fapgen::fap {
namespace {

constexpr int kPitch = 48; // head_pitch

// A stream animating head_pitch with `values`, one frame each.
std::string pitch_stream(const std::vector<int>& values, double fps = 25, std::string name = "s",
                         std::string version = "2.1") {
    std::string text = fmt::format("{} {} {} {}\n", version, name, fps, values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        text += test::mask_line({kPitch}) + "\n" + fmt::format("{} {}\n", i, values[i]);
    return text;
}

// A head_pitch stream of `frames` frames at 25 fps, value k % 100 + offset at frame k, made one
// frame at a time when its reader asks; `lead` is the other stream's generator, for checking
// that neither runs ahead.
class PitchGenerator : public std::streambuf {
public:
    PitchGenerator(std::int64_t frames, int offset) : frames_(frames), offset_(offset) {
        chunk_ = fmt::format("2.1 g 25 {}\n", frames);
        setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
    }
    void watch(const PitchGenerator* other) { other_ = other; }
    std::int64_t produced() const { return produced_; }
    std::int64_t largest_lead() const { return largest_lead_; }

protected:
    int_type underflow() override {
        if (produced_ == frames_) return traits_type::eof();
        chunk_ = test::mask_line({kPitch}) +
                 fmt::format("\n{} {}\n", produced_, produced_ % 100 + offset_);
        ++produced_;
        if (other_) largest_lead_ = std::max(largest_lead_, produced_ - other_->produced());
        setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
        return traits_type::to_int_type(chunk_[0]);
    }

private:
    std::int64_t frames_;
    int offset_;
    std::int64_t produced_ = 0;
    std::int64_t largest_lead_ = 0;
    const PitchGenerator* other_ = nullptr;
    std::string chunk_;
};

StreamDifference compare_texts(const std::string& a, const std::string& b,
                               const Tolerances& tolerances = {}) {
    std::istringstream in_a(a), in_b(b);
    Reader ra(in_a, "a.fap"), rb(in_b, "b.fap");
    return compare_streams(ra, rb, tolerances);
}

TEST(CompareStreams, IdenticalStreamsAreEqual) {
    const std::string s = pitch_stream({0, 100, -200});
    StreamDifference d = compare_texts(s, s);
    EXPECT_TRUE(d.equal());
    EXPECT_EQ(d.frames_compared, 3);
    EXPECT_EQ(d.of(kPitch).compared, 3);
    EXPECT_EQ(d.of(kPitch).max, 0.0);
    EXPECT_EQ(d.of(kPitch).first_beyond, -1);
    EXPECT_EQ(d.of(3).compared, 0); // never animated
    EXPECT_TRUE(d.header_differences().empty());
}

TEST(CompareStreams, MaxRmsAndFirstFrameBeyondTolerance) {
    // Differences 0, 30, 50: max 50, RMS sqrt((0 + 900 + 2500) / 3) = 33.665.
    const std::string a = pitch_stream({0, 100, 200}), b = pitch_stream({0, 130, 150});
    StreamDifference d = compare_texts(a, b, Tolerances::uniform(40));
    const FapDifference& p = d.of(kPitch);
    EXPECT_EQ(p.compared, 3);
    EXPECT_EQ(p.max, 50.0);
    EXPECT_NEAR(p.rms(), 33.665, 0.001);
    EXPECT_EQ(p.beyond, 1);
    EXPECT_EQ(p.first_beyond, 2);
    EXPECT_TRUE(d.values_differ());
    EXPECT_FALSE(d.equal());

    Tolerances tight = Tolerances::uniform(40);
    tight.set(kPitch, 25);
    EXPECT_EQ(compare_texts(a, b, tight).of(kPitch).beyond, 2);
    EXPECT_EQ(compare_texts(a, b, tight).of(kPitch).first_beyond, 1);
    // Within tolerance everywhere: the streams are equal, the differences still reported.
    StreamDifference loose = compare_texts(a, b, Tolerances::uniform(50));
    EXPECT_TRUE(loose.equal());
    EXPECT_EQ(loose.of(kPitch).max, 50.0);
}

TEST(CompareStreams, MaskDifferencesAreNotComparedAsZero) {
    // Frame 1 of A also animates FAP 3 (open_jaw); B does not, and animates FAP 4 in frame 2.
    const std::string a = "2.1 a 25 3\n" + test::mask_line({kPitch}) + "\n0 10\n" +
                          test::mask_line({3, kPitch}) + "\n1 500 10\n" +
                          test::mask_line({kPitch}) + "\n2 10\n";
    const std::string b = "2.1 b 25 3\n" + test::mask_line({kPitch}) + "\n0 10\n" +
                          test::mask_line({kPitch}) + "\n1 10\n" + test::mask_line({4, kPitch}) +
                          "\n2 0 10\n";
    StreamDifference d = compare_texts(a, b);
    EXPECT_EQ(d.of(3).mask_only_a, 1);
    EXPECT_EQ(d.of(3).mask_only_b, 0);
    EXPECT_EQ(d.of(3).first_mask, 1);
    EXPECT_EQ(d.of(3).compared, 0);
    EXPECT_EQ(d.of(4).mask_only_b, 1);
    EXPECT_EQ(d.of(4).first_mask, 2);
    EXPECT_EQ(d.of(kPitch).max, 0.0);
    EXPECT_TRUE(d.masks_differ());
    EXPECT_FALSE(d.values_differ());
    EXPECT_FALSE(d.equal());
}

StreamDifference compare_as(const std::string& a, const std::string& b, Player player,
                            const Tolerances& tolerances = {}) {
    std::istringstream in_a(a), in_b(b);
    Reader ra(in_a, "a.fap"), rb(in_b, "b.fap");
    return compare_streams(ra, rb, tolerances, false, player);
}

TEST(CompareStreams, VersionTwoPointZeroCountsForVreng) {
    // The same numbers under 2.0 and 2.1: VREng shows 100 and 200 of the 2.0 stream as 5 and 10.
    const std::string old = pitch_stream({100, 200}, 25, "s", "2.0");
    const std::string now = pitch_stream({100, 200});
    StreamDifference d = compare_texts(old, now);
    EXPECT_FALSE(d.equal());
    EXPECT_EQ(d.scaled_by, PlayerSet{Player::vreng});
    EXPECT_EQ(d.of(kPitch).beyond, 0); // as written, which every other player shows
    EXPECT_EQ(d.scaled_beyond(), 2);
    EXPECT_EQ(d.scaled_first_beyond(), 0);
    EXPECT_EQ(d.scaled_max(), 190); // 200 / 20 against 200
    ASSERT_FALSE(d.header_differences().empty());
    EXPECT_EQ(d.header_differences()[0].field, HeaderField::version);
    EXPECT_TRUE(d.header_differences()[0].counts);

    // As one player shows them: equal for Xface, 95 and 190 apart for VREng.
    EXPECT_TRUE(compare_as(old, now, Player::xface).equal());
    StreamDifference vreng = compare_as(old, now, Player::vreng);
    EXPECT_FALSE(vreng.equal());
    EXPECT_EQ(vreng.of(kPitch).max, 190);
    EXPECT_EQ(vreng.of(kPitch).beyond, 2);

    // The values divided by 20 show the same on VREng, and differ everywhere else.
    const std::string divided = pitch_stream({5, 10});
    EXPECT_TRUE(compare_as(old, divided, Player::vreng).equal());
    EXPECT_FALSE(compare_texts(old, divided).equal());
    EXPECT_FALSE(compare_as(old, divided, Player::visage).equal());

    // Two 2.0 streams are scaled alike, and zeros read the same on every player.
    EXPECT_TRUE(compare_texts(old, old).equal());
    EXPECT_TRUE(compare_texts(old, old).scaled_by.empty());
    StreamDifference zeros =
        compare_texts(pitch_stream({0, 0}, 25, "s", "2.0"), pitch_stream({0, 0}));
    EXPECT_TRUE(zeros.equal());
    EXPECT_FALSE(zeros.header_differences()[0].counts);
}

TEST(CompareStreams, AFrameTheFileSkipsIsEmpty) {
    // A numbers its frames 0 and 2 of 3: frame 1 animates nothing.
    const std::string a = "2.1 a 25 3\n" + test::mask_line({kPitch}) + "\n0 10\n" +
                          test::mask_line({kPitch}) + "\n2 10\n";
    StreamDifference d = compare_texts(a, pitch_stream({10, 10, 10}));
    EXPECT_EQ(d.of(kPitch).mask_only_b, 1);
    EXPECT_EQ(d.of(kPitch).first_mask, 1);
    EXPECT_EQ(d.of(kPitch).compared, 2);
}

TEST(CompareStreams, VersionAndNameDoNotCountFrameCountDoes) {
    StreamDifference d =
        compare_texts(pitch_stream({5, 6}, 25, "one", "2.2"), pitch_stream({5, 6}, 25, "two"));
    EXPECT_TRUE(d.equal());
    EXPECT_TRUE(d.scaled_by.empty()); // no player scales a 2.2 stream's values
    std::vector<HeaderDifference> h = d.header_differences();
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(h[0].field, HeaderField::version);
    EXPECT_EQ(h[0].a, "2.2");
    EXPECT_EQ(h[0].b, "2.1");
    EXPECT_FALSE(h[0].counts);
    EXPECT_EQ(header_field_key(h[1].field), "name");
    EXPECT_EQ(h[1].a, "one");
    EXPECT_FALSE(h[1].counts);

    // B has a third frame: compared with nothing in A, a mask difference at position 2.
    StreamDifference longer = compare_texts(pitch_stream({5, 6}), pitch_stream({5, 6, 7}));
    EXPECT_FALSE(longer.equal());
    EXPECT_TRUE(longer.count_differs());
    EXPECT_EQ(longer.frames_compared, 3);
    EXPECT_EQ(longer.of(kPitch).mask_only_b, 1);
    EXPECT_EQ(longer.of(kPitch).first_mask, 2);
    h = longer.header_differences();
    ASSERT_EQ(h.size(), 1u);
    EXPECT_EQ(header_field_key(h[0].field), "frame_count");
    EXPECT_EQ(h[0].a, "2");
    EXPECT_EQ(h[0].b, "3");
    EXPECT_TRUE(h[0].counts);
}

TEST(CompareStreams, DifferentRatesCompareBAtAsFrameTimes) {
    // A at 25 fps: frames at 0, 0.04, 0.08, 0.12 s. B at 10 fps: frames at 0 and 0.1 s. Shown
    // at A's times: B's frames 0, 0, 0, 1, i.e. values 10, 10, 10, 20 against A's 10, 11, 12,
    // 20: differences 0, 1, 2, 0, max 2, RMS sqrt(5 / 4) = 1.118.
    StreamDifference d = compare_texts(pitch_stream({10, 11, 12, 20}, 25),
                                       pitch_stream({10, 20}, 10), Tolerances::uniform(2));
    EXPECT_EQ(d.frames_compared, 4);
    EXPECT_EQ(d.of(kPitch).compared, 4);
    EXPECT_EQ(d.of(kPitch).max, 2.0);
    EXPECT_NEAR(d.of(kPitch).rms(), 1.118, 0.001);
    EXPECT_EQ(d.of(kPitch).beyond, 0);
    EXPECT_TRUE(d.rate_differs());
    EXPECT_FALSE(d.equal()); // different rates always differ
    std::vector<HeaderDifference> h = d.header_differences();
    ASSERT_EQ(h.size(), 2u);
    EXPECT_EQ(header_field_key(h[0].field), "frame_rate");
    EXPECT_EQ(h[0].a, "25");
    EXPECT_EQ(h[0].b, "10");
    EXPECT_TRUE(h[0].counts);
}

TEST(StreamComparer, SampleAndHoldStopsAtTheEndOfB) {
    Header a{"2.1", "a", 25, 5}, b{"2.1", "b", 10, 1};
    StreamComparer c(a, b, {});
    EXPECT_EQ(c.positions(), 5);
    EXPECT_EQ(c.b_index(0), 0);
    EXPECT_EQ(c.b_index(2), 0);            // 0.08 s: B's frame 0 still shows
    EXPECT_EQ(c.b_index(3), std::nullopt); // 0.12 s: B's frame 1, past its single frame
    Header b30{"2.1", "b", 30, 10};
    StreamComparer exact(Header{"2.1", "a", 10, 3}, b30, {});
    EXPECT_EQ(exact.b_index(1), 3); // 0.1 s is exactly B's frame 3, not 2
    EXPECT_EQ(exact.b_index(2), 6);
    StreamComparer same(Header{"2.1", "a", 25, 2}, Header{"2.1", "b", 25, 4}, {});
    EXPECT_EQ(same.positions(), 4);
    EXPECT_EQ(same.b_index(3), 3);
}

TEST(StreamComparer, VisemeAndExpressionDifferByTheirLargestField) {
    Frame a, b;
    a.mask.set(kVisemeFap);
    b.mask.set(kVisemeFap);
    a.viseme = {1, 2, 30, 0};
    b.viseme = {1, 5, 32, 0};
    EXPECT_EQ(field_difference(a, b, kVisemeFap), 3.0);
    a.expression = {3, 40, 0, 0, 0, 1};
    b.expression = {3, 10, 0, 0, 0, 0};
    EXPECT_EQ(field_difference(a, b, kExpressionFap), 30.0);
    StreamComparer c(Header{}, Header{}, Tolerances::uniform(2));
    c.compare(0, a, b);
    EXPECT_EQ(c.result().of(kVisemeFap).max, 3.0);
    EXPECT_EQ(c.result().of(kVisemeFap).first_beyond, 0);
    EXPECT_EQ(c.result().of(kExpressionFap).compared, 0); // masked off in both
}

TEST(CompareStreams, AMalformedTailPastTheComparedRangeThrows) {
    // B (10 fps, 1 frame) stops the comparison at A's frame 3; A's frame 4 is still read.
    std::string a = pitch_stream({1, 1, 1, 1});
    a.replace(a.find(" 4\n"), 3, " 5\n"); // the header announces 5 frames
    a += test::mask_line({kPitch}) + "\n4 x\n";
    EXPECT_THROW(compare_texts(a, pitch_stream({1}, 10)), Error);
}

TEST(CompareStreams, ReadsBothStreamsInStep) {
    // 50,000 frames each (about 7 MB of text): the comparison keeps one frame of each.
    constexpr std::int64_t kFrames = 50'000;
    PitchGenerator ga(kFrames, 0), gb(kFrames, 3);
    ga.watch(&gb);
    gb.watch(&ga);
    std::istream in_a(&ga), in_b(&gb);
    Reader ra(in_a, "a.fap"), rb(in_b, "b.fap");
    StreamDifference d = compare_streams(ra, rb, Tolerances::uniform(2));
    EXPECT_EQ(d.frames_compared, kFrames);
    EXPECT_EQ(d.of(kPitch).compared, kFrames);
    EXPECT_EQ(d.of(kPitch).max, 3.0);
    EXPECT_EQ(d.of(kPitch).beyond, kFrames);
    EXPECT_EQ(d.of(kPitch).first_beyond, 0);
    EXPECT_LE(ga.largest_lead(), 2); // neither stream is read ahead of the other
    EXPECT_LE(gb.largest_lead(), 2);
}

// The outcome of a comparison, as a string: every figure of every FAP, or the error's text.
std::string outcome(const std::string& a, const std::string& b, bool read_ahead) {
    try {
        std::istringstream in_a(a), in_b(b);
        Reader ra(in_a, "a.fap"), rb(in_b, "b.fap");
        const StreamDifference d = compare_streams(ra, rb, Tolerances::uniform(1), read_ahead);
        std::string out = fmt::format("{} {}", d.frames_compared, d.equal());
        for (int fap = 3; fap <= kFapCount; ++fap) {
            const FapDifference& f = d.of(fap);
            out +=
                fmt::format(" {}:{},{},{},{},{},{},{},{}", fap, f.compared, f.max, f.sum_squares,
                            f.beyond, f.first_beyond, f.mask_only_a, f.mask_only_b, f.first_mask);
        }
        return out;
    } catch (const Error& e) {
        return std::string("error: ") + e.what();
    }
}

TEST(CompareStreams, ReadingBAheadGivesTheSameResultAndTheSameError) {
    // Streams of 0 to 3,000 frames (a batch of B's reader is 256), equal or not, of other
    // rates, malformed in A or in B or in both at various frames: the same figures, or the
    // same error, read in step or with B read ahead on its own thread.
    std::mt19937 rng(11);
    for (int trial = 0; trial < 60; ++trial) {
        const auto frames = static_cast<std::size_t>(rng() % 3000);
        std::vector<int> va(frames), vb(frames + rng() % 3);
        for (int& v : va)
            v = static_cast<int>(rng() % 50);
        for (std::size_t i = 0; i < vb.size(); ++i)
            vb[i] = i < va.size() && rng() % 4 != 0 ? va[i] : static_cast<int>(rng() % 50);
        std::string a = pitch_stream(va), b = pitch_stream(vb, rng() % 5 == 0 ? 10 : 25);
        const auto spoil = [&](std::string& text) {
            const std::size_t at = text.find('\n', rng() % text.size());
            if (at != std::string::npos && at + 1 < text.size()) text.insert(at + 1, "x ");
        };
        if (rng() % 3 == 0) spoil(a);
        if (rng() % 3 == 0) spoil(b);
        SCOPED_TRACE(trial);
        EXPECT_EQ(outcome(a, b, true), outcome(a, b, false));
    }
}

// A head_pitch stream of `count` frames holding `values` at some of them (frame -> value);
// `dense` writes every other frame too, with nothing masked, as a frame the file skips means.
std::string sparse_stream(std::int64_t count, const std::map<std::int64_t, int>& values, double fps,
                          bool dense) {
    std::string text = fmt::format("2.1 s {} {}\n", fps, count);
    const std::string empty_mask = test::mask_line(Mask{});
    std::int64_t next = 0; // the next frame to write
    for (const auto& [frame, value] : values) {
        for (; dense && next < frame; ++next)
            text += empty_mask + fmt::format("\n{}\n", next);
        text += test::mask_line({kPitch}) + fmt::format("\n{} {}\n", frame, value);
        next = frame + 1;
    }
    for (; dense && next < count; ++next)
        text += empty_mask + fmt::format("\n{}\n", next);
    return text;
}

TEST(CompareStreams, SkippedStretchesCompareAsTheEmptyFramesTheyStandFor) {
    // Streams with long skipped stretches, at equal and at different rates, give the figures
    // of the same streams with every skipped frame written out empty (which the comparison
    // visits one by one): frames compared, and every FAP's figures.
    std::mt19937 rng(5);
    for (int trial = 0; trial < 40; ++trial) {
        const auto count_a = static_cast<std::int64_t>(1 + rng() % 400);
        const auto count_b = static_cast<std::int64_t>(1 + rng() % 400);
        std::map<std::int64_t, int> va, vb;
        for (int k = 0; k < 6; ++k) {
            va[rng() % count_a] = static_cast<int>(rng() % 50);
            vb[rng() % count_b] = static_cast<int>(rng() % 50);
        }
        // Frame 0 present (a file whose first frame is 1 is read as numbered from 1), and the
        // last one (a closed count ends with its last frame).
        va[0] = va[count_a - 1] = 1;
        vb[0] = vb[count_b - 1] = 1;
        const double fps_b = trial % 3 == 0 ? 10 : trial % 3 == 1 ? 60 : 25;
        SCOPED_TRACE(trial);
        EXPECT_EQ(outcome(sparse_stream(count_a, va, 25, false),
                          sparse_stream(count_b, vb, fps_b, false), false),
                  outcome(sparse_stream(count_a, va, 25, true),
                          sparse_stream(count_b, vb, fps_b, true), false));
    }
}

TEST(CompareStreams, WorkFollowsTheFramesPresentNotTheHeadersCount) {
    // 999,999,999 frames announced, two present: compared without visiting the rest.
    const std::map<std::int64_t, int> a{{0, 5}, {999'999'998, 7}}, b{{0, 5}, {999'999'998, 9}};
    std::istringstream in_a(sparse_stream(999'999'999, a, 25, false)),
        in_b(sparse_stream(999'999'999, b, 25, false));
    Reader ra(in_a, "a.fap"), rb(in_b, "b.fap");
    const StreamDifference d = compare_streams(ra, rb, Tolerances::uniform(0));
    EXPECT_EQ(d.frames_compared, 999'999'999);
    EXPECT_EQ(d.of(kPitch).compared, 2);
    EXPECT_EQ(d.of(kPitch).max, 2.0);
    EXPECT_EQ(d.of(kPitch).first_beyond, 999'999'998);
}

} // namespace
} // namespace fapgen::fap
