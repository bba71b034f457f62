// Maps espeak-ng's events back onto the annotation's syllables.
//
// fapgen-speak speaks the romanised syllables themselves, one space-separated word each, with
// the voice that reads Latin text as Jyutping or Pinyin; so each syllable is exactly one
// espeak-ng word, and its WORD event (matched by text position) is where it begins.
#pragma once

#include "espeak_speech.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace fapgen::speak {

// A syllable as spoken: its label with its tone digit, as given ("taai3"), over its interval,
// and its phones, espeak-ng's mnemonics ("t", "aai", "N"), over theirs.
struct SpokenSyllable {
    synth::Timed<std::string> syllable;
    synth::Timeline<std::string> phones;
};

// The text that speaks `syllables` one word each, and where each begins in it (1-based
// characters, as espeak-ng counts them); the syllables are ASCII. A comma follows syllable i
// where `pause_after[i]` is true, so that espeak-ng pauses there (ends a clause).
struct SpokenText {
    std::string text;
    std::vector<std::size_t> positions;
};
SpokenText text_for_syllables(const std::vector<std::string>& syllables,
                              const std::vector<bool>& pause_after = {});

// Each syllable runs from its WORD event to its word's boundary or pause phoneme ("_|", "_",
// "_:", ...), so pauses fall between syllables; its phones run from one phoneme event to the
// next, the first starting with the syllable (a stop's closure belongs to the stop). Throws
// std::runtime_error naming the syllable when espeak-ng did not speak it as one word.
std::vector<SpokenSyllable> time_syllables(const std::vector<std::string>& syllables,
                                           const SpokenText& spoken, const Speech& speech);

// The end of the speech: one past the last sample louder than `threshold` of full scale (0.005
// is -46 dBFS).
synth::Ticks speech_end(const Speech& speech, double threshold = 0.005);

} // namespace fapgen::speak
