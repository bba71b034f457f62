// Building blocks of the setting table: ranges, rows bound to a field of ModelSettings, and the
// function of each section of the model file.
//
// A section is one function that appends its rows; table-like sections take an index and are
// called in a loop (the head's four measured points are). A layer's sections live in its own
// folder (lib/src/layers/head/settings.cpp, lib/src/layers/lips/settings.cpp) behind one
// function that its LayerInfo names (`settings`); build_setting_table() (setting_table.cpp)
// calls them in the layers' order after the shared sections. The layer's values live in a
// member of ModelSettings (`lips`, `syllable_split`; the head's are its first members).
//
// Each row names its field with a generic lambda, so that one accessor serves get and set:
//
//   rows.push_back(number_setting(table, "jaw_open", "source", closed(0, 1, "", "why"),
//                                 [v](auto& s) -> auto& { return s.lips.targets[v].jaw; }));
#pragma once

#include "fapgen/synth/settings.hpp"

#include <string>
#include <utility>
#include <vector>

namespace fapgen::synth::settings {

using SettingRows = std::vector<SettingInfo>;

// [low, high], (low, high], [low, high)
inline SettingRange closed(double low, double high, std::string unit, std::string reason) {
    return {low, high, true, true, std::move(unit), std::move(reason)};
}
inline SettingRange open_low(double low, double high, std::string unit, std::string reason) {
    return {low, high, false, true, std::move(unit), std::move(reason)};
}

// A number stored as a double; `field` is `[](auto& s) -> auto& { return s.member; }`.
template <class Field>
SettingInfo number_setting(std::string table, std::string name, std::string source,
                           SettingRange range, Field field) {
    SettingInfo row;
    row.table = std::move(table);
    row.name = std::move(name);
    row.source = std::move(source);
    row.kind = SettingKind::number;
    row.range = std::move(range);
    row.get = [field](const ModelSettings& s) { return SettingValue(double(field(s))); };
    row.set = [field](ModelSettings& s, const SettingValue& v) -> std::optional<std::string> {
        field(s) = std::get<double>(v);
        return std::nullopt;
    };
    return row;
}

// "expected KEY in RANGE (reason), found VALUE" when a number is out of its row's range.
std::optional<std::string> range_problem(const SettingInfo& row, const SettingValue& value);

// The settings of each section, in the order `fapgen model` prints them.
void timing_settings(SettingRows& rows);                        // [timing]
void annotation_settings(SettingRows& rows);                    // [annotation]
void rng_settings(SettingRows& rows);                           // [rng]
void head_settings(SettingRows& rows);                          // [head]
void head_point_settings(SettingRows& rows, std::size_t point); // [head.point1] ... [head.point4]
void head_random_settings(SettingRows& rows);                   // [head.random]
void head_blend_settings(SettingRows& rows);                    // [head.blend]
void head_layer_settings(SettingRows& rows); // all of the head's, as LayerInfo::settings
void lips_target_settings(SettingRows& rows, std::size_t viseme); // [lips.targets.<viseme>]
void lips_dominance_settings(SettingRows& rows);                  // [lips.dominance]
// [lips.dominance.<class>.<group>]
void lips_class_dominance_settings(SettingRows& rows, std::size_t phone_class, std::size_t group);
// [lips.closure], [lips.labiodental], [lips.pause], [lips.lead], [lips.vowel],
// [lips.outer_lower_lip]
void lips_rule_settings(SettingRows& rows);
void lips_split_settings(SettingRows& rows);  // [lips.split]
void lips_layer_settings(SettingRows& rows);  // all of the lips', as LayerInfo::settings
void blink_layer_settings(SettingRows& rows); // [blink]
void brows_layer_settings(SettingRows& rows); // [brows]

} // namespace fapgen::synth::settings
