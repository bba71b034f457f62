// The lip layer's track: phones -> mouth shapes -> coarticulated lip FAPs or FAP 1 visemes.
#pragma once

#include "fapgen/synth/face.hpp"
#include "fapgen/synth/layer.hpp"
#include "fapgen/synth/lips/coarticulation.hpp"
#include "fapgen/synth/lips/phone_sets.hpp"
#include "fapgen/synth/lips/visemes.hpp"

#include <array>
#include <cstdint>

namespace fapgen::synth::lips {

// --lips: how the lips are written.
enum class Mode : std::uint8_t { fap, viseme, both };

class LipsTrack final : public LayerTrack {
public:
    LipsTrack(const LayerContext& context, Mode mode);
    const ChannelSet& channels() const override { return channels_; }
    void contribute(std::int64_t frame, FaceFrame& face) override;

    PhoneSet phone_set() const { return phone_set_; }
    const Timeline<MouthShape>& shapes() const { return shapes_; }
    // Whether `frame` carries FAP 1 rather than the lip FAPs.
    bool viseme_frame(std::int64_t frame) const;

private:
    Mode mode_;
    PhoneSet phone_set_;
    Timeline<MouthShape> shapes_;
    LipTrack track_;
    ChannelSet channels_;
    LipFrame pose_{};
};

} // namespace fapgen::synth::lips
