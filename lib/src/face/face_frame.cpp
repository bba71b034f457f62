// A frame of the composed face, and the knot curves layers sample.
#include "fapgen/synth/face.hpp"

#include <bit>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace fapgen::synth {

void FaceFrame::set_viseme(const fap::Viseme& v) {
    if (viseme_) throw std::logic_error("two layers write the viseme channel in one frame");
    viseme_ = v;
}

void FaceFrame::set_expression(const fap::Expression& e) {
    if (expression_) throw std::logic_error("two layers write the expression channel in one frame");
    expression_ = e;
}

namespace {

// Calls f(fap) for every FAP set in `bits` (an array of 64-bit words), in increasing order.
template <class Bits, class F>
void for_each_fap(const Bits& bits, F f) {
    for (std::size_t w = 0; w < bits.size(); ++w)
        for (std::uint64_t rest = bits[w]; rest != 0; rest &= rest - 1)
            f(static_cast<int>(w * 64 + static_cast<std::size_t>(std::countr_zero(rest))));
}

} // namespace

void FaceFrame::clear() {
    for_each_fap(active_, [&](int fap) { values_[static_cast<std::size_t>(fap)] = 0; });
    active_ = {};
    viseme_.reset();
    expression_.reset();
}

void FaceFrame::to_frame(std::int64_t index, fap::Frame& out) const {
    // The mask first, then only the values that change: a face animates the same FAPs in most
    // frames, so the frame before usually has exactly this mask.
    if (active_ != mask_of_) {
        mask_ = fap::Mask{};
        for_each_fap(active_, [&](int fap) { mask_.set(fap); });
        mask_of_ = active_;
    }
    fap::Mask mask = mask_;
    if (viseme_) mask.set(fap::kVisemeFap);
    if (expression_) mask.set(fap::kExpressionFap);
    if (!(mask == out.mask))
        for (int fap = 3; fap <= fap::kFapCount; ++fap)
            if (out.mask.test(fap) && !mask.test(fap)) out.set_value(fap, 0);
    out.index = index;
    out.mask = mask;
    out.viseme = viseme_ ? *viseme_ : fap::Viseme{};
    out.expression = expression_ ? *expression_ : fap::Expression{};
    for_each_fap(active_, [&](int fap) {
        out.set_value(fap, fap::round_value(values_[static_cast<std::size_t>(fap)]));
    });
}

KnotCurve::KnotCurve(FrameClock clock, std::vector<Knot> knots)
    : clock_(clock), knots_(std::move(knots)) {}

double KnotCurve::at_frame(std::int64_t frame) {
    if (knots_.empty()) return 0;
    const std::int64_t fps = clock_.fps;
    const std::int64_t now = frame * kTicksPerSecond; // the frame's time, scaled by fps
    // The last knot at or before the frame (knots at one time: the last of them).
    while (cursor_ + 1 < knots_.size() && knots_[cursor_ + 1].time * fps <= now)
        ++cursor_;
    const Knot& a = knots_[cursor_];
    if (now < a.time * fps || cursor_ + 1 == knots_.size()) return a.value;
    return half_cosine_arc(a, knots_[cursor_ + 1], frame, fps);
}

void KnotCurve::drop_behind() {
    // In blocks, so that dropping costs nothing per frame.
    if (cursor_ < 4096) return;
    knots_.erase(knots_.begin(), knots_.begin() + static_cast<std::ptrdiff_t>(cursor_));
    cursor_ = 0;
}

double half_cosine_arc(const Knot& a, const Knot& b, std::int64_t frame, std::int64_t fps) {
    if (b.time <= a.time) return b.value;
    const std::int64_t now = frame * kTicksPerSecond;
    double s =
        static_cast<double>(now - a.time * fps) / static_cast<double>((b.time - a.time) * fps);
    return a.value + (b.value - a.value) * (1 - std::cos(std::numbers::pi * s)) / 2;
}

} // namespace fapgen::synth
