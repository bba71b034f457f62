// The face as the layers compose it. Each layer turns the utterance into a track of channels:
// low-level FAPs in each FAP's own unit (head_pitch in AU, the lips in MNS and MW, ...), and
// the high-level viseme (FAP 1) and expression (FAP 2) channels. The renderer asks every track
// for its contribution at each frame, in increasing frame order, and composes them:
//
//  - Low-level FAPs add, in the FAP's unit: a smile's corner lift adds to a viseme's corner
//    target, a brow raise to an expression's brows. A frame animates a FAP when at least one
//    layer is active on it there.
//  - A layer may own FAPs exclusively, when a hard rule of its own must hold on the composed
//    value (the lips' closure rule on FAPs 3, 4, 5 and the lip FAPs derived from them): no
//    other layer may write those FAPs. The pipeline refuses such a pair of layers.
//  - A high-level channel has one writer per frame.
#pragma once

#include "fapgen/fap/stream.hpp"
#include "fapgen/synth/time.hpp"
#include "fapgen/synth/utterance.hpp"

#include <array>
#include <bitset>
#include <climits>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace fapgen::synth {

// One frame of the face before it becomes a fap::Frame: values indexed by FAP number.
class FaceFrame {
public:
    // Adds `value` (in the FAP's unit) to low-level FAP `fap` (3..68) and marks it animated.
    void add(int fap, double value) {
        const auto i = static_cast<std::size_t>(fap);
        values_[i] += value;
        active_[i / 64] |= std::uint64_t{1} << (i % 64);
    }
    // Sets the viseme (FAP 1) or expression (FAP 2) channel; a second writer is a logic error.
    void set_viseme(const fap::Viseme& v);
    void set_expression(const fap::Expression& e);

    bool animates(int fap) const {
        const auto i = static_cast<std::size_t>(fap);
        return (active_[i / 64] >> (i % 64) & 1) != 0;
    }
    double value(int fap) const { return values_[static_cast<std::size_t>(fap)]; }
    const std::optional<fap::Viseme>& viseme() const { return viseme_; }
    const std::optional<fap::Expression>& expression() const { return expression_; }

    // Clears every channel, for the next frame.
    void clear();
    // The frame as a stream frame: low-level values rounded to whole FAP units. `out` is a new
    // frame or one this function wrote before (FAPs it does not animate hold 0); it becomes
    // what a new frame filled from this one would be, touching only the FAPs that change.
    void to_frame(std::int64_t index, fap::Frame& out) const;

private:
    std::array<double, fap::kFapCount + 1> values_{};
    // The animated FAPs, bit `fap` of 64-bit words (FAP numbers 0..68), so that a frame is
    // cleared and converted by visiting only them.
    using FapBits = std::array<std::uint64_t, (fap::kFapCount + 64) / 64>;
    FapBits active_{};
    // The mask of the active low-level FAPs, kept for the next frame: most frames animate
    // the same FAPs as the one before.
    mutable FapBits mask_of_{};
    mutable fap::Mask mask_;
    std::optional<fap::Viseme> viseme_;
    std::optional<fap::Expression> expression_;
};

// The FAPs a layer's track writes: `shared` ones add to other layers', `owned` ones are its
// alone (see above). FAP 1 and 2 count as channels too.
struct ChannelSet {
    std::bitset<fap::kFapCount + 1> shared;
    std::bitset<fap::kFapCount + 1> owned;
    bool writes(int fap) const {
        return shared.test(static_cast<std::size_t>(fap)) ||
               owned.test(static_cast<std::size_t>(fap));
    }
};

// A layer's output as the utterance arrives. The track is built before the first PW, takes
// the PWs one at a time (extend) and then the end of the speech (finish), and says up to which
// frame its values are final (ready_frames). The renderer asks for frames 0, 1, 2, ... in
// order, never at or past the smallest ready frame of all tracks, and tells each track which
// frames are behind (release), so that it may drop what only they need: a track keeps the
// window it needs, not the utterance. A track that needs nothing of the PWs (or was built
// from the whole utterance) may ignore extend and finish and be ready throughout.
class LayerTrack {
public:
    // ready_frames() of a track whose every frame is final.
    static constexpr std::int64_t kAllFrames = INT64_MAX;
    virtual ~LayerTrack() = default;
    // The channels this track may write.
    virtual const ChannelSet& channels() const = 0;
    // The utterance's next PW, and the phones of its syllables in time order. Throws
    // fapgen::Error on input the layer cannot use.
    virtual void extend(const TimedWord& word, std::span<const Timed<Phone>> phones) {
        (void)word;
        (void)phones;
    }
    // No more PWs; the speech ends at `end` (the last segment of the timing, silences included).
    virtual void finish(Ticks end) { (void)end; }
    // Frames 0..ready_frames()-1 are final: no later PW can change them.
    virtual std::int64_t ready_frames() const { return kAllFrames; }
    // Adds this layer's contribution at `frame` to `face`.
    virtual void contribute(std::int64_t frame, FaceFrame& face) = 0;
    // Frames before `frame` will not be asked for again.
    virtual void release(std::int64_t frame) { (void)frame; }
};

// A curve of knots joined by half-cosine arcs (each arc eases out of one knot into the next),
// holding its first value before the first knot and its last after the last. Sampled at frame
// times exactly: frame k at k/fps s is compared with knot times in integers, so a stream of any
// length does not drift. Frames must be asked for in increasing order.
struct Knot {
    Ticks time = 0;
    double value = 0;
    bool operator==(const Knot&) const = default;
};

// The half-cosine arc from knot a to knot b at frame `frame` of a `fps` clock (b's value when b
// is not after a); exact integers up to one division, so no drift however long the stream.
double half_cosine_arc(const Knot& a, const Knot& b, std::int64_t frame, std::int64_t fps);

class KnotCurve {
public:
    KnotCurve(FrameClock clock, std::vector<Knot> knots);
    double at_frame(std::int64_t frame);
    // Appends a knot at or after the last one. Frames before the last knot's time are final:
    // no knot appended later changes them.
    void push_back(const Knot& knot) { knots_.push_back(knot); }
    // Drops the knots that no frame from the last one asked for on needs.
    void drop_behind();
    std::span<const Knot> knots() const { return knots_; }

private:
    FrameClock clock_;
    std::vector<Knot> knots_;
    std::size_t cursor_ = 0; // the last knot at or before the last frame asked for
};

} // namespace fapgen::synth
