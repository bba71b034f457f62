// Built on utf8cpp (Debian's libutfcpp-dev), which stays private to this file: it validates,
// decodes and encodes; what is added here is what a located diagnostic needs to say, i.e.
// which byte of a bad sequence is at fault and why.
#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <fmt/format.h>
#include <utf8.h>

namespace fapgen::fap::utf8 {
namespace {

bool is_continuation(unsigned char byte) {
    return (byte & 0xC0) == 0x80;
}

// Bytes a lead byte announces, 0 for a byte no sequence starts with.
std::size_t announced_length(unsigned char lead) {
    if (lead < 0x80) return 1;
    if ((lead >> 5) == 0x6) return 2;
    if ((lead >> 4) == 0xE) return 3;
    if ((lead >> 3) == 0x1E) return 4;
    return 0;
}

bool is_scalar_value(char32_t c) {
    return c <= 0x10FFFF && !(c >= 0xD800 && c <= 0xDFFF);
}

// East Asian wide and fullwidth blocks: two columns each.
bool is_wide(char32_t c) {
    constexpr std::array<std::pair<char32_t, char32_t>, 14> kWide{{
        {0x1100, 0x115F},
        {0x2E80, 0x303E},
        {0x3041, 0x33FF},
        {0x3400, 0x4DBF},
        {0x4E00, 0x9FFF},
        {0xA000, 0xA4CF},
        {0xAC00, 0xD7A3},
        {0xF900, 0xFAFF},
        {0xFE30, 0xFE4F},
        {0xFF00, 0xFF60},
        {0xFFE0, 0xFFE6},
        {0x1F300, 0x1F64F},
        {0x1F900, 0x1F9FF},
        {0x20000, 0x3FFFD},
    }};
    return std::any_of(kWide.begin(), kWide.end(),
                       [c](auto range) { return c >= range.first && c <= range.second; });
}

bool is_combining(char32_t c) {
    return (c >= 0x0300 && c <= 0x036F) || (c >= 0x20D0 && c <= 0x20FF) ||
           (c >= 0xFE20 && c <= 0xFE2F);
}

} // namespace

std::size_t valid_prefix(std::string_view text) {
    return static_cast<std::size_t>(::utf8::find_invalid(text.begin(), text.end()) - text.begin());
}

bool is_valid(std::string_view text) {
    return ::utf8::is_valid(text);
}

Sequence decode_first(std::string_view text) {
    if (text.empty()) return {};
    // The longest sequence is 4 bytes: a window that starts with a well-formed one is valid
    // past its first byte.
    const std::string_view window = text.substr(0, 4);
    if (valid_prefix(window) > 0) {
        auto it = window.begin();
        const auto value = static_cast<char32_t>(::utf8::unchecked::next(it));
        return {value, static_cast<std::size_t>(it - window.begin())};
    }
    const auto lead = static_cast<unsigned char>(text[0]);
    const std::size_t length = announced_length(lead);
    if (length == 0) return {lead, 1, Fault::bad_lead, 0};
    for (std::size_t k = 1; k < length; ++k) {
        if (k >= text.size()) return {0, length, Fault::truncated, 0};
        if (!is_continuation(static_cast<unsigned char>(text[k])))
            return {0, length, Fault::not_continuation, k};
    }
    // Well-formed bytes that spell a value UTF-8 does not allow.
    auto it = window.begin();
    const auto value = static_cast<char32_t>(::utf8::unchecked::next(it));
    static constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (value < kSmallest[length]) return {value, length, Fault::overlong, 0};
    if (value >= 0xD800 && value <= 0xDFFF) return {value, length, Fault::surrogate, 0};
    return {value, length, Fault::too_large, 0};
}

std::optional<Invalid> first_invalid(std::string_view text) {
    const std::size_t at = valid_prefix(text);
    if (at == text.size()) return std::nullopt;
    const Sequence s = decode_first(text.substr(at));
    const auto lead = static_cast<unsigned char>(text[at]);
    const auto code_point = [](char32_t c) {
        return fmt::format("U+{:04X}", static_cast<std::uint32_t>(c));
    };
    switch (s.fault) {
    case Fault::none: // not reached: the prefix ends at a fault
    case Fault::bad_lead:
        return Invalid{
            at, fmt::format("expected UTF-8 text, found byte 0x{:02X}{}", lead,
                            (lead & 0xC0) == 0x80 ? " (a continuation byte without a lead)" : "")};
    case Fault::truncated:
        return Invalid{at, fmt::format("expected {} bytes of UTF-8 from byte 0x{:02X}, found the "
                                       "end of the text",
                                       s.length, lead)};
    case Fault::not_continuation:
        // A sequence cut by a line end is a truncated one, at its lead byte.
        if (const char cut = text[at + s.fault_offset]; cut == '\n' || cut == '\r')
            return Invalid{at, fmt::format("expected {} bytes of UTF-8 from byte 0x{:02X}, found "
                                           "the end of the line",
                                           s.length, lead)};
        return Invalid{at + s.fault_offset,
                       fmt::format("expected a UTF-8 continuation byte, found 0x{:02X}",
                                   static_cast<unsigned char>(text[at + s.fault_offset]))};
    case Fault::overlong:
        return Invalid{at, fmt::format("expected the shortest UTF-8 form, found an overlong "
                                       "encoding of {}",
                                       code_point(s.code_point))};
    case Fault::surrogate:
        return Invalid{at, fmt::format("expected a Unicode scalar value, found the surrogate {}",
                                       code_point(s.code_point))};
    case Fault::too_large:
        return Invalid{at, fmt::format("expected a code point up to U+10FFFF, found U+{:X}",
                                       static_cast<std::uint32_t>(s.code_point))};
    }
    return std::nullopt;
}

std::vector<std::string_view> split(std::string_view text) {
    std::vector<std::string_view> points;
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t valid = valid_prefix(text.substr(i));
        const std::string_view run = text.substr(i, valid);
        for (auto it = run.begin(); it != run.end();) {
            const auto start = it;
            ::utf8::unchecked::next(it);
            points.push_back(run.substr(static_cast<std::size_t>(start - run.begin()),
                                        static_cast<std::size_t>(it - start)));
        }
        i += valid;
        if (i < text.size()) points.push_back(text.substr(i++, 1));
    }
    return points;
}

std::string replace_invalid(std::string_view text, std::string_view replacement) {
    std::string out;
    out.reserve(text.size());
    std::size_t i = 0;
    while (i < text.size()) {
        const std::size_t valid = valid_prefix(text.substr(i));
        out.append(text.substr(i, valid));
        i += valid;
        if (i < text.size()) {
            out.append(replacement);
            ++i;
        }
    }
    return out;
}

void append(std::string& out, char32_t code_point) {
    ::utf8::append(is_scalar_value(code_point) ? code_point : kReplacementCharacter, out);
}

std::string from_utf16(std::string_view bytes, ByteOrder order) {
    const bool big = order == ByteOrder::big_endian;
    auto unit_at = [&](std::size_t i) {
        const auto hi = static_cast<unsigned char>(bytes[big ? i : i + 1]);
        const auto lo = static_cast<unsigned char>(bytes[big ? i + 1 : i]);
        return static_cast<char16_t>(hi << 8 | lo);
    };
    std::u16string units;
    units.reserve(bytes.size() / 2);
    for (std::size_t i = 0; i + 1 < bytes.size(); i += 2)
        units.push_back(unit_at(i));
    // utf8cpp converts well-formed UTF-16; an unpaired surrogate is replaced first.
    for (std::size_t i = 0; i < units.size(); ++i) {
        const char16_t u = units[i];
        const bool high = u >= 0xD800 && u < 0xDC00, low = u >= 0xDC00 && u < 0xE000;
        if (high && i + 1 < units.size() && units[i + 1] >= 0xDC00 && units[i + 1] < 0xE000) {
            ++i; // a pair
            continue;
        }
        if (high || low) units[i] = static_cast<char16_t>(kReplacementCharacter);
    }
    return ::utf8::utf16to8(units);
}

std::size_t column_width(std::string_view piece) {
    const Sequence s = decode_first(piece);
    if (s.fault != Fault::none) return 1;
    if (is_combining(s.code_point)) return 0;
    return is_wide(s.code_point) ? 2 : 1;
}

std::size_t display_width(std::string_view text) {
    std::size_t columns = 0;
    for (std::string_view piece : split(text))
        columns += column_width(piece);
    return columns;
}

} // namespace fapgen::fap::utf8
