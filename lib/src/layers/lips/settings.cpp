// The lip layer's sections: [lips.targets.<viseme>], [lips.dominance], [lips.dominance.<class>.
// <group>], [lips.closure], [lips.labiodental], [lips.pause], [lips.lead], [lips.outer_lower_lip]
// and [lips.split]. The keys follow the names check_lip_settings gives them.
#include "fapgen/synth/lips/visemes.hpp"
#include "settings/setting_rows.hpp"

#include <fmt/format.h>

namespace fapgen::synth::settings {
namespace {

// Whole numbers of frames, stored as int.
template <class Field>
SettingInfo frames_setting(std::string table, std::string name, std::string source, double low,
                           double high, std::string reason, Field field) {
    SettingInfo row;
    row.table = std::move(table);
    row.name = std::move(name);
    row.source = std::move(source);
    row.kind = SettingKind::whole_number;
    row.range = closed(low, high, "frames", std::move(reason));
    row.get = [field](const ModelSettings& s) {
        return SettingValue(static_cast<std::int64_t>(field(s)));
    };
    row.set = [field](ModelSettings& s, const SettingValue& v) -> std::optional<std::string> {
        field(s) = static_cast<int>(std::get<std::int64_t>(v));
        return std::nullopt;
    };
    return row;
}

// Durations, written in milliseconds, stored as ticks.
template <class Field>
SettingInfo ms_setting(std::string table, std::string name, std::string source, SettingRange range,
                       Field field) {
    SettingInfo row;
    row.table = std::move(table);
    row.name = std::move(name);
    row.source = std::move(source);
    row.kind = SettingKind::number;
    row.range = std::move(range);
    row.get = [field](const ModelSettings& s) {
        return SettingValue(static_cast<double>(field(s)) / kTicksPerMillisecond);
    };
    row.set = [field](ModelSettings& s, const SettingValue& v) -> std::optional<std::string> {
        field(s) = std::llround(std::get<double>(v) * kTicksPerMillisecond);
        return std::nullopt;
    };
    return row;
}

// Why each target parameter has the default it has (docs/lips.md, "Targets").
constexpr std::array<std::string_view, 7> kTargetSources{
    "fapgen decision: jaw by the viseme's openness, 260 on the open vowel",
    "fapgen decision: upper lip, -0.15 x jaw on open shapes (Greta's lip data); + presses",
    "fapgen decision: lower lip, -1.2 x jaw on open shapes (Xface's streams); + presses",
    "fapgen decision: mouth width, signs and proportions of Greta's lip data",
    "fapgen decision: corner lift, small on e and i",
    "fapgen decision: lower-lip protrusion; f v retract it (Greta: -161)",
    "fapgen decision: upper-lip protrusion, rounded visemes (Greta's u: 98)",
};

SettingRange target_range(std::string_view unit) {
    return closed(-1000, 1000, std::string(unit),
                  "1000 units (a whole mouth-nose separation or mouth width) moves a lip off any "
                  "face");
}

} // namespace

void lips_target_settings(SettingRows& rows, std::size_t viseme) {
    const auto& info = lips::viseme_table()[viseme];
    const std::string table = fmt::format("lips.targets.{}", info.key);
    for (std::size_t p = 0; p < lips::kLipTargetParams.size(); ++p) {
        const lips::LipTargetInfo& param = lips::kLipTargetParams[p];
        rows.push_back(number_setting(
            table, std::string(param.key),
            fmt::format("{} (FAP {}, {})", kTargetSources[p], param.faps, info.phones),
            target_range(param.unit), [ viseme, member = param.member ](auto& s) -> auto& {
                return s.lips.targets[viseme].*member;
            }));
    }
}

void lips_dominance_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "lips.dominance", "exponent",
        "Cohen & Massaro (1993): c on the distance; 1, the exponential of common practice",
        closed(0.5, 4, "", "1 is exponential, 2 Gaussian; beyond 4 a shape is a step"),
        [](auto& s) -> auto& { return s.lips.dominance_exponent; }));
    rows.push_back(ms_setting(
        "lips.dominance", "window",
        "fapgen decision: a shape pulls this far outside its interval (past 200 ms of "
        "anticipation)",
        closed(10, 2000, "ms",
               "a pull shorter than 10 ms or longer than 2 s is not coarticulation"),
        [](auto& s) -> auto& { return s.lips.window; }));
}

void lips_class_dominance_settings(SettingRows& rows, std::size_t phone_class, std::size_t group) {
    const auto& c = lips::phone_class_table()[phone_class];
    const auto& g = lips::lip_group_table()[group];
    const std::string table = fmt::format("lips.dominance.{}.{}", c.key, g.key);
    const std::string about = fmt::format("{} on {} (FAPs {})", c.description, g.key, g.faps);
    auto dominance = [ phone_class, group ](auto& s) -> auto& {
        return s.lips.dominance[phone_class][group];
    };
    rows.push_back(number_setting(
        table, "alpha", "Cohen-Massaro practice: how strongly " + about + " hold their targets",
        open_low(0, 1000, "", "a dominance is positive; beyond 1000 it is a typing error"),
        [dominance](auto& s) -> auto& { return dominance(s).alpha; }));
    rows.push_back(number_setting(
        table, "theta_before", "Cohen-Massaro practice: anticipation rate of " + about,
        open_low(0, 10000, "1/s", "a rate is positive; beyond 10000/s it is a typing error"),
        [dominance](auto& s) -> auto& { return dominance(s).theta_before; }));
    rows.push_back(number_setting(
        table, "theta_after", "Cohen-Massaro practice: carry-over rate of " + about,
        open_low(0, 10000, "1/s", "a rate is positive; beyond 10000/s it is a typing error"),
        [dominance](auto& s) -> auto& { return dominance(s).theta_after; }));
}

void lips_rule_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "lips.closure", "margin",
        "fapgen decision: FAP 4 + FAP 5 >= FAP 3 + margin at p b m, lips meet on every player",
        closed(0, 1000, "MNS", "a negative margin would let the lips stay apart"),
        [](auto& s) -> auto& { return s.lips.closure_margin; }));
    rows.push_back(frames_setting(
        "lips.closure", "frames",
        "fapgen decision: closure frames per bilabial, however short (a 10 ms p)", 1, 100,
        "a bilabial closes for at least one frame",
        [](auto& s) -> auto& { return s.lips.closure_frames; }));
    rows.push_back(frames_setting(
        "lips.closure", "long_frames",
        "fapgen decision: closure frames when phone and preceding gap last long_min (Rhubarb: "
        "80 ms registers)",
        1, 100, "at least lips.closure.frames",
        [](auto& s) -> auto& { return s.lips.long_closure_frames; }));
    rows.push_back(ms_setting(
        "lips.closure", "long_min",
        "fapgen decision: espeak-ng's gaps before stops run 32-39 ms; with the phone, 60 ms",
        closed(0, 10000, "ms", "a phone and its gap of more than 10 s are not speech"),
        [](auto& s) -> auto& { return s.lips.long_closure_min; }));
    rows.push_back(frames_setting(
        "lips.closure", "final_hold_frames",
        "fapgen decision: a final -p (unreleased in Cantonese) stays closed into the pause", 0, 100,
        "frames of the following pause",
        [](auto& s) -> auto& { return s.lips.final_closure_hold_frames; }));
    rows.push_back(number_setting(
        "lips.labiodental", "push_b_max",
        "fapgen decision: FAP 16 at most this at f v, the lower lip under the upper teeth",
        closed(-1000, 0, "MNS", "the lower lip is pulled back, never pushed forward"),
        [](auto& s) -> auto& { return s.lips.labiodental_push_b_max; }));
    rows.push_back(frames_setting(
        "lips.pause", "closed_min_frames",
        "Rhubarb: shapes hold through pauses under 120 ms (3 frames at 25 fps); longer close", 3,
        1000, "a closed pause keeps its first and last frames",
        [](auto& s) -> auto& { return s.lips.closed_pause_min_frames; }));
    rows.push_back(number_setting(
        "lips.lead", "frames",
        "ITU-R BT.1359: the mouth may lead the sound (noticed from 45 ms of sound lead), never lag",
        closed(0, 1, "frames", "the mouth leads the sound by at most a frame, never lags it"),
        [](auto& s) -> auto& { return s.lips.lead_frames; }));
    rows.push_back(number_setting(
        "lips.vowel", "apex_share",
        "fapgen decision, as Greta's vowel apex keys: a vowel's centre frame is at least this "
        "open",
        closed(0, 1, "", "0 leaves the blend alone, 1 opens every vowel fully at its centre"),
        [](auto& s) -> auto& { return s.lips.vowel_apex_share; }));
    rows.push_back(number_setting(
        "lips.outer_lower_lip", "share",
        "Greta's lip-to-FAP rule: outer lower lip (52, 57, 58) moves half the inner (5)",
        closed(0, 2, "", "the outer contour moves with the inner one, at most twice as far"),
        [](auto& s) -> auto& { return s.lips.outer_lower_lip_share; }));
}

void lips_split_settings(SettingRows& rows) {
    const std::string table = "lips.split";
    auto initial = [&](std::string name, std::string what, auto field) {
        rows.push_back(number_setting(
            table, std::move(name),
            "espeak-ng's measured initials and VOT facts (docs/phone-sets.md): " + what,
            closed(0, 500, "ms", "an initial of more than half a second is not speech"), field));
    };
    initial(
        "unaspirated_stop_ms", "b d g",
        [](auto& s) -> auto& { return s.syllable_split.unaspirated_stop_ms; });
    initial(
        "aspirated_stop_ms", "p t k",
        [](auto& s) -> auto& { return s.syllable_split.aspirated_stop_ms; });
    initial(
        "nasal_ms", "m n ng", [](auto& s) -> auto& { return s.syllable_split.nasal_ms; });
    initial(
        "lateral_ms", "l", [](auto& s) -> auto& { return s.syllable_split.lateral_ms; });
    initial(
        "fricative_ms", "f s h, Pinyin sh x",
        [](auto& s) -> auto& { return s.syllable_split.fricative_ms; });
    initial(
        "retroflex_r_ms", "Pinyin r",
        [](auto& s) -> auto& { return s.syllable_split.retroflex_r_ms; });
    initial(
        "unaspirated_affricate_ms", "z, Pinyin zh j",
        [](auto& s) -> auto& { return s.syllable_split.unaspirated_affricate_ms; });
    initial(
        "aspirated_affricate_ms", "c, Pinyin ch q",
        [](auto& s) -> auto& { return s.syllable_split.aspirated_affricate_ms; });
    initial(
        "glide_ms", "Jyutping j w", [](auto& s) -> auto& { return s.syllable_split.glide_ms; });
    initial(
        "labialisation_ms", "the w of gw kw",
        [](auto& s) -> auto& { return s.syllable_split.labialisation_ms; });
    rows.push_back(number_setting(
        table, "reference_syllable_ms",
        "fapgen decision: the syllable length the initial durations are given for",
        open_low(0, 2000, "ms", "a syllable of more than 2 s is not speech"),
        [](auto& s) -> auto& { return s.syllable_split.reference_syllable_ms; }));
    auto share = [&](std::string name, std::string source, auto field) {
        rows.push_back(number_setting(table, std::move(name), std::move(source),
                                      closed(0, 1, "", "a share of the syllable or final"), field));
    };
    rows.push_back(number_setting(
        table, "min_scale", "no initial-final compensation (Mandarin, Cantonese corpora)",
        open_low(0, 5, "", "initials scale with their syllable within the clamp"),
        [](auto& s) -> auto& { return s.syllable_split.min_scale; }));
    rows.push_back(number_setting(
        table, "max_scale", "no initial-final compensation (Mandarin, Cantonese corpora)",
        open_low(0, 5, "", "initials scale with their syllable within the clamp"),
        [](auto& s) -> auto& { return s.syllable_split.max_scale; }));
    share(
        "max_initial_share", "fapgen decision: never a half split",
        [](auto& s) -> auto& { return s.syllable_split.max_initial_share; });
    rows.push_back(number_setting(
        table, "bilabial_min_frames", "fapgen decision: p b m last at least a frame",
        closed(0, 10, "frames", "a closure shorter than a frame can fall between samples"),
        [](auto& s) -> auto& { return s.syllable_split.bilabial_min_frames; }));
    share(
        "coda_share", "Lee (Speech Prosody 2012): the rime timed as one unit, 65/35",
        [](auto& s) -> auto& { return s.syllable_split.coda_share; });
    share(
        "stop_coda_share", "Zhang (2022): stop syllables are shorter",
        [](auto& s) -> auto& { return s.syllable_split.stop_coda_share; });
    share(
        "medial_share", "fapgen decision: a Mandarin medial, 55 ms at 220 ms",
        [](auto& s) -> auto& { return s.syllable_split.medial_share; });
    share(
        "diphthong_first_share", "Rhubarb: diphthongs split 60/40",
        [](auto& s) -> auto& { return s.syllable_split.diphthong_first_share; });
    const std::array<std::string, 3> parts{"medial", "nucleus", "offglide"};
    for (std::size_t i = 0; i < 3; ++i)
        share(
            "triphthong_" + parts[i] + "_share",
            "fapgen decision: triphthongs 25/45/30", [i](auto& s) -> auto& {
                return s.syllable_split.triphthong_shares[i];
            });
}

void lips_layer_settings(SettingRows& rows) {
    for (std::size_t v = 0; v < lips::kVisemeCount; ++v)
        lips_target_settings(rows, v);
    lips_dominance_settings(rows);
    for (std::size_t c = 0; c < lips::kPhoneClassCount; ++c)
        for (std::size_t g = 0; g < lips::kLipGroupCount; ++g)
            lips_class_dominance_settings(rows, c, g);
    lips_rule_settings(rows);
    lips_split_settings(rows);
}

} // namespace fapgen::synth::settings
