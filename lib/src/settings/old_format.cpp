#include "old_format.hpp"

#include <array>
#include <fmt/format.h>
#include <vector>

namespace fapgen::synth::settings {
namespace {

// Each setting of fapgen 0.1's INI file and its TOML key now. The four point sections are
// [point1] ... [point4], each with the same keys, now [head.point1] ... [head.point4].
struct OldSetting {
    std::string_view section, key, new_key;
};
constexpr std::array<OldSetting, 11> kOldSettings{{
    {"interpolation", "power", "head.interpolation_power"},
    {"gain", "au_per_face_height", "head.gain_au_per_face_height"},
    {"stress", "lexicon", "annotation.stress_lexicon"},
    {"tones", "yue_falling", "head.falling_tones_yue"},
    {"tones", "cmn_falling", "head.falling_tones_cmn"},
    {"random", "amp_min", "head.random.amp_min"},
    {"random", "amp_max", "head.random.amp_max"},
    {"random", "avg", "head.random.avg"},
    {"blend", "slope_limit", "head.blend.slope_limit"},
    {"blend", "peak_margin", "head.blend.peak_margin"},
    // [timing] nominal_syllable and [rng] seed are unchanged.
    {"timing", "nominal_syllable", "timing.nominal_syllable"},
}};
constexpr std::array<std::string_view, 5> kOldPointKeys{"pleasure", "arousal", "amp_min", "amp_max",
                                                        "avg"};

bool is_old_point(std::string_view name) {
    return name.size() == 6 && name.starts_with("point") && name[5] >= '1' && name[5] <= '4';
}

std::string_view trim(std::string_view s) {
    std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    std::size_t last = s.find_last_not_of(" \t");
    return s.substr(first, last - first + 1);
}

} // namespace

bool is_old_section(std::string_view name) {
    if (is_old_point(name)) return true;
    for (const OldSetting& s : kOldSettings)
        if (s.section == name && !s.new_key.starts_with(std::string(name) + ".")) return true;
    return false;
}

std::string old_format_message(std::string_view section, std::string_view key) {
    std::string renamed;
    if (is_old_point(section)) {
        renamed = fmt::format("[{0}] is now [head.{0}], with the same keys", section);
    } else {
        std::vector<std::string> renames;
        for (const OldSetting& s : kOldSettings)
            if (s.section == section && (key.empty() || s.key == key))
                renames.push_back(fmt::format("{}.{} is now {}", s.section, s.key, s.new_key));
        renamed = fmt::format("{}", fmt::join(renames, ", "));
    }
    std::string found = key.empty() ? fmt::format("the INI section [{}]", section)
                                    : fmt::format("the INI setting {}.{}", section, key);
    return fmt::format("expected a TOML model file, found {} of fapgen 0.1: the model file is "
                       "TOML now, and `fapgen model` prints the new form to copy the values "
                       "into (strings in quotes, lists as [\"最\", \"極\"]); {}",
                       found, renamed.empty() ? "run `fapgen model` for the new keys" : renamed);
}

std::optional<OldFormatLine> find_old_format_line(std::string_view text) {
    std::string_view section;
    std::size_t number = 0;
    for (std::size_t start = 0; start <= text.size();) {
        ++number;
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string_view::npos || line[first] == '#') continue;
        auto column_of = [&](std::string_view part) {
            return static_cast<std::size_t>(part.data() - line.data()) + 1;
        };
        if (line[first] == '[') {
            if (line.substr(first, 2) == "[[") {
                section = {};
                continue;
            }
            std::string_view inside = line.substr(first + 1);
            section = trim(inside.substr(0, inside.find(']')));
            if (is_old_section(section))
                return OldFormatLine{number, column_of(section), section.size(),
                                     std::string(section), ""};
        } else if (std::size_t eq = line.find('='); eq != std::string_view::npos) {
            // Outside any section, fapgen 0.1 also read `section.key = value`.
            std::string_view key = trim(line.substr(first, eq - first));
            std::size_t dot = key.find('.');
            if (!section.empty() || dot == std::string_view::npos) continue;
            std::string_view old = trim(key.substr(0, dot));
            if (is_old_section(old))
                return OldFormatLine{number, column_of(key), key.size(), std::string(old),
                                     std::string(trim(key.substr(dot + 1)))};
        }
    }
    return std::nullopt;
}

} // namespace fapgen::synth::settings
