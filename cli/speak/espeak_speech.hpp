// Speech from libespeak-ng, synchronously, with its events: the audio and where each word and
// phoneme of the text begins in it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::speak {

struct SpeechEvent {
    enum class Kind { word, phoneme, end };
    Kind kind = Kind::word;
    std::size_t text_position = 0; // 1-based character of the spoken text
    std::size_t length = 0;        // of a word, in characters
    std::int64_t sample = 0;       // where it begins in the PCM
    std::string phoneme;           // espeak-ng's mnemonic, for phoneme events
};

struct Speech {
    int sample_rate = 0;
    std::vector<std::int16_t> pcm; // mono
    std::vector<SpeechEvent> events;
};

// Speaks plain UTF-8 text with a voice (e.g. "yue-Latn-jyutping"); `rate_wpm` 0 keeps the
// voice's rate. Throws std::runtime_error when the library or the voice cannot be used.
Speech speak(std::string_view text, const std::string& voice, int rate_wpm);

} // namespace fapgen::speak
