// What the timing readers share: the file as lines, errors at a token, and time parsing with
// messages that name the unit assumed.
#pragma once

#include "common/text.hpp"
#include "fapgen/synth/timing.hpp"
#include "json_line.hpp"

#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth::timing_text {

// A whole timing file, as lines without line endings; a UTF-8 byte-order mark is dropped and
// UTF-16 (as Praat writes TextGrids with non-ASCII text) is converted to UTF-8.
struct SourceText {
    std::string file;
    std::vector<std::string> lines;

    static SourceText read(std::istream& in, const std::string& file_name);
    // 1-based line; an empty string past the end.
    const std::string& line(std::size_t number) const;
    // Error at `column` of line `number`; a line past the end points just after the last line.
    Error error(std::size_t number, std::size_t column, std::size_t span, std::string code,
                std::string message) const;
    // "found the end of the file" errors: just after the last line.
    Error error_at_end(std::string code, std::string message) const;
};

// The whole stream as UTF-8 text (see SourceText), at most fap::kMaxWholeFileBytes of it;
// errors name `file_name`.
std::string read_all_utf8(std::istream& in, const std::string& file_name);

// Lines of a small text; CR before LF dropped.
std::vector<std::string_view> split_lines(std::string_view text);
// The text without leading and trailing blanks.
std::string_view trim(std::string_view s);
bool is_blank(std::string_view s);
// Digits only.
bool is_unsigned_integer(std::string_view s);

// Numbers as written in a unit, to ticks, exactly where the unit allows; nullopt when `s` is
// not a plain non-negative decimal (or, for integers, has a fraction).
std::optional<Ticks> seconds_to_ticks(std::string_view s);
std::optional<Ticks> milliseconds_to_ticks(std::string_view s);
std::optional<Ticks> integer_ticks(std::string_view s);

// "0.25 s"
std::string seconds_text(Ticks ticks);

// The message for a token that is not a number of `unit`: says what would fit instead.
std::string bad_time_message(std::string_view what, std::string_view token, std::string_view unit);

// The message for a time past options.latest_time: "expected times up to 86400 s, ...".
std::string late_time_message(std::string_view label, Ticks time, std::string_view unit,
                              const TimingOptions& options);

// Adds a segment, keeping the label's column as `where` (pairing messages point at labels).
// Line n of a JSON-lines file as one object; throws at the column where it stops being one
// ("truncated" past the end of the line, "bad-json" elsewhere).
json_line::Object json_object_at(const SourceText& source, std::size_t n);

void add_segment(Timing& timing, Ticks start, Ticks end, std::string label,
                 const SourceText& source, std::size_t line, std::size_t label_column);

} // namespace fapgen::synth::timing_text
