#include "wav_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <stdexcept>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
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

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw std::runtime_error(fmt::format("{}: cannot {}: {}", path, what, std::strerror(errno)));
}

} // namespace

void write_wav_atomically(const std::string& path, int sample_rate,
                          std::span<const std::int16_t> pcm) {
    if (pcm.size() * 2 > 0xFFFFFFFFu - 36)
        throw std::runtime_error(fmt::format("{}: the speech is too long for a WAV file", path));
    std::vector<unsigned char> bytes = wav_bytes(sample_rate, pcm);
    std::string temporary = path + ".XXXXXX";
    int fd = mkstemp(temporary.data());
    if (fd < 0) fail(temporary, "create a temporary file");
    std::size_t written = 0;
    while (written < bytes.size()) {
        ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            ::close(fd);
            std::remove(temporary.c_str());
            fail(temporary, "write");
        }
        written += static_cast<std::size_t>(n);
    }
    // mkstemp creates the file 0600; a WAV is shared like any output file.
    mode_t mask = ::umask(0);
    ::umask(mask);
    if (::fchmod(fd, 0666 & ~mask) != 0 || ::fsync(fd) != 0 || ::close(fd) != 0) {
        std::remove(temporary.c_str());
        fail(temporary, "finish writing");
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
        std::remove(temporary.c_str());
        fail(path, "rename the temporary file into place");
    }
}

} // namespace fapgen::speak
