// The model file: every setting of ModelSettings as a row (TOML table, key, kind, range, source),
// `fapgen model`'s TOML form of the settings, and the reader of `--model FILE`, whose every
// problem is a fapgen::Error at the file's line and column.
#pragma once

#include "fapgen/synth/model.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace fapgen::synth {

// What a setting holds, and so which TOML values it accepts.
enum class SettingKind : std::uint8_t {
    number,       // a TOML float or integer
    whole_number, // a TOML integer only: 1.0 is refused, so that no fraction is silently cut
    text,         // a TOML string
    text_list,    // a TOML array of strings
};

struct SettingKindInfo {
    SettingKind kind;
    std::string_view key;         // for docs: "number", "whole number", "string", "list of strings"
    std::string_view description; // for messages: "a number", "a whole number (TOML integer)", ...
};

std::span<const SettingKindInfo> setting_kind_table();
const SettingKindInfo& setting_kind_info(SettingKind kind);

// The values a number may take, and why: every number and whole number has one.
struct SettingRange {
    double low = 0;
    double high = 0;
    bool low_inclusive = true;
    bool high_inclusive = true;
    std::string unit;   // "face heights", "s", ...; empty for pure numbers
    std::string reason; // why these bounds, for messages and docs
    bool contains(double value) const;
    // "(0, 16]", "[0, 0.05] face heights"
    std::string text() const;
};

// A setting's value, by kind: number → double, whole number → int64, string, list of strings.
using SettingValue = std::variant<double, std::int64_t, std::string, std::vector<std::string>>;

// One setting of the model file: `fapgen model` prints the table, `--model` reads it.
struct SettingInfo {
    std::string table;  // TOML table, dotted: "head.point1"
    std::string name;   // key within it: "amp_min"
    std::string source; // where the default comes from, printed as a comment
    SettingKind kind = SettingKind::number;
    std::optional<SettingRange> range; // every number and whole number has one
    std::function<SettingValue(const ModelSettings&)> get;
    // Stores a value of the row's kind and within its range. Returns an "expected ..., found
    // ..." message when its content is wrong (a tone digit the language lacks, an empty word).
    std::function<std::optional<std::string>(ModelSettings&, const SettingValue&)> set;
    std::string key() const { return table + "." + name; }
};

// Every setting in the order `fapgen model` prints them, each table's rows together. The table
// is assembled from one function per section (lib/src/settings/setting_table.cpp).
const std::vector<SettingInfo>& setting_table();
const SettingInfo* find_setting(std::string_view key); // "head.point1.amp_min"
// Whether `table` ("head", "head.point1") is a table of the model file or contains one.
bool is_setting_table(std::string_view table);

// Checks one value against its row: kind, range and content. Returns "expected ..., found ...".
std::optional<std::string> check_setting_value(const SettingInfo& row, const SettingValue& value);

// Checks settings as a whole: every value in its range, then relations between settings
// (ranges ordered, distinct (P,A) points, head_pitch within what players read). Returns the
// first problem with the keys it involves, the one to blame first.
struct SettingProblem {
    std::vector<std::string> keys;
    std::string message; // "expected ..., found ..."
};
std::optional<SettingProblem> check_settings(const ModelSettings& settings);

// The settings as the TOML file `--model` reads, one commented line per key.
std::string format_model_file(const ModelSettings& settings);

// The largest model file read; a larger one is refused before it is parsed.
inline constexpr std::size_t kMaxModelFileBytes = 1 << 20;

// Reads a model file (TOML, as `fapgen model` prints it) over `base` (the defaults unless
// given). Throws fapgen::Error at the file's line and column, with codes:
//   model-too-large   more than kMaxModelFileBytes (no line)
//   model-read        the stream could not be read (no line)
//   model-too-deep    a key of more than 33 dotted parts (at its 33rd dot)
//   model-encoding    not UTF-8
//   model-syntax      not TOML
//   model-old-format  the INI file of fapgen 0.1 (at its first line that differs)
//   duplicate-setting a key or table given twice (at the second)
//   unknown-setting   a table or key `fapgen model` does not print (at the key)
//   setting-type      a value of the wrong type (at the value)
//   setting-range     a number out of its range (at the value)
//   bad-setting       a string the setting cannot hold (at the value)
//   setting-conflict  settings that disagree (at a key the file sets)
ModelSettings read_model_text(std::string_view text, const std::string& file_name,
                              const ModelSettings& base = {});
ModelSettings read_model_file(std::istream& in, const std::string& file_name,
                              const ModelSettings& base = {});

} // namespace fapgen::synth
