// Statistical checks over thousands of generated PWs, with fixed seeds (so they are exact
// regressions, not flaky tests): the drawn amplitudes are uniform over their Table 5 ranges,
// analyze recovers what the model put in, and --head random is not tied to the rules.
#include "fapgen/synth/analysis.hpp"
#include "synth_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace fapgen::synth {
namespace {

constexpr std::size_t kPerPoint = 4000;
const std::vector<std::pair<double, double>> kPoints{{0, 0}, {0, 0.5}, {1, 0.5}, {1, 1}};

// Kolmogorov-Smirnov distance of samples from the uniform law on [lo, hi].
double ks_uniform(std::vector<double> x, double lo, double hi) {
    std::sort(x.begin(), x.end());
    const auto n = static_cast<double>(x.size());
    double d = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        double u = (x[i] - lo) / (hi - lo);
        d = std::max({d, static_cast<double>(i + 1) / n - u, u - static_cast<double>(i) / n});
    }
    return d;
}

// Pearson chi-square over equal bins of [lo, hi].
double chi_square_uniform(const std::vector<double>& x, double lo, double hi, int bins) {
    std::vector<double> counts(static_cast<std::size_t>(bins), 0);
    for (double v : x) {
        int b = std::min(bins - 1, static_cast<int>((v - lo) / (hi - lo) * bins));
        counts[static_cast<std::size_t>(b)] += 1;
    }
    double expected = static_cast<double>(x.size()) / bins, chi = 0;
    for (double c : counts)
        chi += (c - expected) * (c - expected) / expected;
    return chi;
}

TEST(Statistics, AmplitudesCoverTheirRangesUniformly) {
    ModelSettings settings;
    testing::UtteranceGenerator gen;
    for (auto [p, a] : kPoints) {
        auto words = gen.make(kPerPoint, {{p, a}});
        NodPlanner planner(settings, HeadMode::prosodic, Language::yue, FrameClock{25}, 7);
        std::vector<double> amps;
        for (const TimedWord& w : words)
            amps.push_back(planner.plan(w).amp);
        Expressivity e = expressivity_at(settings, p, a);
        auto [lo, hi] = std::minmax_element(amps.begin(), amps.end());
        EXPECT_GE(*lo, e.amp_min);
        EXPECT_LE(*hi, e.amp_max);
        // Both ends of the range are reached: within 0.2 % of its width.
        EXPECT_LT(*lo - e.amp_min, 0.002 * (e.amp_max - e.amp_min));
        EXPECT_LT(e.amp_max - *hi, 0.002 * (e.amp_max - e.amp_min));
        // KS at the 1 % level: 1.628 / sqrt(n); chi-square, 20 bins (19 df) at 1 %: 36.19.
        double ks = ks_uniform(amps, e.amp_min, e.amp_max);
        double chi = chi_square_uniform(amps, e.amp_min, e.amp_max, 20);
        EXPECT_LT(ks, 1.628 / std::sqrt(static_cast<double>(kPerPoint))) << p << "," << a;
        EXPECT_LT(chi, 36.19) << p << "," << a;
        RecordProperty(fmt::format("ks_{}_{}", p, a), fmt::format("{:.4f}", ks));
        RecordProperty(fmt::format("chi2_{}_{}", p, a), fmt::format("{:.2f}", chi));
    }
}

TEST(Statistics, AnalyzeRecoversPeaksAndAverages) {
    ModelSettings settings;
    testing::UtteranceGenerator gen;
    auto words = gen.make(kPerPoint * kPoints.size(), kPoints);
    auto s = testing::synthesize(words, settings);
    StreamAnalysis a = analyze_head(words, s.head_pitch, FrameClock{25}, settings, Language::yue);

    EXPECT_EQ(a.peaks_on_rule_syllable, words.size());
    EXPECT_EQ(a.peaks_in_range, words.size());
    EXPECT_LE(a.max_step_au, testing::step_bound_au(s.nods, 50000, 25) + 1);
    EXPECT_EQ(s.warnings, 0u);
    // Table 4 shape: the generator stresses 20 % of PWs, so stressed peaks are about 20 %.
    double stressed = static_cast<double>(a.peak_counts[0]) / static_cast<double>(words.size());
    EXPECT_NEAR(stressed, 0.2, 0.02);

    ASSERT_EQ(a.groups.size(), kPoints.size());
    for (const ExpressivityGroup& g : a.groups) {
        Expressivity e = expressivity_at(settings, g.pleasure, g.arousal);
        double mean_amp = (e.amp_min + e.amp_max) / 2;
        // Blending keeps the measured average position at Avg (docs/model.md, "Blending"):
        // within 0.0015 face heights over the group.
        double offset = g.average_mean - e.avg;
        EXPECT_LE(std::abs(offset), 0.0015) << g.pleasure << "," << g.arousal;
        // Peak-to-peak amplitude: at most 2·Amp, at least Amp.
        EXPECT_LE(g.amplitude_mean, 2 * mean_amp + 0.001);
        EXPECT_GE(g.amplitude_mean, mean_amp);
        RecordProperty(fmt::format("avg_offset_{}_{}", g.pleasure, g.arousal),
                       fmt::format("{:.5f}", offset));
        RecordProperty(fmt::format("amplitude_{}_{}", g.pleasure, g.arousal),
                       fmt::format("{:.5f}", g.amplitude_mean));
        std::printf("(P,A)=(%g,%g) n=%zu amplitude %.4f (2Amp %.4f) average %.4f (Avg %.4f, "
                    "offset %.4f = %.2f Amp)\n",
                    g.pleasure, g.arousal, g.count, g.amplitude_mean, 2 * mean_amp, g.average_mean,
                    e.avg, offset, offset / mean_amp);
    }
}

TEST(Statistics, RandomHeadPeaksAreNotTiedToTheRules) {
    ModelSettings settings;
    testing::UtteranceGenerator gen;
    auto words = gen.make(4000, kPoints);
    testing::HeadOptions o;
    o.mode = HeadMode::random;
    auto s = testing::synthesize(words, settings, o);
    StreamAnalysis a = analyze_head(words, s.head_pitch, FrameClock{25}, settings, Language::yue);
    // By chance alone a peak lands on the rule syllable with probability (its frames) /
    // (the PW's frames); compare the count with that expectation.
    FrameClock clock{25};
    double expected = 0, variance = 0;
    for (const TimedWord& w : words) {
        PeakChoice c = choose_peak_syllable(w.word, "4");
        const Interval syl = w.syllables[c.syllable];
        auto frames = [&](Interval i) {
            return static_cast<double>(clock.first_at_or_after(i.end) -
                                       clock.first_at_or_after(i.start));
        };
        double p = frames(syl) / frames(w.span());
        expected += p;
        variance += p * (1 - p);
    }
    auto observed = static_cast<double>(a.peaks_on_rule_syllable);
    EXPECT_LT(std::abs(observed - expected), 5 * std::sqrt(variance))
        << observed << " vs " << expected;
    EXPECT_LT(observed / static_cast<double>(words.size()), 0.6);
    std::printf("random: %.0f of %zu peaks on the rule syllable, chance %.0f +- %.0f\n", observed,
                words.size(), expected, std::sqrt(variance));
    // Amplitudes come from the union of the ranges, whatever the (P,A).
    std::vector<double> amps;
    for (const Nod& n : s.nods)
        amps.push_back(n.amp);
    EXPECT_LT(ks_uniform(amps, settings.random_amp_min, settings.random_amp_max),
              1.628 / std::sqrt(static_cast<double>(amps.size())));
    EXPECT_LE(a.max_step_au, testing::step_bound_au(s.nods, 50000, 25) + 1);
}

} // namespace
} // namespace fapgen::synth
