// `fapgen analyze`: the measurements of the paper's Section 4, read from a stream.
#include "fapgen/synth/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

namespace fapgen::synth {
namespace {

struct Accumulator {
    std::size_t n = 0;
    double sum = 0, sum2 = 0;
    void add(double x) {
        ++n;
        sum += x;
        sum2 += x * x;
    }
    double mean() const { return n ? sum / static_cast<double>(n) : 0; }
    // Sample standard deviation, as the paper's Table 3 reports.
    double std_dev() const {
        if (n < 2) return 0;
        double m = mean();
        double var = (sum2 - static_cast<double>(n) * m * m) / static_cast<double>(n - 1);
        return var > 0 ? std::sqrt(var) : 0;
    }
};

} // namespace

StreamAnalysis analyze_head(const std::vector<TimedWord>& words,
                            const std::vector<std::optional<double>>& head_pitch, FrameClock clock,
                            const ModelSettings& settings, Language language) {
    StreamAnalysis result;
    const double gain = settings.gain_au_per_face_height;
    const std::string& falling = settings.falling_tones(language);
    const auto frame_count = static_cast<std::int64_t>(head_pitch.size());
    std::map<std::pair<double, double>, std::pair<Accumulator, Accumulator>> groups;

    for (const TimedWord& timed : words) {
        WordMeasure m;
        m.word_index = timed.word.index;
        m.pleasure = timed.word.pleasure;
        m.arousal = timed.word.arousal;
        m.span = timed.span();
        m.rule_choice = choose_peak_syllable(timed.word, falling);
        m.model = expressivity_at(settings, m.pleasure, m.arousal);
        std::int64_t first = clock.first_at_or_after(m.span.start);
        std::int64_t last = std::min(frame_count, clock.first_at_or_after(m.span.end)) - 1;
        double lowest = -INFINITY, highest = INFINITY;
        Accumulator values;
        std::int64_t run_start = -1, run_end = -1; // the first run of frames at the maximum
        for (std::int64_t k = first; k <= last; ++k) {
            const auto& v = head_pitch[static_cast<std::size_t>(k)];
            if (!v) continue;
            values.add(*v);
            highest = std::min(highest, *v);
            if (*v > lowest) {
                lowest = *v;
                run_start = run_end = k;
            } else if (*v == lowest && run_end == k - 1) {
                run_end = k;
            }
        }
        m.frames = values.n;
        if (m.frames > 0) {
            m.lowest = lowest / gain;
            m.highest = highest / gain;
            m.amplitude = m.lowest - m.highest;
            m.average = values.mean() / gain;
            m.peak_frame = run_start + (run_end - run_start) / 2;
            const std::int64_t scaled = m.peak_frame * kTicksPerSecond;
            for (std::size_t i = 0; i < timed.syllables.size(); ++i) {
                const Interval& s = timed.syllables[i];
                if (s.start * clock.fps <= scaled && scaled < s.end * clock.fps) {
                    m.peak_syllable = i;
                    m.peak_class = classify_syllable(timed.word, i, falling);
                }
            }
            m.peak_on_rule_syllable = m.peak_syllable == m.rule_choice.syllable;
            m.nod_amp = m.lowest - m.model.avg;
            const double rounding = 0.5 / gain;
            m.nod_amp_in_range =
                m.nod_amp >= m.model.amp_min - rounding && m.nod_amp <= m.model.amp_max + rounding;
            double duration = static_cast<double>(m.span.duration()) / kTicksPerSecond;
            if (duration > 0)
                result.step_bound_au =
                    std::max(result.step_bound_au, std::max(m.nod_amp, 0.0) * 2 * std::numbers::pi /
                                                       duration * gain / clock.fps);
            auto& [amp, avg] = groups[{m.pleasure, m.arousal}];
            amp.add(m.amplitude);
            avg.add(m.average);
            ++result.peak_counts[static_cast<std::size_t>(m.peak_class)];
            result.peaks_on_rule_syllable += m.peak_on_rule_syllable ? 1 : 0;
            result.peaks_in_range += m.nod_amp_in_range ? 1 : 0;
        }
        result.words.push_back(m);
    }
    for (const auto& [pa, acc] : groups) {
        ExpressivityGroup g;
        g.pleasure = pa.first;
        g.arousal = pa.second;
        g.count = acc.first.n;
        g.amplitude_mean = acc.first.mean();
        g.amplitude_std = acc.first.std_dev();
        g.average_mean = acc.second.mean();
        g.average_std = acc.second.std_dev();
        result.groups.push_back(g);
    }
    for (std::size_t k = 1; k < head_pitch.size(); ++k) {
        if (!head_pitch[k] || !head_pitch[k - 1]) continue;
        double step = std::abs(*head_pitch[k] - *head_pitch[k - 1]);
        if (step > result.max_step_au) {
            result.max_step_au = step;
            result.max_step_frame = static_cast<std::int64_t>(k);
        }
    }
    return result;
}

} // namespace fapgen::synth
