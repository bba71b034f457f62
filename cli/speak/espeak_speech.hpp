// Speech from libespeak-ng, synchronously, with its events: the audio and where each word and
// phoneme of the text begins in it.
#pragma once

#include "fapgen/synth/time.hpp"

#include <cstdint>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::speak {

struct SpeechEvent {
    enum class Kind { word, phoneme, end };
    Kind kind = Kind::word;
    std::size_t text_position = 0; // 1-based character of the spoken text
    std::size_t length = 0;        // of a word, in characters
    synth::Ticks time = 0;         // where it begins in the PCM (see ticks_of_samples)
    std::string phoneme;           // espeak-ng's mnemonic, for phoneme events
};

// A position in the PCM as fapgen's time: the nearest 100 ns tick, in integers, so that no two
// writers disagree.
synth::Ticks ticks_of_samples(std::int64_t samples, int sample_rate);

struct Speech {
    int sample_rate = 0;
    std::vector<std::int16_t> pcm; // mono
    std::vector<SpeechEvent> events;

    synth::Ticks time_of(std::int64_t sample) const {
        return ticks_of_samples(sample, sample_rate);
    }
    synth::Ticks duration() const { return time_of(std::ssize(pcm)); }
};

// Speaks plain UTF-8 text with a voice (e.g. "yue-Latn-jyutping"); `rate_wpm` 0 keeps the
// voice's rate. Throws std::runtime_error when the library or the voice cannot be used.
Speech speak(std::string_view text, const std::string& voice, int rate_wpm);

} // namespace fapgen::speak
