// The head layer: nods planned and blended over the whole utterance, on head_pitch (FAP 48).
#include "fapgen/synth/head/head.hpp"
#include "settings/setting_rows.hpp"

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
    return std::make_unique<HeadTrack>(context, *find_head_mode(mode));
}

// Plans and blends every PW's nod; returns the track's knots and fills `placed`.
std::vector<Knot> head_knots(const LayerContext& c, HeadMode mode, std::vector<Nod>& placed) {
    std::vector<Knot> knots;
    TrackBlender blender(
        c.settings, c.clock, [&](const Knot& k) { knots.push_back(k); }, c.warnings);
    NodPlanner planner(c.settings, mode, c.utterance.language, c.clock, c.seed, c.warnings);
    for (const TimedWord& word : c.utterance.words) {
        blender.push(planner.plan(word));
        for (Nod& n : blender.take_placed())
            placed.push_back(n);
    }
    blender.finish();
    for (Nod& n : blender.take_placed())
        placed.push_back(n);
    return knots;
}

} // namespace

HeadTrack::HeadTrack(const LayerContext& context, HeadMode mode)
    : curve_(context.clock, head_knots(context, mode, nods_)),
      gain_(context.settings.gain_au_per_face_height) {
    channels_.owned.set(fap::kHeadPitchFap);
}

void HeadTrack::contribute(std::int64_t frame, FaceFrame& face) {
    face.add(fap::kHeadPitchFap, curve_.at_frame(frame) * gain_);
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
