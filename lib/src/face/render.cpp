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

Face::Face(Streamed, const Utterance& start, const ModelSettings& settings,
           const SynthesisOptions& options, const DiagnosticSink& warnings)
    : clock_{options.fps}, streamed_(true) {
    std::vector<LayerChoice> chosen = options.layers;
    std::stable_sort(chosen.begin(), chosen.end(), [](const LayerChoice& a, const LayerChoice& b) {
        return a.layer->order < b.layer->order;
    });
    for (const LayerChoice& choice : chosen) {
        if (choice.mode == "none") continue;
        LayerContext context{start, settings, clock_, 0, options.seed, warnings, options.strict};
        tracks_.emplace_back(choice.layer, choice.layer->build(context, choice.mode));
    }
    check_channels(tracks_);
}

Face Face::streamed(const Utterance& start, const ModelSettings& settings,
                    const SynthesisOptions& options, const DiagnosticSink& warnings) {
    return Face(Streamed{}, start, settings, options, warnings);
}

Face::Face(const Utterance& utterance, const ModelSettings& settings,
           const SynthesisOptions& options, const DiagnosticSink& warnings)
    : Face(Streamed{}, utterance, settings, options, warnings) {
    streamed_ = false; // the whole utterance stays readable through the tracks
    std::span<const Timed<Phone>> phones = utterance.phones.items();
    std::size_t syllable = 0;
    for (const TimedWord& w : utterance.words) {
        syllable += w.syllables.size();
        std::size_t n = 0;
        while (n < phones.size() && phones[n].value.syllable < syllable)
            ++n;
        push(w, phones.first(n));
        phones = phones.subspan(n);
    }
    finish(utterance.end);
}

void Face::push(const TimedWord& word, std::span<const Timed<Phone>> phones) {
    for (auto& [layer, track] : tracks_)
        track->extend(word, phones);
}

void Face::finish(Ticks end) {
    for (auto& [layer, track] : tracks_)
        track->finish(end);
    frame_count_ = clock_.frames_to_show(end);
    finished_ = true;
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
    render_ready(sink);
}

std::int64_t Face::render_ready(const FrameSink& sink) {
    std::int64_t ready = finished_ ? frame_count_ : LayerTrack::kAllFrames;
    for (auto& [layer, track] : tracks_)
        ready = std::min(ready, track->ready_frames());
    // Before the end, a face whose layers need no PW cannot tell how far to go.
    if (ready <= next_frame_ || ready == LayerTrack::kAllFrames) return next_frame_;
    FaceFrame face;
    fap::Frame frame;
    for (std::int64_t k = next_frame_; k < ready; ++k) {
        face.clear();
        for (auto& [layer, track] : tracks_)
            track->contribute(k, face);
        face.to_frame(k, frame);
        sink(frame);
    }
    next_frame_ = ready;
    if (streamed_)
        for (auto& [layer, track] : tracks_)
            track->release(next_frame_);
    return next_frame_;
}

} // namespace fapgen::synth
