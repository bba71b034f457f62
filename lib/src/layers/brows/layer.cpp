// The brow layer: quick rise-fall raises of both brows on FAPs 31-36 (docs/face.md, "Brows"),
// on a PW's first stressed syllable, or on the first syllable of a high-arousal PW: the rise
// begins before the syllable and peaks on a frame within it, and the raise grows with arousal.
#include "fapgen/synth/layer.hpp"

#include "fapgen/synth/head/head.hpp"
#include "settings/setting_rows.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fapgen::synth {
namespace brows {
namespace {

constexpr std::array<LayerMode, 2> kModes{{
    {"prosodic", "brow raises on stressed syllables and high-arousal PWs, larger with arousal"},
    {"none", "no brow movement (default)"},
}};

Ticks ms(double milliseconds) {
    return std::llround(milliseconds * static_cast<double>(kTicksPerMillisecond));
}

class BrowTrack final : public LayerTrack {
public:
    explicit BrowTrack(const LayerContext& context)
        : settings_(context.settings.brows), clock_(context.clock),
          uniform_(layer_seed(context.seed, "brows")), curve_(context.clock, {}),
          lead_(ms(settings_.lead_ms)), fall_(ms(settings_.fall_ms)) {
        for (int fap = 31; fap <= 36; ++fap)
            channels_.shared.set(static_cast<std::size_t>(fap));
    }

    const ChannelSet& channels() const override { return channels_; }

    void extend(const TimedWord& word, std::span<const Timed<Phone>>) override {
        const auto& syllables = word.word.syllables;
        auto stressed = std::find_if(syllables.begin(), syllables.end(),
                                     [](const Syllable& s) { return s.stressed; });
        if (stressed != syllables.end()) {
            if (uniform_.next() < settings_.stressed_probability)
                raise(word.syllables[static_cast<std::size_t>(stressed - syllables.begin())],
                      word.word.arousal);
        } else if (word.word.arousal >= settings_.aroused_arousal) {
            if (uniform_.next() < settings_.aroused_probability)
                raise(word.syllables.front(), word.word.arousal);
        }
        previous_end_ = word.syllables.back().end;
        started_ = true;
    }

    void finish(Ticks) override { finished_ = true; }

    std::int64_t ready_frames() const override {
        if (finished_) return kAllFrames;
        if (!started_) return 0;
        // A raise still to come starts at most lead_ before a syllable after the last PW.
        const Ticks bound = previous_end_ - lead_;
        return bound <= 0 ? 0 : clock_.first_at_or_after(bound);
    }

    void contribute(std::int64_t frame, FaceFrame& face) override {
        const double raise = curve_.at_frame(frame);
        const std::array<double, 3> shares{settings_.inner_share, settings_.middle_share,
                                           settings_.outer_share};
        for (int point = 0; point < 3; ++point) {
            face.add(31 + 2 * point, raise * shares[static_cast<std::size_t>(point)]);
            face.add(32 + 2 * point, raise * shares[static_cast<std::size_t>(point)]);
        }
    }

    void release(std::int64_t) override { curve_.drop_behind(); }

private:
    void raise(Interval syllable, double arousal) {
        auto [first, last] = clock_.frames_within(syllable);
        if (first > last) return; // no frame shows the syllable
        // The frame nearest the syllable's middle, and the peak knot on it (its time rounded up
        // to a tick, so that the frame is the one nearest the peak).
        const std::int64_t middle =
            (syllable.midpoint() * clock_.fps + kTicksPerSecond / 2) / kTicksPerSecond;
        const std::int64_t frame = std::clamp(middle, first, last);
        const Ticks peak = (frame * kTicksPerSecond + clock_.fps - 1) / clock_.fps;
        const Ticks onset = std::max<Ticks>(0, std::min(syllable.start - lead_, peak));
        // A raise starts a frame after the last one has fallen, so that they stay apart.
        if (onset < last_end_ + kTicksPerSecond / clock_.fps) return;
        const double amplitude =
            settings_.amplitude_low_arousal +
            (settings_.amplitude_high_arousal - settings_.amplitude_low_arousal) *
                std::clamp(arousal, 0.0, 1.0);
        curve_.push_back({onset, 0});
        curve_.push_back({peak, amplitude});
        curve_.push_back({peak + fall_, 0});
        last_end_ = peak + fall_;
    }

    const BrowSettings& settings_;
    FrameClock clock_;
    UniformSource uniform_;
    KnotCurve curve_;
    ChannelSet channels_;
    Ticks lead_, fall_;
    bool started_ = false, finished_ = false;
    Ticks previous_end_ = 0;
    Ticks last_end_ = -kTicksPerSecond;
};

std::unique_ptr<LayerTrack> build_brows(const LayerContext& context, std::string_view) {
    return std::make_unique<BrowTrack>(context);
}

} // namespace
} // namespace brows

extern const LayerInfo brows_layer{
    "brows",
    "brow raises on stressed syllables and high-arousal PWs, on FAPs 31-36 (docs/face.md)",
    brows::kModes,
    "none",
    40,
    brows::build_brows,
    settings::brows_layer_settings,
    "prosodic",
};

} // namespace fapgen::synth
