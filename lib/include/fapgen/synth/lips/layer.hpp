// The lip layer's track: phones -> mouth shapes -> coarticulated lip FAPs or FAP 1 visemes.
#pragma once

#include "fapgen/synth/face.hpp"
#include "fapgen/synth/layer.hpp"
#include "fapgen/synth/lips/coarticulation.hpp"
#include "fapgen/synth/lips/phone_sets.hpp"
#include "fapgen/synth/lips/visemes.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace fapgen::synth::lips {

// --lips: how the lips are written.
enum class Mode : std::uint8_t { fap, viseme, both };

// The lips as the phones arrive. The phone set is known from the timing's format (Polly,
// Azure, phones split from syllables) or, when the labels decide, from all of them at the end.
// Sampling uses a coarticulation track over a window of final mouth shapes, rebuilt as the
// frames move on: the window reaches far enough behind and ahead of the frames it serves
// (the dominance range, which is finite, and the frames a bilabial's closure and a pause's
// rules can move) that every frame samples as the track of the whole utterance would.
class LipsTrack final : public LayerTrack {
public:
    LipsTrack(const LayerContext& context, Mode mode);
    const ChannelSet& channels() const override { return channels_; }
    void extend(const TimedWord& word, std::span<const Timed<Phone>> phones) override;
    void finish(Ticks end) override;
    std::int64_t ready_frames() const override;
    void contribute(std::int64_t frame, FaceFrame& face) override;
    void release(std::int64_t frame) override;

    // The phone set (once known: at the first PW, or at the end when the labels decide).
    PhoneSet phone_set() const { return phone_set_.value_or(PhoneSet::jyutping); }
    // The mouth shapes made so far (after release(), those not yet behind).
    Timeline<MouthShape> shapes() const;
    // Whether `frame` carries FAP 1 rather than the lip FAPs.
    bool viseme_frame(std::int64_t frame) const;

private:
    void start_shaping(PhoneSet set);
    void add(const Timed<Phone>& phone);
    // Frames before this are final given the final shapes so far.
    std::int64_t final_frames() const;
    void build_window(std::int64_t frame);
    Mode mode_;
    const LipSettings& settings_;
    FrameClock clock_;
    Language language_;
    PhoneOrigin origin_;
    DiagnosticSink warnings_;
    bool strict_ = false;
    std::optional<PhoneSet> phone_set_;
    std::vector<Timed<Phone>> waiting_; // phones before the set is known
    std::optional<MouthShaper> shaper_;
    std::size_t phones_added_ = 0;
    bool finished_ = false;
    bool released_ = false;
    Ticks reach_ = 0; // the dominance window plus the frames the hard rules may move, in ticks
    std::optional<LipTrack> track_;
    std::int64_t track_end_ = 0; // the window's track serves frames before this
    ChannelSet channels_;
    LipFrame pose_{};
};

} // namespace fapgen::synth::lips
