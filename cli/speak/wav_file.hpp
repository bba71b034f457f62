// 16-bit mono PCM WAV files, written atomically.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace fapgen::speak {

// Writes a RIFF/WAVE file through a temporary file in the same folder renamed over `path`, so
// that readers never see half a file. Throws std::runtime_error naming the file on failure.
void write_wav_atomically(const std::string& path, int sample_rate,
                          std::span<const std::int16_t> pcm);

} // namespace fapgen::speak
