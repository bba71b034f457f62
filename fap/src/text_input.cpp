#include "fapgen/fap/text_input.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <fmt/format.h>

namespace fapgen::fap {

namespace {

void check_no_nul(std::string_view line, const std::string& file, std::size_t line_number) {
    const std::size_t nul = line.find('\0');
    if (nul == std::string_view::npos) return;
    throw error_at({file, line_number, nul + 1}, std::string(line.substr(0, nul)), 1, "nul-byte",
                   fmt::format("expected text, found a NUL byte (byte {} of line {}: a binary "
                               "file?)",
                               nul + 1, line_number));
}

[[noreturn]] void too_long(std::string_view line, const std::string& file,
                           std::size_t line_number) {
    throw error_at({file, line_number, kMaxLineLength + 1},
                   std::string(line.substr(0, kMaxLineLength)), 1, "line-too-long",
                   fmt::format("expected a line of at most {} bytes, found line {} longer",
                               kMaxLineLength, line_number));
}

} // namespace

void check_line(std::string_view line, const std::string& file, std::size_t line_number) {
    check_no_nul(line.substr(0, kMaxLineLength), file, line_number);
    if (line.size() > kMaxLineLength) too_long(line, file, line_number);
}

bool read_line(std::istream& in, std::string& line, const std::string& file,
               std::size_t line_number) {
    line.clear();
    std::array<char, 1 << 14> chunk;
    bool any = false;
    for (;;) {
        // getline stops at a '\n' (taken, not stored), at the end of the input, or with
        // failbit once the chunk is full.
        in.getline(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        auto got = static_cast<std::size_t>(in.gcount());
        const bool full = in.fail() && !in.eof() && !in.bad() && got == chunk.size() - 1;
        const bool newline = !in.fail() && !in.eof() && got > 0;
        if (newline) --got; // gcount counts the '\n'
        any = any || got > 0 || newline || (!in.fail() && in.eof());
        const std::size_t before = line.size();
        if (before + got > kMaxLineLength) {
            line.append(chunk.data(), kMaxLineLength + 1 - before);
            check_line(line, file, line_number);
        }
        line.append(chunk.data(), got);
        if (std::memchr(line.data() + before, '\0', got)) check_no_nul(line, file, line_number);
        if (!full) break;
        in.clear(); // a full chunk: the line goes on
    }
    if (!any) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
}

namespace {

std::string read_up_to(std::istream& in, const std::string& file, std::size_t limit, bool text) {
    std::string bytes;
    std::array<char, 1 << 16> chunk;
    while (in) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        const auto got = static_cast<std::size_t>(in.gcount());
        if (bytes.size() + got > limit)
            throw error_at({file, 0, 0}, "", 1, "file-too-large",
                           fmt::format("expected a file of at most {} bytes ({} MiB), found a "
                                       "larger one",
                                       limit, limit >> 20));
        const std::size_t before = bytes.size();
        bytes.append(chunk.data(), got);
        if (before == 0 && (bytes.starts_with("\xFF\xFE") || bytes.starts_with("\xFE\xFF")))
            text = false; // UTF-16: its NUL bytes are halves of characters
        if (text && std::memchr(bytes.data() + before, '\0', got)) {
            const std::size_t nul = bytes.find('\0', before);
            const std::size_t line_start = bytes.rfind('\n', nul) + 1; // npos + 1 is 0
            const auto line = static_cast<std::size_t>(
                std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(nul), '\n'));
            check_line(std::string_view(bytes).substr(line_start, nul + 1 - line_start), file,
                       line + 1);
        }
    }
    if (in.bad())
        throw error_at({file, 0, 0}, "", 1, "read-error",
                       "expected readable text, found an I/O error");
    return bytes;
}

} // namespace

std::string read_whole(std::istream& in, const std::string& file, std::size_t limit) {
    return read_up_to(in, file, limit, false);
}

std::string read_whole_text(std::istream& in, const std::string& file, std::size_t limit) {
    return read_up_to(in, file, limit, true);
}

} // namespace fapgen::fap
