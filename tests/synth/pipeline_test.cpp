#include "fapgen/synth/analysis.hpp"
#include "synth_test_support.hpp"

#include <gtest/gtest.h>

namespace fapgen::synth {
namespace {

using testing::parse_pw;

Timing timing_of(const std::string& text) {
    std::istringstream in(text);
    return find_timing_format("audacity")->read(in, "t.txt", TimingOptions{});
}

std::vector<TimedWord> place_all(SyllableClock& clock, std::vector<ProsodicWord> words) {
    std::vector<TimedWord> timed;
    SourceLocation last = words.back().where;
    for (ProsodicWord& w : words)
        timed.push_back(clock.place(std::move(w)));
    clock.finish(last);
    return timed;
}

TEST(SyllableClock, PairsNonSilentSegmentsInOrder) {
    auto clock = SyllableClock::from_timing(
        timing_of("0\t0.3\tsil\n0.3\t0.5\ttaai3\n0.5\t0.7\tPING\n0.7\t0.8\tsp\n0.8\t1.0\tsi\n"
                  "1.0\t1.5\tsil\n"),
        "t.txt");
    auto timed = place_all(clock, parse_pw("太平 0 0 taai3 ping4\n是 0 0 si6\n"));
    ASSERT_EQ(timed.size(), 2u);
    EXPECT_EQ(timed[0].syllables[1], (Interval{5'000'000, 7'000'000}));
    EXPECT_EQ(timed[1].span(), (Interval{8'000'000, 10'000'000}));
    EXPECT_EQ(clock.end_of_speech(), 15'000'000);
}

TEST(SyllableClock, LabelsMayBeTheCharactersSpoken) {
    // Azure and Polly word events carry the text: a PW of one character per syllable pairs
    // them by character; a wrong character is still a mismatch.
    auto clock = SyllableClock::from_timing(
        timing_of("0\t0.3\tsil\n0.3\t0.5\t太\n0.5\t0.7\t平\n0.8\t1.0\tsi6\n"), "t.txt");
    auto timed = place_all(clock, parse_pw("太平 0 0 taai3 ping4\n是 0 0 si6\n"));
    EXPECT_EQ(timed[0].syllables[1], (Interval{5'000'000, 7'000'000}));
    EXPECT_EQ(timed[1].syllables[0], (Interval{8'000'000, 10'000'000}));
    auto wrong = SyllableClock::from_timing(timing_of("0\t0.2\t太\n0.2\t0.4\t山\n"), "t.txt");
    try {
        place_all(wrong, parse_pw("太平 0 0 taai3 ping4\n"));
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "label-mismatch");
    }
}

TEST(SyllableClock, NominalTimingIsBackToBack) {
    auto clock = SyllableClock::nominal(ModelSettings{}.nominal_syllable);
    auto timed = place_all(clock, parse_pw("太平 0 0 taai3 ping4\n是 0 0 si6\n"));
    EXPECT_EQ(timed[1].syllables[0], (Interval{4'000'000, 6'000'000}));
    EXPECT_EQ(clock.end_of_speech(), 6'000'000);
}

Diagnostic pairing_error(const std::string& timing, const std::string& pw) {
    auto clock = SyllableClock::from_timing(timing_of(timing), "t.txt");
    try {
        place_all(clock, parse_pw(pw));
    } catch (const Error& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "no error";
    return {};
}

TEST(SyllableClock, MismatchesNameBothFilesAndLines) {
    // Too few timed syllables: points at the annotation's syllable, names the timing.
    Diagnostic d = pairing_error("0\t0.2\ttaai3\n", "太平 0 0 taai3 ping4\n");
    EXPECT_EQ(d.code, "count-mismatch");
    EXPECT_EQ(d.where.file, "test.pw");
    EXPECT_EQ(d.where.line, 1u);
    EXPECT_EQ(d.where.column, 18u); // ping4
    EXPECT_NE(d.message.find("t.txt"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("line 1"), std::string::npos) << d.message;
    // Too many: points at the timing, names the annotation.
    d = pairing_error("0\t0.2\ttaai3\n0.2\t0.4\tsil\n0.4\t0.5\tping4\n", "太平 0 0 taai3\n");
    EXPECT_EQ(d.code, "count-mismatch");
    EXPECT_EQ(d.where.file, "t.txt");
    EXPECT_EQ(d.where.line, 3u);
    EXPECT_EQ(d.where.column, 9u); // the label
    EXPECT_NE(d.message.find("test.pw"), std::string::npos) << d.message;
    // A label that is not the syllable.
    d = pairing_error("0\t0.2\ttaai3\n0.2\t0.4\tping2\n", "太平 0 0 taai3 ping4\n");
    EXPECT_EQ(d.code, "label-mismatch");
    EXPECT_EQ(d.where.line, 2u);
    EXPECT_NE(d.message.find("test.pw:1:18"), std::string::npos) << d.message;
}

TEST(FrameClock, FramesAreExactOverHours) {
    FrameClock c{30};
    const std::int64_t ten_hours = 30LL * 3600 * 10;
    EXPECT_EQ(c.time_of(ten_hours), 36'000LL * kTicksPerSecond);
    EXPECT_EQ(c.time_of(1), 333'333);
    EXPECT_EQ(c.time_of(ten_hours + 1), 36'000LL * kTicksPerSecond + 333'333);
    EXPECT_EQ(c.first_at_or_after(36'000LL * kTicksPerSecond), ten_hours);
    EXPECT_EQ(c.first_at_or_after(36'000LL * kTicksPerSecond + 1), ten_hours + 1);
    EXPECT_EQ(c.frames_to_show(kTicksPerSecond), 31);
}

TEST(PeakRules, StressedThenFallingThenFirst) {
    auto words = parse_pw("最受歡迎 1 1 zeoi3 sau6 fun1 jing4\n"
                          "名勝景點 1 1 ming4 sing3 ging2 dim2\n"
                          "是香港 0 0 si6 hoeng1 gong2\n"
                          "可俯瞰 1 0.5 ho2 fu2* ham4\n");
    EXPECT_EQ(choose_peak_syllable(words[0], "4").rule, PeakRule::stressed);
    EXPECT_EQ(choose_peak_syllable(words[0], "4").syllable, 0u);
    EXPECT_EQ(choose_peak_syllable(words[1], "4").rule, PeakRule::falling_tone);
    EXPECT_EQ(choose_peak_syllable(words[1], "4").syllable, 0u);
    EXPECT_EQ(choose_peak_syllable(words[2], "4").rule, PeakRule::first);
    EXPECT_EQ(choose_peak_syllable(words[3], "4").syllable, 1u);
    EXPECT_EQ(choose_peak_syllable(words[2], "2").syllable, 2u); // falling tones are a setting
    EXPECT_EQ(classify_syllable(words[3], 2, "4"), PeakRule::falling_tone);
    EXPECT_EQ(classify_syllable(words[2], 1, "4"), PeakRule::other);
}

// The head layer's warnings over an annotation timed by Audacity labels.
std::vector<Diagnostic> head_warnings(const std::string& pw, const std::string& timing) {
    auto clock = SyllableClock::from_timing(timing_of(timing), "t.txt");
    const Utterance u = testing::utterance_of(place_all(clock, parse_pw(pw)));
    SynthesisOptions so;
    so.layers = {{find_layer("head"), "prosodic"}};
    std::vector<Diagnostic> warnings;
    Face face(u, ModelSettings{}, so, [&](const Diagnostic& d) { warnings.push_back(d); });
    face.render([](const fap::Frame&) {});
    return warnings;
}

TEST(Synthesis, SlopeWarningsNameThePWFileAndTheLaterPWsLine) {
    // The first PW's peak on a 40 ms syllable at the start: no PW before it (there is no PW 0).
    std::vector<Diagnostic> first =
        head_warnings("好 1 1 hou2\n天 1 1 tin1\n", "0\t0.04\thou2\n0.04\t0.5\ttin1\n");
    ASSERT_EQ(first.size(), 1u);
    EXPECT_EQ(first[0].code, "slope-bound");
    EXPECT_EQ(render(first[0]).rfind("test.pw:1:1: warning: expected the nod of PW 1 to leave "
                                     "the rest position within the slope bound",
                                     0),
              0u)
        << render(first[0]);
    EXPECT_EQ(first[0].source_line, "好 1 1 hou2");
    // Between two PWs, the second's peak on a 20 ms first syllable: at the second's line.
    std::vector<Diagnostic> between = head_warnings(
        "好 1 1 hou2\n天氣 0 0 tin1 hei3\n", "0\t0.4\thou2\n0.4\t0.42\ttin1\n0.42\t0.9\thei3\n");
    ASSERT_EQ(between.size(), 1u);
    EXPECT_EQ(render(between[0])
                  .rfind("test.pw:2:1: warning: expected the nods of PWs 1 and 2 "
                         "to join within the slope bound",
                         0),
              0u)
        << render(between[0]);
}

// The Done-when checks over one stream.
void expect_model_properties(const std::vector<TimedWord>& words, const ModelSettings& settings,
                             const testing::Synthesized& s, int fps) {
    StreamAnalysis a = analyze_head(words, s.head_pitch, FrameClock{fps}, settings, Language::yue);
    double bound = testing::step_bound_au(s.nods, settings.gain_au_per_face_height, fps);
    for (const WordMeasure& m : a.words) {
        EXPECT_TRUE(m.peak_on_rule_syllable) << "PW " << m.word_index;
        EXPECT_TRUE(m.nod_amp_in_range) << "PW " << m.word_index << ": " << m.nod_amp;
    }
    // Rounding to integer AU adds at most one AU to a step.
    EXPECT_LE(a.max_step_au, bound + 1) << "at frame " << a.max_step_frame;
    EXPECT_EQ(s.warnings, 0u);
}

TEST(Synthesis, ExampleLikeUtteranceKeepsPeaksRangesAndSlope) {
    auto clock = SyllableClock::nominal(ModelSettings{}.nominal_syllable);
    auto words = place_all(clock, parse_pw("太平山頂 0 0.5 taai3 ping4 saan1 ding2\n"
                                           "是香港 0 0 si6 hoeng1 gong2\n"
                                           "最受歡迎 1 1 zeoi3 sau6 fun1 jing4\n"
                                           "名勝景點 1 1 ming4 sing3 ging2 dim2\n"
                                           "山下 0 0 saan1 haa6\n"
                                           "鱗次櫛比 1 1 leon4 ci3 zit3 bei2\n"));
    ModelSettings settings;
    for (int fps : {25, 30, 60}) {
        testing::HeadOptions o;
        o.fps = fps;
        auto s = testing::synthesize(words, settings, o);
        expect_model_properties(words, settings, s, fps);
        EXPECT_EQ(static_cast<std::int64_t>(s.frames.size()), s.frame_count);
        for (std::size_t k = 0; k < s.frames.size(); ++k) {
            EXPECT_EQ(s.frames[k].index, static_cast<std::int64_t>(k));
            EXPECT_EQ(s.frames[k].mask.count(), 1u);
            EXPECT_EQ(s.frames[k].value(48), std::round(s.frames[k].value(48)));
        }
    }
}

TEST(Synthesis, GeneratedUtterancesKeepPeaksRangesAndSlope) {
    testing::UtteranceGenerator gen;
    ModelSettings settings;
    auto words = gen.make(400, {{0, 0}, {0, 0.5}, {1, 0.5}, {1, 1}, {0.3, 0.8}});
    auto s = testing::synthesize(words, settings);
    expect_model_properties(words, settings, s, 25);
}

TEST(Synthesis, SameSeedSameFramesOtherSeedDiffers) {
    testing::UtteranceGenerator gen;
    auto words = gen.make(30, {{0, 0.5}, {1, 1}});
    ModelSettings settings;
    testing::HeadOptions o;
    auto a = testing::synthesize(words, settings, o);
    auto b = testing::synthesize(words, settings, o);
    EXPECT_EQ(a.frames, b.frames);
    o.seed = 2;
    auto c = testing::synthesize(words, settings, o);
    EXPECT_NE(a.frames, c.frames);
}

TEST(Synthesis, HeadNoneAnimatesNothing) {
    testing::UtteranceGenerator gen;
    auto words = gen.make(10, {{1, 1}});
    testing::HeadOptions o;
    o.mode = HeadMode::none;
    auto s = testing::synthesize(words, ModelSettings{}, o);
    EXPECT_EQ(static_cast<std::int64_t>(s.frames.size()), s.frame_count);
    for (const fap::Frame& f : s.frames)
        EXPECT_TRUE(f.mask.none());
}

TEST(Synthesis, NodsFollowEquationOneWithinAPw) {
    // A single PW peaking at its middle syllable is exactly Eq. 1 with ω = 2π/duration:
    // y = Avg - Amp·cos(2π(t - start)/D), troughs at both ends.
    auto clock = SyllableClock::nominal(2'000'000);
    auto words = place_all(clock, parse_pw("一二三 0 0 jat1 ji4 saam1\n"));
    ModelSettings settings;
    testing::HeadOptions o;
    o.fps = 50; // the peak, at 0.3 s, falls on frame 15
    auto s = testing::synthesize(words, settings, o);
    const Nod& n = s.nods.at(0);
    EXPECT_EQ(n.peak_frame, 15);
    for (std::int64_t k = 0; k <= 30; ++k) {
        double t = static_cast<double>(k) / 50 / 0.6;
        double y = n.avg - n.amp * std::cos(2 * 3.141592653589793 * t);
        EXPECT_NEAR(s.frames[static_cast<std::size_t>(k)].value(48), y * 50000, 0.5) << k;
    }
}

} // namespace
} // namespace fapgen::synth
