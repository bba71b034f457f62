// The blink layer: both eyes blink as speakers' do in conversation, on FAPs 19-22 (docs/face.md,
// "Blinks"). A blink falls due after an interval drawn from the rate of the PW's arousal, then
// waits for a PW boundary, a pause or (sometimes) a stressed syllable, and none comes closer to
// the one before than the minimum gap. Its lids close fast, stay closed at least a frame and
// open slower.
#include "fapgen/synth/layer.hpp"

#include "fapgen/synth/head/head.hpp"
#include "settings/setting_rows.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

namespace fapgen::synth {
namespace blink {
namespace {

constexpr std::array<LayerMode, 2> kModes{{
    {"conversation", "blinks at the rate of conversation, rising with arousal, at PW "
                     "boundaries, pauses and stressed syllables"},
    {"none", "no blinks (default)"},
}};

constexpr std::array<int, 2> kTopLids{19, 20};
constexpr std::array<int, 2> kBottomLids{21, 22};

Ticks ms(double milliseconds) {
    return std::llround(milliseconds * static_cast<double>(kTicksPerMillisecond));
}

class BlinkTrack final : public LayerTrack {
public:
    explicit BlinkTrack(const LayerContext& context)
        : settings_(context.settings.blink), clock_(context.clock),
          uniform_(layer_seed(context.seed, "blink")), curve_(context.clock, {}),
          closing_(ms(settings_.closing_ms)), closed_(ms(settings_.closed_ms)),
          opening_(ms(settings_.closing_ms * (1 + settings_.opening_slowdown))),
          early_(ms(settings_.early_ms)), max_wait_(ms(settings_.max_wait_ms)),
          pause_min_(ms(settings_.pause_min_ms)), min_gap_(ms(settings_.min_gap_ms)) {
        for (int fap : kTopLids)
            channels_.shared.set(static_cast<std::size_t>(fap));
        for (int fap : kBottomLids)
            channels_.shared.set(static_cast<std::size_t>(fap));
        // Whole units at full closure, top and bottom adding up to the closure exactly.
        const double total = std::round(settings_.closure * 1024);
        top_units_ = std::round(total * (1 - settings_.bottom_share));
        bottom_units_ = total - top_units_;
    }

    const ChannelSet& channels() const override { return channels_; }

    void extend(const TimedWord& word, std::span<const Timed<Phone>>) override {
        arousal_ = std::clamp(word.word.arousal, 0.0, 1.0);
        const Ticks start = word.syllables.front().start;
        if (!started_) {
            started_ = true;
            // The first blink falls due at a uniform phase of the first interval.
            due_ = static_cast<Ticks>(static_cast<double>(interval()) * uniform_.next());
            if (start >= pause_min_) pause(0, start, start);
        } else if (start - previous_end_ >= pause_min_) {
            pause(previous_end_, start, start);
        } else {
            const Ticks boundary = previous_end_ + (start - previous_end_) / 2;
            if (boundary >= due_ - early_) blink_at(boundary);
        }
        for (std::size_t i = 1; i < word.syllables.size(); ++i) {
            const Ticks onset = word.syllables[i].start;
            if (word.word.syllables[i].stressed) {
                if (onset >= due_ - early_ && uniform_.next() < settings_.stressed_probability)
                    blink_at(onset);
            } else if (onset >= due_ + max_wait_) {
                blink_at(onset);
            }
        }
        previous_end_ = word.syllables.back().end;
    }

    void finish(Ticks end) override {
        // A final silence long enough blinks too, each blink over before the speech ends.
        if (started_ && end - previous_end_ >= pause_min_)
            pause(previous_end_, end, end - closed_ / 2 - opening_);
        finished_ = true;
    }

    std::int64_t ready_frames() const override {
        if (finished_) return kAllFrames;
        if (!started_) return 0;
        // A blink still to come closes at or after the last PW's end.
        const Ticks bound = previous_end_ - closing_ - closed_ / 2;
        return bound <= 0 ? 0 : clock_.first_at_or_after(bound);
    }

    void contribute(std::int64_t frame, FaceFrame& face) override {
        const double closure = curve_.at_frame(frame);
        for (int fap : kTopLids)
            face.add(fap, closure * top_units_);
        for (int fap : kBottomLids)
            face.add(fap, closure * bottom_units_);
    }

    void release(std::int64_t) override { curve_.drop_behind(); }

private:
    // The next interval between blinks, from the rate at the current PW's arousal.
    Ticks interval() {
        const double rate = settings_.rate_low_arousal +
                            (settings_.rate_high_arousal - settings_.rate_low_arousal) * arousal_;
        const double mean = 60.0 * kTicksPerSecond / rate;
        const double spread = settings_.interval_spread;
        return std::llround(mean * (1 - spread + 2 * spread * uniform_.next()));
    }

    // Blinks in the silence [a, b], as often as they fall due, each closed within it.
    void pause(Ticks a, Ticks b, Ticks latest) {
        const Ticks edge = std::min((b - a) / 2, closing_ + closed_ / 2);
        const Ticks last = std::min(b - edge, latest);
        for (;;) {
            Ticks t = std::max(a + edge, due_ - early_);
            if (last_centre_) t = std::max(t, *last_centre_ + min_gap_);
            if (t > last || !blink_at(t)) return;
        }
    }

    // A blink whose closure centres on `centre`, unless it comes too close to the last one.
    bool blink_at(Ticks centre) {
        if (last_centre_ && centre < *last_centre_ + min_gap_) return false;
        const Ticks closed_from = centre - closed_ / 2;
        const Ticks onset = closed_from - closing_;
        if (onset < 0 || onset <= last_end_) return false;
        // The plateau lasts until a frame has shown it: the first frame at or after the closure.
        const std::int64_t frame = clock_.first_at_or_after(closed_from);
        const Ticks frame_time = (frame * kTicksPerSecond + clock_.fps - 1) / clock_.fps;
        const Ticks closed_to = std::max(closed_from + closed_, frame_time);
        curve_.push_back({onset, 0});
        curve_.push_back({closed_from, 1});
        curve_.push_back({closed_to, 1});
        curve_.push_back({closed_to + opening_, 0});
        last_centre_ = centre;
        last_end_ = closed_to + opening_;
        due_ = centre + interval();
        return true;
    }

    const BlinkSettings& settings_;
    FrameClock clock_;
    UniformSource uniform_;
    KnotCurve curve_;
    ChannelSet channels_;
    Ticks closing_, closed_, opening_, early_, max_wait_, pause_min_, min_gap_;
    double top_units_ = 0, bottom_units_ = 0;
    double arousal_ = 0;
    bool started_ = false, finished_ = false;
    Ticks previous_end_ = 0;
    Ticks due_ = 0;
    std::optional<Ticks> last_centre_;
    Ticks last_end_ = -1;
};

std::unique_ptr<LayerTrack> build_blink(const LayerContext& context, std::string_view) {
    return std::make_unique<BlinkTrack>(context);
}

} // namespace
} // namespace blink

extern const LayerInfo blink_layer{
    "blink",
    "eye blinks as in conversation, on FAPs 19-22 (docs/face.md)",
    blink::kModes,
    "none",
    30,
    blink::build_blink,
    settings::blink_layer_settings,
    "conversation",
};

} // namespace fapgen::synth
