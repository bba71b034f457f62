// Timing as TTS engines emit it: labelled intervals on an integer time base, read by one reader
// per format from a table (timing_formats()).
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/time.hpp"

#include <cstdint>
#include <istream>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

// One phone of a syllable, as the timing file gave it.
struct TimedPhone {
    Interval time;
    std::string label;    // as written, e.g. "aai3", "t", "AY1"
    SourceLocation where; // where the phone was read
};

// What the original system's one-syllable-per-line list carries besides times
// (docs/timing-formats.md, "syllable-list").
struct SyllableAnnotation {
    bool starts_word = false; // pw_boundary: this syllable begins a prosodic word
    int tone = 0;
    bool stressed = false;
    double pleasure = 0;
    double arousal = 0;
    double dominance = 0; // read and validated; the model does not use it
};

// One labelled interval of a timing file.
struct TimedSegment {
    Interval time;
    std::string label;       // as written: a syllable, a phone, or a silence label
    SourceLocation where;    // where the segment was read, for messages; the column is the
                             // label's, which messages about pairing point at
    std::string source_line; // the line as read, for carets (may be empty)
    // The phones of a syllable grouped from phone-level timing, kept for lip sync; and the
    // annotation of formats that carry their own (the original system's syllable list).
    std::vector<TimedPhone> phones;
    std::optional<SyllableAnnotation> annotation;
};

enum class SegmentLevel { syllable, phone, word };

struct Timing {
    std::string format; // key of the reader that produced it, e.g. "audacity"
    SegmentLevel level = SegmentLevel::syllable;
    std::vector<TimedSegment> segments; // in time order, silences included
};

// Silence labels shared by the formats: sil, sp, pau, _, and the empty label.
bool is_silence_label(std::string_view label);

// Settings of the readers; the defaults suit speech.
struct TimingOptions {
    std::string tier;                              // TextGrid --tier; empty picks a default
    Ticks longest_segment = 5 * kTicksPerSecond;   // a non-silent segment longer is an error
    Ticks shortest_segment = kTicksPerMillisecond; // a non-silent segment shorter is an error
    Ticks shortest_listed_syllable = 20 * kTicksPerMillisecond; // syllable-list `dur`
    // A time later is an error, silences included: it keeps frame arithmetic in 64 bits at
    // any frame rate and a stream's length bounded.
    Ticks latest_time = 24 * 3600 * kTicksPerSecond;
};

struct TimingFormat {
    std::string_view key;         // as given to --timing-format
    std::string_view description; // for help text
    std::string_view unit;        // named in messages about implausible times
    // Whether the start of a file (its first few KiB) looks like this format.
    bool (*detect)(std::string_view head);
    // Reads a whole file; throws fapgen::Error with the file, line and column on bad input,
    // including implausible times (check_plausible_timing).
    Timing (*read)(std::istream& in, const std::string& file_name, const TimingOptions& options);
};

std::span<const TimingFormat> timing_formats();
const TimingFormat* find_timing_format(std::string_view key);
// The first format whose detect() accepts `head`, in table order; nullptr when none does.
const TimingFormat* detect_timing_format(std::string_view head);
// "audacity, htk, textgrid, ..." for help and messages.
std::string timing_format_keys();

// Reads a timing file: the format is `forced_format` (--timing-format) or detected from the
// content, and a note "detected timing format X" goes to `notes`. Throws fapgen::Error for an
// unknown forced format, undetectable content, and anything the reader rejects.
Timing read_timing(std::istream& in, const std::string& file_name,
                   std::optional<std::string_view> forced_format, const TimingOptions& options = {},
                   const DiagnosticSink& notes = {});

// Rejects what no real timing looks like: backward, overlapping or out-of-order intervals, and
// non-silent segments too long or too short for `unit` (the message says which unit was assumed
// and which one the numbers would fit). Every reader calls it; public for readers elsewhere.
void check_plausible_timing(const Timing& timing, std::string_view unit,
                            const TimingOptions& options);
// The same checks a segment at a time, for timing read as it arrives.
class TimingChecker {
public:
    TimingChecker(std::string_view unit, const TimingOptions& options);
    void check(const TimedSegment& segment);

private:
    std::string unit_;
    TimingOptions options_;
    bool has_previous_ = false;
    Interval previous_time_;
    std::string previous_label_;
    std::size_t previous_line_ = 0;
};

// The format a timing is read in: `forced_format` (--timing-format), or the one detected from
// `head` (the file's first 4 KiB), with a note "detected timing format X" to `notes`. Throws
// fapgen::Error as read_timing does.
const TimingFormat& choose_timing_format(std::string_view head, const std::string& file_name,
                                         std::optional<std::string_view> forced_format,
                                         const DiagnosticSink& notes = {});
inline constexpr std::size_t kTimingDetectionHead = 4096;

} // namespace fapgen::synth
