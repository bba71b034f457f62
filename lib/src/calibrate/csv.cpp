#include "calibrate/csv.hpp"

#include "common/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace fapgen::synth::csv {
namespace {

bool blank(char c) {
    return c == ' ' || c == '\t';
}

// [+-]? (digits [. digits*] | . digits) ([eE] [+-]? digits)?
bool is_number(std::string_view s) {
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9')
        ++i, ++digits;
    if (i < s.size() && s[i] == '.') {
        ++i;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9')
            ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        std::size_t exponent = 0;
        while (i < s.size() && s[i] >= '0' && s[i] <= '9')
            ++i, ++exponent;
        if (exponent == 0) return false;
    }
    return i == s.size();
}

std::string shown(std::string_view text) {
    return text.empty() ? std::string("nothing") : fmt::format("'{}'", text);
}

} // namespace

std::vector<Cell> split(std::string_view line) {
    std::vector<Cell> cells;
    std::size_t start = 0;
    while (true) {
        std::size_t end = line.find(',', start);
        if (end == std::string_view::npos) end = line.size();
        std::size_t a = start, b = end;
        while (a < b && blank(line[a]))
            ++a;
        while (b > a && blank(line[b - 1]))
            --b;
        cells.push_back({line.substr(a, b - a), a + 1});
        if (end == line.size()) break;
        start = end + 1;
    }
    return cells;
}

bool Lines::next() {
    while (text::read_line(in_, line_)) {
        ++number_;
        if (number_ == 1 && line_.starts_with("\xEF\xBB\xBF")) line_.erase(0, 3);
        if (std::all_of(line_.begin(), line_.end(), blank)) continue;
        return true;
    }
    if (in_.bad())
        throw error_at({file_, 0, 0}, "", 1, "read-error",
                       "expected a readable file, found a read error");
    return false;
}

Error Lines::error(std::size_t column, std::size_t span, std::string code,
                   std::string message) const {
    return error_at({file_, number_, column}, line_, std::max<std::size_t>(span, 1),
                    std::move(code), std::move(message));
}

const Cell& Lines::cell(const std::vector<Cell>& cells, std::size_t index,
                        std::string_view header) const {
    if (index < cells.size()) return cells[index];
    throw error(line_.size() + 1, 1, "track-cell",
                fmt::format("expected a cell under '{}' (column {} of the header), found the "
                            "end of the row after {} cells",
                            header, index + 1, cells.size()));
}

double Lines::number(const Cell& cell, std::string_view what) const {
    double value = 0;
    if (is_number(cell.text)) {
        std::string_view s = cell.text;
        if (s.front() == '+') s.remove_prefix(1);
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
        if (ec == std::errc{} && end == s.data() + s.size() && std::isfinite(value)) return value;
    }
    throw error(cell.column, cell.text.size(), "track-number",
                fmt::format("expected {} (a decimal number), found {}", what, shown(cell.text)));
}

Ticks Lines::seconds(const Cell& cell) const {
    std::string_view s = cell.text;
    bool negative = !s.empty() && s.front() == '-';
    if (negative || (!s.empty() && s.front() == '+')) s.remove_prefix(1);
    if (auto t = text::parse_seconds(s)) return negative ? -*t : *t;
    throw error(cell.column, cell.text.size(), "track-number",
                fmt::format("expected a time in seconds (a decimal such as 0.040), found {}",
                            shown(cell.text)));
}

std::size_t require_column(const Lines& lines, const std::vector<Cell>& header,
                           std::string_view name, std::string_view format) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i].text == name) return i;
    throw lines.error(lines.line().size() + 1, 1, "track-column",
                      fmt::format("expected a column '{}' in the header of {}, found the end "
                                  "of the header",
                                  name, format));
}

void append_sample(const Lines& lines, const Cell& time_cell, HeadTrack& track,
                   std::vector<std::size_t>& sample_lines, TrackSample sample) {
    if (!track.samples.empty() && sample.time <= track.samples.back().time)
        throw lines.error(time_cell.column, time_cell.text.size(), "track-time-order",
                          fmt::format("expected a time after {} s (line {}), found {}",
                                      text::format_seconds(track.samples.back().time),
                                      sample_lines.back(), shown(time_cell.text)));
    track.samples.push_back(sample);
    sample_lines.push_back(lines.number());
}

double median_rate(const HeadTrack& track) {
    if (track.samples.size() < 2) return 0;
    std::vector<Ticks> steps;
    steps.reserve(track.samples.size() - 1);
    for (std::size_t i = 1; i < track.samples.size(); ++i)
        steps.push_back(track.samples[i].time - track.samples[i - 1].time);
    auto middle = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2);
    std::nth_element(steps.begin(), middle, steps.end());
    return static_cast<double>(kTicksPerSecond) / static_cast<double>(*middle);
}

void require_samples(const HeadTrack& track, std::string_view what, SourceLocation where,
                     std::string source_line) {
    for (const TrackSample& s : track.samples)
        if (s.pitch) return;
    throw error_at(std::move(where), std::move(source_line), 1, "track-no-samples",
                   fmt::format("expected at least one {} with a head pitch, found {}", what,
                               track.samples.empty() ? "none at all" : "only gaps"));
}

} // namespace fapgen::synth::csv
