// The face: the chosen layers' tracks, composed frame by frame into stream frames.
#include "fapgen/synth/pipeline.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace fapgen::synth {
namespace {

// Two layers may add to a FAP, but a FAP one layer owns is that layer's alone.
void check_channels(
    const std::vector<std::pair<const LayerInfo*, std::unique_ptr<LayerTrack>>>& tracks) {
    for (std::size_t i = 0; i < tracks.size(); ++i)
        for (std::size_t j = 0; j < tracks.size(); ++j) {
            if (i == j) continue;
            const ChannelSet& a = tracks[i].second->channels();
            const ChannelSet& b = tracks[j].second->channels();
            auto clash = a.owned & (b.owned | b.shared);
            if (clash.none()) continue;
            std::size_t fap = 0;
            while (!clash.test(fap))
                ++fap;
            Diagnostic d;
            d.code = "layer-conflict";
            d.message =
                fmt::format("expected FAP {} to be written by the {} layer alone, found the "
                            "{} layer writing it too",
                            fap, tracks[i].first->key, tracks[j].first->key);
            throw Error(std::move(d));
        }
}

} // namespace

Face::Face(const Utterance& utterance, const ModelSettings& settings,
           const SynthesisOptions& options, const DiagnosticSink& warnings)
    : clock_{options.fps}, frame_count_(clock_.frames_to_show(utterance.end)) {
    std::vector<LayerChoice> chosen = options.layers;
    std::stable_sort(chosen.begin(), chosen.end(), [](const LayerChoice& a, const LayerChoice& b) {
        return a.layer->order < b.layer->order;
    });
    for (const LayerChoice& choice : chosen) {
        if (choice.mode == "none") continue;
        LayerContext context{utterance,    settings, clock_,        frame_count_,
                             options.seed, warnings, options.strict};
        tracks_.emplace_back(choice.layer, choice.layer->build(context, choice.mode));
    }
    check_channels(tracks_);
}

const LayerTrack* Face::track(std::string_view layer_key) const {
    for (const auto& [layer, track] : tracks_)
        if (layer->key == layer_key) return track.get();
    return nullptr;
}

ChannelSet Face::channels() const {
    ChannelSet all;
    for (const auto& [layer, track] : tracks_) {
        all.shared |= track->channels().shared;
        all.owned |= track->channels().owned;
    }
    return all;
}

void Face::render(const FrameSink& sink) {
    FaceFrame face;
    fap::Frame frame;
    for (std::int64_t k = 0; k < frame_count_; ++k) {
        face.clear();
        for (auto& [layer, track] : tracks_)
            track->contribute(k, face);
        face.to_frame(k, frame);
        sink(frame);
    }
}

} // namespace fapgen::synth
