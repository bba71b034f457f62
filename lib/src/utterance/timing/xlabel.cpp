// xlabel files as Festival (`utt.save.segs`, `utt.save.words`) and MaryTTS
// (REALISED_DURATIONS) write them: a header ending in a line `#`, then `end colour label` per
// line, with end times in seconds; each segment starts where the one before ended.
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <fmt/format.h>

namespace fapgen::synth {
namespace {

using namespace timing_text;

// The colour field of the first data line after the `#` line, or nullopt if the head does not
// look like xlabel.
std::optional<std::string_view> first_colour(std::string_view head) {
    bool in_header = true;
    std::size_t header_lines = 0;
    for (std::string_view line : split_lines(head)) {
        if (in_header) {
            if (trim(line) == "#")
                in_header = false;
            else if (++header_lines > 20)
                return std::nullopt;
            continue;
        }
        if (is_blank(line)) continue;
        std::vector<text::Token> tokens = text::split_blank(line);
        if (tokens.size() < 2 || !text::is_plain_decimal(tokens[0].text) ||
            !is_unsigned_integer(tokens[1].text))
            return std::nullopt;
        return tokens[1].text;
    }
    return std::nullopt;
}

Timing read_xlabel(std::istream& in, const std::string& file_name, const TimingOptions& options,
                   std::string_view format) {
    SourceText source = SourceText::read(in, file_name);
    Timing timing;
    timing.format = std::string(format);
    timing.level = SegmentLevel::phone;
    std::size_t n = 1;
    for (; n <= source.lines.size(); ++n) {
        if (trim(source.line(n)) == "#") break;
        std::vector<text::Token> tokens = text::split_blank(source.line(n));
        if (tokens.size() >= 3 && text::is_plain_decimal(tokens[0].text) &&
            is_unsigned_integer(tokens[1].text))
            throw source.error(n, 1, source.line(n).size(), "missing-header",
                               "expected the header to end in a line '#' before the first "
                               "'end colour label' line, found a data line");
    }
    if (n > source.lines.size())
        throw source.error_at_end("truncated", "expected the line '#' that ends the xlabel "
                                               "header, found the end of the file");
    Ticks previous_end = 0;
    for (++n; n <= source.lines.size(); ++n) {
        const std::string& line = source.line(n);
        if (is_blank(line)) continue;
        std::vector<text::Token> tokens = text::split_blank(line);
        std::optional<Ticks> end = seconds_to_ticks(tokens[0].text);
        if (!end)
            throw source.error(n, tokens[0].column, tokens[0].text.size(), "bad-time",
                               bad_time_message("end time", tokens[0].text, "seconds"));
        if (tokens.size() < 2 || !is_unsigned_integer(tokens[1].text))
            throw source.error(n, tokens.size() < 2 ? line.size() + 1 : tokens[1].column,
                               tokens.size() < 2 ? 1 : tokens[1].text.size(),
                               tokens.size() < 2 ? "truncated" : "bad-xlabel",
                               fmt::format("expected the colour field (an integer, e.g. {}) after "
                                           "the end time, found {}",
                                           format == "marytts" ? "125" : "100",
                                           tokens.size() < 2
                                               ? std::string("the end of the line")
                                               : fmt::format("'{}'", tokens[1].text)));
        if (tokens.size() < 3)
            throw source.error(
                n, line.size() + 1, 1, "truncated",
                "expected a label after the colour field, found the end of the line");
        if (*end < previous_end)
            throw source.error(n, tokens[0].column, tokens[0].text.size(), "non-monotonic",
                               fmt::format("expected end times in order (xlabel lines give end "
                                           "times, in seconds), found {} after {}",
                                           seconds_text(*end), seconds_text(previous_end)));
        // Fields after a `;` separator are extra features, not part of the label.
        std::string_view label = tokens[2].text;
        if (std::size_t semicolon = label.find(';'); semicolon != label.npos)
            label = label.substr(0, semicolon);
        add_segment(timing, previous_end, *end, std::string(label), source, n, tokens[2].column);
        previous_end = *end;
    }
    if (timing.segments.empty())
        throw source.error_at_end(
            "empty-timing", "expected 'end colour label' lines after the '#' line, found none");
    check_plausible_timing(timing, "seconds", options);
    return timing;
}

} // namespace

// MaryTTS writes the colour 125; Festival writes others (100 in practice).
bool detect_marytts(std::string_view head) {
    return first_colour(head) == "125";
}
bool detect_festival(std::string_view head) {
    std::optional<std::string_view> colour = first_colour(head);
    return colour && *colour != "125";
}

Timing read_festival(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    return read_xlabel(in, file_name, options, "festival");
}

Timing read_marytts(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    return read_xlabel(in, file_name, options, "marytts");
}

} // namespace fapgen::synth
