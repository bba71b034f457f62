// The setting table, assembled from the sections, and the checks of values and of settings as a
// whole.
#include "fapgen/synth/layer.hpp"
#include "setting_rows.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace fapgen::synth {
namespace {

constexpr std::array<SettingKindInfo, 4> kKinds{{
    {SettingKind::number, "number", "a number"},
    {SettingKind::whole_number, "whole number", "a whole number (a TOML integer such as 7)"},
    {SettingKind::text, "string", "a string"},
    {SettingKind::text_list, "list of strings", "a list of strings"},
}};

// Each section of the model file, in the order `fapgen model` prints them: the shared ones,
// then each layer's, from its own folder (LayerInfo::settings), in the layers' order.
std::vector<SettingInfo> build_setting_table() {
    using namespace settings;
    SettingRows rows;
    timing_settings(rows);
    annotation_settings(rows);
    rng_settings(rows);
    for (const LayerInfo* layer : layer_table())
        if (layer->settings) layer->settings(rows);
    return rows;
}

// A bound as a reader expects it: whole numbers in full, others in their shortest form.
std::string format_bound(double value) {
    if (value == std::floor(value) && std::abs(value) < 1e19) return fmt::format("{:.0f}", value);
    return fmt::format("{}", value);
}

std::string format_value(const SettingValue& value) {
    if (const double* d = std::get_if<double>(&value)) return fmt::format("{}", *d);
    if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) return fmt::format("{}", *i);
    if (const std::string* s = std::get_if<std::string>(&value)) return "\"" + *s + "\"";
    return fmt::format("[{}]", fmt::join(std::get<std::vector<std::string>>(value), ", "));
}

bool holds_kind(const SettingValue& value, SettingKind kind) {
    switch (kind) {
    case SettingKind::number:
        return std::holds_alternative<double>(value);
    case SettingKind::whole_number:
        return std::holds_alternative<std::int64_t>(value);
    case SettingKind::text:
        return std::holds_alternative<std::string>(value);
    case SettingKind::text_list:
        return std::holds_alternative<std::vector<std::string>>(value);
    }
    return false;
}

} // namespace

std::span<const SettingKindInfo> setting_kind_table() {
    return kKinds;
}
const SettingKindInfo& setting_kind_info(SettingKind kind) {
    return kKinds[static_cast<std::size_t>(kind)];
}

bool SettingRange::contains(double value) const {
    if (std::isnan(value)) return false;
    bool above_low = low_inclusive ? value >= low : value > low;
    bool below_high = high_inclusive ? value <= high : value < high;
    return above_low && below_high;
}

std::string SettingRange::text() const {
    std::string out = fmt::format("{}{}, {}{}", low_inclusive ? '[' : '(', format_bound(low),
                                  format_bound(high), high_inclusive ? ']' : ')');
    if (!unit.empty()) out += " " + unit;
    return out;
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

bool is_setting_table(std::string_view table) {
    for (const SettingInfo& s : setting_table()) {
        std::string_view t = s.table;
        if (t == table ||
            (t.size() > table.size() && t.starts_with(table) && t[table.size()] == '.'))
            return true;
    }
    return false;
}

namespace settings {
std::optional<std::string> range_problem(const SettingInfo& row, const SettingValue& value) {
    if (!row.range) return std::nullopt;
    double number = 0;
    if (const double* d = std::get_if<double>(&value))
        number = *d;
    else if (const std::int64_t* i = std::get_if<std::int64_t>(&value))
        number = static_cast<double>(*i);
    else
        return std::nullopt;
    if (row.range->contains(number)) return std::nullopt;
    return fmt::format("expected {} in {} ({}), found {}", row.key(), row.range->text(),
                       row.range->reason, format_value(value));
}
} // namespace settings

std::optional<std::string> check_setting_value(const SettingInfo& row, const SettingValue& value) {
    if (!holds_kind(value, row.kind))
        return fmt::format("expected {}, found {}", setting_kind_info(row.kind).description,
                           format_value(value));
    if (auto problem = settings::range_problem(row, value)) return problem;
    ModelSettings scratch;
    return row.set(scratch, value);
}

std::optional<SettingProblem> check_settings(const ModelSettings& s) {
    auto problem = [](std::vector<std::string> keys, std::string message) {
        return std::optional<SettingProblem>(SettingProblem{std::move(keys), std::move(message)});
    };
    if (s.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        return problem(
            {"rng.seed"},
            fmt::format("expected rng.seed below 2^63 (a TOML integer), found {}", s.seed));
    for (const SettingInfo& row : setting_table())
        if (auto message = check_setting_value(row, row.get(s)))
            return problem({row.key()}, *message);

    for (std::size_t i = 0; i < s.points.size(); ++i) {
        const ExpressivityPoint& p = s.points[i];
        std::string table = fmt::format("head.point{}", i + 1);
        if (p.amp_max < p.amp_min)
            return problem({table + ".amp_max", table + ".amp_min"},
                           fmt::format("expected {0}.amp_min <= {0}.amp_max, found {1} > {2}",
                                       table, p.amp_min, p.amp_max));
        for (std::size_t j = 0; j < i; ++j)
            if (s.points[j].pleasure == p.pleasure && s.points[j].arousal == p.arousal)
                return problem({table + ".arousal", table + ".pleasure",
                                fmt::format("head.point{}.arousal", j + 1),
                                fmt::format("head.point{}.pleasure", j + 1)},
                               fmt::format("expected a (P,A) for {} that head.point{} does not "
                                           "already give, found ({}, {}) in both",
                                           table, j + 1, p.pleasure, p.arousal));
    }
    if (s.random_amp_max < s.random_amp_min)
        return problem({"head.random.amp_max", "head.random.amp_min"},
                       fmt::format("expected head.random.amp_min <= head.random.amp_max, found "
                                   "{} > {}",
                                   s.random_amp_min, s.random_amp_max));
    // Every head position the settings allow must fit the integers players read.
    auto extreme_au = [&](double amp_max, double avg) {
        return (amp_max + std::abs(avg)) * s.gain_au_per_face_height;
    };
    constexpr double kMaxAu = 2147483647.0;
    for (std::size_t i = 0; i < s.points.size(); ++i)
        if (!(extreme_au(s.points[i].amp_max, s.points[i].avg) <= kMaxAu))
            return problem({"head.gain_au_per_face_height",
                            fmt::format("head.point{}.amp_max", i + 1),
                            fmt::format("head.point{}.avg", i + 1)},
                           fmt::format("expected a gain that keeps head_pitch within +/-{} AU, "
                                       "found {} (head.point{} reaches {:.0f} AU)",
                                       kMaxAu, s.gain_au_per_face_height, i + 1,
                                       extreme_au(s.points[i].amp_max, s.points[i].avg)));
    if (!(extreme_au(s.random_amp_max, s.random_avg) <= kMaxAu))
        return problem({"head.gain_au_per_face_height", "head.random.amp_max", "head.random.avg"},
                       fmt::format("expected a gain that keeps head_pitch within +/-{} AU, "
                                   "found {} (head.random reaches {:.0f} AU)",
                                   kMaxAu, s.gain_au_per_face_height,
                                   extreme_au(s.random_amp_max, s.random_avg)));
    // The lip layer's relations between settings.
    if (s.lips.long_closure_frames < s.lips.closure_frames)
        return problem({"lips.closure.long_frames", "lips.closure.frames"},
                       fmt::format("expected lips.closure.long_frames >= lips.closure.frames, "
                                   "found {} < {}",
                                   s.lips.long_closure_frames, s.lips.closure_frames));
    const lips::SyllableSplitSettings& split = s.syllable_split;
    if (split.max_scale < split.min_scale)
        return problem({"lips.split.max_scale", "lips.split.min_scale"},
                       fmt::format("expected lips.split.min_scale <= lips.split.max_scale, found "
                                   "{} > {}",
                                   split.min_scale, split.max_scale));
    const double triphthong =
        split.triphthong_shares[0] + split.triphthong_shares[1] + split.triphthong_shares[2];
    if (std::abs(triphthong - 1) > 1e-9)
        return problem(
            {"lips.split.triphthong_offglide_share", "lips.split.triphthong_nucleus_share",
             "lips.split.triphthong_medial_share"},
            fmt::format("expected the triphthong shares to add up to 1, found {}", triphthong));
    // The living face's relations between settings (docs/face.md).
    auto ordered = [&](const char* low_key, double low, const char* high_key,
                       double high) -> std::optional<SettingProblem> {
        if (!(high < low)) return std::nullopt;
        return problem({high_key, low_key}, fmt::format("expected {} <= {}, found {} > {}", low_key,
                                                        high_key, low, high));
    };
    if (auto p = ordered("gaze.amplitude_min", s.gaze.amplitude_min, "gaze.amplitude_max",
                         s.gaze.amplitude_max))
        return p;
    if (auto p = ordered("gaze.hold_min", s.gaze.hold_min, "gaze.hold_max", s.gaze.hold_max))
        return p;
    if (!(s.expression.neutral_radius < s.expression.full_distance))
        return problem({"expression.select.full_distance", "expression.select.neutral_radius"},
                       fmt::format("expected expression.select.neutral_radius < "
                                   "expression.select.full_distance, found {} >= {}",
                                   s.expression.neutral_radius, s.expression.full_distance));
    for (std::size_t i = 0; i < s.expression.points.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) {
            const ExpressionPoint& a = s.expression.points[i];
            const ExpressionPoint& b = s.expression.points[j];
            if (a.pleasure == b.pleasure && a.arousal == b.arousal)
                return problem({fmt::format("expression.point{}.arousal", i + 1),
                                fmt::format("expression.point{}.pleasure", i + 1),
                                fmt::format("expression.point{}.arousal", j + 1),
                                fmt::format("expression.point{}.pleasure", j + 1)},
                               fmt::format("expected a (P,A) for expression.point{} that "
                                           "expression.point{} does not already give, found "
                                           "({}, {}) in both",
                                           i + 1, j + 1, a.pleasure, a.arousal));
        }
    // Anything else the lip layer refuses (its own names, under [lips]).
    if (auto message = lips::check_lip_settings(s.lips)) {
        std::string key = message->substr(0, message->find(' ', 9));
        key = key.size() > 9 ? "lips." + key.substr(9) : "lips";
        return problem({key}, *message);
    }
    return std::nullopt;
}

} // namespace fapgen::synth
