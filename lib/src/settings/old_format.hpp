// The INI model file of fapgen 0.1 ([point1], [gain], lexicon = 最 極, ...): recognised so that
// it gets one message saying how to move to TOML, not a TOML syntax error.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace fapgen::synth::settings {

// Whether `name` is a section of fapgen 0.1's INI file that the TOML file no longer has
// ([timing] and [rng] kept their names and keys).
bool is_old_section(std::string_view name);

// The message for an old section, or for one of its keys (`key` is the key within it).
std::string old_format_message(std::string_view section, std::string_view key = {});

// The first line of `text` that only the INI file of fapgen 0.1 has: a [section] header that
// TOML files do not have, or a top-level `section.key =` of one. For text that is not TOML.
struct OldFormatLine {
    std::size_t line = 0;   // 1-based
    std::size_t column = 0; // 1-based byte column of the section (or key) name
    std::size_t span = 1;
    std::string section, key;
};
std::optional<OldFormatLine> find_old_format_line(std::string_view text);

} // namespace fapgen::synth::settings
