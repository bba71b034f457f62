#include "fapgen/fap/reader.hpp"

#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

namespace fapgen::fap {
namespace {

using P = Player;

constexpr std::array<DeviationInfo, kDeviationCount> kDeviations{{
    {Deviation::byte_order_mark, "byte-order-mark", PlayerSet::all(),
     "a UTF-8 byte-order mark: every known player reads it as part of the version"},
    {Deviation::comment_before_header,
     "comment-before-header",
     {P::greta_java},
     "a comment line: Greta Java reads none, and takes it for the header"},
    {Deviation::comment_after_header,
     "comment-after-header",
     {P::xface, P::greta_java},
     "a comment line after the header: Xface fails to load the file, and Greta Java takes it "
     "for a mask or data line"},
    {Deviation::blank_line,
     "blank-line",
     {P::greta, P::greta_java},
     "a blank line: Greta and Greta Java read lines strictly in pairs and lose the frame "
     "alignment"},
    {Deviation::crlf,
     "crlf",
     {},
     "CRLF line endings: every known player reads them, but LF is "
     "the most compatible form"},
    {Deviation::tab_separator,
     "tab-separator",
     {P::vreng},
     "tab-separated tokens: VREng splits on spaces only and misreads the values"},
    {Deviation::irregular_spacing,
     "irregular-spacing",
     {},
     "leading, trailing or repeated spaces: every known player reads them, but single spaces are "
     "the most compatible form"},
    {Deviation::name_with_spaces,
     "name-with-spaces",
     {P::xface, P::greta, P::vreng, P::visage},
     "a stream name with spaces, as Greta Java writes it: Xface, Greta, VREng and visage read the "
     "name as one token and "
     "take its second word for the frame rate"},
    {Deviation::version_2_0,
     "version-2.0",
     {P::greta, P::vreng},
     "version 2.0: the players disagree on its values: VREng divides every value by 20, while "
     "Xface, Greta, Greta Java and visage show them as written (and Greta warns)"},
    {Deviation::version_other,
     "version-other",
     {P::greta, P::vreng},
     "a version other than 2.0 or 2.1: Greta warns and VREng refuses the file"},
    {Deviation::mask_69_tokens,
     "mask-69-tokens",
     {P::xface, P::visage},
     "69 mask tokens, as Greta Java writes them: Xface and visage read one FAP off from here on"},
    {Deviation::decimal_value,
     "decimal-value",
     {P::greta, P::greta_java, P::vreng, P::visage},
     "a decimal value: Greta, Greta Java, VREng and visage read integers only"},
    {Deviation::high_level_fap,
     "high-level-fap",
     {P::greta_java, P::vreng},
     "FAP 1 or 2 with its 4 or 6 fields: Xface, Greta and visage show it, but Greta Java and "
     "VREng read one token per FAP and misread every later value"},
    {Deviation::high_level_one_token,
     "high-level-one-token",
     {P::xface, P::greta, P::visage},
     "FAP 1 or 2 written as one token: Xface, Greta and visage expect 4 and 6 fields and "
     "misread every later value, and Greta loops forever at the end of the file",
     {P::greta}},
    {Deviation::high_level_with_low_level,
     "high-level-with-low-level",
     {P::xface},
     "FAP 1 or 2 and low-level FAPs in one frame: Xface shows the viseme or expression and "
     "skips every low-level FAP of that frame, lips and head included"},
    {Deviation::numbered_from_1,
     "numbered-from-1",
     {P::xface},
     "frames numbered from 1: Xface uses the frame number as an index and writes the last frame "
     "past the end of the stream"},
    {Deviation::skipped_frames,
     "skipped-frames",
     {P::xface, P::greta},
     "skipped frames: Greta needs exactly as many frames as the header says, and Xface shows "
     "the missing ones as the neutral face"},
    {Deviation::no_final_newline,
     "no-final-newline",
     {P::greta},
     "no newline at the end of the file: Greta's reader would loop on the last line"},
    {Deviation::open_frame_count,
     "open-frame-count",
     {P::xface, P::greta, P::vreng},
     "a header announcing the most frames the format allows (\"until the stream ends\", as "
     "fapgen synth --live writes it) and fewer frames: Greta and VREng need the exact frame "
     "count, and Xface sizes its buffers from it"},
    {Deviation::long_header,
     "long-header",
     {P::vreng},
     "a header line of more than 78 bytes: VREng reads the header into 80 bytes, its newline "
     "and the end of the string included, and misreads the rest of the line and the file",
     {P::vreng}},
    {Deviation::long_name,
     "long-name",
     {P::xface},
     "a stream name of more than 254 bytes: Xface reads the name into 255 bytes and writes "
     "past them",
     {P::xface}},
    {Deviation::high_level_past_greta_limit,
     "high-level-past-frame-8000",
     {P::greta},
     "FAP 1 or 2 after the 8000th frame: Greta holds them in arrays of 8000 frames and crashes "
     "here",
     {P::greta}},
    {Deviation::frame_count_past_16_bits,
     "frame-count-over-65535",
     {P::vreng},
     "a frame count above 65535: VREng stores it in 16 bits and plays only the count modulo "
     "65536",
     {P::vreng}},
}};

constexpr bool deviation_table_in_order() {
    for (std::size_t i = 0; i < kDeviationCount; ++i)
        if (static_cast<std::size_t>(kDeviations[i].deviation) != i) return false;
    return true;
}
static_assert(deviation_table_in_order(), "deviation rows must follow the enum's order");

constexpr bool fatal_only_to_tripped_players() {
    for (const DeviationInfo& d : kDeviations)
        for (Player p : {P::xface, P::greta, P::greta_java, P::vreng, P::visage})
            if (d.fatal.contains(p) && !d.players.contains(p)) return false;
    return true;
}
static_assert(fatal_only_to_tripped_players(), "a deviation is fatal only to players it trips");

struct Token {
    std::string_view text;
    std::size_t column; // 1-based
};

bool is_space(char c) {
    return c == ' ' || c == '\t';
}

bool is_integer_syntax(std::string_view s) {
    if (!s.empty() && (s.front() == '-' || s.front() == '+')) s.remove_prefix(1);
    if (s.empty()) return false;
    for (char c : s)
        if (c < '0' || c > '9') return false;
    return true;
}

// Drops one leading '+'; a second sign after it ("+-5", "++5") leaves nothing to parse.
std::string_view without_plus(std::string_view s) {
    if (s.empty() || s.front() != '+') return s;
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return {};
    return s;
}

// A whole number of at most 15 digits, optionally after '-', read exactly as from_chars reads
// it ("-0" is -0.0); nullopt for anything else. Most values of a stream are such numbers.
std::optional<double> parse_small_integer(std::string_view s) {
    const bool negative = !s.empty() && s.front() == '-';
    if (negative) s.remove_prefix(1);
    if (s.empty() || s.size() > 15) return std::nullopt;
    std::int64_t v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return std::nullopt;
        v = v * 10 + (c - '0');
    }
    const auto d = static_cast<double>(v); // exact below 2^53
    return negative ? -d : d;
}

std::optional<double> parse_number(std::string_view s) {
    s = without_plus(s);
    if (s.empty()) return std::nullopt;
    if (auto whole = parse_small_integer(s)) return whole;
    double value = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<std::int64_t> parse_integer(std::string_view s) {
    s = without_plus(s);
    std::int64_t value = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc{} || end != s.data() + s.size() || s.empty()) return std::nullopt;
    return value;
}

// Shows a token in a message; long or binary tokens are shortened.
std::string quoted(std::string_view token) {
    constexpr std::size_t kMax = 24;
    std::string out(token.substr(0, kMax));
    for (char& c : out)
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    if (token.size() > kMax) out += "...";
    return "'" + out + "'";
}

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

} // namespace

std::span<const DeviationInfo, kDeviationCount> deviation_table() {
    return kDeviations;
}

const DeviationInfo& deviation_info(Deviation deviation) {
    return kDeviations[static_cast<std::size_t>(deviation)];
}

bool is_version_2_0(std::string_view version) {
    const std::optional<double> number = parse_number(version);
    return number && std::abs(*number - 2.0) < 1e-9;
}

double shown_scale(const Header& header, Player player) {
    return player == Player::vreng && is_version_2_0(header.version) ? 1.0 / kVrengVersion20Divisor
                                                                     : 1.0;
}

struct Reader::Impl {
    std::istream& in;
    std::string file;
    DiagnosticSink sink;
    Header header;
    std::array<DeviationSeen, kDeviationCount> seen{};

    static constexpr std::size_t kChunkSize = 1 << 16;
    std::vector<char> chunk = std::vector<char>(kChunkSize); // read ahead of `line`
    std::size_t chunk_pos = 0, chunk_len = 0;
    std::vector<Token> tokens; // of the current line (tokenize)

    std::string line;            // current line, without its line ending
    std::size_t line_number = 0; // of `line`
    bool at_eof = false;
    bool ended_without_newline = false;
    bool line_had_cr = false; // `line` ended with a carriage return, now removed
    std::size_t header_line = 0;
    std::string header_text;      // the header line
    std::size_t count_column = 0; // of its frame count
    std::size_t skip = 0; // bytes at the start of `line` that are not content (a byte-order mark)
    bool byte_order_mark = false; // the file starts with one

    std::int64_t index_base = 0;      // 1 when the file numbers frames from 1
    std::int64_t previous_index = -1; // last frame read
    std::size_t previous_line = 0;    // its data line
    std::size_t previous_column = 0;  // and the column of its frame number there
    bool finished = false;

    Impl(std::istream& stream, std::string name, DiagnosticSink s)
        : in(stream), file(std::move(name)), sink(std::move(s)) {}

    SourceLocation at(std::size_t column) const { return {file, line_number, column}; }

    [[noreturn]] void fail(std::size_t column, std::size_t span, std::string code,
                           std::string message) const {
        throw error_at(at(column), line, span, std::move(code), std::move(message));
    }

    void deviate(Deviation d, std::size_t column, std::size_t span = 1, std::string detail = {}) {
        DeviationSeen& s = seen[static_cast<std::size_t>(d)];
        if (s.count++ > 0) return; // each deviation is reported once, where first seen
        s.first = at(column);
        if (!sink) return;
        const DeviationInfo& info = deviation_info(d);
        Diagnostic diag;
        diag.severity = info.players.empty() ? Severity::note : Severity::warning;
        diag.where = s.first;
        diag.source_line = line;
        diag.span = span;
        diag.code = std::string(info.key);
        diag.message = detail.empty() ? std::string(info.consequence)
                                      : fmt::format("{} ({})", info.consequence, detail);
        sink(diag);
    }

    // Reads the next physical line; false at the end of the input. Copies what the stream
    // has buffered in one go and looks for the line end with memchr; asks the stream for
    // more (one read, which on a pipe returns what has arrived) only when that is used up.
    bool read_line() {
        if (at_eof) return false;
        line.clear();
        bool any = false;
        for (;;) {
            if (chunk_pos == chunk_len && !refill()) {
                at_eof = true;
                if (!any) return false;
                ended_without_newline = true;
                break;
            }
            any = true;
            const char* begin = chunk.data() + chunk_pos;
            const std::size_t available = chunk_len - chunk_pos;
            const void* newline = std::memchr(begin, '\n', available);
            const std::size_t take =
                newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin)
                        : available;
            if (line.size() + take > kMaxLineLength) {
                ++line_number;
                line.append(begin, kMaxLineLength - line.size());
                fail(line.size() + 1, 1, "line-too-long",
                     fmt::format("expected a line of at most {} bytes, found a longer one",
                                 kMaxLineLength));
            }
            line.append(begin, take);
            chunk_pos += take;
            if (newline) {
                ++chunk_pos; // the '\n'
                break;
            }
        }
        ++line_number;
        line_had_cr = !line.empty() && line.back() == '\r';
        if (line_had_cr) {
            line.pop_back();
            deviate(Deviation::crlf, line.size() + 1);
        }
        if (line_number == 1 && line.starts_with(utf8::kByteOrderMark)) {
            byte_order_mark = true;
            deviate(Deviation::byte_order_mark, 1, utf8::kByteOrderMark.size());
        }
        return true;
    }

    // Moves what the stream holds into `chunk`; false at the end of the input. A failed read
    // is an error at the line being read ("read-error"), not the end of the stream.
    bool refill() {
        std::streambuf* buf = in.rdbuf();
        if (!buf) return false;
        chunk_pos = chunk_len = 0;
        try {
            std::streamsize ready = buf->in_avail();
            if (ready <= 0) {
                // Nothing buffered: one character makes the stream read (or say it has ended).
                if (buf->sgetc() == std::char_traits<char>::eof()) return false;
                ready = std::max<std::streamsize>(buf->in_avail(), 1);
            }
            const auto want = std::min<std::size_t>(static_cast<std::size_t>(ready), kChunkSize);
            chunk_len = static_cast<std::size_t>(
                buf->sgetn(chunk.data(), static_cast<std::streamsize>(want)));
        } catch (const std::system_error& e) {
            read_failed(e.code().value() != 0 ? e.code().message() : e.what());
        } catch (const std::exception& e) {
            read_failed(e.what());
        }
        return chunk_len > 0;
    }

    [[noreturn]] void read_failed(const std::string& why) const {
        throw error_at({file, line_number + 1, 0}, "", 1, "read-error",
                       fmt::format("expected readable text, found an I/O error ({})", why));
    }

    // The current line without the byte-order mark that may open the file.
    std::string_view content() const {
        std::string_view view(line);
        if (line_number == 1 && byte_order_mark) view.remove_prefix(utf8::kByteOrderMark.size());
        return view;
    }

    // The tokens of the current line; valid until the next call.
    const std::vector<Token>& tokenize() {
        tokens.clear();
        const char* const base = line.data();
        const char* const end = base + line.size();
        const char* p = base + skip;
        std::size_t irregular_column = 0; // of the first gap that is not one space; 0: none
        const auto column = [base](const char* at) {
            return static_cast<std::size_t>(at - base) + 1;
        };
        while (p < end) {
            const char* const gap = p;
            while (p < end && is_space(*p)) {
                if (*p == '\t') deviate(Deviation::tab_separator, column(p));
                ++p;
            }
            // Tokens are separated by one space: a gap at either end or a wider one deviates.
            const bool irregular = p - gap > 1 || (p > gap && (gap == base + skip || p == end));
            if (irregular && irregular_column == 0) irregular_column = column(gap);
            if (p == end) break;
            const char* const begin = p;
            while (p < end && !is_space(*p))
                ++p;
            tokens.push_back(
                {std::string_view(begin, static_cast<std::size_t>(p - begin)), column(begin)});
        }
        if (irregular_column != 0) deviate(Deviation::irregular_spacing, irregular_column);
        return tokens;
    }

    static bool is_blank(std::string_view s) {
        for (char c : s)
            if (!is_space(c)) return false;
        return true;
    }
    static bool is_comment(std::string_view s) {
        std::size_t i = 0;
        while (i < s.size() && is_space(s[i]))
            ++i;
        return i < s.size() && s[i] == '#';
    }

    // Next line that carries content, skipping (and reporting) comments and blank lines.
    bool next_content_line() {
        while (read_line()) {
            if (is_blank(content())) {
                deviate(Deviation::blank_line, 1);
                continue;
            }
            if (is_comment(content())) {
                deviate(header_line == 0 ? Deviation::comment_before_header
                                         : Deviation::comment_after_header,
                        1);
                continue;
            }
            return true;
        }
        return false;
    }

    // Moves to just past the end of the input, for "file ends here" errors; returns the column.
    std::size_t point_at_end() {
        if (ended_without_newline) return line.size() + 1;
        ++line_number;
        line.clear();
        return 1;
    }

    void read_header() {
        if (!next_content_line()) {
            if (line_number == 0) {
                line_number = 1;
                fail(1, 1, "empty-file",
                     "expected a header line 'VERSION NAME FPS NFRAMES', found an empty file");
            }
            fail(point_at_end(), 1, "missing-header",
                 "expected a header line 'VERSION NAME FPS NFRAMES', found only comments and "
                 "blank lines");
        }
        header_line = line_number;
        skip = line.size() - content().size(); // past a byte-order mark
        const std::vector<Token>& t = tokenize();
        skip = 0;
        if (t.size() < 4)
            fail(line.size() + 1, 1, "header-fields",
                 fmt::format("expected a header 'VERSION NAME FPS NFRAMES', found {}",
                             plural(t.size(), "field", "fields")));

        const Token& version = t.front();
        auto version_number = parse_number(version.text);
        if (!version_number)
            fail(version.column, version.text.size(), "header-version",
                 fmt::format("expected a version number such as 2.1, found {}",
                             quoted(version.text)));
        header.version = std::string(version.text);
        if (is_version_2_0(version.text))
            deviate(Deviation::version_2_0, version.column, version.text.size());
        else if (std::abs(*version_number - 2.1) >= 1e-9)
            deviate(Deviation::version_other, version.column, version.text.size(),
                    fmt::format("version {}", version.text));

        const Token& rate = t[t.size() - 2];
        auto fps = parse_number(rate.text);
        if (!fps)
            fail(rate.column, rate.text.size(), "header-frame-rate",
                 fmt::format("expected a frame rate in frames per second, found {}",
                             quoted(rate.text)));
        if (!(*fps >= kMinFrameRate && *fps <= kMaxFrameRate))
            fail(rate.column, rate.text.size(), "header-frame-rate",
                 fmt::format("expected a frame rate from {} to {} frames per second, found {}",
                             kMinFrameRate, kMaxFrameRate, rate.text));
        header.frame_rate = *fps;

        const Token& count = t.back();
        auto frames = parse_integer(count.text);
        if (!frames)
            fail(count.column, count.text.size(), "header-frame-count",
                 fmt::format("expected a whole number of frames, found {}", quoted(count.text)));
        if (*frames < 0 || *frames > kMaxFrameCount)
            fail(count.column, count.text.size(), "header-frame-count",
                 fmt::format("expected a frame count from 0 to {}, found {}", kMaxFrameCount,
                             count.text));
        header.frame_count = *frames;
        header_text = line;
        count_column = count.column;
        if (*frames > kVrengMaxFrameCount)
            deviate(
                Deviation::frame_count_past_16_bits, count.column, count.text.size(),
                fmt::format("VREng reads {} as {}", *frames, *frames % (kVrengMaxFrameCount + 1)));

        const Token& first_name = t[1];
        const Token& last_name = t[t.size() - 3];
        std::size_t name_end = last_name.column - 1 + last_name.text.size();
        header.name = line.substr(first_name.column - 1, name_end - (first_name.column - 1));
        if (t.size() > 4)
            deviate(Deviation::name_with_spaces, first_name.column,
                    name_end - (first_name.column - 1));
        if (header.name.size() > kMaxNameLength)
            deviate(Deviation::long_name, first_name.column, header.name.size(),
                    fmt::format("{} bytes", header.name.size()));
        // VREng reads bytes: a byte-order mark and a carriage return count.
        const std::size_t length = line.size() + (line_had_cr ? 1 : 0);
        if (length > kMaxHeaderLength)
            deviate(Deviation::long_header, kMaxHeaderLength + 1,
                    std::max<std::size_t>(line.size(), kMaxHeaderLength + 1) - kMaxHeaderLength,
                    fmt::format("{} bytes", length));
    }

    // The usual mask line, 68 tokens of 0 or 1 each followed by one space but the last, read
    // without tokenizing; false for any other line.
    bool read_plain_mask(Mask& mask) const {
        constexpr std::size_t kPlainLength = 2 * kFapCount - 1;
        if (skip != 0 || line.size() != kPlainLength) return false;
        for (std::size_t i = 0; i < kPlainLength; i += 2) {
            const char c = line[i];
            if ((c != '0' && c != '1') || (i + 1 < kPlainLength && line[i + 1] != ' '))
                return false;
            if (c == '1') mask.set(static_cast<int>(i / 2) + 1);
        }
        return true;
    }

    Mask read_mask(std::size_t& mask_line) {
        mask_line = line_number;
        if (Mask plain; read_plain_mask(plain)) return plain;
        const std::vector<Token>& t = tokenize();
        Mask mask;
        for (std::size_t i = 0; i < t.size() && i < kFapCount + 1; ++i) {
            if (t[i].text != "0" && t[i].text != "1")
                fail(t[i].column, t[i].text.size(), "mask-token",
                     fmt::format("expected mask token {} to be 0 or 1, found {}", i + 1,
                                 quoted(t[i].text)));
            if (i < kFapCount && t[i].text == "1") mask.set(static_cast<int>(i) + 1);
        }
        if (t.size() < kFapCount)
            fail(line.size() + 1, 1, "mask-length",
                 fmt::format("expected a mask of 68 tokens, found {}", t.size()));
        if (t.size() > kFapCount + 1)
            fail(t[kFapCount + 1].column, line.size() - t[kFapCount + 1].column + 1, "mask-length",
                 fmt::format("expected a mask of 68 tokens, found {}", t.size()));
        if (t.size() == kFapCount + 1)
            deviate(Deviation::mask_69_tokens, t[kFapCount].column, t[kFapCount].text.size());
        return mask;
    }

    int read_field(const Token& token, std::string_view what) {
        auto n = parse_integer(token.text);
        if (!n || *n < std::numeric_limits<int>::min() || *n > std::numeric_limits<int>::max())
            fail(token.column, token.text.size(), "field-value",
                 fmt::format("expected an integer {}, found {}", what, quoted(token.text)));
        return static_cast<int>(*n);
    }

    double read_value(const Token& token, int fap) {
        auto v = parse_number(token.text);
        if (!v)
            fail(token.column, token.text.size(), "value",
                 fmt::format("expected a number for FAP {} ({}), found {}", fap, fap_info(fap).name,
                             quoted(token.text)));
        if (std::abs(*v) > kMaxValue)
            fail(token.column, token.text.size(), "value-range",
                 fmt::format("expected a value within +/-2147483647 for FAP {} ({}), found {}", fap,
                             fap_info(fap).name, token.text));
        if (!is_integer_syntax(token.text))
            deviate(Deviation::decimal_value, token.column, token.text.size());
        return *v;
    }

    // Checks frame number `n`, the token at `column` of `size` bytes, against the previous
    // frame and the header's count; returns the frame's index.
    std::int64_t frame_index(std::int64_t n, std::size_t column, std::size_t size) {
        if (previous_index < 0 && n == 1) {
            index_base = 1;
            deviate(Deviation::numbered_from_1, column, size);
        }
        const std::int64_t index = n - index_base;
        if (index <= previous_index)
            fail(column, size, "frame-order",
                 fmt::format("expected a frame number after {} (line {}), found {}",
                             previous_index + index_base, previous_line, n));
        if (header.frame_count == 0)
            fail(column, size, "frame-beyond-count",
                 fmt::format("expected no frame, as the header (line {}) announces 0 frames, "
                             "found frame {}",
                             header_line, n));
        if (index >= header.frame_count)
            fail(column, size, "frame-beyond-count",
                 fmt::format(
                     "expected at most frame {}, as the header (line {}) announces {}, "
                     "found frame {}",
                     header.frame_count - 1 + index_base, header_line,
                     plural(static_cast<std::size_t>(header.frame_count), "frame", "frames"), n));
        if (index > previous_index + 1)
            deviate(Deviation::skipped_frames, column, size,
                    fmt::format("frame {} follows frame {}", n, previous_index + index_base));
        return index;
    }

    // A whole number of 1 to 15 digits at `p`, optionally after '-', ending at a space or at
    // `end`; moves `p` past it. False for anything else.
    static bool plain_integer(const char*& p, const char* end, std::int64_t& value,
                              bool& negative) {
        negative = p < end && *p == '-';
        if (negative) ++p;
        const char* const digits = p;
        value = 0;
        // At most 16 digits are taken, so that the value cannot overflow; a 16th says "too long".
        while (p < end && p - digits < 16 && static_cast<unsigned>(*p - '0') < 10u) {
            value = value * 10 + (*p - '0');
            ++p;
        }
        const auto count = p - digits;
        return count >= 1 && count <= 15 && (p == end || *p == ' ');
    }

    // The usual data line of a mask without FAP 1 and 2: the frame number and one whole
    // number per masked FAP, separated by single spaces, read without tokenizing. False, with
    // nothing read, for any other line: the general path then reads (or rejects) it.
    bool read_plain_data(Frame& frame) {
        if (skip != 0 || frame.mask.test(kVisemeFap) || frame.mask.test(kExpressionFap))
            return false;
        const char* p = line.data();
        const char* const end = p + line.size();
        std::int64_t number = 0;
        bool negative = false;
        if (!plain_integer(p, end, number, negative) || negative) return false;
        const auto number_size = static_cast<std::size_t>(p - line.data());
        std::array<double, kFapCount> values{};
        const std::size_t expected = frame.mask.count();
        std::size_t count = 0;
        while (p < end) {
            ++p; // the space
            std::int64_t v = 0;
            if (count == expected || !plain_integer(p, end, v, negative)) return false;
            const auto magnitude = static_cast<double>(v); // exact: at most 15 digits
            if (magnitude > kMaxValue) return false;
            values[count++] = negative ? -magnitude : magnitude; // "-0" is -0.0, as from_chars
        }
        if (count != expected) return false;
        const std::int64_t index = frame_index(number, 1, number_size);
        std::size_t k = 0;
        for (int fap = 3; fap <= kFapCount; ++fap)
            if (frame.mask.test(fap)) frame.set_value(fap, values[k++]);
        frame.index = index;
        previous_index = index;
        previous_line = line_number;
        previous_column = 1;
        return true;
    }

    void read_data(Frame& frame, std::size_t mask_line) {
        if (read_plain_data(frame)) return;
        const std::vector<Token>& t = tokenize();
        const Token& number = t.front(); // a content line has at least one token
        auto n = parse_integer(number.text);
        if (!n || *n < 0)
            fail(number.column, number.text.size(), "frame-number",
                 fmt::format("expected a frame number (a whole number from 0), found {}",
                             quoted(number.text)));
        const std::int64_t index = frame_index(*n, number.column, number.text.size());

        const std::size_t values = t.size() - 1;
        const std::size_t expected = value_token_count(frame.mask);
        bool one_token = false;
        if (values != expected) {
            const bool high_level = frame.mask.test(kVisemeFap) || frame.mask.test(kExpressionFap);
            if (high_level && values == value_token_count(frame.mask, true)) {
                one_token = true;
                deviate(Deviation::high_level_one_token, number.column);
            } else {
                std::string what = fmt::format(
                    "{} for the {} masked on line {}", plural(expected, "value", "values"),
                    plural(frame.mask.count(), "FAP", "FAPs"), mask_line);
                if (values < expected)
                    fail(line.size() + 1, 1, "too-few-values",
                         fmt::format("expected {}, found {}", what, values));
                const Token& extra = t[expected + 1];
                fail(extra.column, line.size() - extra.column + 1, "too-many-values",
                     fmt::format("expected {}, found {}", what, values));
            }
        } else if (frame.mask.test(kVisemeFap) || frame.mask.test(kExpressionFap)) {
            deviate(Deviation::high_level_fap, number.column);
        }
        if ((frame.mask.test(kVisemeFap) || frame.mask.test(kExpressionFap)) &&
            index >= kGretaHighLevelFrames)
            deviate(Deviation::high_level_past_greta_limit, number.column, number.text.size(),
                    fmt::format("frame {} of the file", *n));
        if ((frame.mask.test(kVisemeFap) || frame.mask.test(kExpressionFap)) &&
            frame.mask.count() > static_cast<std::size_t>(frame.mask.test(kVisemeFap)) +
                                     static_cast<std::size_t>(frame.mask.test(kExpressionFap)))
            deviate(Deviation::high_level_with_low_level, number.column);

        std::size_t k = 1;
        if (frame.mask.test(kVisemeFap)) {
            Viseme& v = frame.viseme;
            v.select1 = read_field(t[k++], "viseme_select1");
            if (!one_token) {
                v.select2 = read_field(t[k++], "viseme_select2");
                v.blend = read_field(t[k++], "viseme_blend");
                v.def = read_field(t[k++], "viseme_def");
            }
        }
        if (frame.mask.test(kExpressionFap)) {
            Expression& e = frame.expression;
            e.select1 = read_field(t[k++], "expression_select1");
            if (!one_token) {
                e.intensity1 = read_field(t[k++], "expression_intensity1");
                e.select2 = read_field(t[k++], "expression_select2");
                e.intensity2 = read_field(t[k++], "expression_intensity2");
                e.init_face = read_field(t[k++], "init_face");
                e.def = read_field(t[k++], "expression_def");
            }
        }
        for (int fap = 3; fap <= kFapCount; ++fap)
            if (frame.mask.test(fap)) frame.set_value(fap, read_value(t[k++], fap));

        frame.index = index;
        previous_index = index;
        previous_line = line_number;
        previous_column = number.column;
    }

    std::optional<Frame> next() {
        if (finished) return std::nullopt;
        if (!next_content_line()) {
            finished = true;
            const std::int64_t last = header.frame_count - 1;
            if (previous_index < last && header.frame_count == kMaxFrameCount) {
                // A live stream: its length was unknown when the header was written.
                deviate(Deviation::open_frame_count, point_at_end(), 1,
                        fmt::format(
                            "{} in the file, {} announced on line {}",
                            plural(static_cast<std::size_t>(previous_index + 1), "frame", "frames"),
                            kMaxFrameCount, header_line));
            } else if (previous_index < last) {
                const std::size_t column = point_at_end();
                std::string found = previous_index < 0
                                        ? std::string("no frame")
                                        : fmt::format("the end of the file after frame {}",
                                                      previous_index + index_base);
                fail(column, 1, "truncated",
                     fmt::format(
                         "expected {} as the header (line {}) announces, found {}: the "
                         "file is truncated",
                         plural(static_cast<std::size_t>(header.frame_count), "frame", "frames"),
                         header_line, found));
            }
            if (ended_without_newline) {
                deviate(Deviation::no_final_newline, line.size() + 1);
            }
            return std::nullopt;
        }
        Frame frame;
        std::size_t mask_line = 0;
        frame.mask = read_mask(mask_line);
        if (!next_content_line()) {
            const std::size_t column = point_at_end();
            fail(column, 1, "truncated",
                 fmt::format("expected the data line of the mask on line {}, found the end of "
                             "the file",
                             mask_line));
        }
        read_data(frame, mask_line);
        return frame;
    }
};

Reader::Reader(std::istream& in, std::string file_name, DiagnosticSink sink)
    : impl_(std::make_unique<Impl>(in, std::move(file_name), std::move(sink))) {
    impl_->read_header();
}

Reader::~Reader() = default;

const Header& Reader::header() const {
    return impl_->header;
}

std::optional<Frame> Reader::next() {
    return impl_->next();
}

const std::array<DeviationSeen, kDeviationCount>& Reader::deviations() const {
    return impl_->seen;
}

const std::string& Reader::file_name() const {
    return impl_->file;
}

SourceLocation Reader::frame_location() const {
    return {impl_->file, impl_->previous_line, impl_->previous_column};
}

const std::string& Reader::frame_source_line() const {
    return impl_->line;
}

SourceLocation Reader::frame_count_location() const {
    return {impl_->file, impl_->header_line, impl_->count_column};
}

const std::string& Reader::header_source_line() const {
    return impl_->header_text;
}

} // namespace fapgen::fap
