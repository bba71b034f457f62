#include "fapgen/fap/text_input.hpp"
#include "fapgen/synth/timing.hpp"
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <array>
#include <fmt/format.h>
#include <sstream>

namespace fapgen::synth {

bool is_silence_label(std::string_view label) {
    return label.empty() || label == "sil" || label == "sp" || label == "pau" || label == "_";
}

namespace {

// synth's Audacity reader checks its own layout; the plausibility checks all readers share
// are added here.
Timing read_audacity_checked(std::istream& in, const std::string& file_name,
                             const TimingOptions& options) {
    Timing timing = read_audacity(in, file_name);
    check_plausible_timing(timing, "seconds", options);
    return timing;
}

// One row per format; detection tries them in this order, so more specific layouts come first:
// TextGrid, Polly and Azure have unmistakable heads; the syllable list's 9 typed columns before
// .pho (a name and numbers); xlabel's `#` header before the bare number layouts; HTK's integer
// times before Audacity's decimals.
constexpr std::array<TimingFormat, 10> kFormats{{
    {"textgrid", "Praat TextGrid, long or short text form (--tier NAME picks the tier)", "seconds",
     detect_textgrid, read_textgrid},
    {"polly", "Amazon Polly speech marks: JSON lines of word and viseme marks", "milliseconds",
     detect_polly, read_polly},
    {"azure", "Azure Speech SDK events: JSON lines of VisemeReceived and WordBoundary", "100 ns",
     detect_azure, read_azure},
    {"syllable-list",
     "the original system's list: syllable pause dur pw_boundary tone stressed P A D",
     "milliseconds", detect_syllable_list, read_syllable_list},
    {"marytts", "MaryTTS REALISED_DURATIONS: '#', then 'end 125 phone'", "seconds", detect_marytts,
     read_marytts},
    {"festival", "Festival xlabel (utt.save.segs/words): header, '#', then 'end 100 label'",
     "seconds", detect_festival, read_festival},
    {"flite", "flite -psdur: 'phone:end phone:end ...'", "seconds", detect_flite, read_flite},
    {"htk", "HTK/HTS label: 'start end label', integer 100 ns (full-context labels too)", "100 ns",
     detect_htk, read_htk},
    {"audacity", "Audacity label track: start<TAB>end<TAB>label", "seconds", detect_audacity,
     read_audacity_checked},
    {"pho", "MBROLA .pho: 'phoneme duration_ms [position% pitch]...'", "milliseconds", detect_pho,
     read_pho},
}};

constexpr std::size_t kDetectionHead = kTimingDetectionHead;

} // namespace

std::span<const TimingFormat> timing_formats() {
    return kFormats;
}

const TimingFormat* find_timing_format(std::string_view key) {
    for (const TimingFormat& f : kFormats)
        if (f.key == key) return &f;
    return nullptr;
}

const TimingFormat* detect_timing_format(std::string_view head) {
    for (const TimingFormat& f : kFormats)
        if (f.detect(head)) return &f;
    return nullptr;
}

std::string timing_format_keys() {
    std::string keys;
    for (const TimingFormat& f : kFormats)
        keys += fmt::format("{}{}", keys.empty() ? "" : ", ", f.key);
    return keys;
}

const TimingFormat& choose_timing_format(std::string_view content, const std::string& file_name,
                                         std::optional<std::string_view> forced_format,
                                         const DiagnosticSink& notes) {
    const TimingFormat* format = nullptr;
    if (forced_format) {
        format = find_timing_format(*forced_format);
        if (!format)
            throw error_at({file_name, 0, 0}, "", 1, "unknown-timing-format",
                           fmt::format("expected a timing format among {}, found '{}' "
                                       "(--timing-format)",
                                       timing_format_keys(), *forced_format));
        return *format;
    }
    std::istringstream head_stream(std::string(content.substr(0, kDetectionHead)));
    std::string head = timing_text::read_all_utf8(head_stream, file_name);
    // Binary input (/dev/zero, an audio file given as the timing) is refused at its first NUL.
    {
        const std::vector<std::string_view> lines = timing_text::split_lines(head);
        for (std::size_t n = 0; n < lines.size(); ++n)
            fap::check_line(lines[n], file_name, n + 1);
    }
    format = detect_timing_format(head);
    if (!format) {
        std::vector<std::string_view> lines = timing_text::split_lines(head);
        std::size_t first = 0;
        while (first < lines.size() && timing_text::is_blank(lines[first]))
            ++first;
        if (first == lines.size())
            throw error_at({file_name, 1, 1}, "", 1, "empty-timing",
                           "expected a timing file, found an empty one");
        throw error_at({file_name, first + 1, 1}, std::string(lines[first]), lines[first].size(),
                       "unknown-timing-format",
                       fmt::format("expected a timing file in one of the formats {} "
                                   "(docs/timing-formats.md), found a line none of them "
                                   "starts with; --timing-format NAME forces one",
                                   timing_format_keys()));
    }
    if (notes)
        notes({Severity::note,
               {file_name, 0, 0},
               fmt::format("detected timing format '{}' ({}; times in {})", format->key,
                           format->description, format->unit),
               "",
               1,
               "timing-format"});
    return *format;
}

Timing read_timing(std::istream& in, const std::string& file_name,
                   std::optional<std::string_view> forced_format, const TimingOptions& options,
                   const DiagnosticSink& notes) {
    // Read once: standard input cannot be rewound after detection looked at it.
    std::string content = fap::read_whole_text(in, file_name);
    const TimingFormat& format = choose_timing_format(content, file_name, forced_format, notes);
    std::istringstream body(content);
    return format.read(body, file_name, options);
}

} // namespace fapgen::synth
