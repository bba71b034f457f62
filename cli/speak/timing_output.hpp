// The timing fapgen-speak prints, in formats `fapgen synth --timing` reads.
#pragma once

#include "syllable_timing.hpp"

#include <ostream>
#include <string_view>
#include <vector>

namespace fapgen::speak {

struct TimingOutputFormat {
    std::string_view key;
    std::string_view description;
    void (*write)(std::ostream& out, const std::vector<SpokenSyllable>& syllables,
                  std::int64_t total_samples, int sample_rate);
};

// audacity: one label per syllable (seconds), with `sil` for pauses — read by every fapgen;
// textgrid: a Praat TextGrid with a "syllables" tier and a "phones" tier of espeak-ng phones.
const std::vector<TimingOutputFormat>& timing_output_formats();
const TimingOutputFormat* find_timing_output_format(std::string_view key);

// Samples to seconds as a fixed 7-decimal string (100 ns, fapgen's tick), e.g. "0.2297279".
std::string seconds(std::int64_t samples, int sample_rate);

} // namespace fapgen::speak
