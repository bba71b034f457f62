// The synthesis, stage by stage (each a folder of lib/src):
//
//   utterance/   annotation + timing --load_utterance--> Utterance (timed words and phones)
//   layers/*/    Utterance --layer--> LayerTrack: the channels it animates (head, lips, ...)
//   face/        LayerTracks --Face::render--> fap::Frame, frame by frame, to the writer
//
// Times are integer 100 ns ticks throughout; frame k is at exactly k/fps seconds.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/fap/stream.hpp"
#include "fapgen/synth/face.hpp"
#include "fapgen/synth/layer.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/utterance.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

namespace fapgen::synth {

using FrameSink = std::function<void(const fap::Frame&)>;

struct SynthesisOptions {
    int fps = 25;
    std::uint64_t seed = 1;
    std::vector<LayerChoice> layers = default_layers(); // layers in mode "none" are left out
    bool strict = false;
};

// The face of one utterance: the chosen layers' tracks, composed and rendered frame by frame.
class Face {
public:
    // Builds every chosen layer's track; throws fapgen::Error on input a layer cannot use, or
    // when two layers claim the same FAP (face.hpp).
    Face(const Utterance& utterance, const ModelSettings& settings, const SynthesisOptions& options,
         const DiagnosticSink& warnings = {});
    // Frames 0..frame_count()-1 show the utterance up to its end.
    std::int64_t frame_count() const { return frame_count_; }
    FrameClock clock() const { return clock_; }
    // The track of a layer, or nullptr when that layer is not in the face.
    const LayerTrack* track(std::string_view layer_key) const;
    // Every channel some layer of the face writes.
    ChannelSet channels() const;
    // Sends every frame, in order, to `sink`. Renders once.
    void render(const FrameSink& sink);

private:
    FrameClock clock_;
    std::int64_t frame_count_ = 0;
    std::vector<std::pair<const LayerInfo*, std::unique_ptr<LayerTrack>>> tracks_;
};

} // namespace fapgen::synth
