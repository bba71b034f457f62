// The living face's gaze, idle head and expression layers, measured on the frames they render:
// the expression's intensity rises with P (smile) and with A (eyes, brows); FAP 2 stays in its
// ranges; none of the three changes head_pitch or the lips' closure FAPs; both eyes move
// together within the saccades' sizes; the idle head stays within its amplitudes and is never
// still for long; everything is seeded; analyze reads back what was drawn.
#include "fapgen/synth/analysis.hpp"
#include "fapgen/synth/face_expression.hpp"
#include "fapgen/synth/pipeline.hpp"
#include "synth_test_support.hpp"

#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fapgen::synth {
namespace {

using testing::UtteranceGenerator;

// Syllables "ba": a bilabial in every one.
Utterance make_utterance(std::size_t count, const std::vector<std::pair<double, double>>& pa,
                         std::uint64_t seed = 12345) {
    UtteranceGenerator generator;
    generator.uniform = UniformSource(seed);
    Utterance u = testing::utterance_of(generator.make(count, pa));
    phones_from_romanisation(u, ModelSettings{}.syllable_split, FrameClock{25});
    return u;
}

std::vector<fap::Frame> render(const Utterance& u, const std::vector<LayerChoice>& layers,
                               std::uint64_t seed = 1, const ModelSettings& settings = {}) {
    SynthesisOptions options;
    options.seed = seed;
    options.layers = layers;
    Face face(u, settings, options);
    std::vector<fap::Frame> frames;
    face.render([&](const fap::Frame& f) { frames.push_back(f); });
    return frames;
}

std::vector<LayerChoice> layers(const char* gaze, const char* idle, const char* expression) {
    return {{find_layer("head"), "prosodic"},
            {find_layer("lips"), "fap"},
            {find_layer("gaze"), gaze},
            {find_layer("idle"), idle},
            {find_layer("expression"), expression}};
}

// Mean over the frames within each PW of the mean of `faps` (0 where a frame leaves one off).
std::vector<double> per_word_mean(const Utterance& u, const std::vector<fap::Frame>& frames,
                                  const std::vector<int>& faps) {
    std::vector<double> out;
    const FrameClock clock{25};
    for (const TimedWord& w : u.words) {
        auto [first, last] = clock.frames_within(w.span());
        double sum = 0;
        std::size_t n = 0;
        for (std::int64_t k = first; k <= last && k < static_cast<std::int64_t>(frames.size());
             ++k, ++n)
            for (int fap : faps)
                if (frames[static_cast<std::size_t>(k)].mask.test(fap))
                    sum += frames[static_cast<std::size_t>(k)].value(fap) /
                           static_cast<double>(faps.size());
        out.push_back(n ? sum / static_cast<double>(n) : 0);
    }
    return out;
}

const std::vector<int> kSmile{12, 13, 59, 60};
const std::vector<int> kLids{19, 20};
const std::vector<int> kBrows{31, 32, 33, 34, 35, 36};

// Annotations that differ only in P (or only in A), at several steps: the smile (the eyes'
// widening, the brows' lift) of every PW grows with it.
TEST(Expression, IntensityRisesWithPleasureAndWithArousal) {
    const std::vector<double> steps{0, 0.2, 0.4, 0.5, 0.6, 0.8, 1};
    for (double fixed : {0.0, 0.5, 1.0}) {
        std::vector<std::vector<double>> smile, lids, brows;
        for (double p : steps) {
            const Utterance u = make_utterance(6, {{p, fixed}});
            const auto frames = render(u, layers("none", "none", "fap"));
            smile.push_back(per_word_mean(u, frames, kSmile));
        }
        for (double a : steps) {
            const Utterance u = make_utterance(6, {{fixed, a}});
            const auto frames = render(u, layers("none", "none", "fap"));
            lids.push_back(per_word_mean(u, frames, kLids));
            brows.push_back(per_word_mean(u, frames, kBrows));
        }
        for (std::size_t s = 1; s < steps.size(); ++s)
            for (std::size_t w = 0; w < smile[s].size(); ++w) {
                const std::string what = fmt::format("PW {}, step {} -> {}, the other at {}", w,
                                                     steps[s - 1], steps[s], fixed);
                EXPECT_GT(smile[s][w], smile[s - 1][w] + 1) << "smile, " << what;
                // Widening is negative closing.
                EXPECT_LT(lids[s][w], lids[s - 1][w] - 1) << "lids, " << what;
                EXPECT_GT(brows[s][w], brows[s - 1][w] + 1) << "brows, " << what;
            }
        // At P = 1 every PW's corners are raised by most of the smile's full size (the
        // lips' own corner targets add a little, the easing at the first PW takes a little).
        for (std::size_t w = 1; w < smile.back().size(); ++w)
            EXPECT_GT(smile.back()[w], 0.8 * ExpressionSettings{}.corner_lift) << "PW " << w;
    }
}

// No jumps: between PWs of opposite (P,A) the cheeks (which only the smile moves) change by
// no more than a half-cosine ramp of the set length allows, whatever the PWs' lengths.
TEST(Expression, EasesBetweenPwsWithoutJumps) {
    const Utterance u = make_utterance(20, {{0, 0}, {1, 1}});
    const auto frames = render(u, {{find_layer("expression"), "fap"}});
    const ExpressionSettings s;
    // A half-cosine over `ramp` ms from 0 to the full size: its steepest frame step.
    const double ramp_frames = s.ramp / 40.0;
    const double largest = s.cheek_lift * std::sin(3.14159265358979 / 2 / ramp_frames) + 1;
    double moved = 0;
    for (std::size_t k = 1; k < frames.size(); ++k) {
        const double step = std::abs(frames[k].value(41) - frames[k - 1].value(41));
        ASSERT_LE(step, largest) << "frame " << k;
        moved = std::max(moved, step);
    }
    EXPECT_GT(moved, largest / 2); // the ramps do run
}

// FAP 2 over a grid of (P,A): every frame carries it, with valid expression numbers, two
// different selects, intensities 0-63, and the strongest first.
TEST(Expression, SelectModeStaysInRange) {
    std::vector<std::pair<double, double>> grid;
    for (int p = 0; p <= 10; ++p)
        for (int a = 0; a <= 10; ++a)
            grid.emplace_back(p / 10.0, a / 10.0);
    const Utterance u = make_utterance(grid.size(), grid);
    const auto frames = render(u, layers("none", "none", "select"));
    std::size_t expressive = 0;
    for (const fap::Frame& f : frames) {
        ASSERT_TRUE(f.mask.test(fap::kExpressionFap)) << "frame " << f.index;
        const fap::Expression& e = f.expression;
        EXPECT_GE(e.select1, 0);
        EXPECT_LE(e.select1, 6);
        EXPECT_GE(e.select2, 0);
        EXPECT_LE(e.select2, 6);
        EXPECT_GE(e.intensity1, 0);
        EXPECT_LE(e.intensity1, 63);
        EXPECT_GE(e.intensity2, 0);
        EXPECT_LE(e.intensity2, e.intensity1);
        if (e.intensity2 > 0) EXPECT_NE(e.select1, e.select2) << "frame " << f.index;
        if (e.select1 == 0) EXPECT_EQ(e.intensity1, 0);
        EXPECT_EQ(e.init_face, 0);
        EXPECT_EQ(e.def, 0);
        if (e.intensity1 > 0) ++expressive;
    }
    EXPECT_GT(expressive, frames.size() / 2);
}

// The PAD quadrants: joy for pleased, sadness for displeased and calm, anger or fear for
// displeased and aroused, surprise for aroused and neither; neutral in the middle. Intensity
// grows with the distance from the middle.
TEST(Expression, SelectFollowsThePadQuadrants) {
    const ExpressionSettings s;
    auto at = [&](double p, double a) { return expression_choice_at(s, p, a); };
    EXPECT_EQ(at(1, 0.5).expression, FacialExpression::joy);
    EXPECT_EQ(at(1, 1).expression, FacialExpression::joy);
    EXPECT_EQ(at(0, 0).expression, FacialExpression::sadness);
    EXPECT_TRUE(at(0, 1).expression == FacialExpression::anger ||
                at(0, 1).expression == FacialExpression::fear);
    EXPECT_EQ(at(0.5, 1).expression, FacialExpression::surprise);
    EXPECT_EQ(at(0.5, 0.5).expression, FacialExpression::neutral);
    EXPECT_EQ(at(0.5, 0.5).intensity, 0);
    int last = 0;
    for (double p = 0.55; p <= 1.0001; p += 0.05) {
        const ExpressionChoice c = at(p, 0.6);
        EXPECT_GE(c.intensity, last) << p;
        last = c.intensity;
    }
    EXPECT_EQ(last, 63);
}

// Gaze, idle and expression leave head_pitch and the lips' closure FAPs as they are, in every
// frame; and every bilabial still closes under the smile.
TEST(LivingFace, LeavesHeadPitchAndLipClosuresAlone) {
    const Utterance u = make_utterance(30, {{1, 1}, {1, 0.5}, {0, 0}, {0, 0.5}});
    const auto base = render(u, layers("none", "none", "none"));
    for (const char* expression : {"fap", "select"}) {
        const auto living = render(u, layers("saccades", "sway", expression));
        ASSERT_EQ(base.size(), living.size());
        for (std::size_t k = 0; k < base.size(); ++k) {
            ASSERT_EQ(base[k].value(48), living[k].value(48)) << "frame " << k;
            for (int fap : {3, 4, 5, 8, 9, 10, 11, 51, 52, 55, 56, 57, 58})
                ASSERT_EQ(base[k].value(fap), living[k].value(fap)) << "FAP " << fap << ", " << k;
        }
        std::vector<MouthFrame> mouth;
        for (const fap::Frame& f : living)
            mouth.push_back(mouth_frame(f));
        const ModelSettings settings;
        const LipAnalysis lips =
            analyze_lips(u, mouth, FrameClock{25}, settings, lips::choose_phone_set(u));
        EXPECT_GT(lips.bilabials, 20u);
        EXPECT_EQ(lips.bilabials_closed, lips.bilabials) << expression;
    }
}

TEST(Gaze, BothEyesTogetherWithinTheSaccadesSizes) {
    const GazeSettings s;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const Utterance u = make_utterance(60, {{0.5, 0.5}}, seed + 100);
        const auto frames = render(u, layers("saccades", "none", "none"), seed);
        std::size_t away = 0;
        for (const fap::Frame& f : frames) {
            ASSERT_TRUE(f.mask.test(23) && f.mask.test(24) && f.mask.test(25) && f.mask.test(26));
            ASSERT_EQ(f.value(23), f.value(24)) << "frame " << f.index;
            ASSERT_EQ(f.value(25), f.value(26)) << "frame " << f.index;
            EXPECT_LE(std::abs(f.value(23)), s.amplitude_max * kAuPerDegree + 1);
            EXPECT_LE(std::abs(f.value(25)), s.pitch_max * kAuPerDegree + 1);
            if (std::abs(f.value(23)) >= s.amplitude_min * kAuPerDegree - 1) ++away;
        }
        // Some of the time away, most of it on the listener.
        EXPECT_GT(away, frames.size() / 20) << seed;
        EXPECT_LT(away, frames.size() * 3 / 4) << seed;
        EXPECT_EQ(frames.front().value(23), 0);
    }
}

TEST(Idle, WithinItsAmplitudesAndNeverStillForLong) {
    const IdleSettings s;
    double yaw_max = 0, roll_max = 0;
    for (std::size_t i = 0; i < s.yaw.size(); ++i) {
        yaw_max += s.yaw[i].amplitude * kAuPerDegree;
        roll_max += s.roll[i].amplitude * kAuPerDegree;
    }
    for (std::uint64_t seed : {1u, 7u, 99u}) {
        const Utterance u = make_utterance(150, {{0.5, 0.5}}, seed);
        const auto frames = render(u, layers("none", "sway", "none"), seed);
        ASSERT_GT(frames.size(), 1500u); // a minute and more
        for (int fap : {49, 50}) {
            std::size_t run = 1, longest = 1;
            double largest = 0;
            for (std::size_t k = 0; k < frames.size(); ++k) {
                ASSERT_TRUE(frames[k].mask.test(fap));
                largest = std::max(largest, std::abs(frames[k].value(fap)));
                run = k > 0 && frames[k].value(fap) == frames[k - 1].value(fap) ? run + 1 : 1;
                longest = std::max(longest, run);
            }
            EXPECT_LE(largest, (fap == 49 ? yaw_max : roll_max) + 1) << fap;
            EXPECT_GT(largest, 0.3 * (fap == 49 ? yaw_max : roll_max)) << fap;
            // Never the same value for more than 5 frames (0.2 s) in a row.
            EXPECT_LE(longest, 5u) << "FAP " << fap << ", seed " << seed;
        }
        // head_pitch is the head layer's alone: the idle layer never writes it.
        for (const fap::Frame& f : render(u, {{find_layer("idle"), "sway"}}, seed))
            ASSERT_FALSE(f.mask.test(fap::kHeadPitchFap)) << "frame " << f.index;
    }
}

// Same seed, same frames; another seed, other saccades and sway; and each layer draws from its
// own generator: turning idle on does not move the eyes, turning gaze on does not move the head.
TEST(LivingFace, SeededPerLayer) {
    const Utterance u = make_utterance(40, {{1, 1}, {0, 0.5}});
    const auto a = render(u, layers("saccades", "sway", "fap"), 5);
    const auto b = render(u, layers("saccades", "sway", "fap"), 5);
    const auto c = render(u, layers("saccades", "sway", "fap"), 6);
    ASSERT_EQ(a, b);
    bool eyes_differ = false, head_differs = false;
    for (std::size_t k = 0; k < a.size(); ++k) {
        eyes_differ = eyes_differ || a[k].value(23) != c[k].value(23);
        head_differs = head_differs || a[k].value(49) != c[k].value(49);
    }
    EXPECT_TRUE(eyes_differ);
    EXPECT_TRUE(head_differs);
    const auto gaze_alone = render(u, layers("saccades", "none", "none"), 5);
    const auto idle_alone = render(u, layers("none", "sway", "none"), 5);
    for (std::size_t k = 0; k < a.size(); ++k) {
        ASSERT_EQ(a[k].value(23), gaze_alone[k].value(23)) << k;
        ASSERT_EQ(a[k].value(49), idle_alone[k].value(49)) << k;
    }
}

// analyze's expression report reads back the means a user would compute from the frames.
TEST(Expression, AnalyzeReadsBackTheStream) {
    const Utterance u = make_utterance(12, {{1, 1}, {0, 0}, {1, 0.5}});
    for (const char* mode : {"fap", "select"}) {
        const auto frames = render(u, layers("none", "none", mode));
        std::vector<ExpressionFrame> faces;
        for (const fap::Frame& f : frames)
            faces.push_back(expression_frame(f));
        const ExpressionAnalysis a = analyze_expression(u.words, faces, FrameClock{25});
        ASSERT_TRUE(a.animated());
        ASSERT_EQ(a.words.size(), u.words.size());
        const auto smile = per_word_mean(u, frames, kSmile);
        const auto brows = per_word_mean(u, frames, kBrows);
        for (std::size_t w = 0; w < a.words.size(); ++w) {
            EXPECT_NEAR(a.words[w].corner_lift, smile[w], 1e-9);
            EXPECT_NEAR(a.words[w].brow_lift, brows[w], 1e-9);
            if (std::string(mode) == "select") {
                const ExpressionChoice want = expression_choice_at(
                    ExpressionSettings{}, u.words[w].word.pleasure, u.words[w].word.arousal);
                EXPECT_EQ(a.words[w].expression, want.expression) << w;
                EXPECT_EQ(a.words[w].intensity_max, want.intensity) << w;
            }
        }
    }
}

} // namespace
} // namespace fapgen::synth
