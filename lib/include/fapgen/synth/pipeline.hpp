// The synthesis stages, each over plain values and each able to run one PW at a time:
//
//   ProsodicWord --SyllableClock--> TimedWord --NodPlanner--> Nod --TrackBlender--> Knot...
//   --FrameSampler--> fap::Frame
//
// Times are integer 100 ns ticks throughout; frame k is at exactly k/fps seconds.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/fap/stream.hpp"
#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/timing.hpp"
#include "fapgen/synth/utterance.hpp"

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace fapgen::synth {

// Pairs annotation syllables with timing: the non-silent segments of a timing file in order,
// or back-to-back syllables of a nominal duration.
class SyllableClock {
public:
    // `timing_file` names the timing in messages.
    static SyllableClock from_timing(Timing timing, std::string timing_file);
    static SyllableClock nominal(Ticks syllable_duration);

    // Times the next PW. Throws fapgen::Error on a label or count mismatch, naming both files.
    TimedWord place(ProsodicWord word);
    // Checks that the timing has no syllables left; `annotation_end` names where the
    // annotation ended. Throws fapgen::Error otherwise.
    void finish(const SourceLocation& annotation_end) const;
    // End of the speech: the last segment of the timing (silences included), or of the last
    // nominal syllable placed.
    Ticks end_of_speech() const;

private:
    SyllableClock() = default;
    std::optional<Timing> timing_;
    std::string timing_file_;
    std::size_t next_segment_ = 0;
    Ticks nominal_duration_ = 0;
    Ticks nominal_time_ = 0;
};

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

// A point of the head track, in face heights; the track runs between knots along half-cosine
// arcs and holds its value before the first knot and after the last.
struct Knot {
    Ticks time = 0;
    double value = 0;
    bool operator==(const Knot&) const = default;
};

// Joins the nods into one track without jumps. Within a PW the track is Eq. 1 itself: its
// peak and its trough, half a period apart, joined by half-cosine arcs (exact sine halves).
// Between the last extreme of one PW and the first of the next, the track passes through one
// junction value at the boundary (held through a pause): the mean of the two sines' boundary
// values, clamped so that no arc is steeper than the steeper PW's slope and so that the
// junction stays below both peaks; a trough next to a junction is lifted when the slope needs
// it, the next PW's peak moves later within its syllable when that is needed, and as a last
// resort the steepest slope of all PWs so far (never above the stream's bound) is allowed
// (docs/model.md, "Blending").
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
    };

private:
    Shape shape_of(const Nod& nod) const;
    // The junction between a's last extreme and b's first; either may be absent (stream ends).
    double junction(Shape* a, Shape* b);
    void warn(std::string message) const;
    const ModelSettings& settings_;
    FrameClock clock_;
    KnotSink sink_;
    DiagnosticSink warnings_;
    std::optional<Shape> pending_; // the last PW, whose second extreme is not final yet
    double steepest_so_far_ = 0;   // max Amp·2π/duration of the PWs pushed
    std::vector<Nod> placed_;
};

// Samples the track at every frame and hands out head_pitch frames in order.
class FrameSampler {
public:
    using FrameSink = std::function<void(const fap::Frame&)>;
    FrameSampler(FrameClock clock, double gain, FrameSink sink);
    void push(const Knot& knot);
    // Emits the frames up to frame_count - 1.
    void finish(std::int64_t frame_count);
    std::int64_t frames_emitted() const { return next_frame_; }

private:
    void emit_until(Ticks t);
    double value_at(std::int64_t frame) const;
    FrameClock clock_;
    double gain_;
    FrameSink sink_;
    std::deque<Knot> knots_; // the last knot emitted from and any after it
    std::int64_t next_frame_ = 0;
};

// The whole head pipeline for one utterance of timed PWs, writing frames to a sink; used by
// `fapgen synth` and by the tests. Returns the nods as placed.
struct SynthesisOptions {
    HeadMode mode = HeadMode::prosodic;
    Language language = Language::yue;
    int fps = 25;
    std::uint64_t seed = 1;
};
std::vector<Nod> synthesize_head(const std::vector<TimedWord>& words, std::int64_t frame_count,
                                 const ModelSettings& settings, const SynthesisOptions& options,
                                 const FrameSampler::FrameSink& sink,
                                 const DiagnosticSink& warnings = {});

} // namespace fapgen::synth
