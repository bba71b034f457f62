// flite -psdur: `phone:end phone:end ...`, end times in seconds; each phone starts where the
// one before ended. Usually one line; further lines continue the same clock.
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <fmt/format.h>

namespace fapgen::synth {

using namespace timing_text;

bool detect_flite(std::string_view head) {
    for (std::string_view line : split_lines(head)) {
        if (is_blank(line)) continue;
        std::vector<text::Token> tokens = text::split_blank(line);
        std::size_t checked = 0;
        for (const text::Token& t : tokens) {
            if (++checked > 8) break; // the head may end mid-token
            std::size_t colon = t.text.rfind(':');
            if (colon == t.text.npos || colon == 0 ||
                !text::is_plain_decimal(t.text.substr(colon + 1)))
                return false;
        }
        return true;
    }
    return false;
}

Timing read_flite(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    SourceText source = SourceText::read(in, file_name);
    Timing timing;
    timing.format = "flite";
    timing.level = SegmentLevel::phone;
    Ticks previous_end = 0;
    for (std::size_t n = 1; n <= source.lines.size(); ++n) {
        for (const text::Token& t : text::split_blank(source.line(n))) {
            std::size_t colon = t.text.rfind(':');
            if (colon == t.text.npos)
                throw source.error(n, t.column, t.text.size(), "truncated",
                                   fmt::format("expected 'phone:end' (end in seconds), found '{}' "
                                               "without ':end'",
                                               t.text));
            std::string_view label = t.text.substr(0, colon);
            std::string_view time = t.text.substr(colon + 1);
            std::optional<Ticks> end = seconds_to_ticks(time);
            if (!end)
                throw source.error(n, t.column + colon + 1, std::max<std::size_t>(time.size(), 1),
                                   time.empty() ? "truncated" : "bad-time",
                                   time.empty() ? fmt::format("expected the end time of '{}' in "
                                                              "seconds after ':', found nothing",
                                                              label)
                                                : bad_time_message("end time", time, "seconds"));
            if (*end < previous_end)
                throw source.error(n, t.column + colon + 1, time.size(), "non-monotonic",
                                   fmt::format("expected end times in order (flite -psdur gives "
                                               "end times, in seconds), found {} after {}",
                                               seconds_text(*end), seconds_text(previous_end)));
            add_segment(timing, previous_end, *end, std::string(label), source, n, t.column);
            previous_end = *end;
        }
    }
    if (timing.segments.empty())
        throw source.error_at_end("empty-timing", "expected 'phone:end' pairs, found none");
    check_plausible_timing(timing, "seconds", options);
    return timing;
}

} // namespace fapgen::synth
