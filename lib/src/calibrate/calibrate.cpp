// Calibration: the track on a frame clock, measured by analyze_head, and the model's points
// estimated from the measures (docs/calibrate.md).
#include "fapgen/synth/calibrate.hpp"

#include "common/text.hpp"
#include "fapgen/synth/settings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

namespace fapgen::synth {
namespace {

constexpr std::array<AmpEstimatorInfo, 2> kAmpEstimators{{
    {AmpEstimator::order, "order",
     "min - (max - min)/(n - 1) to max + (max - min)/(n - 1): the unbiased ends of a uniform "
     "draw from its smallest and largest values"},
    {AmpEstimator::sd, "sd",
     "mean - sqrt(3) sd to mean + sqrt(3) sd: the uniform with the values' mean and variance"},
}};

constexpr std::array<AvgEstimatorInfo, 3> kAvgEstimators{{
    {AvgEstimator::mode, "mode",
     "the half-sample mode of the PWs' average positions: the value most PWs hold"},
    {AvgEstimator::median, "median", "the median of the PWs' average positions"},
    {AvgEstimator::mean, "mean",
     "the mean of the PWs' average positions, as the paper's Table 5 takes Table 3's"},
}};

double seconds(Ticks t) {
    return static_cast<double>(t) / kTicksPerSecond;
}

double mean(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v)
        sum += x;
    return v.empty() ? 0 : sum / static_cast<double>(v.size());
}

// Sample standard deviation (n - 1), as Table 3 reports.
double sample_sd(const std::vector<double>& v) {
    if (v.size() < 2) return 0;
    const double m = mean(v);
    double sum = 0;
    for (double x : v)
        sum += (x - m) * (x - m);
    return std::sqrt(sum / static_cast<double>(v.size() - 1));
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// The calibrated numbers, rounded to 1e-7 face heights (a twentieth of an AU at the default
// gain) so that the file's bytes do not hang on the last bits of a sum.
double rounded(double x) {
    const double r = std::round(x * 1e7) / 1e7;
    return r == 0 ? 0.0 : r;
}

void check_range(const PointCalibration& p, const std::string& track_name) {
    const SettingInfo* amp = find_setting("head.point1.amp_max");
    const SettingInfo* avg = find_setting("head.point1.avg");
    auto fail = [&](std::string_view what, double value, const SettingInfo* row) {
        return error_at({track_name, 0, 0}, "", 1, "calibrated-range",
                        fmt::format("expected the {} of (P,A) = ({},{}) in {}, found {:.4f} "
                                    "(measured on {} PWs); is the track's gain (--gain) right?",
                                    what, p.pleasure, p.arousal, row->range->text(), value,
                                    p.words));
    };
    if (!avg->range->contains(p.after.avg)) throw fail("average position", p.after.avg, avg);
    if (!amp->range->contains(p.after.amp_max)) throw fail("largest Amp", p.after.amp_max, amp);
}

} // namespace

std::span<const AmpEstimatorInfo> amp_estimator_table() {
    return kAmpEstimators;
}

std::optional<AmpEstimator> find_amp_estimator(std::string_view key) {
    for (const AmpEstimatorInfo& e : kAmpEstimators)
        if (e.key == key) return e.estimator;
    return std::nullopt;
}

std::span<const AvgEstimatorInfo> avg_estimator_table() {
    return kAvgEstimators;
}

std::optional<AvgEstimator> find_avg_estimator(std::string_view key) {
    for (const AvgEstimatorInfo& e : kAvgEstimators)
        if (e.key == key) return e.estimator;
    return std::nullopt;
}

std::optional<double> half_sample_mode(std::vector<double> values) {
    if (values.empty()) return std::nullopt;
    std::sort(values.begin(), values.end());
    std::size_t first = 0, n = values.size();
    while (n > 3) {
        const std::size_t half = (n + 1) / 2;
        std::size_t best = first;
        for (std::size_t i = first; i + half <= first + n; ++i)
            if (values[i + half - 1] - values[i] < values[best + half - 1] - values[best]) best = i;
        first = best;
        n = half;
    }
    const double* x = values.data() + first;
    if (n == 3) {
        const double low = x[1] - x[0], high = x[2] - x[1];
        return low < high ? (x[0] + x[1]) / 2 : low > high ? (x[1] + x[2]) / 2 : x[1];
    }
    return n == 2 ? (x[0] + x[1]) / 2 : x[0];
}

std::vector<std::optional<double>> resample_track(const HeadTrack& track, FrameClock clock,
                                                  Ticks offset, double gain_au_per_face_height) {
    std::vector<std::optional<double>> out;
    if (track.samples.empty()) return out;
    const Ticks end = track.samples.back().time - offset;
    if (end < 0) return out;
    const std::int64_t frames = clock.first_at_or_after(end + 1);
    // Two nominal sample periods: a missing row is a gap, not a line across it.
    const double period = track.rate > 0 ? kTicksPerSecond / track.rate : 0;
    const auto longest = static_cast<Ticks>(std::ceil(2 * period));
    out.resize(static_cast<std::size_t>(frames));
    std::size_t i = 0; // first sample at or after the frame's time
    for (std::int64_t k = 0; k < frames; ++k) {
        const Ticks t = clock.time_of(k) + offset;
        while (i < track.samples.size() && track.samples[i].time < t)
            ++i;
        if (i == track.samples.size()) break;
        const TrackSample& b = track.samples[i];
        std::optional<double> y;
        if (b.time == t) {
            y = b.pitch;
        } else if (i > 0) {
            const TrackSample& a = track.samples[i - 1];
            if (a.pitch && b.pitch && b.time - a.time <= longest) {
                const double w =
                    static_cast<double>(t - a.time) / static_cast<double>(b.time - a.time);
                y = *a.pitch + (*b.pitch - *a.pitch) * w;
            }
        }
        if (y) out[static_cast<std::size_t>(k)] = *y * gain_au_per_face_height;
    }
    return out;
}

Calibration calibrate(const HeadTrack& track, const Utterance& utterance, const ModelSettings& base,
                      const CalibrationOptions& options, const std::string& timing_name) {
    Calibration c;
    c.settings = base;
    c.min_words = options.min_words;
    c.estimator = options.estimator;
    c.avg_estimator = options.avg_estimator;
    const double gain = base.gain_au_per_face_height;
    c.fps = options.fps > 0 ? options.fps
                            : std::clamp(static_cast<int>(std::ceil(track.rate - 1e-6)), 1, 1000);
    const FrameClock clock{c.fps};

    // Alignment: the track covers the speech, and the timing covers the track.
    if (utterance.words.empty())
        throw error_at({timing_name, 0, 0}, "", 1, "track-coverage",
                       "expected prosodic words to measure, found none");
    const Ticks speech_start = utterance.words.front().span().start;
    const Ticks speech_end = utterance.words.back().span().end;
    std::optional<Ticks> first, last;
    for (const TrackSample& s : track.samples)
        if (s.pitch) {
            if (!first) first = s.time - options.offset;
            last = s.time - options.offset;
        }
    if (!first)
        throw error_at({track.source, 0, 0}, "", 1, "track-no-samples",
                       "expected at least one sample with a head pitch, found only gaps");
    if (*first > speech_start + options.tolerance || *last < speech_end - options.tolerance)
        throw error_at({track.source, 0, 0}, "", 1, "track-coverage",
                       fmt::format("expected the track {} to cover the speech of {}, from {:.3f} "
                                   "to {:.3f} s (within {:.3f} s), found samples from {:.3f} to "
                                   "{:.3f} s{}; --offset sets the timing's time 0 on the track",
                                   track.source, timing_name, seconds(speech_start),
                                   seconds(speech_end), seconds(options.tolerance), seconds(*first),
                                   seconds(*last), options.offset ? " after the offset" : ""));
    const Ticks track_end = track.samples.back().time - options.offset;
    if (track_end > utterance.end + options.tolerance)
        throw error_at({timing_name, 0, 0}, "", 1, "track-coverage",
                       fmt::format("expected the timing {} to cover the track {}, which runs to "
                                   "{:.3f} s, found a timing that ends at {:.3f} s (within "
                                   "{:.3f} s); are they of the same recording?",
                                   timing_name, track.source, seconds(track_end),
                                   seconds(utterance.end), seconds(options.tolerance)));

    const std::vector<std::optional<double>> head_pitch =
        resample_track(track, clock, options.offset, gain);
    c.frames = head_pitch.size();
    c.gap_frames = static_cast<std::size_t>(
        std::count_if(head_pitch.begin(), head_pitch.end(), [](const auto& v) { return !v; }));
    auto measure = [&](const ModelSettings& settings) {
        return analyze_head(utterance.words, head_pitch, clock, settings, utterance.language);
    };

    // Avg first, from the PWs' average positions; then each PW's Eq. 1 Amp read back against
    // it (nod_amp = lowest - Avg), and the range from those.
    const StreamAnalysis first_pass = measure(base);
    auto at_point = [&](const WordMeasure& m, const ExpressivityPoint& p) {
        return m.frames > 0 && m.pleasure == p.pleasure && m.arousal == p.arousal;
    };
    for (std::size_t i = 0; i < 4; ++i) {
        PointCalibration& p = c.points[i];
        p.index = i;
        p.before = p.after = base.points[i];
        p.pleasure = p.before.pleasure;
        p.arousal = p.before.arousal;
        std::vector<double> averages;
        for (const WordMeasure& m : first_pass.words)
            if (at_point(m, p.before)) averages.push_back(m.average);
        p.words = averages.size();
        p.calibrated = p.words >= std::max<std::size_t>(options.min_words, 2);
        if (!p.words) continue;
        p.avg_sd = sample_sd(averages);
        if (!p.calibrated) continue;
        double avg = 0;
        switch (options.avg_estimator) {
        case AvgEstimator::mode:
            avg = *half_sample_mode(averages);
            break;
        case AvgEstimator::median:
            avg = median(averages);
            break;
        case AvgEstimator::mean:
            avg = mean(averages);
            break;
        }
        c.settings.points[i].avg = rounded(avg);
    }
    const StreamAnalysis second_pass = measure(c.settings);
    for (std::size_t i = 0; i < 4; ++i) {
        PointCalibration& p = c.points[i];
        std::vector<double> amps;
        for (const WordMeasure& m : second_pass.words)
            if (at_point(m, p.before)) amps.push_back(m.nod_amp);
        if (amps.empty()) continue;
        const auto [lo, hi] = std::minmax_element(amps.begin(), amps.end());
        p.amp_min_seen = *lo;
        p.amp_max_seen = *hi;
        p.amp_mean = mean(amps);
        p.amp_sd = sample_sd(amps);
        if (!p.calibrated) continue;
        double amp_min = 0, amp_max = 0;
        if (options.estimator == AmpEstimator::order) {
            const double stretch = (*hi - *lo) / static_cast<double>(amps.size() - 1);
            amp_min = *lo - stretch;
            amp_max = *hi + stretch;
        } else {
            amp_min = p.amp_mean - std::sqrt(3.0) * p.amp_sd;
            amp_max = p.amp_mean + std::sqrt(3.0) * p.amp_sd;
        }
        c.settings.points[i].amp_min = rounded(std::max(amp_min, 0.0));
        c.settings.points[i].amp_max = rounded(std::max(amp_max, 0.0));
        p.after = c.settings.points[i];
        check_range(p, track.source);
    }
    for (const PointCalibration& p : c.points)
        if (!p.calibrated)
            c.notes.push_back(
                {Severity::note,
                 {track.source, 0, 0},
                 fmt::format("(P,A) = ({},{}) keeps the base model's Amp range and Avg: {} PWs "
                             "measured, fewer than {} (--min-words)",
                             p.pleasure, p.arousal, p.words, options.min_words),
                 "",
                 1,
                 "point-kept"});
    c.analysis = measure(c.settings);
    for (const ExpressivityGroup& g : c.analysis.groups) {
        bool at = false;
        for (const ExpressivityPoint& p : base.points)
            at = at || (p.pleasure == g.pleasure && p.arousal == g.arousal);
        if (at) continue;
        c.unused_groups.push_back(g);
        c.notes.push_back({Severity::note,
                           {timing_name, 0, 0},
                           fmt::format("(P,A) = ({},{}) is no point of the model: its {} PWs are "
                                       "measured but calibrate no point",
                                       g.pleasure, g.arousal, g.count),
                           "",
                           1,
                           "pa-unused"});
    }
    return c;
}

std::string format_calibrated_model(const Calibration& c, std::string_view track_name) {
    const ModelSettings& s = c.settings;
    std::size_t measured = 0;
    for (const WordMeasure& m : c.analysis.words)
        measured += m.frames > 0 ? 1 : 0;
    std::string out;
    out +=
        fmt::format("# The head model fitted by `fapgen calibrate` to the track {}:\n", track_name);
    out += fmt::format("# {} of {} prosodic words measured at {} fps; at least {} PWs per point.\n",
                       measured, c.analysis.words.size(), c.fps, c.min_words);
    out += fmt::format("# Avg: {}.\n",
                       kAvgEstimators[static_cast<std::size_t>(c.avg_estimator)].description);
    out += fmt::format("# Amp range, of each PW's lowest position minus Avg: {}.\n",
                       kAmpEstimators[static_cast<std::size_t>(c.estimator)].description);
    out += "# (docs/calibrate.md)\n";
    out += "# fapgen synth --model FILE reads it; settings not here keep their defaults.\n\n";
    out += "[head]\n";
    out += fmt::format("gain_au_per_face_height = {} # the track's angles to face heights\n",
                       s.gain_au_per_face_height);
    for (const PointCalibration& p : c.points) {
        const ExpressivityPoint& e = s.points[p.index];
        out += fmt::format("\n[head.point{}]\n", p.index + 1);
        if (p.calibrated)
            out += fmt::format("# measured on {} PWs: Eq. 1 Amp {:.4f} to {:.4f}, mean {:.4f}, sd "
                               "{:.4f}; average position sd {:.4f}\n",
                               p.words, p.amp_min_seen, p.amp_max_seen, p.amp_mean, p.amp_sd,
                               p.avg_sd);
        else
            out += fmt::format("# kept from the base model: {} PWs measured, fewer than the "
                               "minimum of {}\n",
                               p.words, c.min_words);
        out += fmt::format("pleasure = {}\narousal = {}\namp_min = {}\namp_max = {}\navg = {}\n",
                           e.pleasure, e.arousal, e.amp_min, e.amp_max, e.avg);
    }
    return out;
}

} // namespace fapgen::synth
