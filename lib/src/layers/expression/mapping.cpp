// The expression layer's mapping from a PW's (P,A): low-level intensities by inverse-distance
// weighting between the settings' points, and FAP 2's expression by the nearest prototype.
#include "fapgen/synth/face_expression.hpp"
#include "fapgen/synth/model.hpp"

#include <algorithm>
#include <cmath>

namespace fapgen::synth {
namespace {

constexpr std::array<FacialExpressionInfo, kFacialExpressionCount> kExpressions{{
    {FacialExpression::neutral, "neutral"},
    {FacialExpression::joy, "joy"},
    {FacialExpression::sadness, "sadness"},
    {FacialExpression::anger, "anger"},
    {FacialExpression::fear, "fear"},
    {FacialExpression::disgust, "disgust"},
    {FacialExpression::surprise, "surprise"},
}};

} // namespace

std::span<const FacialExpressionInfo> facial_expression_table() {
    return kExpressions;
}

const FacialExpressionInfo& facial_expression_info(FacialExpression e) {
    return kExpressions[static_cast<std::size_t>(e)];
}

ExpressionIntensity expression_intensity_at(const ExpressionSettings& settings, double power,
                                            double pleasure, double arousal) {
    std::array<PaValues<3>, std::tuple_size_v<decltype(settings.points)>> points;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ExpressionPoint& p = settings.points[i];
        points[i] = {
            p.pleasure, p.arousal, {p.intensity.smile, p.intensity.eyes, p.intensity.brows}};
    }
    const auto v = interpolate_pa<3>(points, power, pleasure, arousal);
    return {v[0], v[1], v[2]};
}

ExpressionChoice expression_choice_at(const ExpressionSettings& settings, double pleasure,
                                      double arousal) {
    const double dp = pleasure - settings.neutral_pleasure;
    const double da = arousal - settings.neutral_arousal;
    const double distance = std::sqrt(dp * dp + da * da);
    if (!(distance > settings.neutral_radius)) return {};
    // The nearest prototype; ties to the lower expression number.
    std::size_t nearest = 0;
    double best = 0;
    for (std::size_t i = 0; i < settings.prototypes.size(); ++i) {
        const ExpressionPrototype& p = settings.prototypes[i];
        const double d2 = (pleasure - p.pleasure) * (pleasure - p.pleasure) +
                          (arousal - p.arousal) * (arousal - p.arousal);
        if (i == 0 || d2 < best) {
            nearest = i;
            best = d2;
        }
    }
    const double share = std::clamp((distance - settings.neutral_radius) /
                                        (settings.full_distance - settings.neutral_radius),
                                    0.0, 1.0);
    const int intensity = static_cast<int>(std::lround(63 * share));
    if (intensity == 0) return {};
    return {static_cast<FacialExpression>(nearest + 1), intensity};
}

} // namespace fapgen::synth
