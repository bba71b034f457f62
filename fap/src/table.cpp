#include "fapgen/fap/table.hpp"

#include <cassert>
#include <charconv>

namespace fapgen::fap {
namespace {

constexpr std::array<UnitInfo, 7> kUnits{{
    {Unit::none, "-", "high-level parameter, no unit"},
    {Unit::MNS, "MNS", "mouth-nose separation / 1024"},
    {Unit::MW, "MW", "mouth width / 1024"},
    {Unit::ENS, "ENS", "eye-nose separation / 1024"},
    {Unit::ES, "ES", "eye separation / 1024"},
    {Unit::IRISD, "IRISD", "iris diameter / 1024"},
    {Unit::AU, "AU", "angle unit, 1e-5 rad"},
}};

constexpr bool U = false;
constexpr bool B = true;
using enum Unit;

constexpr std::array<FapInfo, kFapCount> kFaps{{
    {1, "viseme", none, U, "", 1, 1},
    {2, "expression", none, U, "", 1, 1},
    {3, "open_jaw", MNS, U, "down", 2, 4},
    {4, "lower_t_midlip", MNS, B, "down", 2, 2},
    {5, "raise_b_midlip", MNS, B, "up", 2, 2},
    {6, "stretch_l_cornerlip", MW, B, "left", 2, 2},
    {7, "stretch_r_cornerlip", MW, B, "right", 2, 2},
    {8, "lower_t_lip_lm", MNS, B, "down", 2, 2},
    {9, "lower_t_lip_rm", MNS, B, "down", 2, 2},
    {10, "raise_b_lip_lm", MNS, B, "up", 2, 2},
    {11, "raise_b_lip_rm", MNS, B, "up", 2, 2},
    {12, "raise_l_cornerlip", MNS, B, "up", 2, 2},
    {13, "raise_r_cornerlip", MNS, B, "up", 2, 2},
    {14, "thrust_jaw", MNS, U, "forward", 2, 1},
    {15, "shift_jaw", MW, B, "right", 2, 1},
    {16, "push_b_lip", MNS, B, "forward", 2, 1},
    {17, "push_t_lip", MNS, B, "forward", 2, 1},
    {18, "depress_chin", MNS, B, "up", 2, 1},
    {19, "close_t_l_eyelid", IRISD, B, "down", 3, 1},
    {20, "close_t_r_eyelid", IRISD, B, "down", 3, 1},
    {21, "close_b_l_eyelid", IRISD, B, "up", 3, 1},
    {22, "close_b_r_eyelid", IRISD, B, "up", 3, 1},
    {23, "yaw_l_eyeball", AU, B, "left", 3, 128},
    {24, "yaw_r_eyeball", AU, B, "left", 3, 128},
    {25, "pitch_l_eyeball", AU, B, "down", 3, 128},
    {26, "pitch_r_eyeball", AU, B, "down", 3, 128},
    {27, "thrust_l_eyeball", ES, B, "forward", 3, 1},
    {28, "thrust_r_eyeball", ES, B, "forward", 3, 1},
    {29, "dilate_l_pupil", IRISD, B, "growing", 3, 1},
    {30, "dilate_r_pupil", IRISD, B, "growing", 3, 1},
    {31, "raise_l_i_eyebrow", ENS, B, "up", 4, 2},
    {32, "raise_r_i_eyebrow", ENS, B, "up", 4, 2},
    {33, "raise_l_m_eyebrow", ENS, B, "up", 4, 2},
    {34, "raise_r_m_eyebrow", ENS, B, "up", 4, 2},
    {35, "raise_l_o_eyebrow", ENS, B, "up", 4, 2},
    {36, "raise_r_o_eyebrow", ENS, B, "up", 4, 2},
    {37, "squeeze_l_eyebrow", ES, B, "right", 4, 1},
    {38, "squeeze_r_eyebrow", ES, B, "left", 4, 1},
    {39, "puff_l_cheek", ES, B, "left", 5, 2},
    {40, "puff_r_cheek", ES, B, "right", 5, 2},
    {41, "lift_l_cheek", ENS, U, "up", 5, 2},
    {42, "lift_r_cheek", ENS, U, "up", 5, 2},
    {43, "shift_tongue_tip", MW, B, "right", 6, 1},
    {44, "raise_tongue_tip", MNS, B, "up", 6, 1},
    {45, "thrust_tongue_tip", MW, B, "forward", 6, 1},
    {46, "raise_tongue", MNS, B, "up", 6, 1},
    {47, "tongue_roll", AU, U, "concave upward", 6, 512},
    {48, "head_pitch", AU, B, "down", 7, 170},
    {49, "head_yaw", AU, B, "left", 7, 170},
    {50, "head_roll", AU, B, "right", 7, 170},
    {51, "lower_t_midlip_o", MNS, B, "down", 8, 2},
    {52, "raise_b_midlip_o", MNS, B, "up", 8, 2},
    {53, "stretch_l_cornerlip_o", MW, B, "left", 8, 2},
    {54, "stretch_r_cornerlip_o", MW, B, "right", 8, 2},
    {55, "lower_t_lip_lm_o", MNS, B, "down", 8, 2},
    {56, "lower_t_lip_rm_o", MNS, B, "down", 8, 2},
    {57, "raise_b_lip_lm_o", MNS, B, "up", 8, 2},
    {58, "raise_b_lip_rm_o", MNS, B, "up", 8, 2},
    {59, "raise_l_cornerlip_o", MNS, B, "up", 8, 2},
    {60, "raise_r_cornerlip_o", MNS, B, "up", 8, 2},
    {61, "stretch_l_nose", ENS, B, "left", 9, 1},
    {62, "stretch_r_nose", ENS, B, "right", 9, 1},
    {63, "raise_nose", ENS, B, "up", 9, 1},
    {64, "bend_nose", ENS, B, "right", 9, 1},
    {65, "raise_l_ear", ENS, B, "up", 10, 1},
    {66, "raise_r_ear", ENS, B, "up", 10, 1},
    {67, "pull_l_ear", ENS, B, "left", 10, 1},
    {68, "pull_r_ear", ENS, B, "right", 10, 1},
}};

constexpr bool table_is_dense() {
    for (int i = 0; i < kFapCount; ++i)
        if (kFaps[i].number != i + 1) return false;
    return true;
}
static_assert(table_is_dense(), "FAP table rows must be numbered 1..68 in order");

} // namespace

std::span<const UnitInfo> unit_table() {
    return kUnits;
}

const UnitInfo& unit_info(Unit unit) {
    return kUnits[static_cast<std::size_t>(unit)];
}

std::span<const FapInfo, kFapCount> fap_table() {
    return kFaps;
}

const FapInfo& fap_info(int number) {
    assert(number >= 1 && number <= kFapCount);
    return kFaps[static_cast<std::size_t>(number - 1)];
}

std::optional<int> find_fap(std::string_view text) {
    int number = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (ec == std::errc{} && end == text.data() + text.size())
        return number >= 1 && number <= kFapCount ? std::optional<int>(number) : std::nullopt;
    for (const FapInfo& fap : kFaps)
        if (fap.name == text) return fap.number;
    return std::nullopt;
}

} // namespace fapgen::fap
