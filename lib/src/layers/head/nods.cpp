// The head layer, stage 1: one nod per PW, Eq. 1 with Amp drawn, Avg fixed and the peak placed
// by the rules.
#include "fapgen/synth/head/head.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <numbers>
#include <utility>

namespace fapgen::synth {
namespace {

std::pair<std::int64_t, std::int64_t> frames_within(const FrameClock& clock, Interval interval) {
    return clock.frames_within(interval);
}

} // namespace

bool is_falling(const Syllable& s, std::string_view falling_tones) {
    return falling_tones.find(static_cast<char>('0' + s.tone)) != std::string_view::npos;
}

PeakChoice choose_peak_syllable(const ProsodicWord& word, std::string_view falling_tones) {
    for (std::size_t i = 0; i < word.syllables.size(); ++i)
        if (word.syllables[i].stressed) return {i, PeakRule::stressed};
    for (std::size_t i = 0; i < word.syllables.size(); ++i)
        if (is_falling(word.syllables[i], falling_tones)) return {i, PeakRule::falling_tone};
    return {0, PeakRule::first};
}

PeakRule classify_syllable(const ProsodicWord& word, std::size_t syllable,
                           std::string_view falling_tones) {
    const Syllable& s = word.syllables.at(syllable);
    if (s.stressed) return PeakRule::stressed;
    if (is_falling(s, falling_tones)) return PeakRule::falling_tone;
    if (syllable == 0) return PeakRule::first;
    return PeakRule::other;
}

NodPlanner::NodPlanner(const ModelSettings& settings, HeadMode mode, Language language,
                       FrameClock clock, std::uint64_t seed, DiagnosticSink warnings)
    : settings_(settings), mode_(mode), language_(language), clock_(clock), uniform_(seed),
      warnings_(std::move(warnings)) {}

Nod NodPlanner::plan(const TimedWord& timed) {
    const ProsodicWord& word = timed.word;
    Nod nod;
    nod.word_index = word.index;
    nod.where = word.where;
    nod.source_line = word.source_line;
    nod.span = timed.span();
    if (mode_ == HeadMode::random) {
        // Session II: Amp from the union of the ranges, the phase (so the peak time) uniform.
        nod.amp_min = settings_.random_amp_min;
        nod.amp_max = settings_.random_amp_max;
        nod.avg = settings_.random_avg;
        nod.amp = nod.amp_min + uniform_.next() * (nod.amp_max - nod.amp_min);
        auto [first, last] = frames_within(clock_, nod.span);
        if (last < first) last = first = clock_.first_at_or_after(nod.span.start);
        auto count = static_cast<double>(last - first + 1);
        nod.peak_frame = std::min(last, first + static_cast<std::int64_t>(uniform_.next() * count));
        nod.rule = PeakRule::other;
        nod.peak_frame_min = nod.peak_frame_max = nod.peak_frame;
        Ticks peak_time = clock_.time_of(nod.peak_frame);
        nod.peak_syllable = timed.syllables.size() - 1;
        for (std::size_t i = 0; i < timed.syllables.size(); ++i)
            if (peak_time < timed.syllables[i].end) {
                nod.peak_syllable = i;
                auto [lo, hi] = frames_within(clock_, timed.syllables[i]);
                if (lo <= nod.peak_frame && nod.peak_frame <= hi) {
                    nod.peak_frame_min = lo;
                    nod.peak_frame_max = hi;
                }
                break;
            }
    } else {
        Expressivity e = expressivity_at(settings_, word.pleasure, word.arousal);
        nod.amp_min = e.amp_min;
        nod.amp_max = e.amp_max;
        nod.avg = e.avg;
        nod.amp = e.amp_min + uniform_.next() * (e.amp_max - e.amp_min);
        PeakChoice choice = choose_peak_syllable(word, settings_.falling_tones(language_));
        nod.peak_syllable = choice.syllable;
        nod.rule = choice.rule;
        const Interval syllable = timed.syllables[choice.syllable];
        auto [lo, hi] = frames_within(clock_, syllable);
        // The frame nearest the syllable's midpoint, so that frame shows the lowest point.
        std::int64_t mid =
            (syllable.midpoint() * clock_.fps + kTicksPerSecond / 2) / kTicksPerSecond;
        if (lo <= hi) {
            nod.peak_frame = std::clamp(mid, lo, hi);
            nod.peak_frame_min = lo;
            nod.peak_frame_max = hi;
        } else {
            nod.peak_frame = nod.peak_frame_min = nod.peak_frame_max = mid;
            if (warnings_) {
                Diagnostic d;
                d.severity = Severity::warning;
                d.where = {word.where.file, word.where.line,
                           word.syllables[choice.syllable].column};
                d.source_line = word.source_line;
                d.span = word.syllables[choice.syllable].text.size();
                d.code = "peak-between-frames";
                d.message = fmt::format("expected the peak syllable '{}' to span a frame at {} "
                                        "fps, found it between frames; its peak shows on frame {}",
                                        word.syllables[choice.syllable].text, clock_.fps, mid);
                warnings_(d);
            }
        }
    }
    double seconds = static_cast<double>(nod.span.duration()) / kTicksPerSecond;
    nod.max_slope = seconds > 0 ? nod.amp * 2 * std::numbers::pi / seconds : 0;
    return nod;
}

} // namespace fapgen::synth
