#include "fapgen/synth/model.hpp"

#include "text.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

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

std::optional<double> parse_signed(std::string_view s) {
    bool negative = !s.empty() && s.front() == '-';
    if (negative) s.remove_prefix(1);
    auto value = text::parse_decimal(s);
    if (!value) return std::nullopt;
    return negative ? -*value : *value;
}

std::string format_double(double value) {
    return fmt::format("{}", value);
}

// Accessors of the per-point fields, so one setter covers all four points.
using PointField = double ExpressivityPoint::*;
constexpr std::array<PointField, 5> kPointFields{
    &ExpressivityPoint::pleasure, &ExpressivityPoint::arousal, &ExpressivityPoint::amp_min,
    &ExpressivityPoint::amp_max, &ExpressivityPoint::avg};

// Index packs point and field: index = point * 8 + field.
std::string get_point(const ModelSettings& s, std::size_t index) {
    return format_double(s.points[index / 8].*kPointFields[index % 8]);
}
std::optional<std::string> set_point(ModelSettings& s, std::size_t index, std::string_view v) {
    auto value = parse_signed(v);
    if (!value) return fmt::format("expected a decimal number, found '{}'", v);
    s.points[index / 8].*kPointFields[index % 8] = *value;
    return std::nullopt;
}

template <double ModelSettings::*Member>
std::string get_double(const ModelSettings& s, std::size_t) {
    return format_double(s.*Member);
}
template <double ModelSettings::*Member>
std::optional<std::string> set_double(ModelSettings& s, std::size_t, std::string_view v) {
    auto value = parse_signed(v);
    if (!value) return fmt::format("expected a decimal number, found '{}'", v);
    s.*Member = *value;
    return std::nullopt;
}

std::string get_nominal(const ModelSettings& s, std::size_t) {
    return text::format_seconds(s.nominal_syllable);
}
std::optional<std::string> set_nominal(ModelSettings& s, std::size_t, std::string_view v) {
    auto ticks = text::parse_seconds(v);
    if (!ticks || *ticks <= 0)
        return fmt::format("expected a positive duration in seconds, found '{}'", v);
    s.nominal_syllable = *ticks;
    return std::nullopt;
}

std::string get_lexicon(const ModelSettings& s, std::size_t) {
    return fmt::format("{}", fmt::join(s.stress_lexicon, " "));
}
std::optional<std::string> set_lexicon(ModelSettings& s, std::size_t, std::string_view v) {
    s.stress_lexicon.clear();
    for (const text::Token& t : text::split_blank(v))
        s.stress_lexicon.emplace_back(t.text);
    return std::nullopt;
}

template <Language L>
std::string get_tones(const ModelSettings& s, std::size_t) {
    return s.falling_tones(L);
}
template <Language L>
std::optional<std::string> set_tones(ModelSettings& s, std::size_t, std::string_view v) {
    std::string tones;
    for (char c : v) {
        if (c == ' ' || c == ',') continue;
        if (language_info(L).tones.find(c) == std::string_view::npos)
            return fmt::format("expected {} tone digits ({}), found '{}'",
                               language_info(L).romanisation, language_info(L).tones, v);
        tones += c;
    }
    (L == Language::yue ? s.falling_tones_yue : s.falling_tones_cmn) = tones;
    return std::nullopt;
}

std::string get_seed(const ModelSettings& s, std::size_t) {
    return std::to_string(s.seed);
}
std::optional<std::string> set_seed(ModelSettings& s, std::size_t, std::string_view v) {
    std::uint64_t seed = 0;
    auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), seed);
    if (v.empty() || ec != std::errc{} || end != v.data() + v.size())
        return fmt::format("expected an unsigned integer seed, found '{}'", v);
    s.seed = seed;
    return std::nullopt;
}

std::vector<SettingInfo> build_setting_table() {
    // Table 3's mean and std behind each Table 5 range, quoted in the comments.
    constexpr std::array<const char*, 4> kPair{"(0,0)", "(0,0.5)", "(1,0.5)", "(1,1)"};
    constexpr std::array<const char*, 4> kAmpStats{"0.039, std 0.014", "0.058, std 0.025",
                                                   "0.059, std 0.028", "0.081, std 0.037"};
    std::vector<SettingInfo> table;
    for (std::size_t p = 0; p < 4; ++p) {
        std::string section = fmt::format("point{}", p + 1);
        std::string row = fmt::format("Table 5 row {}", kPair[p]);
        auto add = [&](std::string name, std::string source, std::size_t field) {
            table.push_back(
                {section, std::move(name), std::move(source), get_point, set_point, p * 8 + field});
        };
        add("pleasure", row + ": P of a measured combination (Table 1)", 0);
        add("arousal", row + ": A of a measured combination (Table 1)", 1);
        add("amp_min", row + ": Amp range low end (Table 3 amplitude mean " + kAmpStats[p] + ")",
            2);
        add("amp_max", row + ": Amp range high end (Table 3 amplitude mean " + kAmpStats[p] + ")",
            3);
        add("avg", row + ": Avg = Table 3 mean average position", 4);
    }
    table.push_back({"interpolation", "power",
                     "fapgen decision (other (P,A) interpolated): inverse-distance "
                     "weighting power",
                     get_double<&ModelSettings::interpolation_power>,
                     set_double<&ModelSettings::interpolation_power>});
    table.push_back({"gain", "au_per_face_height",
                     "fapgen decision: head_pitch AU per face height of y (0.5 rad), as the "
                     "authors' implementation",
                     get_double<&ModelSettings::gain_au_per_face_height>,
                     set_double<&ModelSettings::gain_au_per_face_height>});
    table.push_back({"timing", "nominal_syllable",
                     "fapgen decision: seconds per syllable without --timing (5 syllables/s)",
                     get_nominal, set_nominal});
    table.push_back({"stress", "lexicon",
                     "paper, Section 3: superlatives whose characters are stressed", get_lexicon,
                     set_lexicon});
    table.push_back({"tones", "yue_falling", "Jyutping tone 4 (contour 21) falls",
                     get_tones<Language::yue>, set_tones<Language::yue>});
    table.push_back({"tones", "cmn_falling", "Pinyin tone 4 (contour 51) falls",
                     get_tones<Language::cmn>, set_tones<Language::cmn>});
    table.push_back({"random", "amp_min", "fapgen decision: union of the Table 5 Amp ranges",
                     get_double<&ModelSettings::random_amp_min>,
                     set_double<&ModelSettings::random_amp_min>});
    table.push_back({"random", "amp_max", "fapgen decision: union of the Table 5 Amp ranges",
                     get_double<&ModelSettings::random_amp_max>,
                     set_double<&ModelSettings::random_amp_max>});
    table.push_back({"random", "avg",
                     "fapgen decision: Table 3 average positions weighted by Table 1 PW counts",
                     get_double<&ModelSettings::random_avg>,
                     set_double<&ModelSettings::random_avg>});
    table.push_back({"blend", "slope_limit",
                     "fapgen decision: share of the steepest slope Amp*2pi/duration of the two "
                     "PWs a blended step may use",
                     get_double<&ModelSettings::blend_slope_limit>,
                     set_double<&ModelSettings::blend_slope_limit>});
    table.push_back({"blend", "peak_margin",
                     "fapgen decision: junctions stay this far below both peaks (50 AU), so each "
                     "PW's lowest point stays its peak",
                     get_double<&ModelSettings::blend_peak_margin>,
                     set_double<&ModelSettings::blend_peak_margin>});
    table.push_back({"rng", "seed",
                     "fapgen decision: fixed default seed (std::mt19937_64); --seed overrides",
                     get_seed, set_seed});
    return table;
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
    Expressivity sum;
    double weights = 0;
    for (const ExpressivityPoint& p : settings.points) {
        double d2 = (pleasure - p.pleasure) * (pleasure - p.pleasure) +
                    (arousal - p.arousal) * (arousal - p.arousal);
        if (d2 < 1e-18) return {p.amp_min, p.amp_max, p.avg}; // a measured point: exact
        double w = 1.0 / std::pow(d2, settings.interpolation_power / 2);
        sum.amp_min += w * p.amp_min;
        sum.amp_max += w * p.amp_max;
        sum.avg += w * p.avg;
        weights += w;
    }
    return {sum.amp_min / weights, sum.amp_max / weights, sum.avg / weights};
}

const std::vector<SettingInfo>& setting_table() {
    static const std::vector<SettingInfo> table = build_setting_table();
    return table;
}

const SettingInfo* find_setting(std::string_view key) {
    for (const SettingInfo& s : setting_table())
        if (s.key() == key) return &s;
    return nullptr;
}

std::string format_model_file(const ModelSettings& settings) {
    std::string out =
        "# The head-movement model of Zhang, Wu, Meng and Cai, as fapgen uses it.\n"
        "# Edit a copy and pass it with --model FILE; every key is optional.\n"
        "# Sources: the paper's tables, or fapgen's decision where it is silent (docs/model.md).\n";
    std::string section;
    for (const SettingInfo& s : setting_table()) {
        if (s.section != section) {
            section = s.section;
            out += fmt::format("\n[{}]\n", section);
        }
        std::string assignment = fmt::format("{} = {}", s.name, s.get(settings, s.index));
        out += fmt::format("{:<28} # {}\n", assignment, s.source);
    }
    return out;
}

std::optional<SettingProblem> check_settings(const ModelSettings& s) {
    auto problem = [](std::string key, std::string message) {
        return std::optional<SettingProblem>(SettingProblem{std::move(key), std::move(message)});
    };
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        const ExpressivityPoint& p = s.points[i];
        std::string section = fmt::format("point{}", i + 1);
        if (p.pleasure < 0 || p.pleasure > 1)
            return problem(section + ".pleasure",
                           fmt::format("expected P in [0, 1], found {}", p.pleasure));
        if (p.arousal < 0 || p.arousal > 1)
            return problem(section + ".arousal",
                           fmt::format("expected A in [0, 1], found {}", p.arousal));
        if (p.amp_min < 0 || p.amp_max < p.amp_min)
            return problem(section + ".amp_max",
                           fmt::format("expected 0 <= amp_min <= amp_max, found [{}, {}]",
                                       p.amp_min, p.amp_max));
        for (std::size_t j = 0; j < i; ++j)
            if (s.points[j].pleasure == p.pleasure && s.points[j].arousal == p.arousal)
                return problem(section + ".arousal",
                               fmt::format("expected a (P,A) not already given by point{}, "
                                           "found ({},{})",
                                           j + 1, p.pleasure, p.arousal));
    }
    if (!(s.interpolation_power > 0))
        return problem("interpolation.power",
                       fmt::format("expected a positive power, found {}", s.interpolation_power));
    if (!(s.gain_au_per_face_height > 0))
        return problem("gain.au_per_face_height", fmt::format("expected a positive gain, found {}",
                                                              s.gain_au_per_face_height));
    if (s.random_amp_min < 0 || s.random_amp_max < s.random_amp_min)
        return problem("random.amp_max",
                       fmt::format("expected 0 <= amp_min <= amp_max, found [{}, {}]",
                                   s.random_amp_min, s.random_amp_max));
    if (s.blend_peak_margin < 0)
        return problem("blend.peak_margin",
                       fmt::format("expected a margin >= 0, found {}", s.blend_peak_margin));
    if (!(s.blend_slope_limit > 0))
        return problem("blend.slope_limit",
                       fmt::format("expected a positive share, found {}", s.blend_slope_limit));
    // Every head position the settings allow must fit the integers players read.
    auto extreme_au = [&](double amp_max, double avg) {
        return (amp_max + std::abs(avg)) * s.gain_au_per_face_height;
    };
    constexpr double kMaxAu = 2147483647.0;
    for (std::size_t i = 0; i < s.points.size(); ++i)
        if (!(extreme_au(s.points[i].amp_max, s.points[i].avg) <= kMaxAu))
            return problem("gain.au_per_face_height",
                           fmt::format("expected a gain that keeps head_pitch within +/-{} AU, "
                                       "found {} (point{} reaches {:.0f} AU)",
                                       kMaxAu, s.gain_au_per_face_height, i + 1,
                                       extreme_au(s.points[i].amp_max, s.points[i].avg)));
    if (!(extreme_au(s.random_amp_max, s.random_avg) <= kMaxAu))
        return problem("gain.au_per_face_height",
                       fmt::format("expected a gain that keeps head_pitch within +/-{} AU, "
                                   "found {} (the random baseline reaches {:.0f} AU)",
                                   kMaxAu, s.gain_au_per_face_height,
                                   extreme_au(s.random_amp_max, s.random_avg)));
    constexpr Ticks kLongestNominal = 10 * kTicksPerSecond;
    if (s.nominal_syllable > kLongestNominal)
        return problem("timing.nominal_syllable",
                       fmt::format("expected a syllable of at most 10 s, found {}",
                                   text::format_seconds(s.nominal_syllable)));
    return std::nullopt;
}

} // namespace fapgen::synth
