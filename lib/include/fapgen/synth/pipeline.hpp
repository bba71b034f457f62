// The synthesis, stage by stage (each a folder of lib/src):
//
//   utterance/   annotation + timing --load_utterance--> Utterance (timed words and phones)
//   layers/*/    Utterance --layer--> LayerTrack: the channels it animates (head, lips, ...)
//   face/        LayerTracks --Face::render--> fap::Frame, frame by frame, to the writer
//
// Each stage can run one PW at a time (UtteranceStream, LayerTrack::extend, Face::push and
// render_ready), so that a stream of any length is made in constant memory.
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
#include <span>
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
// A face is built from a whole utterance, or before its first PW and then given the PWs one at
// a time (push), rendering each frame as soon as every layer has it final (render_ready) and
// dropping what is behind, so that memory does not grow with the utterance.
class Face {
public:
    // Builds every chosen layer's track over the whole utterance; throws fapgen::Error on input
    // a layer cannot use, or when two layers claim the same FAP (face.hpp).
    Face(const Utterance& utterance, const ModelSettings& settings, const SynthesisOptions& options,
         const DiagnosticSink& warnings = {});
    // A face whose PWs arrive through push(): `start` gives the utterance's language and phone
    // origin (its words, phones and end are not read). `settings` must outlive the face.
    static Face streamed(const Utterance& start, const ModelSettings& settings,
                         const SynthesisOptions& options, const DiagnosticSink& warnings = {});
    Face(Face&&) = default;

    // The next PW and the phones of its syllables, in time order. Throws fapgen::Error on input
    // a layer cannot use.
    void push(const TimedWord& word, std::span<const Timed<Phone>> phones);
    // No more PWs: the speech ends at `end` (the utterance's end); the frame count is known.
    void finish(Ticks end);
    bool finished() const { return finished_; }
    // Frames 0..frame_count()-1 show the utterance up to its end (known once finished).
    std::int64_t frame_count() const { return frame_count_; }
    FrameClock clock() const { return clock_; }
    // The track of a layer, or nullptr when that layer is not in the face.
    const LayerTrack* track(std::string_view layer_key) const;
    // Every channel some layer of the face writes.
    ChannelSet channels() const;
    // Sends every frame, in order, to `sink`; the face must be finished. Renders once.
    void render(const FrameSink& sink);
    // Sends the frames not yet sent that every layer has final, in order, to `sink`, then lets
    // the layers of a streamed face drop what is behind them; returns the frames sent so far.
    std::int64_t render_ready(const FrameSink& sink);

private:
    struct Streamed {};
    Face(Streamed, const Utterance& start, const ModelSettings& settings,
         const SynthesisOptions& options, const DiagnosticSink& warnings);
    FrameClock clock_;
    std::int64_t frame_count_ = 0;
    std::int64_t next_frame_ = 0;
    bool finished_ = false;
    bool streamed_ = false;
    std::vector<std::pair<const LayerInfo*, std::unique_ptr<LayerTrack>>> tracks_;
};

} // namespace fapgen::synth
