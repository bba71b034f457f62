// Small text helpers shared by the readers of lib/: tokens with columns, exact decimals.
#pragma once

#include "fapgen/synth/timing.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth::text {

struct Token {
    std::string_view text;
    std::size_t column = 0; // 1-based byte column
};

// Splits on spaces and tabs.
std::vector<Token> split_blank(std::string_view line);

// A plain decimal: digits with an optional fraction ("0", "0.5", ".5", "12.250").
bool is_plain_decimal(std::string_view s);
std::optional<double> parse_decimal(std::string_view s);

// Seconds as a plain decimal to ticks, exactly (rounded half up past the 7th decimal).
std::optional<Ticks> parse_seconds(std::string_view s);
// Ticks as seconds, shortest exact decimal ("0.25", "12").
std::string format_seconds(Ticks ticks);

// ASCII letters in lower or upper case; other bytes (UTF-8 included) unchanged.
std::string lower(std::string_view s);
std::string upper(std::string_view s);

} // namespace fapgen::synth::text
