// The living face's gaze, idle head motion and expression (docs/face.md): the
// settings of the layers `gaze` (FAPs 23-26), `idle` (FAPs 49, 50) and `expression` (smile,
// eye widening and brow lift from a PW's (P,A), or FAP 2), and the mapping from (P,A) that
// the expression layer writes and `fapgen analyze` reads back.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace fapgen::synth {

// AU (1e-5 rad) per degree.
inline constexpr double kAuPerDegree = 1e5 * 3.14159265358979323846 / 180.0;

// --gaze: saccades of both eyes away from the listener at some PW starts, and back.
struct GazeSettings {
    double probability = 0.5;  // of a saccade away at a PW's start
    double amplitude_min = 2;  // degrees of yaw, drawn uniformly in [min, max]
    double amplitude_max = 10; //   (to the left or the right, evenly)
    double pitch_max = 3;      // degrees of pitch, drawn uniformly in [-max, max]
    double duration_base = 21; // ms: a saccade lasts base + per_degree x amplitude
    double duration_per_degree = 2.2;
    double hold_min = 400; // ms away, drawn uniformly in [min, max]; back before the PW ends
    double hold_max = 1500;
    bool operator==(const GazeSettings&) const = default;
};

// One slow sinusoid of the idle head motion.
struct IdleComponent {
    double amplitude = 0; // degrees
    double period = 1;    // seconds
    bool operator==(const IdleComponent&) const = default;
};

// --idle: head yaw (FAP 49) and roll (FAP 50) as sums of slow sinusoids of seeded phases.
struct IdleSettings {
    std::array<IdleComponent, 3> yaw{{{1.0, 9.1}, {0.5, 4.3}, {0.25, 2.1}}};
    std::array<IdleComponent, 3> roll{{{0.6, 7.7}, {0.3, 3.7}, {0.15, 1.9}}};
    double period_jitter = 0.15; // each period is drawn in period x [1 - jitter, 1 + jitter]
    double fade_in = 1000;       // ms from the still head at the first frame to full motion
    bool operator==(const IdleSettings&) const = default;
};

// What one PW's (P,A) asks of the low-level face, each in [0, 1] of its full size.
struct ExpressionIntensity {
    double smile = 0; // lip corners raised and stretched, cheeks lifted
    double eyes = 0;  // upper lids raised (eyes widened)
    double brows = 0; // brows lifted
    bool operator==(const ExpressionIntensity&) const = default;
};

// An intensity given at a (P,A); the expression interpolates between its points as the head
// interpolates Amp and Avg (inverse-distance weighting, head.interpolation_power).
struct ExpressionPoint {
    double pleasure = 0;
    double arousal = 0;
    ExpressionIntensity intensity;
    bool operator==(const ExpressionPoint&) const = default;
};

// FAP 2's expressions (MPEG-4 numbering), select 0 being neutral.
enum class FacialExpression : std::uint8_t {
    neutral,
    joy,
    sadness,
    anger,
    fear,
    disgust,
    surprise
};
inline constexpr std::size_t kFacialExpressionCount = 7;

struct FacialExpressionInfo {
    FacialExpression expression;
    std::string_view key; // "joy", as in the settings' tables and analyze's report
};
std::span<const FacialExpressionInfo> facial_expression_table();
const FacialExpressionInfo& facial_expression_info(FacialExpression e);

// A point of the (P,A) plane where an expression of FAP 2 is at its most typical.
struct ExpressionPrototype {
    double pleasure = 0;
    double arousal = 0;
    bool operator==(const ExpressionPrototype&) const = default;
};

struct ExpressionSettings {
    std::array<ExpressionPoint, 4> points{{
        {0, 0, {0, 0, 0}},
        {1, 0, {1, 0, 0}},
        {0, 1, {0, 1, 1}},
        {1, 1, {1, 1, 1}},
    }};
    // Sizes at intensity 1, each in its FAP's unit.
    double corner_lift = 150;    // MNS, FAPs 12, 13, 59, 60 (up)
    double corner_stretch = 110; // MW, FAPs 6, 7, 53, 54 (outward)
    double cheek_lift = 150;     // ENS, FAPs 41, 42
    double cheek_puff = 0;       // ES, FAPs 39, 40
    double lid_raise = 100;      // IRISD, FAPs 19, 20 (written negative: opening)
    double brow_inner = 120;     // ENS, FAPs 31, 32
    double brow_middle = 150;    // ENS, FAPs 33, 34
    double brow_outer = 120;     // ENS, FAPs 35, 36
    double ramp = 300;           // ms of easing at each PW boundary
    // FAP 2 (--expression select): the nearest prototype names the expression; the intensity
    // grows from 0 at neutral_radius from the neutral point to 63 at full_distance.
    double neutral_pleasure = 0.5;
    double neutral_arousal = 0.5;
    double neutral_radius = 0.15;
    double full_distance = 0.5;
    // Indexed by FacialExpression - 1 (joy ... surprise).
    std::array<ExpressionPrototype, 6> prototypes{{
        {1.0, 0.75}, // joy: P high
        {0.0, 0.0},  // sadness: P low, A low
        {0.0, 0.9},  // anger: P low, A high
        {0.25, 1.0}, // fear: P low, A high
        {0.0, 0.5},  // disgust: P low, A middle
        {0.5, 1.0},  // surprise: A high
    }};
    bool operator==(const ExpressionSettings&) const = default;
};

// The low-level intensities for a (P,A): exact at the points, inverse-distance weighted
// between them with `power` (head.interpolation_power).
ExpressionIntensity expression_intensity_at(const ExpressionSettings& settings, double power,
                                            double pleasure, double arousal);

// FAP 2's expression and intensity (0-63) for a (P,A).
struct ExpressionChoice {
    FacialExpression expression = FacialExpression::neutral;
    int intensity = 0;
    bool operator==(const ExpressionChoice&) const = default;
};
ExpressionChoice expression_choice_at(const ExpressionSettings& settings, double pleasure,
                                      double arousal);

} // namespace fapgen::synth
