// UTF-8 and UTF-16 text: fapgen's one decoder, validator and encoder (RFC 3629: no overlong
// forms, no surrogates, nothing above U+10FFFF), used by the format library, the synthesis
// library and the programs alike.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::fap::utf8 {

// What Windows editors put before UTF-8 text.
inline constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";
// U+FFFD, written where text cannot be represented.
inline constexpr char32_t kReplacementCharacter = 0xFFFD;

// What keeps the bytes at the start of a text from being one well-formed sequence.
enum class Fault {
    none,
    bad_lead,         // a byte no sequence starts with: a continuation byte, 0xF8-0xFF
    truncated,        // the text ends before the bytes its lead byte announces
    not_continuation, // a byte inside the sequence is not a continuation byte (10xxxxxx)
    overlong,         // more bytes than the value needs (0xC0 0xAF for '/')
    surrogate,        // U+D800-U+DFFF, which only UTF-16 uses
    too_large,        // above U+10FFFF
};

// The first sequence of a text.
struct Sequence {
    // The value; with overlong, surrogate and too_large, the value the bytes spell. The lead
    // byte with bad_lead.
    char32_t code_point = 0;
    // Bytes of the sequence; with a fault, the bytes the lead announces (1 for bad_lead).
    std::size_t length = 0;
    Fault fault = Fault::none;
    // Offset in the sequence of the byte at fault: the byte that is not a continuation, else 0.
    std::size_t fault_offset = 0;
};

// The sequence that starts `text`; a zero Sequence for empty text.
Sequence decode_first(std::string_view text);

// Bytes at the start of `text` that are well-formed UTF-8.
std::size_t valid_prefix(std::string_view text);
bool is_valid(std::string_view text);

// The first place where `text` is not well-formed UTF-8: the offset of the byte at fault and
// what is wrong there, for a located message ("expected UTF-8 text, found byte 0xFF").
struct Invalid {
    std::size_t offset = 0;
    std::string message;
};
std::optional<Invalid> first_invalid(std::string_view text);

// Each code point of `text` as its bytes; a byte that does not start a well-formed sequence
// stands alone.
std::vector<std::string_view> split(std::string_view text);

// `text` with each byte that does not start a well-formed sequence replaced by `replacement`
// (e.g. "\\ufffd" in JSON): one replacement per byte, so "\xC0\x80" gives two.
std::string replace_invalid(std::string_view text, std::string_view replacement);

// Appends a code point as UTF-8; what is not a Unicode scalar value (a surrogate, a value above
// U+10FFFF) is written as U+FFFD, so the result is always valid.
void append(std::string& out, char32_t code_point);

enum class ByteOrder { little_endian, big_endian };

// UTF-16 bytes (without their byte-order mark) as UTF-8: surrogate pairs joined, an unpaired
// surrogate written as U+FFFD, an odd last byte dropped.
std::string from_utf16(std::string_view bytes, ByteOrder order);

// Columns a code point (the first sequence of `piece`) takes on a terminal: 2 for East Asian
// wide and fullwidth characters, 0 for combining marks, 1 for everything else, a byte that
// starts no well-formed sequence included.
std::size_t column_width(std::string_view piece);
// Columns a text takes on a terminal: the sum of its code points' widths.
std::size_t display_width(std::string_view text);

} // namespace fapgen::fap::utf8
