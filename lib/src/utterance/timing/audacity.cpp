// Audacity label tracks: `start<TAB>end<TAB>label` per line, times in seconds.
#include "common/text.hpp"
#include "fapgen/fap/text_input.hpp"
#include "timing_readers.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace fapgen::synth {
namespace {

struct Field {
    std::string_view text;
    std::size_t column = 0;
};

// Start, end and label. Audacity separates them with tabs; some tools write spaces instead,
// which we accept when a line has no tab. The label is the rest of the line.
std::vector<Field> split_label_line(std::string_view line) {
    char separator = line.find('\t') != std::string_view::npos ? '\t' : ' ';
    std::vector<Field> fields;
    std::size_t i = 0;
    for (int f = 0; f < 2; ++f) {
        while (i < line.size() && line[i] == ' ')
            ++i; // padding around a field
        std::size_t start = i;
        while (i < line.size() && line[i] != separator && line[i] != ' ')
            ++i;
        fields.push_back({line.substr(start, i - start), start + 1});
        while (i < line.size() && line[i] == ' ' && separator == '\t')
            ++i;
        if (i < line.size() && line[i] == separator) ++i;
    }
    std::string_view label = line.substr(i);
    while (!label.empty() && (label.back() == ' ' || label.back() == '\t'))
        label.remove_suffix(1);
    while (!label.empty() && (label.front() == ' ' || label.front() == '\t')) {
        label.remove_prefix(1);
        ++i;
    }
    fields.push_back({label, i + 1});
    return fields;
}

bool looks_like_time(std::string_view s) {
    return text::is_plain_decimal(s);
}

} // namespace

bool detect_audacity(std::string_view head) {
    std::size_t pos = 0;
    while (pos < head.size()) {
        std::size_t eol = head.find('\n', pos);
        std::string_view line = head.substr(pos, eol == std::string_view::npos ? eol : eol - pos);
        pos = eol == std::string_view::npos ? head.size() : eol + 1;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.find_first_not_of(" \t") == std::string_view::npos) continue;
        std::size_t tab = line.find('\t');
        if (tab == std::string_view::npos) return false;
        std::size_t tab2 = line.find('\t', tab + 1);
        std::string_view end = line.substr(
            tab + 1, tab2 == std::string_view::npos ? std::string_view::npos : tab2 - tab - 1);
        return looks_like_time(line.substr(0, tab)) && looks_like_time(end);
    }
    return false;
}

AudacityReader::AudacityReader(std::istream& in, std::string file_name)
    : in_(in), file_name_(std::move(file_name)) {}

std::optional<TimedSegment> AudacityReader::next() {
    std::string& line = line_;
    while (fap::read_line(in_, line, file_name_, line_number_ + 1)) {
        ++line_number_;
        last_line_ = line;
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        if (line.front() == '\\') continue; // spectral-selection row of the label above
        auto error = [&](std::size_t column, std::size_t span, std::string code,
                         std::string message) {
            return error_at({file_name_, line_number_, column}, line, span, std::move(code),
                            std::move(message));
        };
        std::vector<Field> fields = split_label_line(line);
        std::optional<Ticks> times[2];
        for (int f = 0; f < 2; ++f) {
            const Field& field = fields[static_cast<std::size_t>(f)];
            std::string_view what = f == 0 ? "start" : "end";
            if (field.text.empty())
                throw error(
                    field.column, 1, "bad-time",
                    fmt::format("expected the {} time in seconds (Audacity label: "
                                "start<TAB>end<TAB>label), found {}",
                                what,
                                field.column > line.size() ? "end of line" : "an empty field"));
            times[f] = text::parse_seconds(field.text);
            if (!times[f])
                throw error(field.column, field.text.size(),
                            field.text.front() == '-' ? "negative-time" : "bad-time",
                            fmt::format("expected the {} time as seconds >= 0 (e.g. 1.25), found "
                                        "'{}'",
                                        what, field.text));
        }
        TimedSegment segment;
        segment.time.start = *times[0];
        segment.time.end = *times[1];
        segment.label = fields.size() > 2 ? std::string(fields[2].text) : std::string();
        segment.where = {file_name_, line_number_, fields[2].column};
        segment.source_line = line;
        if (segment.time.end < segment.time.start)
            throw error(fields[1].column, fields[1].text.size(), "backward-interval",
                        fmt::format("expected an end time at or after the start {} s, found {} "
                                    "s (a backward interval)",
                                    fields[0].text, fields[1].text));
        if (segment.time.start < previous_end_)
            throw error(fields[0].column, fields[0].text.size(), "overlapping-interval",
                        fmt::format("expected a start at or after {} s, where the interval of "
                                    "line {} ends, found {} s (overlapping intervals)",
                                    text::format_seconds(previous_end_), previous_line_,
                                    fields[0].text));
        previous_end_ = segment.time.end;
        previous_line_ = line_number_;
        ++segments_;
        return segment;
    }
    if (in_.bad())
        throw error_at({file_name_, line_number_, 0}, "", 1, "read-error",
                       "expected readable text, found an I/O error");
    if (segments_ == 0) // as the other readers: just after the last line
        throw error_at({file_name_, std::max<std::size_t>(line_number_, 1), last_line_.size() + 1},
                       last_line_, 1, "empty-timing",
                       "expected 'start<TAB>end<TAB>label' lines (Audacity label, seconds), "
                       "found none");
    return std::nullopt;
}

Timing read_audacity(std::istream& in, const std::string& file_name) {
    Timing timing;
    timing.format = "audacity";
    timing.level = SegmentLevel::syllable;
    AudacityReader reader(in, file_name);
    while (std::optional<TimedSegment> segment = reader.next())
        timing.segments.push_back(std::move(*segment));
    return timing;
}

} // namespace fapgen::synth
