// The table of layers, from the registry the build generates (lib/layers.cmake).
#include "fapgen/synth/layer.hpp"

#include <algorithm>
#include <vector>

namespace fapgen::synth {
namespace detail {
extern const LayerInfo* const kRegisteredLayers[];
extern const std::size_t kRegisteredLayerCount;
} // namespace detail

std::span<const LayerInfo* const> layer_table() {
    static const std::vector<const LayerInfo*> table = [] {
        std::vector<const LayerInfo*> out(
            detail::kRegisteredLayers, detail::kRegisteredLayers + detail::kRegisteredLayerCount);
        std::stable_sort(out.begin(), out.end(), [](const LayerInfo* a, const LayerInfo* b) {
            return a->order < b->order;
        });
        return out;
    }();
    return table;
}

const LayerInfo* find_layer(std::string_view key) {
    for (const LayerInfo* layer : layer_table())
        if (layer->key == key) return layer;
    return nullptr;
}

bool has_mode(const LayerInfo& layer, std::string_view mode) {
    return std::any_of(layer.modes.begin(), layer.modes.end(),
                       [&](const LayerMode& m) { return m.key == mode; });
}

std::vector<LayerChoice> default_layers() {
    std::vector<LayerChoice> out;
    for (const LayerInfo* layer : layer_table())
        out.push_back({layer, std::string(layer->default_mode)});
    return out;
}

void make_living(std::vector<LayerChoice>& layers, std::span<const LayerInfo* const> chosen) {
    for (LayerChoice& c : layers)
        if (!c.layer->living_mode.empty() &&
            std::find(chosen.begin(), chosen.end(), c.layer) == chosen.end())
            c.mode = std::string(c.layer->living_mode);
}

std::uint64_t layer_seed(std::uint64_t seed, std::string_view layer_key) {
    // FNV-1a of the key, mixed with the seed by SplitMix64's finaliser.
    std::uint64_t h = 0xcbf29ce484222325u;
    for (char c : layer_key)
        h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3u;
    std::uint64_t z = seed ^ h;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
    return z ^ (z >> 31);
}

} // namespace fapgen::synth
