// The head-movement model of Zhang, Wu, Meng and Cai, with every number a setting whose default
// is the paper's value (or fapgen's decision where the paper is silent), and the enums that select
// what it does.
#pragma once

#include "fapgen/synth/blink/settings.hpp"
#include "fapgen/synth/brows/settings.hpp"
#include "fapgen/synth/lips/coarticulation.hpp"
#include "fapgen/synth/lips/syllable_split.hpp"
#include "fapgen/synth/timing.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

// --lang: the romanisation of the syllables and which of its tones fall.
enum class Language : std::uint8_t { yue, cmn };

struct LanguageInfo {
    Language language;
    std::string_view key;  // as given to --lang
    std::string_view name; // for help and messages
    std::string_view romanisation;
    std::string_view tones; // the tone digits a syllable may end in
};

std::span<const LanguageInfo> language_table();
const LanguageInfo& language_info(Language language);
std::optional<Language> find_language(std::string_view key);

// --head: the three conditions of the paper's perceptual evaluation.
enum class HeadMode : std::uint8_t { prosodic, random, none };

struct HeadModeInfo {
    HeadMode mode;
    std::string_view key;         // as given to --head
    std::string_view description; // for help text
};

std::span<const HeadModeInfo> head_mode_table();
const HeadModeInfo& head_mode_info(HeadMode mode);
std::optional<HeadMode> find_head_mode(std::string_view key);

// Why a syllable carries a PW's peak (the paper's three rules, Table 4's columns, and the
// random baseline).
enum class PeakRule : std::uint8_t { stressed, falling_tone, first, other };

struct PeakRuleInfo {
    PeakRule rule;
    std::string_view key;     // "stressed", "falling-tone", "first", "other"
    std::string_view display; // Table 4's column heading
};

std::span<const PeakRuleInfo> peak_rule_table();
const PeakRuleInfo& peak_rule_info(PeakRule rule);

// One measured (P,A) combination of Table 5.
struct ExpressivityPoint {
    double pleasure = 0;
    double arousal = 0;
    double amp_min = 0; // Amp is drawn uniformly in [amp_min, amp_max]
    double amp_max = 0;
    double avg = 0; // the sine's mean, in face heights, downward positive
    bool operator==(const ExpressivityPoint&) const = default;
};

// What the model uses for one PW's (P,A).
struct Expressivity {
    double amp_min = 0;
    double amp_max = 0;
    double avg = 0;
};

struct ModelSettings {
    std::array<ExpressivityPoint, 4> points{{
        {0.0, 0.0, 0.025, 0.053, -0.004},
        {0.0, 0.5, 0.033, 0.082, -0.025},
        {1.0, 0.5, 0.031, 0.087, -0.015},
        {1.0, 1.0, 0.043, 0.118, -0.012},
    }};
    // Inverse-distance weighting power for (P,A) between the measured points.
    double interpolation_power = 2.0;
    // head_pitch angle units per face height of y (0.5 rad).
    double gain_au_per_face_height = 50'000.0;
    // Duration of a syllable when no timing is given.
    Ticks nominal_syllable = 2 * kTicksPerSecond / 10;
    // Superlatives whose characters stress their syllables (UTF-8, one entry per word).
    std::vector<std::string> stress_lexicon{"最", "極", "极", "很", "非常"};
    // Falling tones, per language (tone digits).
    std::string falling_tones_yue = "4";
    std::string falling_tones_cmn = "4";
    // --head random: Amp from the union of the Table 5 ranges, fixed Avg.
    double random_amp_min = 0.025;
    double random_amp_max = 0.118;
    double random_avg = -0.019;
    // Fraction of the model's steepest slope a blended frame step may use.
    double blend_slope_limit = 1.0;
    // Junctions stay this far (face heights) below both peaks, so that each PW's lowest point
    // stays on its peak frame after rounding to integer AU.
    double blend_peak_margin = 0.001;
    std::uint64_t seed = 1;
    // The lip layer: targets, coarticulation and hard rules (docs/lips.md), and how syllables
    // are split into parts when the timing has no phones (docs/phone-sets.md).
    lips::LipSettings lips;
    lips::SyllableSplitSettings syllable_split;
    // The blinks and the brow raises of the living face (docs/face.md).
    blink::BlinkSettings blink;
    brows::BrowSettings brows;

    bool operator==(const ModelSettings&) const = default;
    const std::string& falling_tones(Language language) const {
        return language == Language::yue ? falling_tones_yue : falling_tones_cmn;
    }
};

// Amp range and Avg for a (P,A) in [0,1]²: exact at the measured points, inverse-distance
// weighted between them (see docs/model.md).
Expressivity expressivity_at(const ModelSettings& settings, double pleasure, double arousal);

// The settings as a model file (`fapgen model`, `--model FILE`): fapgen/synth/settings.hpp.

} // namespace fapgen::synth
