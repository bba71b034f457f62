// HTK / HTS label files: `start end label [score [aux...]]` per line, integer 100 ns times.
// HTS full-context labels (`p1^p2-p3+p4=p5@...`) stand for their current phone, p3.
#include "fapgen/fap/text_input.hpp"
#include "fapgen/fap/utf8.hpp"
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <fmt/format.h>
#include <sstream>

namespace fapgen::synth {
namespace {

using namespace timing_text;

// The current phone of an HTS full-context label, or nullopt for a plain label.
std::optional<std::string_view> full_context_phone(std::string_view label) {
    std::size_t caret = label.find('^');
    std::size_t minus = label.find('-', caret == label.npos ? 0 : caret + 1);
    if (minus == label.npos) return std::nullopt;
    std::size_t plus = label.find('+', minus + 1);
    if (plus == label.npos || (caret == label.npos && label.find('=') == label.npos))
        return std::nullopt;
    return label.substr(minus + 1, plus - minus - 1);
}

} // namespace

bool detect_htk(std::string_view head) {
    for (std::string_view line : split_lines(head)) {
        if (is_blank(line)) continue;
        std::vector<text::Token> tokens = text::split_blank(line);
        if (tokens.size() < 3 || !is_unsigned_integer(tokens[0].text) ||
            !is_unsigned_integer(tokens[1].text))
            return false;
        // Audacity labels with whole seconds also read "0<TAB>1<TAB>x": HTK uses spaces, or
        // times far beyond what seconds would be.
        return line.find('\t') == line.npos || tokens[1].text.size() >= 5;
    }
    return false;
}

HtkReader::HtkReader(std::istream& in, std::string file_name)
    : in_(in), file_name_(std::move(file_name)) {}

std::optional<TimedSegment> HtkReader::next() {
    std::string& line = line_;
    auto error = [&](std::size_t column, std::size_t span, std::string code, std::string message) {
        return error_at({file_name_, line_number_, column}, line, std::max<std::size_t>(span, 1),
                        std::move(code), std::move(message));
    };
    while (fap::read_line(in_, line, file_name_, line_number_ + 1)) {
        ++line_number_;
        if (line_number_ == 1 && line.starts_with(fap::utf8::kByteOrderMark))
            line.erase(0, fap::utf8::kByteOrderMark.size());
        last_line_ = line;
        if (is_blank(line)) continue;
        std::vector<text::Token> tokens = text::split_blank(line);
        if (tokens[0].text == "///" || tokens[0].text == ".")
            throw error(tokens[0].column, tokens[0].text.size(), "unsupported-label",
                        fmt::format("expected one level and one alternative of labels, "
                                    "found '{}' (split the file per alternative)",
                                    tokens[0].text));
        std::optional<Ticks> times[2];
        for (std::size_t f = 0; f < 2; ++f) {
            const char* what = f == 0 ? "start time" : "end time";
            if (tokens.size() <= f)
                throw error(line.size() + 1, 1, "truncated",
                            fmt::format("expected the {} (integer, 100 ns), found the end "
                                        "of the line",
                                        what));
            times[f] = integer_ticks(tokens[f].text);
            if (!times[f]) {
                bool label_only =
                    tokens.size() == 1 || (f == 0 && !text::is_plain_decimal(tokens[0].text));
                throw error(tokens[f].column, tokens[f].text.size(),
                            label_only ? "missing-time" : "bad-time",
                            label_only ? fmt::format("expected 'start end label' with integer "
                                                     "times of 100 ns, found the label '{}' "
                                                     "without times",
                                                     tokens[f].text)
                                       : bad_time_message(what, tokens[f].text, "100 ns"));
            }
        }
        if (tokens.size() < 3)
            throw error(line.size() + 1, 1, "truncated",
                        "expected a label after the end time, found the end of the line");
        std::string_view label = tokens[2].text;
        std::size_t column = tokens[2].column;
        if (std::optional<std::string_view> phone = full_context_phone(label)) {
            column += static_cast<std::size_t>(phone->data() - label.data());
            label = *phone;
            phone_level_ = true;
        }
        TimedSegment segment;
        segment.time = {*times[0], *times[1]};
        segment.label = std::string(label);
        segment.where = {file_name_, line_number_, column};
        segment.source_line = line;
        ++segments_;
        return segment;
    }
    if (in_.bad())
        throw error_at({file_name_, 0, 0}, "", 1, "read-error",
                       "expected readable text, found an I/O error");
    if (segments_ == 0) {
        line = last_line_;
        throw error_at({file_name_, std::max<std::size_t>(line_number_, 1), last_line_.size() + 1},
                       last_line_, 1, "empty-timing",
                       "expected 'start end label' lines (HTK label, 100 ns), found none");
    }
    return std::nullopt;
}

Timing read_htk(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    // UTF-16 and a byte-order mark become UTF-8 first; then the lines as they stream.
    std::istringstream text(read_all_utf8(in, file_name));
    HtkReader reader(text, file_name);
    Timing timing;
    timing.format = "htk";
    timing.level = SegmentLevel::syllable;
    while (std::optional<TimedSegment> segment = reader.next())
        timing.segments.push_back(std::move(*segment));
    if (reader.phone_level()) timing.level = SegmentLevel::phone;
    check_plausible_timing(timing, "100 ns", options);
    return timing;
}

} // namespace fapgen::synth
