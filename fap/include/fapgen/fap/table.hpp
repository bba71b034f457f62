// The 68 MPEG-4 facial animation parameters and their units: one table that drives parsing,
// messages, help text and `fapgen info`.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string_view>

namespace fapgen::fap {

inline constexpr int kFapCount = 68;
inline constexpr int kVisemeFap = 1;
inline constexpr int kExpressionFap = 2;
inline constexpr int kHeadPitchFap = 48;
inline constexpr int kVisemeFieldCount = 4;
inline constexpr int kExpressionFieldCount = 6;

// FAP units. Each distance unit is a neutral-face distance divided by 1024; AU is 1e-5 rad.
enum class Unit { none, MNS, MW, ENS, ES, IRISD, AU };

struct UnitInfo {
    Unit unit;
    std::string_view key;
    std::string_view description;
};

std::span<const UnitInfo> unit_table();
const UnitInfo& unit_info(Unit unit);

struct FapInfo {
    int number;                // 1..68
    std::string_view name;     // e.g. "head_pitch"
    Unit unit;                 // Unit::none for the high-level FAPs 1 and 2
    bool bidirectional;        // B (true) or U (false); false for FAPs 1 and 2
    std::string_view positive; // direction of positive motion, empty for FAPs 1 and 2
    int group;                 // FAP group 1..10
    int quantiser_step;        // step used by FBA coders
};

std::span<const FapInfo, kFapCount> fap_table();

// FAP by number; number must be in 1..68.
const FapInfo& fap_info(int number);

// FAP by name ("head_pitch") or by number as text ("48").
std::optional<int> find_fap(std::string_view name_or_number);

// Degrees for a value in angle units.
constexpr double au_to_degrees(double au) {
    return au * 1e-5 * 180.0 / 3.14159265358979323846;
}

} // namespace fapgen::fap
