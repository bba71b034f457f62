// The gaze layer: at some PW starts both eyes make a saccade away from the listener, hold
// there, and come back before the PW ends (FAPs 23-26; docs/face.md).
#include "fapgen/synth/layer.hpp"

#include "fapgen/synth/face_expression.hpp"
#include "fapgen/synth/head/head.hpp"
#include "settings/setting_rows.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fapgen::synth {
namespace {

constexpr std::array<LayerMode, 2> kModes{{
    {"saccades", "saccades of both eyes away from the listener at some PW starts, and back "
                 "(FAPs 23-26)"},
    {"none", "eyes fixed on the listener (default)"},
}};

class GazeTrack final : public LayerTrack {
public:
    explicit GazeTrack(const LayerContext& context)
        : settings_(context.settings.gaze), clock_(context.clock),
          uniform_(layer_seed(context.seed, "gaze")), yaw_(clock_, {}), pitch_(clock_, {}) {
        for (int fap : {23, 24, 25, 26})
            channels_.shared.set(static_cast<std::size_t>(fap));
    }

    const ChannelSet& channels() const override { return channels_; }

    void extend(const TimedWord& word, std::span<const Timed<Phone>>) override {
        const Interval span = word.span();
        // Five draws per PW, in PW order, whether or not it looks away: a PW's saccade does
        // not depend on the ones before it.
        const bool away = uniform_.next() < settings_.probability;
        const double size = settings_.amplitude_min +
                            uniform_.next() * (settings_.amplitude_max - settings_.amplitude_min);
        const double side = uniform_.next() < 0.5 ? 1.0 : -1.0;
        const double pitch = (2 * uniform_.next() - 1) * settings_.pitch_max;
        const double hold_ms =
            settings_.hold_min + uniform_.next() * (settings_.hold_max - settings_.hold_min);
        // The saccade's duration by its amplitude (the main sequence).
        const double amplitude = std::hypot(size, pitch);
        const Ticks duration =
            std::llround((settings_.duration_base + settings_.duration_per_degree * amplitude) *
                         kTicksPerMillisecond);
        const Ticks out_end = span.start + duration;
        const Ticks back =
            std::min(out_end + static_cast<Ticks>(std::llround(hold_ms * kTicksPerMillisecond)),
                     span.end - duration);
        if (away && back > out_end) {
            const double yaw_au = side * size * kAuPerDegree;
            const double pitch_au = pitch * kAuPerDegree;
            push(span.start, 0, 0);
            push(out_end, yaw_au, pitch_au);
            push(back, yaw_au, pitch_au);
            push(back + duration, 0, 0);
        }
        if (last_time_ < span.end || !started_) push(span.end, 0, 0);
    }

    void finish(Ticks) override { finished_ = true; }

    std::int64_t ready_frames() const override {
        if (finished_) return kAllFrames;
        if (!started_) return 0;
        return clock_.first_at_or_after(last_time_);
    }

    void contribute(std::int64_t frame, FaceFrame& face) override {
        // Both eyes together: one value for 23 and 24, one for 25 and 26.
        const double yaw = yaw_.at_frame(frame);
        const double pitch = pitch_.at_frame(frame);
        face.add(23, yaw);
        face.add(24, yaw);
        face.add(25, pitch);
        face.add(26, pitch);
    }

    void release(std::int64_t) override {
        yaw_.drop_behind();
        pitch_.drop_behind();
    }

private:
    void push(Ticks time, double yaw, double pitch) {
        yaw_.push_back({time, yaw});
        pitch_.push_back({time, pitch});
        last_time_ = time;
        started_ = true;
    }

    const GazeSettings& settings_;
    FrameClock clock_;
    UniformSource uniform_;
    KnotCurve yaw_, pitch_;
    ChannelSet channels_;
    Ticks last_time_ = 0;
    bool started_ = false;
    bool finished_ = false;
};

std::unique_ptr<LayerTrack> build_gaze(const LayerContext& context, std::string_view) {
    return std::make_unique<GazeTrack>(context);
}

} // namespace

extern const LayerInfo gaze_layer{
    "gaze",
    "eye movements: saccades away from the listener and back (docs/face.md)",
    kModes,
    "none",
    50,
    build_gaze,
    settings::gaze_layer_settings,
    "saccades",
};

} // namespace fapgen::synth
