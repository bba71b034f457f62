#include "fapgen/synth/model.hpp"

#include <array>
#include <cmath>

namespace fapgen::synth {
namespace {

constexpr std::array<LanguageInfo, 2> kLanguages{{
    {Language::yue, "yue", "Cantonese", "Jyutping", "123456"},
    {Language::cmn, "cmn", "Mandarin", "Pinyin", "12345"},
}};

constexpr std::array<HeadModeInfo, 3> kHeadModes{{
    {HeadMode::prosodic, "prosodic",
     "the paper's model: Amp and Avg by (P,A), peak by the stress/tone/first rules (session III)"},
    {HeadMode::random, "random",
     "Eq. 1 without (P,A) modulation or peak rules: Amp from all ranges, peak anywhere (session "
     "II)"},
    {HeadMode::none, "none", "no head movement: lips only (session I)"},
}};

constexpr std::array<PeakRuleInfo, 4> kPeakRules{{
    {PeakRule::stressed, "stressed", "stressed syllable"},
    {PeakRule::falling_tone, "falling-tone", "syllable with falling tone"},
    {PeakRule::first, "first", "first syllable"},
    {PeakRule::other, "other", "others"},
}};

template <class Table, class Key>
auto find_key(const Table& table, std::string_view key, Key member) {
    for (const auto& row : table)
        if (row.key == key) return std::optional(row.*member);
    return std::optional<std::remove_cvref_t<decltype(table[0].*member)>>();
}

} // namespace

std::span<const LanguageInfo> language_table() {
    return kLanguages;
}
const LanguageInfo& language_info(Language language) {
    return kLanguages[static_cast<std::size_t>(language)];
}
std::optional<Language> find_language(std::string_view key) {
    return find_key(kLanguages, key, &LanguageInfo::language);
}

std::span<const HeadModeInfo> head_mode_table() {
    return kHeadModes;
}
const HeadModeInfo& head_mode_info(HeadMode mode) {
    return kHeadModes[static_cast<std::size_t>(mode)];
}
std::optional<HeadMode> find_head_mode(std::string_view key) {
    return find_key(kHeadModes, key, &HeadModeInfo::mode);
}

std::span<const PeakRuleInfo> peak_rule_table() {
    return kPeakRules;
}
const PeakRuleInfo& peak_rule_info(PeakRule rule) {
    return kPeakRules[static_cast<std::size_t>(rule)];
}

Expressivity expressivity_at(const ModelSettings& settings, double pleasure, double arousal) {
    std::array<PaValues<3>, std::tuple_size_v<decltype(settings.points)>> points;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ExpressivityPoint& p = settings.points[i];
        points[i] = {p.pleasure, p.arousal, {p.amp_min, p.amp_max, p.avg}};
    }
    const auto v = interpolate_pa<3>(points, settings.interpolation_power, pleasure, arousal);
    return {v[0], v[1], v[2]};
}

} // namespace fapgen::synth
