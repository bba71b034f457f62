// The blending between PWs must not move the measured average position of the PWs away from
// Avg (docs/model.md, "Blending"): over thousands of generated PWs per (P,A), measured on the
// stream as `fapgen analyze` measures it, the mean of (average - Avg) stays within 0.0015 face
// heights, while every peak keeps its syllable and its Eq. 1 value and no step exceeds the
// slope bound.
#include "fapgen/synth/analysis.hpp"
#include "synth_test_support.hpp"

#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace fapgen::synth {
namespace {

constexpr std::size_t kPerPoint = 1500;
constexpr double kBiasLimit = 0.0015; // face heights
const std::vector<std::pair<double, double>> kPoints{{0, 0}, {0, 0.5}, {1, 0.5}, {1, 1}};

struct Measured {
    StreamAnalysis analysis;
    std::vector<Nod> planned; // the nods as the planner drew them, before any blending
    double bound_au = 0;      // the stream's slope bound, from the planned nods
    std::size_t warnings = 0;
};

Measured measure(const std::vector<TimedWord>& words, const ModelSettings& settings, int fps) {
    testing::HeadOptions options;
    options.fps = fps;
    auto s = testing::synthesize(words, settings, options);
    Measured m;
    m.analysis = analyze_head(words, s.head_pitch, FrameClock{fps}, settings, Language::yue);
    // The planner alone, with the synthesis' seed, gives each PW's Amp and slope independently
    // of the blender under test.
    NodPlanner planner(settings, HeadMode::prosodic, Language::yue, FrameClock{fps}, options.seed);
    for (const TimedWord& w : words)
        m.planned.push_back(planner.plan(w));
    m.bound_au = testing::step_bound_au(m.planned, settings.gain_au_per_face_height, fps);
    m.warnings = s.warnings;
    return m;
}

// Every peak inside its rule's syllable with Eq. 1's value Avg + Amp (to rounding at whole AU),
// and no step beyond the bound (plus 1 AU of rounding).
void expect_peaks_and_steps(const Measured& m, double gain, int fps) {
    ASSERT_EQ(m.analysis.words.size(), m.planned.size());
    std::size_t off_syllable = 0, off_value = 0, good = 0;
    for (std::size_t i = 0; i < m.planned.size(); ++i) {
        const WordMeasure& w = m.analysis.words[i];
        const Nod& n = m.planned[i];
        if (!w.peak_on_rule_syllable) ++off_syllable;
        const bool on_value = std::abs(w.lowest * gain - (n.avg + n.amp) * gain) <= 0.5 + 1e-6;
        if (!on_value) ++off_value;
        if (on_value && w.peak_on_rule_syllable) ++good;
    }
    EXPECT_EQ(off_syllable, 0u) << fps << " fps";
    EXPECT_EQ(off_value, 0u) << fps << " fps";
    EXPECT_LE(m.analysis.max_step_au, m.bound_au + 1)
        << fps << " fps, at frame " << m.analysis.max_step_frame;
    EXPECT_EQ(m.warnings, 0u) << fps << " fps";
    std::printf("%d fps: largest step %.0f AU, bound %.1f AU; %zu of %zu peaks on the rule's "
                "syllable with their Eq. 1 value\n",
                fps, m.analysis.max_step_au, m.bound_au, good, m.planned.size());
}

void expect_unbiased(const Measured& m, const ModelSettings& settings, int fps,
                     const std::string& layout) {
    ASSERT_EQ(m.analysis.groups.size(), kPoints.size());
    for (const ExpressivityGroup& g : m.analysis.groups) {
        Expressivity e = expressivity_at(settings, g.pleasure, g.arousal);
        const double bias = g.average_mean - e.avg;
        EXPECT_GE(g.count, 1000u);
        EXPECT_LE(std::abs(bias), kBiasLimit)
            << layout << ", " << fps << " fps, (P,A) = (" << g.pleasure << "," << g.arousal << ")";
        std::printf("%s, %d fps, (P,A)=(%g,%g): n=%zu, average %.5f, Avg %.3f, bias %+.5f\n",
                    layout.c_str(), fps, g.pleasure, g.arousal, g.count, g.average_mean, e.avg,
                    bias);
        ::testing::Test::RecordProperty(
            fmt::format("bias_{}_{}fps_{}_{}", layout, fps, g.pleasure, g.arousal),
            fmt::format("{:+.5f}", bias));
    }
}

// The (P,A) points alternate PW by PW, so every kind of neighbour meets every other.
TEST(BlendBias, AlternatingPointsKeepTheirAverage) {
    ModelSettings settings;
    testing::UtteranceGenerator gen;
    auto words = gen.make(kPerPoint * kPoints.size(), kPoints);
    for (int fps : {25, 30, 60}) {
        Measured m = measure(words, settings, fps);
        expect_unbiased(m, settings, fps, "alternating");
        expect_peaks_and_steps(m, settings.gain_au_per_face_height, fps);
    }
}

// Runs of one (P,A): neighbours of the same expressivity, then a change.
TEST(BlendBias, RunsOfOnePointKeepTheirAverage) {
    ModelSettings settings;
    testing::UtteranceGenerator gen;
    gen.uniform = UniformSource{2024};
    std::vector<std::pair<double, double>> runs;
    for (auto pa : kPoints)
        for (int i = 0; i < 25; ++i)
            runs.push_back(pa);
    auto words = gen.make(kPerPoint * kPoints.size(), runs);
    for (int fps : {25, 30, 60}) {
        Measured m = measure(words, settings, fps);
        expect_unbiased(m, settings, fps, "runs");
        expect_peaks_and_steps(m, settings.gain_au_per_face_height, fps);
    }
}

// At high frame rates a step is a few AU, so only the bound (and its 1 AU of rounding) and the
// peaks are checked there.
TEST(BlendBias, HighFrameRatesKeepPeaksAndSteps) {
    ModelSettings settings;
    testing::UtteranceGenerator gen;
    auto words = gen.make(400, kPoints);
    for (int fps : {100, 1000}) {
        Measured m = measure(words, settings, fps);
        expect_peaks_and_steps(m, settings.gain_au_per_face_height, fps);
    }
}

} // namespace
} // namespace fapgen::synth
