// analyze_lips on hand-made frames: the frames each measure looks at are worked out here from
// the times (25 fps, the default lead of one frame: frame k shows time (k + 1) / 25 s), and the
// mouth values are chosen so that the answer is known without the analysis.
#include "fapgen/synth/analysis.hpp"

#include <gtest/gtest.h>

namespace fapgen::synth {
namespace {

using lips::Viseme;

constexpr Ticks ms(std::int64_t v) {
    return v * kTicksPerMillisecond;
}

// One PW of two syllables: baa1 at 400-600 ms (b 400-440, aa 440-600), a pause 600-800 ms,
// maa1 at 800-1000 ms (m 800-840, aa 840-1000); speech ends at 1200 ms. Frames 0-30.
//   leading pause 0-400:   shown by frames 0-8 (9 frames), middle frame 4
//   b: closure searched over frames 8-11 (frame 8 shows 360 ms, a frame before b; frame 11 is
//      at 440 ms, b's end)
//   baa1: shown by frames 9-13
//   pause 600-800: shown by frames 14-18 (5 frames), middle frame 16
//   m: closure searched over frames 18-21
//   maa1: shown by frames 19-23
//   final pause 1000-1200: frames 24-30 (the last frame), middle frame 27
Utterance two_syllables(Ticks gap_end = ms(800)) {
    Utterance u;
    u.language = Language::yue;
    TimedWord w;
    w.word.text = "爸媽";
    w.word.syllables = {{"baa1", "baa", 1}, {"maa1", "maa", 1}};
    const Ticks shift = gap_end - ms(800);
    w.syllables = {{ms(400), ms(600)}, {ms(800) + shift, ms(1000) + shift}};
    u.words.push_back(w);
    u.phones.push_back({ms(400), ms(440)}, Phone{"b", {}, 0});
    u.phones.push_back({ms(440), ms(600)}, Phone{"aa", {}, 0});
    u.phones.push_back({ms(800) + shift, ms(840) + shift}, Phone{"m", {}, 1});
    u.phones.push_back({ms(840) + shift, ms(1000) + shift}, Phone{"aa", {}, 1});
    u.end = ms(1200) + shift;
    return u;
}

MouthFrame lips(double jaw, double top, double bottom) {
    MouthFrame m;
    m.lips = true;
    m.open_jaw = jaw;
    m.lower_t_midlip = top;
    m.raise_b_midlip = bottom;
    return m;
}
const MouthFrame kOpen = lips(200, -30, -240); // opening 470
const MouthFrame kPressed = lips(30, 20, 80);  // 100 >= 30 + 20: closed for a bilabial
const MouthFrame kNeutral = lips(0, 0, 0);     // lips in contact
const MouthFrame kTouching = lips(30, 10, 30); // 40 < 30 + 20: not closed enough

MouthFrame viseme(Viseme v) {
    MouthFrame m;
    m.viseme = v;
    return m;
}

LipAnalysis analyze(const Utterance& u, const std::vector<MouthFrame>& mouth) {
    return analyze_lips(u, mouth, FrameClock{25}, ModelSettings{}, lips::PhoneSet::jyutping);
}

// Every frame open but the pauses neutral and the given frames pressed.
std::vector<MouthFrame> open_track(std::initializer_list<std::int64_t> pressed, int frames = 31) {
    std::vector<MouthFrame> mouth(static_cast<std::size_t>(frames), kOpen);
    for (int k : {0, 1, 2, 3, 4, 5, 6, 7, 15, 16, 17, 25, 26, 27, 28, 29, 30})
        if (k < frames) mouth[static_cast<std::size_t>(k)] = kNeutral;
    for (std::int64_t k : pressed)
        mouth[static_cast<std::size_t>(k)] = kPressed;
    return mouth;
}

TEST(LipAnalysis, SyllablesListTheirVisemesWithTheirTimes) {
    LipAnalysis a = analyze(two_syllables(), open_track({10, 20}));
    ASSERT_EQ(a.syllables.size(), 2u);
    const SyllableLips& baa = a.syllables[0];
    ASSERT_EQ(baa.visemes.size(), 2u);
    EXPECT_EQ(baa.visemes[0].viseme, Viseme::pbm);
    EXPECT_EQ(baa.visemes[0].time, (Interval{ms(400), ms(440)}));
    EXPECT_EQ(baa.visemes[1].viseme, Viseme::aa);
    EXPECT_EQ(baa.visemes[1].time, (Interval{ms(440), ms(600)}));
    EXPECT_EQ(baa.first_frame, 9);
    EXPECT_EQ(baa.last_frame, 13);
    EXPECT_EQ(a.syllables[1].first_frame, 19);
    EXPECT_EQ(a.syllables[1].last_frame, 23);
    EXPECT_EQ(a.syllables[1].word_index, 0u);
    EXPECT_EQ(a.syllables[1].syllable, 1u);
    EXPECT_EQ(a.lip_frames, 31u);
    EXPECT_EQ(a.viseme_frames, 0u);
}

TEST(LipAnalysis, OpeningIsTheLargestInnerLipGapOverTheSyllablesFrames) {
    std::vector<MouthFrame> mouth = open_track({10, 20});
    mouth[12] = lips(260, -39, -312); // 611, the widest within baa1 (frames 9-13)
    mouth[14] = lips(400, -50, -400); // 850, but frame 14 shows the pause
    LipAnalysis a = analyze(two_syllables(), mouth);
    ASSERT_TRUE(a.syllables[0].opening);
    EXPECT_DOUBLE_EQ(*a.syllables[0].opening, 611);
    EXPECT_EQ(a.syllables[0].opening_frame, 12);
    EXPECT_EQ(a.syllables[0].lip_frames, 5u);
    EXPECT_DOUBLE_EQ(*a.syllables[1].opening, 470);
}

TEST(LipAnalysis, BilabialThatClosesWithinItsFramesIsClosed) {
    // Frame 8 (a frame before b) and frame 21 (m's end) are the edges of the searches.
    LipAnalysis a = analyze(two_syllables(), open_track({8, 21}));
    ASSERT_EQ(a.syllables[0].bilabials.size(), 1u);
    const BilabialMeasure& b = a.syllables[0].bilabials[0];
    EXPECT_EQ(b.phone, "b");
    EXPECT_EQ(b.first_frame, 8);
    EXPECT_EQ(b.last_frame, 11);
    EXPECT_TRUE(b.closed);
    EXPECT_EQ(b.closed_frame, 8);
    EXPECT_TRUE(a.syllables[1].bilabials[0].closed);
    EXPECT_EQ(a.syllables[1].bilabials[0].closed_frame, 21);
    EXPECT_EQ(a.bilabials, 2u);
    EXPECT_EQ(a.bilabials_closed, 2u);
}

TEST(LipAnalysis, BilabialThatNeverClosesIsFlagged) {
    // Pressed two frames before b (frame 7) and right after m (frame 22): both outside.
    std::vector<MouthFrame> mouth = open_track({7, 22});
    mouth[10] = kTouching; // lips together, but short of the margin
    LipAnalysis a = analyze(two_syllables(), mouth);
    EXPECT_FALSE(a.syllables[0].bilabials[0].closed);
    EXPECT_FALSE(a.syllables[0].bilabials_closed());
    EXPECT_FALSE(a.syllables[1].bilabials[0].closed);
    EXPECT_EQ(a.syllables[1].bilabials[0].time, (Interval{ms(800), ms(840)}));
    EXPECT_EQ(a.bilabials_closed, 0u);
    // A smaller margin accepts the touching lips.
    ModelSettings loose;
    loose.lips.closure_margin = 10;
    LipAnalysis b =
        analyze_lips(two_syllables(), mouth, FrameClock{25}, loose, lips::PhoneSet::jyutping);
    EXPECT_TRUE(b.syllables[0].bilabials[0].closed);
    EXPECT_EQ(b.syllables[0].bilabials[0].closed_frame, 10);
}

TEST(LipAnalysis, LongPausesAreMeasuredAtTheirMiddleFrame) {
    LipAnalysis a = analyze(two_syllables(), open_track({10, 20}));
    ASSERT_EQ(a.pauses.size(), 3u);
    EXPECT_EQ(a.pauses[0].time, (Interval{0, ms(400)}));
    EXPECT_EQ(a.pauses[0].middle_frame, 4);
    EXPECT_FALSE(a.pauses[0].after);
    EXPECT_EQ(a.pauses[0].before, 0u);
    const PauseLips& gap = a.pauses[1];
    EXPECT_EQ(gap.first_frame, 14);
    EXPECT_EQ(gap.last_frame, 18);
    EXPECT_EQ(gap.middle_frame, 16);
    EXPECT_EQ(gap.after, 0u);
    EXPECT_EQ(gap.before, 1u);
    EXPECT_TRUE(gap.closed);
    EXPECT_EQ(a.pauses[2].last_frame, 30);
    EXPECT_EQ(a.pauses[2].middle_frame, 27);
    EXPECT_FALSE(a.pauses[2].before);
    EXPECT_EQ(a.pauses_measured, 3u);
    EXPECT_EQ(a.pauses_closed, 3u);
}

TEST(LipAnalysis, PauseOpenInTheMiddleIsFlagged) {
    std::vector<MouthFrame> mouth = open_track({10, 20});
    mouth[16] = lips(10, 0, 0); // a 10-unit gap
    LipAnalysis a = analyze(two_syllables(), mouth);
    EXPECT_FALSE(a.pauses[1].closed);
    ASSERT_TRUE(a.pauses[1].opening);
    EXPECT_DOUBLE_EQ(*a.pauses[1].opening, 10);
    EXPECT_EQ(a.pauses_closed, 2u);
    // Open next to the middle frame only: still closed.
    mouth[16] = kNeutral;
    mouth[15] = kOpen;
    mouth[17] = kOpen;
    EXPECT_TRUE(analyze(two_syllables(), mouth).pauses[1].closed);
}

TEST(LipAnalysis, ShortPausesAreNotMeasured) {
    // maa1 at 640-840 ms: the pause 600-640 ms is shown by frame 14 alone.
    Utterance u = two_syllables(ms(640));
    LipAnalysis a = analyze(u, std::vector<MouthFrame>(31, kOpen));
    ASSERT_EQ(a.pauses.size(), 2u); // the leading and the final pause only
    EXPECT_EQ(a.pauses[0].time.end, ms(400));
    EXPECT_EQ(a.pauses[1].time.start, ms(840));
}

TEST(LipAnalysis, Fap1FramesCloseWithVisemePbm) {
    std::vector<MouthFrame> mouth(31, viseme(Viseme::sil));
    for (int k = 9; k <= 13; ++k)
        mouth[static_cast<std::size_t>(k)] = viseme(Viseme::aa);
    mouth[9] = viseme(Viseme::pbm);
    for (int k = 19; k <= 23; ++k)
        mouth[static_cast<std::size_t>(k)] = viseme(Viseme::aa);
    mouth[16] = viseme(Viseme::e); // the pause between them shows an open vowel
    LipAnalysis a = analyze(two_syllables(), mouth);
    EXPECT_EQ(a.lip_frames, 0u);
    EXPECT_EQ(a.viseme_frames, 31u);
    EXPECT_EQ(a.syllables[0].shown, (std::vector<Viseme>{Viseme::pbm, Viseme::aa}));
    EXPECT_FALSE(a.syllables[0].opening);
    EXPECT_TRUE(a.syllables[0].bilabials[0].closed);
    EXPECT_EQ(a.syllables[0].bilabials[0].closed_frame, 9);
    EXPECT_FALSE(a.syllables[1].bilabials[0].closed); // frames 18-21 show sil, aa
    EXPECT_TRUE(a.pauses[0].closed);                  // sil
    EXPECT_FALSE(a.pauses[1].closed);                 // e
    EXPECT_EQ(a.pauses[1].viseme, Viseme::e);
    EXPECT_TRUE(a.pauses[2].closed);
}

TEST(LipAnalysis, AlternateFramesMeasureEachKindByItsOwnTest) {
    // Lip FAPs on odd frames, FAP 1 on even ones, as `--lips both` writes them.
    std::vector<MouthFrame> mouth = open_track({});
    for (std::size_t k = 0; k < mouth.size(); k += 2)
        mouth[k] = viseme(k == 16 ? Viseme::sil : Viseme::aa);
    mouth[10] = viseme(Viseme::pbm); // closes b
    mouth[21] = kPressed;            // closes m
    LipAnalysis a = analyze(two_syllables(), mouth);
    EXPECT_TRUE(a.syllables[0].bilabials[0].closed);
    EXPECT_TRUE(a.syllables[1].bilabials[0].closed);
    EXPECT_EQ(a.syllables[0].lip_frames, 3u); // frames 9, 11 and 13
    // The pause's frames 14-18 all carry one or the other; the middle one, 16, shows sil.
    EXPECT_TRUE(a.pauses[1].closed);
    // The leading pause's middle frame, 4, shows aa: open.
    EXPECT_FALSE(a.pauses[0].closed);
}

TEST(LipAnalysis, FramesWithoutLipsAreNotMeasured) {
    LipAnalysis a = analyze(two_syllables(), std::vector<MouthFrame>(31));
    EXPECT_FALSE(a.syllables[0].opening);
    EXPECT_FALSE(a.syllables[0].bilabials[0].closed);
    EXPECT_EQ(a.pauses_measured, 0u);
    // A stream shorter than the utterance: the final pause ends with it, nothing past it.
    LipAnalysis short_stream = analyze(two_syllables(), open_track({10, 20}, 26));
    EXPECT_EQ(short_stream.pauses.size(), 2u); // 1000 ms on: frames 24-25, too short
    EXPECT_TRUE(short_stream.syllables[1].bilabials[0].closed);
}

TEST(LipAnalysis, MouthFrameTakesFap1sDominantViseme) {
    fap::Frame f;
    f.mask.set(fap::kVisemeFap);
    f.viseme = {1, 10, 40, 0};
    EXPECT_EQ(mouth_frame(f).viseme, Viseme::pbm);
    f.viseme = {1, 10, 20, 0};
    EXPECT_EQ(mouth_frame(f).viseme, Viseme::aa);
    f.viseme = {99, 10, 63, 0};
    EXPECT_FALSE(mouth_frame(f).viseme);
    EXPECT_FALSE(mouth_frame(f).lips);
    fap::Frame g;
    g.animate(4, 25);
    g.animate(5, 75);
    MouthFrame m = mouth_frame(g);
    EXPECT_TRUE(m.lips);
    EXPECT_DOUBLE_EQ(m.opening(), -100); // FAP 3 masked off counts as 0
    EXPECT_FALSE(m.viseme);
}

} // namespace
} // namespace fapgen::synth
