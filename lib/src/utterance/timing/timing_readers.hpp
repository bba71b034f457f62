// The readers behind timing_formats(), one pair of functions per format.
#pragma once

#include "fapgen/synth/timing.hpp"

#include <istream>
#include <optional>
#include <string>

namespace fapgen::synth {

// timing_formats.cpp adapts it to TimingOptions.
bool detect_audacity(std::string_view head);
Timing read_audacity(std::istream& in, const std::string& file_name);
// The label track a line at a time: the next segment, or nullopt at the end (an error when the
// track had none). read_audacity reads through it.
class AudacityReader {
public:
    AudacityReader(std::istream& in, std::string file_name);
    std::optional<TimedSegment> next();

private:
    std::istream& in_;
    std::string file_name_;
    std::string line_, last_line_;
    std::size_t line_number_ = 0, previous_line_ = 0, segments_ = 0;
    Ticks previous_end_ = 0;
};

bool detect_textgrid(std::string_view head);
Timing read_textgrid(std::istream& in, const std::string& file_name, const TimingOptions& options);

bool detect_polly(std::string_view head);
Timing read_polly(std::istream& in, const std::string& file_name, const TimingOptions& options);

bool detect_azure(std::string_view head);
Timing read_azure(std::istream& in, const std::string& file_name, const TimingOptions& options);

bool detect_syllable_list(std::string_view head);
Timing read_syllable_list(std::istream& in, const std::string& file_name,
                          const TimingOptions& options);

bool detect_marytts(std::string_view head);
Timing read_marytts(std::istream& in, const std::string& file_name, const TimingOptions& options);

bool detect_festival(std::string_view head);
Timing read_festival(std::istream& in, const std::string& file_name, const TimingOptions& options);

bool detect_flite(std::string_view head);
Timing read_flite(std::istream& in, const std::string& file_name, const TimingOptions& options);

bool detect_htk(std::string_view head);
Timing read_htk(std::istream& in, const std::string& file_name, const TimingOptions& options);
// HTK labels a line at a time (UTF-8; a byte-order mark is dropped), without the plausibility
// checks; read_htk reads through it. phone_level(): some label so far was full-context.
class HtkReader {
public:
    HtkReader(std::istream& in, std::string file_name);
    std::optional<TimedSegment> next();
    bool phone_level() const { return phone_level_; }

private:
    std::istream& in_;
    std::string file_name_;
    std::string line_, last_line_;
    std::size_t line_number_ = 0, segments_ = 0;
    bool phone_level_ = false;
};

bool detect_pho(std::string_view head);
Timing read_pho(std::istream& in, const std::string& file_name, const TimingOptions& options);

} // namespace fapgen::synth
