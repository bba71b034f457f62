// The idle layer: slow head yaw (FAP 49) and roll (FAP 50), each a sum of a few sinusoids of
// seeded phases and periods, so that the head is never frozen between nods. Head pitch
// (FAP 48) stays the head layer's model alone (docs/face.md).
#include "fapgen/synth/layer.hpp"

#include "fapgen/synth/face_expression.hpp"
#include "fapgen/synth/head/head.hpp"
#include "settings/setting_rows.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace fapgen::synth {
namespace {

constexpr std::array<LayerMode, 2> kModes{{
    {"sway", "slow head yaw and roll of a degree or two (FAPs 49, 50; never 48)"},
    {"none", "no idle motion (default)"},
}};

constexpr int kHeadYawFap = 49;
constexpr int kHeadRollFap = 50;

class IdleTrack final : public LayerTrack {
public:
    explicit IdleTrack(const LayerContext& context)
        : fps_(context.clock.fps), fade_in_(context.settings.idle.fade_in / 1000.0) {
        const IdleSettings& s = context.settings.idle;
        // Drawn once, in a fixed order (yaw's components, then roll's): phase, then period.
        UniformSource uniform(layer_seed(context.seed, "idle"));
        auto draw = [&](const std::array<IdleComponent, 3>& from, std::array<Wave, 3>& to) {
            for (std::size_t i = 0; i < from.size(); ++i) {
                const double phase = 2 * std::numbers::pi * uniform.next();
                const double period =
                    from[i].period * (1 + s.period_jitter * (2 * uniform.next() - 1));
                to[i] = {from[i].amplitude * kAuPerDegree, 2 * std::numbers::pi / period, phase};
            }
        };
        draw(s.yaw, yaw_);
        draw(s.roll, roll_);
        channels_.shared.set(kHeadYawFap);
        channels_.shared.set(kHeadRollFap);
    }

    const ChannelSet& channels() const override { return channels_; }

    void contribute(std::int64_t frame, FaceFrame& face) override {
        const double t = static_cast<double>(frame) / fps_;
        const double fade =
            t < fade_in_ ? (1 - std::cos(std::numbers::pi * t / fade_in_)) / 2 : 1.0;
        face.add(kHeadYawFap, fade * sum(yaw_, t));
        face.add(kHeadRollFap, fade * sum(roll_, t));
    }

private:
    struct Wave {
        double amplitude = 0; // AU
        double omega = 0;     // rad/s
        double phase = 0;
    };
    static double sum(const std::array<Wave, 3>& waves, double t) {
        double v = 0;
        for (const Wave& w : waves)
            v += w.amplitude * std::sin(w.omega * t + w.phase);
        return v;
    }

    int fps_;
    double fade_in_; // seconds
    std::array<Wave, 3> yaw_{}, roll_{};
    ChannelSet channels_;
};

std::unique_ptr<LayerTrack> build_idle(const LayerContext& context, std::string_view) {
    return std::make_unique<IdleTrack>(context);
}

} // namespace

extern const LayerInfo idle_layer{
    "idle",
    "idle head motion: slow yaw and roll between the nods (docs/face.md)",
    kModes,
    "none",
    60,
    build_idle,
    settings::idle_layer_settings,
    "sway",
};

} // namespace fapgen::synth
