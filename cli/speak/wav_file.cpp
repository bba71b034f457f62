#include "wav_file.hpp"

#include "fapgen/fap/output.hpp"

#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace fapgen::speak {
namespace {

void put_u16(std::vector<unsigned char>& out, std::uint32_t v) {
    out.push_back(static_cast<unsigned char>(v & 0xFF));
    out.push_back(static_cast<unsigned char>((v >> 8) & 0xFF));
}
void put_u32(std::vector<unsigned char>& out, std::uint32_t v) {
    put_u16(out, v & 0xFFFF);
    put_u16(out, v >> 16);
}
void put_tag(std::vector<unsigned char>& out, const char* tag) {
    out.insert(out.end(), tag, tag + 4);
}

// The whole file in memory: little-endian RIFF header, "fmt " PCM chunk, "data" chunk.
std::vector<unsigned char> wav_bytes(int sample_rate, std::span<const std::int16_t> pcm) {
    const auto rate = static_cast<std::uint32_t>(sample_rate);
    const auto data_size = static_cast<std::uint32_t>(pcm.size() * 2);
    std::vector<unsigned char> out;
    out.reserve(44 + data_size);
    put_tag(out, "RIFF");
    put_u32(out, 36 + data_size);
    put_tag(out, "WAVE");
    put_tag(out, "fmt ");
    put_u32(out, 16); // chunk size
    put_u16(out, 1);  // PCM
    put_u16(out, 1);  // mono
    put_u32(out, rate);
    put_u32(out, rate * 2); // bytes per second
    put_u16(out, 2);        // block align
    put_u16(out, 16);       // bits per sample
    put_tag(out, "data");
    put_u32(out, data_size);
    for (std::int16_t s : pcm)
        put_u16(out, static_cast<std::uint16_t>(s));
    return out;
}

} // namespace

void write_wav_atomically(const std::string& path, int sample_rate,
                          std::span<const std::int16_t> pcm) {
    if (pcm.size() * 2 > 0xFFFFFFFFu - 36)
        throw std::runtime_error(fmt::format("{}: the speech is too long for a WAV file", path));
    std::vector<unsigned char> bytes = wav_bytes(sample_rate, pcm);
    fap::OutputFile out(path); // complete or absent, as every fapgen output
    out.stream().write(reinterpret_cast<const char*>(bytes.data()),
                       static_cast<std::streamsize>(bytes.size()));
    out.commit();
}

} // namespace fapgen::speak
