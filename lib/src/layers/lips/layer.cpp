// The lip layer: the utterance's phones as mouth shapes, blended by coarticulation, written as
// low-level lip FAPs, as FAP 1 visemes, or both (docs/lips.md).
#include "fapgen/synth/lips/layer.hpp"

#include "fapgen/synth/lips/coarticulation.hpp"
#include "fapgen/synth/lips/phone_sets.hpp"
#include "settings/setting_rows.hpp"

#include <array>

namespace fapgen::synth {
namespace lips {
namespace {

constexpr std::array<LayerMode, 4> kModes{{
    {"fap", "low-level lip FAPs 3-13, 16, 17, 51-60, which every known player moves (default)"},
    {"viseme", "FAP 1 visemes, for players that show their own viseme shapes (Xface, Greta, "
               "visage)"},
    {"both", "FAP 1 and the lip FAPs in alternate frames, never in one frame (docs/lips.md)"},
    {"none", "no lip movement"},
}};

// The FAPs whose values the closure rule constrains: FAP 4 + FAP 5 >= FAP 3 + margin, and the
// lip FAPs derived from 4 and 5. No other layer may add to them.
constexpr std::array<int, 13> kClosureFaps{3, 4, 5, 8, 9, 10, 11, 51, 52, 55, 56, 57, 58};

Mode mode_of(std::string_view key) {
    if (key == "viseme") return Mode::viseme;
    if (key == "both") return Mode::both;
    return Mode::fap;
}

std::unique_ptr<LayerTrack> build_lips(const LayerContext& context, std::string_view mode) {
    return std::make_unique<LipsTrack>(context, mode_of(mode));
}

} // namespace

LipsTrack::LipsTrack(const LayerContext& context, Mode mode)
    : mode_(mode), phone_set_(choose_phone_set(context.utterance)),
      shapes_(mouth_shapes(context.utterance, phone_set_, context.warnings, context.strict)),
      track_(shapes_, context.settings.lips, context.clock) {
    if (mode_ != Mode::viseme) {
        for (int fap : kLipFaps)
            channels_.shared.set(static_cast<std::size_t>(fap));
        for (int fap : kClosureFaps) {
            channels_.shared.reset(static_cast<std::size_t>(fap));
            channels_.owned.set(static_cast<std::size_t>(fap));
        }
    }
    if (mode_ != Mode::fap) channels_.owned.set(fap::kVisemeFap);
}

bool LipsTrack::viseme_frame(std::int64_t frame) const {
    return mode_ == Mode::viseme || (mode_ == Mode::both && frame % 2 == 0);
}

void LipsTrack::contribute(std::int64_t frame, FaceFrame& face) {
    if (viseme_frame(frame)) {
        VisemeValue v = track_.viseme(frame);
        face.set_viseme({viseme_number(v.select1), viseme_number(v.select2), v.blend, 0});
        return;
    }
    track_.sample(frame, pose_);
    for (std::size_t i = 0; i < kLipFaps.size(); ++i)
        face.add(kLipFaps[i], pose_[i]);
}

} // namespace lips

extern const LayerInfo lips_layer{
    "lips",
    "lip movement from the phones (docs/lips.md)",
    lips::kModes,
    "fap",
    20,
    lips::build_lips,
    settings::lips_layer_settings,
};

} // namespace fapgen::synth
