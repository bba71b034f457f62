// Streaming reader for ASCII .fap files in every dialect real players write.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/fap/players.hpp"
#include "fapgen/fap/stream.hpp"
#include "fapgen/fap/text_input.hpp" // kMaxLineLength

#include <array>
#include <cstdint>
#include <istream>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace fapgen::fap {

// Every way a readable file departs from the most compatible form. Each is reported as a
// warning naming the players that would fail on it; an error for the players it is fatal to
// (a crash, a hang, a misread header) when they are targeted.
enum class Deviation : std::uint8_t {
    byte_order_mark,
    comment_before_header,
    comment_after_header,
    blank_line,
    crlf,
    tab_separator,
    irregular_spacing,
    name_with_spaces,
    version_2_0,
    version_other,
    mask_69_tokens,
    decimal_value,
    high_level_fap,
    high_level_one_token,
    high_level_with_low_level,
    numbered_from_1,
    skipped_frames,
    no_final_newline,
    open_frame_count,
    long_header,
    long_name,
    high_level_past_greta_limit,
    frame_count_past_16_bits,
};
inline constexpr std::size_t kDeviationCount = 23;

struct DeviationInfo {
    Deviation deviation;
    std::string_view key;         // stable id in reports, e.g. "mask-69-tokens"
    PlayerSet players;            // who would fail or misread; empty: cosmetic only
    std::string_view consequence; // what those players do, completes the warning sentence
    PlayerSet fatal = {};         // of `players`, those that cannot play the file at all
};

std::span<const DeviationInfo, kDeviationCount> deviation_table();
const DeviationInfo& deviation_info(Deviation deviation);

// Whether a header's version is 2.0 as the players read it ("2.0", "2", "2.00").
bool is_version_2_0(std::string_view version);
// What `player` multiplies the low-level values (FAPs 3-68) of a stream with this header by
// before it shows them: 1/20 for VREng and a version 2.0 stream, 1 otherwise.
double shown_scale(const Header& header, Player player);

// What the reader saw of each deviation: how often, and where first.
struct DeviationSeen {
    std::size_t count = 0;
    SourceLocation first;
};

class Reader {
public:
    // Reads the header at once; throws fapgen::Error when it is missing or malformed.
    // Warnings go to `sink` the first time each deviation is seen.
    Reader(std::istream& in, std::string file_name, DiagnosticSink sink = {});
    ~Reader();
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;

    const Header& header() const;

    // The next frame, or nullopt at the end of the stream. Throws fapgen::Error on
    // malformed input, including a stream that ends before its header's frame count.
    std::optional<Frame> next();

    const std::array<DeviationSeen, kDeviationCount>& deviations() const;
    const std::string& file_name() const;

    // Where the frame number of the last frame next() returned is, and its data line: for an
    // error about that frame that only the command reading it knows of (a limit of its own).
    SourceLocation frame_location() const;
    const std::string& frame_source_line() const;
    // Where the header's frame count is written, and the header line.
    SourceLocation frame_count_location() const;
    const std::string& header_source_line() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace fapgen::fap
