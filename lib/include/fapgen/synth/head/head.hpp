// The head layer: the paper's sine model of head nods (Zhang, Wu, Meng and Cai), one nod per
// prosodic word on head_pitch (FAP 48).
//
//   TimedWord --NodPlanner--> Nod --TrackBlender--> Knot... (face heights)
//             --HeadLayerTrack--> FAP 48
//
// Each stage runs one PW at a time. The track is in face heights, downward positive; the layer
// turns it into head_pitch angle units through its gain.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/face.hpp"
#include "fapgen/synth/layer.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/utterance.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace fapgen::synth {

// Whether the syllable's tone is one of `falling_tones` (digits, ModelSettings::falling_tones).
bool is_falling(const Syllable& s, std::string_view falling_tones);
// Chooses the peak syllable by the paper's rules: stressed, else falling tone, else first.
struct PeakChoice {
    std::size_t syllable = 0;
    PeakRule rule = PeakRule::first;
};
PeakChoice choose_peak_syllable(const ProsodicWord& word, std::string_view falling_tones);
// What Table 4 would call a syllable: stressed, falling-tone, first, or other.
PeakRule classify_syllable(const ProsodicWord& word, std::size_t syllable,
                           std::string_view falling_tones);

// One PW's nod: Eq. 1 with its parameters chosen.
struct Nod {
    std::size_t word_index = 0;
    Interval span;  // the PW, first syllable start to last syllable end
    double amp = 0; // drawn in [amp_min, amp_max]
    double avg = 0;
    double amp_min = 0, amp_max = 0;
    std::size_t peak_syllable = 0;
    PeakRule rule = PeakRule::first; // PeakRule::other in --head random
    std::int64_t peak_frame = 0;     // the frame at which the head is lowest
    // Frames the blender may move the peak to (inside the peak syllable).
    std::int64_t peak_frame_min = 0, peak_frame_max = 0;
    // The model's steepest slope within this PW: Amp·2π/duration, face heights per second.
    double max_slope = 0;
    double peak_value() const { return avg + amp; }
    double trough_value() const { return avg - amp; }
};

// Uniform doubles in [0,1) from a generator whose output the standard fixes, so that a seed
// gives the same stream with every standard library.
class UniformSource {
public:
    explicit UniformSource(std::uint64_t seed) : engine_(seed) {}
    double next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

private:
    std::mt19937_64 engine_;
};

class NodPlanner {
public:
    NodPlanner(const ModelSettings& settings, HeadMode mode, Language language, FrameClock clock,
               std::uint64_t seed, DiagnosticSink warnings = {});
    Nod plan(const TimedWord& word);

private:
    const ModelSettings& settings_;
    HeadMode mode_;
    Language language_;
    FrameClock clock_;
    UniformSource uniform_;
    DiagnosticSink warnings_;
};

// Joins the nods into one track without jumps. Within a PW the track is Eq. 1 itself: its
// peak and its trough, half a period apart, joined by half-cosine arcs (exact sine halves).
// Between the last extreme of one PW and the first of the next, the track passes through a
// junction value at the boundary: one value, or across a pause one at each end of it joined by
// an arc through the pause. Each is chosen so that the mean of the PW's frames (the average
// position `fapgen analyze` measures) is the PW's Avg while the next PW can still reach its
// own, within bounds that keep every arc no steeper than the steeper PW's slope and the
// junction between both troughs and below both peaks; a trough next to a junction is lifted
// when the slope needs it, the next PW's peak may move within its syllable when that brings
// the means nearer Avg or is needed for the slope, and as a last resort the steepest slope of
// all PWs so far (never above the stream's bound) is allowed (docs/model.md, "Blending").
class TrackBlender {
public:
    using KnotSink = std::function<void(const Knot&)>;
    TrackBlender(const ModelSettings& settings, FrameClock clock, KnotSink sink,
                 DiagnosticSink warnings = {});
    // Takes the next nod; emits the knots that are final once it is known.
    void push(const Nod& nod);
    // Emits the last knots.
    void finish();
    // Nods as the blender finally placed them (peak frames may have moved within their
    // syllable), in order; cleared by take_placed().
    std::vector<Nod> take_placed();

    struct Extreme {
        Ticks time = 0;
        double value = 0;
        bool peak = false;
    };
    struct Shape {
        Nod nod;
        std::array<Extreme, 2> extremes; // peak and trough, in time order
        double entry = 0;                // the junction value at the PW's start
    };

private:
    Shape shape_of(const Nod& nod) const;
    // The junction between a's last extreme and b's first; either may be absent (stream ends).
    double junction(Shape* a, Shape* b);
    // Across a pause between a and b: a's exit and b's entry values, when they can differ.
    std::optional<std::pair<double, double>> across_pause(Shape& a, Shape& b);
    // A junction value and its cost: the sum of the squared offsets from Avg of a's mean and
    // of the best mean b can still reach.
    struct Choice {
        double value = 0, cost = 0;
    };
    // Whether s's peak frame alone shows its lowest position, after rounding to whole AU.
    bool stands_out(const Shape& s, double entry, double k) const;
    // Tries b's peak on other frames of its syllable; keeps the cheapest (evaluate gives the
    // junction a candidate would get, none when it has no admissible one).
    void move_peak(Shape& b, double k, Choice& best,
                   const std::function<std::optional<Choice>(const Shape&)>& evaluate) const;
    // The junction value in [lo, hi] that keeps the mean of a's frames at its Avg while b can
    // still reach its own (the value nearest `target` when only b is present).
    Choice unbiased_junction(const Shape* a, const Shape* b, double lo, double hi, double k,
                             double target) const;
    void warn(std::string message) const;
    const ModelSettings& settings_;
    FrameClock clock_;
    KnotSink sink_;
    DiagnosticSink warnings_;
    std::optional<Shape> pending_; // the last PW, whose second extreme is not final yet
    double steepest_so_far_ = 0;   // max Amp·2π/duration of the PWs pushed
    std::vector<Nod> placed_;
};

// The head layer's track: the nods of the PWs, planned and blended as they arrive, on
// head_pitch. A PW's knots are final once the next PW is known (its junction).
class HeadLayerTrack final : public LayerTrack {
public:
    HeadLayerTrack(const LayerContext& context, HeadMode mode);
    const ChannelSet& channels() const override { return channels_; }
    void extend(const TimedWord& word, std::span<const Timed<Phone>> phones) override;
    void finish(Ticks end) override;
    std::int64_t ready_frames() const override;
    void contribute(std::int64_t frame, FaceFrame& face) override;
    void release(std::int64_t frame) override;
    // The nods as the blender finally placed them, in PW order (after release(), those not
    // yet behind).
    const std::vector<Nod>& nods() const { return nods_; }
    // The head track in face heights.
    std::span<const Knot> knots() const { return curve_.knots(); }

private:
    void take_placed();
    ChannelSet channels_;
    FrameClock clock_;
    NodPlanner planner_;
    TrackBlender blender_;
    std::vector<Nod> nods_;
    KnotCurve curve_;
    double gain_ = 0;
    bool finished_ = false;
};

} // namespace fapgen::synth
