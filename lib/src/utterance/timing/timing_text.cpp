#include "timing_text.hpp"

#include "fapgen/fap/text_input.hpp"
#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <iterator>

namespace fapgen::synth {
namespace timing_text {
std::string read_all_utf8(std::istream& in, const std::string& file_name) {
    std::string bytes = fap::read_whole_text(in, file_name);
    if (bytes.starts_with(fap::utf8::kByteOrderMark))
        return bytes.substr(fap::utf8::kByteOrderMark.size());
    if (bytes.starts_with("\xFF\xFE"))
        return fap::utf8::from_utf16(std::string_view(bytes).substr(2),
                                     fap::utf8::ByteOrder::little_endian);
    if (bytes.starts_with("\xFE\xFF"))
        return fap::utf8::from_utf16(std::string_view(bytes).substr(2),
                                     fap::utf8::ByteOrder::big_endian);
    return bytes;
}

std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    std::size_t pos = 0;
    while (pos < text.size()) {
        std::size_t eol = text.find('\n', pos);
        std::string_view line =
            text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        if (eol == std::string_view::npos) break;
        pos = eol + 1;
    }
    return lines;
}

SourceText SourceText::read(std::istream& in, const std::string& file_name) {
    SourceText source;
    source.file = file_name;
    std::string text = read_all_utf8(in, file_name);
    for (std::string_view line : split_lines(text)) {
        fap::check_line(line, file_name, source.lines.size() + 1);
        source.lines.emplace_back(line);
    }
    return source;
}

const std::string& SourceText::line(std::size_t number) const {
    static const std::string empty;
    return number >= 1 && number <= lines.size() ? lines[number - 1] : empty;
}

Error SourceText::error(std::size_t number, std::size_t column, std::size_t span, std::string code,
                        std::string message) const {
    return error_at({file, number, column}, line(number), std::max<std::size_t>(span, 1),
                    std::move(code), std::move(message));
}

Error SourceText::error_at_end(std::string code, std::string message) const {
    std::size_t last = lines.empty() ? 1 : lines.size();
    return error(last, line(last).size() + 1, 1, std::move(code), std::move(message));
}

std::string_view trim(std::string_view s) {
    std::size_t b = s.find_first_not_of(" \t");
    if (b == std::string_view::npos) return {};
    std::size_t e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
}

bool is_blank(std::string_view s) {
    return trim(s).empty();
}

bool is_unsigned_integer(std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::optional<Ticks> seconds_to_ticks(std::string_view s) {
    return text::parse_seconds(s);
}

std::optional<Ticks> milliseconds_to_ticks(std::string_view s) {
    // Milliseconds are seconds shifted by three digits; parse_seconds keeps 7 decimals, so
    // 4 decimals of a millisecond stay exact.
    std::optional<Ticks> scaled = text::parse_seconds(s);
    if (!scaled) return std::nullopt;
    return (*scaled + 500) / 1000;
}

std::optional<Ticks> integer_ticks(std::string_view s) {
    if (!is_unsigned_integer(s) || s.size() > 17) return std::nullopt;
    Ticks value = 0;
    for (char c : s)
        value = value * 10 + (c - '0');
    return value;
}

std::string seconds_text(Ticks ticks) {
    return text::format_seconds(ticks) + " s";
}

std::string bad_time_message(std::string_view what, std::string_view token, std::string_view unit) {
    std::string hint;
    if (unit == "100 ns" && text::is_plain_decimal(token) && token.find('.') != token.npos)
        hint = " (it has a fraction: seconds? HTK times are integers of 100 ns)";
    else if (!token.empty() && token.front() == '-')
        hint = " (times cannot be negative)";
    return fmt::format("expected the {} as {} (a number >= 0), found '{}'{}", what,
                       unit == "100 ns" ? "an integer of 100 ns" : unit, token, hint);
}

std::string late_time_message(std::string_view label, Ticks time, std::string_view unit,
                              const TimingOptions& options) {
    return fmt::format("expected times up to {}, found '{}' ending at {} (times read as {})",
                       seconds_text(options.latest_time), label, seconds_text(time), unit);
}

json_line::Object json_object_at(const SourceText& source, std::size_t n) {
    json_line::ParseResult parsed = json_line::parse_object(source.line(n));
    if (!parsed.object)
        throw source.error(n, parsed.error.column, 1,
                           parsed.error.column > source.line(n).size() ? "truncated" : "bad-json",
                           parsed.error.message);
    return std::move(*parsed.object);
}

void add_segment(Timing& timing, Ticks start, Ticks end, std::string label,
                 const SourceText& source, std::size_t line, std::size_t label_column) {
    TimedSegment segment;
    segment.time.start = start;
    segment.time.end = end;
    segment.label = std::move(label);
    segment.where = {source.file, line, label_column};
    segment.source_line = source.line(line);
    timing.segments.push_back(std::move(segment));
}

} // namespace timing_text

namespace {

struct UnitScale {
    std::string_view name;
    Ticks ticks; // ticks per unit
};

// The units users confuse, for "these look like X" hints.
constexpr std::array<UnitScale, 3> kUnits{{
    {"seconds", kTicksPerSecond},
    {"milliseconds", kTicksPerMillisecond},
    {"100 ns", 1},
}};

Ticks ticks_per(std::string_view unit) {
    for (const UnitScale& u : kUnits)
        if (u.name == unit) return u.ticks;
    return 1;
}

// " (read as seconds; as milliseconds it would last 0.12 s)", or " (read as seconds)".
std::string unit_hint(Ticks duration, std::string_view unit, const TimingOptions& options) {
    const Ticks assumed = ticks_per(unit);
    double written = static_cast<double>(duration) / static_cast<double>(assumed);
    for (const UnitScale& other : kUnits) {
        if (other.name == unit) continue;
        double as_other = written * static_cast<double>(other.ticks);
        if (as_other >= static_cast<double>(options.shortest_segment) * 10 &&
            as_other <= static_cast<double>(options.longest_segment))
            return fmt::format(" (times read as {}; as {} it would last {}: is the file in {}?)",
                               unit, other.name, timing_text::seconds_text(std::llround(as_other)),
                               other.name);
    }
    return fmt::format(" (times read as {})", unit);
}

Error segment_error(const TimedSegment& s, std::string code, std::string message) {
    return error_at(s.where, s.source_line, std::max<std::size_t>(1, s.label.size()),
                    std::move(code), std::move(message));
}

} // namespace

TimingChecker::TimingChecker(std::string_view unit, const TimingOptions& options)
    : unit_(unit), options_(options) {}

void TimingChecker::check(const TimedSegment& s) {
    using timing_text::seconds_text;
    const std::string_view unit = unit_;
    const TimingOptions& options = options_;
    const bool previous = has_previous_;
    if (s.time.start < 0)
        throw segment_error(s, "negative-time",
                            fmt::format("expected times >= 0, found '{}' starting at {}{}", s.label,
                                        seconds_text(s.time.start), unit_hint(0, unit, options)));
    if (s.time.end > options.latest_time)
        throw segment_error(s, "implausible-time",
                            timing_text::late_time_message(s.label, s.time.end, unit, options));
    if (s.time.end < s.time.start)
        throw segment_error(
            s, "backward-interval",
            fmt::format("expected '{}' to end at or after its start {}, found an end at {} "
                        "(a backward interval; times read as {})",
                        s.label, seconds_text(s.time.start), seconds_text(s.time.end), unit));
    if (previous && s.time.start < previous_time_.start)
        throw segment_error(
            s, "non-monotonic",
            fmt::format("expected segments in time order, found '{}' starting at {}, before "
                        "'{}' of line {} at {} (times read as {})",
                        s.label, seconds_text(s.time.start), previous_label_, previous_line_,
                        seconds_text(previous_time_.start), unit));
    if (previous && s.time.start < previous_time_.end)
        throw segment_error(
            s, "overlapping-interval",
            fmt::format("expected '{}' to start at or after {}, where '{}' of line {} ends, "
                        "found {} (overlapping segments; times read as {})",
                        s.label, seconds_text(previous_time_.end), previous_label_, previous_line_,
                        seconds_text(s.time.start), unit));
    if (!is_silence_label(s.label)) {
        Ticks duration = s.time.end - s.time.start;
        if (duration > options.longest_segment)
            throw segment_error(s, "implausible-duration",
                                fmt::format("expected '{}' to last at most {}, found {}{}", s.label,
                                            seconds_text(options.longest_segment),
                                            seconds_text(duration),
                                            unit_hint(duration, unit, options)));
        if (duration < options.shortest_segment)
            throw segment_error(s, "implausible-duration",
                                fmt::format("expected '{}' to last at least {}, found {}{}",
                                            s.label, seconds_text(options.shortest_segment),
                                            seconds_text(duration),
                                            unit_hint(duration, unit, options)));
    }
    has_previous_ = true;
    previous_time_ = s.time;
    previous_label_ = s.label;
    previous_line_ = s.where.line;
}

void check_plausible_timing(const Timing& timing, std::string_view unit,
                            const TimingOptions& options) {
    TimingChecker checker(unit, options);
    for (const TimedSegment& s : timing.segments)
        checker.check(s);
}

} // namespace fapgen::synth
