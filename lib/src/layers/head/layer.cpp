// The head layer: nods planned and blended PW by PW, on head_pitch (FAP 48).
#include "fapgen/synth/head/head.hpp"
#include "settings/setting_rows.hpp"

#include <algorithm>
#include <vector>

namespace fapgen::synth {
namespace {

std::span<const LayerMode> head_modes() {
    static const std::vector<LayerMode> modes = [] {
        std::vector<LayerMode> out;
        for (const HeadModeInfo& m : head_mode_table())
            out.push_back({m.key, m.description});
        return out;
    }();
    return modes;
}

std::unique_ptr<LayerTrack> build_head(const LayerContext& context, std::string_view mode) {
    return std::make_unique<HeadLayerTrack>(context, *find_head_mode(mode));
}

} // namespace

HeadLayerTrack::HeadLayerTrack(const LayerContext& context, HeadMode mode)
    : clock_(context.clock), planner_(context.settings, mode, context.utterance.language,
                                      context.clock, context.seed, context.warnings),
      blender_(
          context.settings, context.clock, [this](const Knot& k) { curve_.push_back(k); },
          context.warnings),
      curve_(context.clock, {}), gain_(context.settings.gain_au_per_face_height) {
    channels_.owned.set(fap::kHeadPitchFap);
}

void HeadLayerTrack::take_placed() {
    for (Nod& n : blender_.take_placed())
        nods_.push_back(n);
}

void HeadLayerTrack::extend(const TimedWord& word, std::span<const Timed<Phone>>) {
    // The nods draw their numbers in PW order, as the PWs come.
    blender_.push(planner_.plan(word));
    take_placed();
}

void HeadLayerTrack::finish(Ticks) {
    blender_.finish();
    take_placed();
    finished_ = true;
}

std::int64_t HeadLayerTrack::ready_frames() const {
    if (finished_) return kAllFrames;
    if (curve_.knots().empty()) return 0;
    // A frame before the last knot samples knots that are all known; a knot still to come
    // starts at or after the last one.
    return clock_.first_at_or_after(curve_.knots().back().time);
}

void HeadLayerTrack::contribute(std::int64_t frame, FaceFrame& face) {
    face.add(fap::kHeadPitchFap, curve_.at_frame(frame) * gain_);
}

void HeadLayerTrack::release(std::int64_t frame) {
    curve_.drop_behind();
    if (nods_.size() < 1024) return;
    const Ticks now = clock_.time_of(frame);
    auto behind =
        std::find_if(nods_.begin(), nods_.end(), [&](const Nod& n) { return n.span.end >= now; });
    nods_.erase(nods_.begin(), behind);
}

extern const LayerInfo head_layer{
    "head",
    "head nods by the sine model of Zhang, Wu, Meng and Cai (docs/model.md)",
    head_modes(),
    "prosodic",
    10,
    build_head,
    settings::head_layer_settings,
};

} // namespace fapgen::synth
