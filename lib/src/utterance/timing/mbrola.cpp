// MBROLA .pho: `phoneme duration_ms [position% pitch_hz]...` per line; `;` starts a comment,
// a line `#` flushes the synthesiser. Durations accumulate from time 0; `_` is silence.
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <fmt/format.h>

namespace fapgen::synth {
namespace {

using namespace timing_text;

std::string_view without_comment(std::string_view line) {
    std::size_t semicolon = line.find(';');
    return semicolon == line.npos ? line : line.substr(0, semicolon);
}

} // namespace

bool detect_pho(std::string_view head) {
    for (std::string_view line : split_lines(head)) {
        line = trim(without_comment(line));
        if (line.empty() || line == "#") continue;
        std::vector<text::Token> tokens = text::split_blank(line);
        // a phoneme name, then an odd count of numbers: the duration and pitch pairs
        if (tokens.size() < 2 || tokens.size() % 2 != 0 || text::is_plain_decimal(tokens[0].text))
            return false;
        for (std::size_t i = 1; i < tokens.size(); ++i)
            if (!text::is_plain_decimal(tokens[i].text)) return false;
        return true;
    }
    return false;
}

Timing read_pho(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    SourceText source = SourceText::read(in, file_name);
    Timing timing;
    timing.format = "pho";
    timing.level = SegmentLevel::phone;
    Ticks now = 0;
    for (std::size_t n = 1; n <= source.lines.size(); ++n) {
        std::string_view content = without_comment(source.line(n));
        if (is_blank(content) || trim(content) == "#") continue;
        std::vector<text::Token> tokens = text::split_blank(content);
        const text::Token& phone = tokens[0];
        if (tokens.size() < 2)
            throw source.error(n, content.size() + 1, 1, "truncated",
                               fmt::format("expected the duration of '{}' in milliseconds, found "
                                           "the end of the line",
                                           phone.text));
        std::optional<Ticks> duration = milliseconds_to_ticks(tokens[1].text);
        if (!duration)
            throw source.error(n, tokens[1].column, tokens[1].text.size(), "bad-time",
                               bad_time_message("duration", tokens[1].text, "milliseconds"));
        for (std::size_t i = 2; i < tokens.size(); i += 2) {
            std::optional<double> position = text::parse_decimal(tokens[i].text);
            if (!position || *position > 100)
                throw source.error(n, tokens[i].column, tokens[i].text.size(), "bad-pitch",
                                   fmt::format("expected a pitch point's position in percent of "
                                               "the phoneme (0 to 100), found '{}'",
                                               tokens[i].text));
            if (i + 1 >= tokens.size())
                throw source.error(n, content.size() + 1, 1, "truncated",
                                   fmt::format("expected the pitch in Hz after the position {}%, "
                                               "found the end of the line (pitch points are "
                                               "pairs: position% pitch)",
                                               tokens[i].text));
            std::optional<double> pitch = text::parse_decimal(tokens[i + 1].text);
            if (!pitch || *pitch <= 0)
                throw source.error(
                    n, tokens[i + 1].column, tokens[i + 1].text.size(), "bad-pitch",
                    fmt::format("expected a pitch in Hz > 0, found '{}'", tokens[i + 1].text));
        }
        // Durations add up: stop at the latest time, before the sum could overflow.
        if (*duration > options.latest_time - now)
            throw source.error(
                n, tokens[1].column, tokens[1].text.size(), "implausible-time",
                late_time_message(phone.text, now + *duration, "milliseconds", options));
        add_segment(timing, now, now + *duration, std::string(phone.text), source, n, phone.column);
        now += *duration;
    }
    if (timing.segments.empty())
        throw source.error_at_end("empty-timing",
                                  "expected 'phoneme duration' lines (MBROLA .pho, milliseconds), "
                                  "found none");
    check_plausible_timing(timing, "milliseconds", options);
    return timing;
}

} // namespace fapgen::synth
