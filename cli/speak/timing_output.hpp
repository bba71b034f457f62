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
    // `total`: the length of the speech; pauses fill what the syllables leave of [0, total].
    void (*write)(std::ostream& out, const std::vector<SpokenSyllable>& syllables,
                  synth::Ticks total);
};

// audacity: one label per syllable (seconds), with `sil` for pauses — read by every fapgen;
// textgrid: a Praat TextGrid with a "syllables" tier and a "phones" tier of espeak-ng phones.
const std::vector<TimingOutputFormat>& timing_output_formats();
const TimingOutputFormat* find_timing_output_format(std::string_view key);

// Ticks as seconds, a fixed 7-decimal string (100 ns, one tick), e.g. "0.2297279".
std::string seconds(synth::Ticks time);

} // namespace fapgen::speak
