// The head layer, stage 2: the nods joined into one track of half-cosine arcs.
#include "fapgen/synth/head/head.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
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

} // namespace

void TrackBlender::warn(std::string message) const {
    if (!warnings_) return;
    Diagnostic d;
    d.severity = Severity::warning;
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
        value = std::clamp(target, range.lo, range.hi);
    } else {
        value = std::min(range.lo, ceiling);
        warn(fmt::format("expected the nods of PWs {} and {} to join within the slope bound, "
                         "found their peaks too close to the boundary: a step exceeds it there",
                         a ? a->nod.word_index + 1 : 0, b ? b->nod.word_index + 1 : 0));
    }
    // Lift a trough next to the junction as far as its arc needs.
    auto lift = [&](Extreme& e, Ticks boundary) {
        if (!e.peak) e.value = std::max(e.value, value - reach(k, e, boundary));
    };
    if (a) lift(a->extremes[1], a->nod.span.end);
    if (b) lift(b->extremes[0], b->nod.span.start);
    return value;
}

void TrackBlender::push(const Nod& nod) {
    steepest_so_far_ = std::max(steepest_so_far_, nod.max_slope);
    Shape next = shape_of(nod);
    if (!pending_) {
        // Before the first PW the head holds the value its sine starts from.
        double value = junction(nullptr, &next);
        sink_({next.nod.span.start, value});
    } else {
        Shape& last = *pending_;
        double value = junction(&last, &next);
        sink_({last.extremes[1].time, last.extremes[1].value});
        sink_({last.nod.span.end, value});
        if (next.nod.span.start > last.nod.span.end) sink_({next.nod.span.start, value});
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
