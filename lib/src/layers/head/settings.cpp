// The head layer's sections: [head], [head.point1] ... [head.point4], [head.random],
// [head.blend].
#include "settings/setting_rows.hpp"

#include <array>
#include <fmt/format.h>

namespace fapgen::synth::settings {
namespace {

// Amp and Avg are in face heights of y; the ranges keep every nod a nod.
SettingRange amp_range() {
    return closed(0, 0.5, "face heights",
                  "a nod of half a face height (0.25 rad at the default gain) is four times "
                  "Table 5's largest Amp, 0.118");
}
SettingRange avg_range() {
    return closed(-0.5, 0.5, "face heights",
                  "a mean position beyond half a face height (0.25 rad) is a tilted head, not "
                  "Table 3's averages (-0.004 to -0.025)");
}

template <Language L>
SettingInfo tones_setting(std::string name, std::string source) {
    SettingInfo row;
    row.table = "head";
    row.name = std::move(name);
    row.source = std::move(source);
    row.kind = SettingKind::text;
    row.get = [](const ModelSettings& s) { return SettingValue(s.falling_tones(L)); };
    row.set = [](ModelSettings& s, const SettingValue& v) -> std::optional<std::string> {
        const std::string& text = std::get<std::string>(v);
        const LanguageInfo& language = language_info(L);
        std::string tones;
        for (char c : text) {
            if (c == ' ' || c == ',') continue;
            if (language.tones.find(c) == std::string_view::npos)
                return fmt::format("expected {} tone digits ({}), found \"{}\"",
                                   language.romanisation, language.tones, text);
            tones += c;
        }
        (L == Language::yue ? s.falling_tones_yue : s.falling_tones_cmn) = tones;
        return std::nullopt;
    };
    return row;
}

} // namespace

void head_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "head", "gain_au_per_face_height",
        "fapgen decision: head_pitch AU per face height of y (0.5 rad), as the authors' "
        "implementation",
        open_low(0, 1e6, "AU per face height",
                 "head_pitch keeps y's sign (down is positive), and 10^6 AU (10 rad) per face "
                 "height is beyond any head"),
        [](auto& s) -> auto& { return s.gain_au_per_face_height; }));
    rows.push_back(number_setting(
        "head", "interpolation_power",
        "fapgen decision (other (P,A) interpolated): inverse-distance weighting power",
        open_low(0, 16, "",
                 "a weight must fall with distance, and beyond 16 the nearest point alone "
                 "decides while the weights leave the range of a double"),
        [](auto& s) -> auto& { return s.interpolation_power; }));
    rows.push_back(
        tones_setting<Language::yue>("falling_tones_yue", "Jyutping tone 4 (contour 21) falls"));
    rows.push_back(
        tones_setting<Language::cmn>("falling_tones_cmn", "Pinyin tone 4 (contour 51) falls"));
}

void head_point_settings(SettingRows& rows, std::size_t point) {
    // Table 3's mean and std behind each Table 5 range, quoted in the comments.
    constexpr std::array<const char*, 4> kPair{"(0,0)", "(0,0.5)", "(1,0.5)", "(1,1)"};
    constexpr std::array<const char*, 4> kAmpStats{"0.039, std 0.014", "0.058, std 0.025",
                                                   "0.059, std 0.028", "0.081, std 0.037"};
    std::string table = fmt::format("head.point{}", point + 1);
    std::string row = fmt::format("Table 5 row {}", kPair.at(point));
    SettingRange pa = closed(0, 1, "", "P and A of an annotation are in [0, 1]");
    rows.push_back(number_setting(
        table, "pleasure", row + ": P of a measured combination (Table 1)",
        pa, [point](auto& s) -> auto& { return s.points[point].pleasure; }));
    rows.push_back(number_setting(
        table, "arousal", row + ": A of a measured combination (Table 1)",
        pa, [point](auto& s) -> auto& { return s.points[point].arousal; }));
    rows.push_back(number_setting(
        table, "amp_min",
        row + ": Amp range low end (Table 3 amplitude mean " + kAmpStats[point] + ")",
        amp_range(), [point](auto& s) -> auto& { return s.points[point].amp_min; }));
    rows.push_back(number_setting(
        table, "amp_max",
        row + ": Amp range high end (Table 3 amplitude mean " + kAmpStats[point] + ")",
        amp_range(), [point](auto& s) -> auto& { return s.points[point].amp_max; }));
    rows.push_back(number_setting(
        table, "avg", row + ": Avg = Table 3 mean average position",
        avg_range(), [point](auto& s) -> auto& { return s.points[point].avg; }));
}

void head_random_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "head.random", "amp_min", "fapgen decision: union of the Table 5 Amp ranges", amp_range(),
        [](auto& s) -> auto& { return s.random_amp_min; }));
    rows.push_back(number_setting(
        "head.random", "amp_max", "fapgen decision: union of the Table 5 Amp ranges", amp_range(),
        [](auto& s) -> auto& { return s.random_amp_max; }));
    rows.push_back(number_setting(
        "head.random", "avg",
        "fapgen decision: Table 3 average positions weighted by Table 1 PW counts", avg_range(),
        [](auto& s) -> auto& { return s.random_avg; }));
}

void head_blend_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "head.blend", "slope_limit",
        "fapgen decision: share of the steepest slope Amp*2pi/duration of the two PWs a "
        "blended step may use",
        open_low(0, 1, "",
                 "a share of the nods' own steepest slope: more would make a blended step "
                 "steeper than any nod"),
        [](auto& s) -> auto& { return s.blend_slope_limit; }));
    rows.push_back(number_setting(
        "head.blend", "peak_margin",
        "fapgen decision: junctions stay this far below both peaks (50 AU), so each PW's "
        "lowest point stays its peak",
        closed(0, 0.05, "face heights",
               "twice the smallest Table 5 Amp (0.025): a larger margin would pull junctions "
               "far below the nods"),
        [](auto& s) -> auto& { return s.blend_peak_margin; }));
}

void head_layer_settings(SettingRows& rows) {
    head_settings(rows);
    for (std::size_t point = 0; point < ModelSettings{}.points.size(); ++point)
        head_point_settings(rows, point);
    head_random_settings(rows);
    head_blend_settings(rows);
}

} // namespace fapgen::synth::settings
