// Reading text inputs within bounds: a line at a time, or a whole file, never more than the
// limits below, and never a NUL byte (binary input such as /dev/zero is refused where its
// first NUL is, not read without end).
#pragma once

#include "fapgen/fap/diagnostic.hpp"

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

namespace fapgen::fap {

// Longest line any reader accepts (1 MiB); longer lines are an error ("line-too-long"), not
// an allocation.
inline constexpr std::size_t kMaxLineLength = 1 << 20;

// Largest file a reader that needs its input whole accepts (256 MiB); a larger one is an
// error ("file-too-large") after reading one byte past the limit, not an allocation.
inline constexpr std::size_t kMaxWholeFileBytes = std::size_t{256} << 20;

// Reads line `line_number` of `file` (1-based, for messages) without its LF or CRLF; false at
// the end of the stream. Throws fapgen::Error "line-too-long" past kMaxLineLength bytes and
// "nul-byte" at the column of a NUL byte; the stream's state is that std::getline leaves.
bool read_line(std::istream& in, std::string& line, const std::string& file,
               std::size_t line_number);

// Reads the rest of the stream, at most `limit` bytes; throws fapgen::Error "file-too-large"
// beyond it and "read-error" on an I/O error, naming `file`.
std::string read_whole(std::istream& in, const std::string& file,
                       std::size_t limit = kMaxWholeFileBytes);

// read_whole for text: also stops at the first NUL byte, an error at its line and column
// ("nul-byte"), unless the text is UTF-16 (starts with a byte-order mark FF FE or FE FF).
std::string read_whole_text(std::istream& in, const std::string& file,
                            std::size_t limit = kMaxWholeFileBytes);

// Checks line `line_number` of `file` as read_line does, for readers that split a whole file
// into lines: throws fapgen::Error "nul-byte" at its first NUL byte, "line-too-long" past
// kMaxLineLength bytes.
void check_line(std::string_view line, const std::string& file, std::size_t line_number);

} // namespace fapgen::fap
