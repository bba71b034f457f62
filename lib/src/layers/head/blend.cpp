// The head layer, stage 2: the nods joined into one track of half-cosine arcs.
#include "fapgen/synth/head/head.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

namespace fapgen::synth {
namespace {

double seconds(Ticks t) {
    return static_cast<double>(t) / kTicksPerSecond;
}
Ticks ticks(double s) {
    return static_cast<Ticks>(std::llround(s * kTicksPerSecond));
}

// A half-cosine arc that changes by `drop` over `duration` seconds is steepest at its middle,
// at π·drop/(2·duration). So a slope bound S allows drop <= (2/π)·S·duration.
double drop_per_second(double slope) {
    return 2 / std::numbers::pi * slope;
}

} // namespace

TrackBlender::TrackBlender(const ModelSettings& settings, FrameClock clock, KnotSink sink,
                           DiagnosticSink warnings)
    : settings_(settings), clock_(clock), sink_(std::move(sink)), warnings_(std::move(warnings)) {}

TrackBlender::Shape TrackBlender::shape_of(const Nod& nod) const {
    Shape shape{nod, {}};
    const Ticks p = std::clamp(clock_.time_of(nod.peak_frame), nod.span.start, nod.span.end);
    const Ticks half = nod.span.duration() / 2;
    const Extreme peak{p, nod.peak_value(), true};
    // One period per PW: the trough is half a period from the peak, on whichever side stays
    // inside the PW.
    if (p + half <= nod.span.end)
        shape.extremes = {peak, Extreme{p + half, nod.trough_value(), false}};
    else
        shape.extremes = {Extreme{p - half, nod.trough_value(), false}, peak};
    return shape;
}

namespace {

// Eq. 1 of a PW at time t: Avg + Amp·cos(2π(t - peak)/D), its maximum at the peak.
double sine_at(const TrackBlender::Shape& s, Ticks t) {
    const Ticks peak = s.extremes[0].peak ? s.extremes[0].time : s.extremes[1].time;
    const double phase = static_cast<double>(t - peak) / static_cast<double>(s.nod.span.duration());
    return s.nod.avg + s.nod.amp * std::cos(2 * std::numbers::pi * phase);
}

constexpr double kUnbounded = std::numeric_limits<double>::infinity();
// A PW whose mean is this close to its Avg (face heights; 5 AU) needs no peak moved.
constexpr double kCloseEnough = 1e-4;

// The mean of the track over a PW's frames (those in [start, end), as `fapgen analyze`
// measures a PW's average position) is linear in its four knot values: the entry junction, the
// two extremes and the exit junction. These are its weights, from the frames as KnotCurve
// samples them; none when no frame falls inside the PW.
using Weights = std::array<double, 4>;
std::optional<Weights> frame_weights(const TrackBlender::Shape& s, FrameClock clock) {
    const std::array<Ticks, 4> times{s.nod.span.start, s.extremes[0].time, s.extremes[1].time,
                                     s.nod.span.end};
    const std::int64_t fps = clock.fps;
    auto [first, last] = clock.frames_within(s.nod.span);
    if (last < first) return std::nullopt;
    Weights w{};
    std::size_t i = 0; // the last knot at or before the frame
    for (std::int64_t k = first; k <= last; ++k) {
        while (i + 1 < times.size() && times[i + 1] * fps <= k * kTicksPerSecond)
            ++i;
        // Frames lie before the exit knot, so knot i + 1 exists and is strictly later.
        const double c = half_cosine_arc(Knot{times[i], 0}, Knot{times[i + 1], 1}, k, fps);
        w[i] += 1 - c; // c is the share of the later knot
        w[i + 1] += c;
    }
    for (double& x : w)
        x /= static_cast<double>(last - first + 1);
    return w;
}

} // namespace

void TrackBlender::warn(const Nod& at, std::string message) const {
    if (!warnings_) return;
    Diagnostic d;
    d.severity = Severity::warning;
    d.where = at.where;
    d.source_line = at.source_line;
    d.span = std::max<std::size_t>(1, at.source_line.find_first_of(" \t"));
    d.code = "slope-bound";
    d.message = std::move(message);
    warnings_(d);
}

// The junction value at a boundary, from a's last extreme X to b's first extreme Y. Each arc
// to or from it must change by at most k·duration (k = (2/π)·slope bound). A peak is fixed,
// so it bounds the junction on both sides; a trough can be lifted, so it bounds it only from
// below. The junction stays peak_margin below both peaks.
double TrackBlender::junction(Shape* a, Shape* b) {
    double ceiling = kUnbounded, target = 0;
    if (a) ceiling = std::min(ceiling, a->nod.peak_value() - settings_.blend_peak_margin);
    if (b) ceiling = std::min(ceiling, b->nod.peak_value() - settings_.blend_peak_margin);
    if (a && b)
        target = (sine_at(*a, a->nod.span.end) + sine_at(*b, b->nod.span.start)) / 2;
    else
        target = a ? sine_at(*a, a->nod.span.end) : sine_at(*b, b->nod.span.start);

    struct Bounds {
        double lo = -kUnbounded, hi = kUnbounded;
    };
    auto reach = [](double k, const Extreme& e, Ticks boundary) {
        return k * seconds(e.time > boundary ? e.time - boundary : boundary - e.time);
    };
    auto bounds_of = [&](double k, const Extreme& e, Ticks boundary) {
        double r = reach(k, e, boundary);
        return Bounds{e.value - r, e.peak ? e.value + r : kUnbounded};
    };
    // The junction's admissible range for a drop rate k; moves b's peak later when that is
    // what makes the range non-empty.
    auto solve = [&](double k) {
        Bounds from_a = a ? bounds_of(k, a->extremes[1], a->nod.span.end) : Bounds{};
        Bounds from_b = b ? bounds_of(k, b->extremes[0], b->nod.span.start) : Bounds{};
        Bounds range{std::max(from_a.lo, from_b.lo), std::min({from_a.hi, from_b.hi, ceiling})};
        if (range.lo > range.hi && b && b->extremes[0].peak && k > 0) {
            // b's peak is too near its start: move it (and its trough after it) later within
            // its syllable, just far enough.
            Nod& n = b->nod;
            double needed = (n.peak_value() - std::min(from_a.hi, ceiling)) / k;
            std::int64_t frame = clock_.first_at_or_after(n.span.start + ticks(needed));
            if (frame > n.peak_frame && frame <= n.peak_frame_max &&
                clock_.time_of(frame) + n.span.duration() / 2 <= n.span.end) {
                n.peak_frame = frame;
                *b = shape_of(n);
                from_b = bounds_of(k, b->extremes[0], n.span.start);
                range = {std::max(from_a.lo, from_b.lo), std::min({from_a.hi, from_b.hi, ceiling})};
            }
        }
        return range;
    };

    // First the steeper slope of the two PWs; where their extremes are too close to the
    // boundary for it, the steepest slope of any PW so far (still within the stream's bound).
    double slope = std::max(a ? a->nod.max_slope : 0.0, b ? b->nod.max_slope : 0.0);
    double k = drop_per_second(slope * settings_.blend_slope_limit);
    Bounds range = solve(k);
    if (range.lo > range.hi && steepest_so_far_ > slope) {
        k = drop_per_second(steepest_so_far_ * settings_.blend_slope_limit);
        range = solve(k);
    }
    double value;
    if (range.lo <= range.hi) {
        Choice best = unbiased_junction(a, b, range.lo, range.hi, k, target);
        // Where the two cannot both reach their Avg (most often b's peak near b's start
        // holds the junction up and so lifts a's trough), b's peak may move.
        if (a && b && best.cost > kCloseEnough * kCloseEnough) {
            const Bounds from_a = bounds_of(k, a->extremes[1], a->nod.span.end);
            move_peak(*b, k, best, [&](const Shape& candidate) -> std::optional<Choice> {
                const Bounds from_b = bounds_of(k, candidate.extremes[0], b->nod.span.start);
                const double lo = std::max(from_a.lo, from_b.lo);
                const double hi = std::min({from_a.hi, from_b.hi, ceiling});
                if (lo > hi) return std::nullopt;
                return unbiased_junction(a, &candidate, lo, hi, k, target);
            });
        }
        value = best.value;
    } else {
        value = std::min(range.lo, ceiling);
        // At the later PW's line; PWs are numbered from 1. The first PW has no PW before it,
        // the last none after it: the stream's rest position is the other side.
        const Nod& later = b ? b->nod : a->nod;
        if (a && b)
            warn(later,
                 fmt::format("expected the nods of PWs {} and {} to join within the slope bound, "
                             "found their peaks too close to the boundary: a step exceeds it "
                             "there",
                             a->nod.word_index + 1, b->nod.word_index + 1));
        else
            warn(later,
                 fmt::format("expected the nod of PW {} to {} the rest position within "
                             "the slope bound, found its peak too close to the {} of the "
                             "speech: a step exceeds it there",
                             later.word_index + 1, b ? "leave" : "return to", b ? "start" : "end"));
    }
    // Lift a trough next to the junction as far as its arc needs.
    auto lift = [&](Extreme& e, Ticks boundary) {
        if (!e.peak) e.value = std::max(e.value, value - reach(k, e, boundary));
    };
    if (a) lift(a->extremes[1], a->nod.span.end);
    if (b) lift(b->extremes[0], b->nod.span.start);
    return value;
}

// Tries b's peak on other frames of its syllable (its trough moves with it) and keeps the one
// whose junction costs least, if any costs less than `best`. At most about eight candidates, so
// that high frame rates cost no more; none in the eighths of the syllable at its ends, and its
// first and last frames only where the frames next to the peak round lower (else the lowest
// position could show on a run of frames reaching past the syllable).
void TrackBlender::move_peak(
    Shape& b, double k, Choice& best,
    const std::function<std::optional<Choice>(const Shape&)>& evaluate) const {
    const Nod n = b.nod;
    const std::int64_t width = n.peak_frame_max - n.peak_frame_min;
    const std::int64_t stride = std::max<std::int64_t>(1, width / 8);
    for (std::int64_t frame = n.peak_frame_min + width / 8; frame <= n.peak_frame_max - width / 8;
         frame += stride) {
        if (frame == n.peak_frame) continue;
        Nod moved = n;
        moved.peak_frame = frame;
        Shape candidate = shape_of(moved);
        // A peak that ends b may not come nearer b's end, or the next junction might find no
        // value within the slope bound.
        if (candidate.extremes[1].peak && frame > n.peak_frame) continue;
        std::optional<Choice> c = evaluate(candidate);
        if (!c) continue;
        if ((frame == n.peak_frame_min || frame == n.peak_frame_max) &&
            !stands_out(candidate, c->value, k))
            continue;
        if (c->cost < best.cost) {
            best = *c;
            b = candidate;
        }
    }
}

// Whether the frames next to s's peak, where they are s's frames, round to fewer AU than the
// peak with `entry` as s's entry junction, so that the peak's frame alone shows the lowest
// position. The frame before lies on the arc into the peak, which is known; the one after, on
// the arc from the peak to its trough (peak first; a peak that ends s is never moved later),
// is taken with the trough lifted as far as s's exit could ever lift it.
bool TrackBlender::stands_out(const Shape& s, double entry, double k) const {
    const bool first = s.extremes[0].peak;
    const Extreme& peak = first ? s.extremes[0] : s.extremes[1];
    const std::int64_t at = clock_.nearest(peak.time), fps = clock_.fps;
    const auto [lo, hi] = clock_.frames_within(s.nod.span);
    const double gain = settings_.gain_au_per_face_height;
    const double top = std::round(peak.value * gain);
    if (at - 1 >= lo) {
        Knot from{s.nod.span.start, entry};
        if (!first) {
            const Extreme& t = s.extremes[0];
            from = {t.time, std::max(t.value, entry - k * seconds(t.time - s.nod.span.start))};
        }
        if ((at - 1) * kTicksPerSecond >= from.time * fps &&
            std::round(half_cosine_arc(from, Knot{peak.time, peak.value}, at - 1, fps) * gain) >=
                top)
            return false;
    }
    if (at + 1 <= hi && first) {
        const Extreme& t = s.extremes[1];
        const double k_own = drop_per_second(s.nod.max_slope * settings_.blend_slope_limit);
        const double lifted = std::max(t.value, peak.value - settings_.blend_peak_margin -
                                                    k_own * seconds(s.nod.span.end - t.time));
        if ((at + 1) * kTicksPerSecond < t.time * fps &&
            std::round(
                half_cosine_arc(Knot{peak.time, peak.value}, Knot{t.time, lifted}, at + 1, fps) *
                gain) >= top)
            return false;
    }
    return true;
}

// A PW's frames run from its entry junction through its extremes to its exit junction along
// half-cosine arcs, so their mean is piecewise linear in each junction value: linear while the
// extreme next to the junction keeps its value, steeper once that extreme is a trough the
// junction lifts. The junction between a and b is the value in [lo, hi] that brings a's mean
// to its Avg, as long as b can still reach its own Avg through its exit junction (within b's
// own slope, whatever the PW after it); where the two conflict, the value that minimises the
// sum of both squared offsets.
TrackBlender::Choice TrackBlender::unbiased_junction(const Shape* a, const Shape* b, double lo,
                                                     double hi, double k, double target) const {
    // Never below the troughs of the PWs it joins, as no value of their sines is.
    double floor = -kUnbounded;
    if (a) floor = std::max(floor, a->nod.trough_value());
    if (b) floor = std::max(floor, b->nod.trough_value());
    lo = std::min(std::max(lo, floor), hi);
    // The mean of a PW's frames (weights w) with the given entry and exit, each lifting the
    // trough next to it as its arc needs (k_in, k_out: the drop rates of the two junctions).
    auto mean_of = [&](const Shape& s, const Weights& w, double entry, double k_in, double exit,
                       double k_out) {
        const Extreme& first = s.extremes[0];
        const Extreme& last = s.extremes[1];
        double v1 = first.value, v2 = last.value;
        if (!first.peak) v1 = std::max(v1, entry - k_in * seconds(first.time - s.nod.span.start));
        if (!last.peak) v2 = std::max(v2, exit - k_out * seconds(s.nod.span.end - last.time));
        return w[0] * entry + w[1] * v1 + w[2] * v2 + w[3] * exit;
    };
    const std::optional<Weights> w_a = a ? frame_weights(*a, clock_) : std::nullopt;
    const std::optional<Weights> w_b = b ? frame_weights(*b, clock_) : std::nullopt;
    // a's offset from Avg with junction j; 0 when a has no frames.
    auto offset_a = [&](double j) {
        return w_a ? mean_of(*a, *w_a, a->entry, 0, j, k) - a->nod.avg : 0;
    };
    // How far b stays from its Avg with entry j, at best, over the exits its own slope allows.
    double k_b = 0, exit_lo = 0, exit_hi = 0;
    if (b) {
        k_b = drop_per_second(b->nod.max_slope * settings_.blend_slope_limit);
        const Extreme& last = b->extremes[1];
        const double r = k_b * seconds(b->nod.span.end - last.time);
        exit_hi = b->nod.peak_value() - settings_.blend_peak_margin;
        exit_lo = std::min(std::max(last.value - r, b->nod.trough_value()), exit_hi);
        if (last.peak) exit_hi = std::max(exit_lo, std::min(exit_hi, last.value + r));
    }
    auto residual_b = [&](double j) {
        if (!w_b) return 0.0;
        double low = mean_of(*b, *w_b, j, k, exit_lo, k_b);
        if (low > b->nod.avg) return low - b->nod.avg;
        double high = mean_of(*b, *w_b, j, k, exit_hi, k_b);
        return high < b->nod.avg ? high - b->nod.avg : 0.0;
    };

    double start = std::clamp(target, lo, hi);
    if (a) {
        // a's offset is nondecreasing in j and piecewise linear with at most one break.
        const Extreme& last = a->extremes[1];
        const double lift_from = last.value + k * seconds(a->nod.span.end - last.time);
        std::array<double, 3> x{lo, hi, hi};
        std::size_t n = 2;
        if (!last.peak && lo < lift_from && lift_from < hi) {
            x = {lo, lift_from, hi};
            n = 3;
        }
        std::array<double, 3> f{};
        for (std::size_t i = 0; i < n; ++i)
            f[i] = offset_a(x[i]);
        start = x[n - 1];
        if (f[0] >= 0) {
            start = x[0];
        } else {
            for (std::size_t i = 0; i + 1 < n; ++i)
                if (f[i + 1] >= 0) {
                    start = f[i + 1] > f[i] ? x[i] - f[i] * (x[i + 1] - x[i]) / (f[i + 1] - f[i])
                                            : x[i];
                    break;
                }
        }
    }
    auto cost = [&](double j) {
        double e = a ? offset_a(j) : 0, f = b ? residual_b(j) : 0;
        return e * e + f * f;
    };
    if (!b) return {start, cost(start)};
    const double r = residual_b(start);
    if (r == 0) return {start, cost(start)};
    // Towards the values that let b reach its Avg, as far as the sum of squares falls (it is
    // unimodal there: a's offset grows, b's shrinks).
    double x0 = start, x1 = r > 0 ? lo : hi;
    for (int i = 0; i < 40; ++i) {
        double m1 = x0 + (x1 - x0) / 3, m2 = x1 - (x1 - x0) / 3;
        if (cost(m1) <= cost(m2))
            x1 = m2;
        else
            x0 = m1;
    }
    const double value = (x0 + x1) / 2;
    return {value, cost(value)};
}

// Across a pause the track need not hold one value: a's exit and b's entry are chosen each
// for its own PW (a's mean at its Avg; b's entry where b can still reach its Avg, as near a's
// exit as that allows), joined by a half-cosine arc through the pause that changes by at most
// k·pause. None when the two ranges cannot be joined that way (the held junction decides).
std::optional<std::pair<double, double>> TrackBlender::across_pause(Shape& a, Shape& b) {
    const double k =
        drop_per_second(std::max(a.nod.max_slope, b.nod.max_slope) * settings_.blend_slope_limit);
    const double hold = k * seconds(b.nod.span.start - a.nod.span.end);
    auto range_of = [&](const Extreme& e, Ticks boundary, const Nod& n) {
        const double r = k * seconds(e.time > boundary ? e.time - boundary : boundary - e.time);
        return std::pair{e.value - r, std::min(e.peak ? e.value + r : kUnbounded,
                                               n.peak_value() - settings_.blend_peak_margin)};
    };
    auto [a_lo, a_hi] = range_of(a.extremes[1], a.nod.span.end, a.nod);
    const auto [b_lo, b_hi] = range_of(b.extremes[0], b.nod.span.start, b.nod);
    a_lo = std::max(a_lo, b_lo - hold);
    a_hi = std::min(a_hi, b_hi + hold);
    if (a_lo > a_hi || b_lo > b_hi) return std::nullopt;
    const double exit =
        unbiased_junction(&a, nullptr, a_lo, a_hi, k, sine_at(a, a.nod.span.end)).value;
    auto entry_for = [&](const Shape& s) -> std::optional<Choice> {
        const auto [lo, hi] = range_of(s.extremes[0], s.nod.span.start, s.nod);
        if (std::max(lo, exit - hold) > std::min(hi, exit + hold)) return std::nullopt;
        return unbiased_junction(nullptr, &s, std::max(lo, exit - hold), std::min(hi, exit + hold),
                                 k, exit);
    };
    const std::optional<Choice> held = entry_for(b);
    if (!held) return std::nullopt; // only by rounding at the ends of the ranges
    Choice best = *held;
    if (best.cost > kCloseEnough * kCloseEnough) move_peak(b, k, best, entry_for);
    const double entry = best.value;
    // Lift a trough next to either value as far as its arc needs.
    auto lift = [&](Extreme& e, double value, Ticks boundary) {
        const double r = k * seconds(e.time > boundary ? e.time - boundary : boundary - e.time);
        if (!e.peak) e.value = std::max(e.value, value - r);
    };
    lift(a.extremes[1], exit, a.nod.span.end);
    lift(b.extremes[0], entry, b.nod.span.start);
    return std::pair{exit, entry};
}

void TrackBlender::push(const Nod& nod) {
    steepest_so_far_ = std::max(steepest_so_far_, nod.max_slope);
    Shape next = shape_of(nod);
    if (!pending_) {
        // Before the first PW the head holds the value its sine starts from, or the nearest
        // from which the PW can still reach its Avg.
        double value = junction(nullptr, &next);
        next.entry = value;
        sink_({next.nod.span.start, value});
    } else {
        Shape& last = *pending_;
        std::optional<std::pair<double, double>> across;
        if (next.nod.span.start > last.nod.span.end) across = across_pause(last, next);
        if (!across) {
            double value = junction(&last, &next);
            across = {value, value};
        }
        next.entry = across->second;
        sink_({last.extremes[1].time, last.extremes[1].value});
        sink_({last.nod.span.end, across->first});
        if (next.nod.span.start > last.nod.span.end) sink_({next.nod.span.start, next.entry});
        placed_.push_back(last.nod);
    }
    sink_({next.extremes[0].time, next.extremes[0].value});
    pending_ = next;
}

void TrackBlender::finish() {
    if (!pending_) return;
    Shape& last = *pending_;
    double value = junction(&last, nullptr);
    sink_({last.extremes[1].time, last.extremes[1].value});
    sink_({last.nod.span.end, value});
    placed_.push_back(last.nod);
    pending_.reset();
}

std::vector<Nod> TrackBlender::take_placed() {
    return std::exchange(placed_, {});
}

} // namespace fapgen::synth
