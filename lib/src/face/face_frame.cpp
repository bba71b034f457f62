// A frame of the composed face, and the knot curves layers sample.
#include "fapgen/synth/face.hpp"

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

void FaceFrame::clear() {
    for (std::size_t fap = active_._Find_first(); fap < active_.size();
         fap = active_._Find_next(fap))
        values_[fap] = 0;
    active_.reset();
    viseme_.reset();
    expression_.reset();
}

void FaceFrame::to_frame(std::int64_t index, fap::Frame& out) const {
    out = fap::Frame{};
    out.index = index;
    if (viseme_) {
        out.mask.set(fap::kVisemeFap);
        out.viseme = *viseme_;
    }
    if (expression_) {
        out.mask.set(fap::kExpressionFap);
        out.expression = *expression_;
    }
    for (std::size_t fap = active_._Find_first(); fap < active_.size();
         fap = active_._Find_next(fap))
        out.animate(static_cast<int>(fap), std::round(values_[fap]));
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

double half_cosine_arc(const Knot& a, const Knot& b, std::int64_t frame, std::int64_t fps) {
    if (b.time <= a.time) return b.value;
    const std::int64_t now = frame * kTicksPerSecond;
    double s =
        static_cast<double>(now - a.time * fps) / static_cast<double>((b.time - a.time) * fps);
    return a.value + (b.value - a.value) * (1 - std::cos(std::numbers::pi * s)) / 2;
}

} // namespace fapgen::synth
