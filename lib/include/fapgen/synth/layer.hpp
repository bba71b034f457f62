// Layers: each is a stage from the utterance to the channels it owns (face.hpp), registered
// in a table that drives the command line (one option per layer, `--KEY MODE`), its help and
// the settings file (one section per layer). A layer lives in its own folder under
// lib/src/layers/; the build registers every folder there that defines `KEY_layer`.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/face.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/utterance.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

struct SettingInfo; // fapgen/synth/settings.hpp

// What a layer is built from.
struct LayerContext {
    const Utterance& utterance;
    const ModelSettings& settings;
    FrameClock clock;
    std::int64_t frame_count = 0;
    std::uint64_t seed = 1;
    DiagnosticSink warnings;
    bool strict = false; // warnings about the input become errors
};

struct LayerMode {
    std::string_view key;         // as given to the layer's option; "none" turns it off
    std::string_view description; // for help text
};

struct LayerInfo {
    std::string_view key;         // the option (--KEY) and the settings section ([KEY])
    std::string_view description; // for help text
    std::span<const LayerMode> modes;
    std::string_view default_mode; // what a plain `fapgen synth` uses
    int order = 0;                 // layers are listed, built and composed in this order
    // Builds the layer's track for a mode other than "none"; throws fapgen::Error on input
    // the layer cannot use.
    std::unique_ptr<LayerTrack> (*build)(const LayerContext& context, std::string_view mode);
    // Appends the rows of the layer's settings section ([KEY] and its tables) to the model
    // file's table (fapgen/synth/settings.hpp); null for a layer without settings.
    void (*settings)(std::vector<SettingInfo>& rows) = nullptr;
    // The mode --living turns the layer on in; empty: --living leaves it as it is.
    std::string_view living_mode = {};
};

// Every registered layer, in order.
std::span<const LayerInfo* const> layer_table();
const LayerInfo* find_layer(std::string_view key);
// Whether `mode` is one of the layer's modes ("none" always is).
bool has_mode(const LayerInfo& layer, std::string_view mode);

// A layer and the mode it runs in.
struct LayerChoice {
    const LayerInfo* layer = nullptr;
    std::string mode;
};
// Every layer in its default mode.
std::vector<LayerChoice> default_layers();
// --living: every layer of `layers` with a living mode set to it, except those whose mode was
// chosen explicitly (`chosen`, as `--KEY MODE`), which keep theirs.
void make_living(std::vector<LayerChoice>& layers, std::span<const LayerInfo* const> chosen);
// A layer's random numbers: a seed from the synthesis seed and the layer's key, so that turning
// one layer on or off does not change another's draws.
std::uint64_t layer_seed(std::uint64_t seed, std::string_view layer_key);

} // namespace fapgen::synth
