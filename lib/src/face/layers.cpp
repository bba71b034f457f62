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

} // namespace fapgen::synth
