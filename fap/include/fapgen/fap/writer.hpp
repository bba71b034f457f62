// Writes FAP streams in the most compatible form real players read.
#pragma once

#include "fapgen/fap/players.hpp"
#include "fapgen/fap/stream.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

namespace fapgen::fap {

// Which reading of a version 2.0 stream's low-level values a 2.1 stream keeps: the numbers as
// written (what Xface, Greta, Greta Java and visage show), or divided by 20 and rounded (what
// VREng shows). No 2.1 stream shows both; `fapgen convert` asks which.
enum class Version20Reading : std::uint8_t { as_written, vreng };

struct WriteOptions {
    // Without a target, the writer emits the form every known player reads: FAPs 1 and 2 are
    // masked off, since no layout of them satisfies every player. Targeting one player keeps
    // them in the layout it reads: 4 and 6 fields for Xface, Greta and visage, one token each
    // for VREng and Greta Java.
    std::optional<Player> target;
    // Keeps FAPs 1 and 2, in the standard 4- and 6-field layout that Xface, Greta and visage
    // read, without targeting one player: for streams whose lips or expressions are meant to be
    // high-level (`fapgen synth --lips viseme`).
    bool keep_high_level = false;
    // For a header of version 2.0: what its values mean in the 2.1 stream written.
    Version20Reading version_2_0 = Version20Reading::as_written;
};

// What a write had to change to reach the requested form.
struct WriteReport {
    std::int64_t frames_filled = 0;       // missing frames written with an empty mask
    std::int64_t values_rounded = 0;      // non-integer values rounded to the nearest integer
    std::int64_t high_level_dropped = 0;  // frames whose FAP 1 or 2 was masked off
    std::int64_t high_level_narrowed = 0; // frames whose FAP 1 or 2 lost fields (one-token form)
    // Targeting Greta: frames from the 8001st on whose FAP 1 or 2 was masked off, since Greta
    // holds them for 8000 frames only.
    std::int64_t high_level_past_limit = 0;
    bool name_changed = false;    // spaces in the name replaced by '_'
    bool name_shortened = false;  // the name cut to fit the header line every player reads
    bool version_changed = false; // version rewritten to 2.1
    bool values_divided = false;  // a version 2.0 stream's values divided by 20 (VREng's reading)
};

// Streams frames to `out`. Frames must come in increasing index order; gaps are filled with
// empty frames so that every frame 0..frame_count-1 is present.
class Writer {
public:
    Writer(std::ostream& out, Header header, WriteOptions options = {});
    ~Writer();
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;

    const Header& header() const;
    void write(const Frame& frame);
    // Fills any frames left up to the frame count (a header announcing kMaxFrameCount, "until
    // the stream ends", ends after the last frame written) and flushes. Throws std::runtime_error
    // if the stream cannot be written.
    const WriteReport& finish();
    // Ends a stream whose header announced more frames than it has (a live stream, announced
    // with kMaxFrameCount): fills any frames left up to `frame_count` and flushes.
    const WriteReport& finish(std::int64_t frame_count);
    // Writes what is formatted so far and flushes the stream (for a live stream's readers).
    void flush();

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The header line the writer writes for `header` ("2.1 NAME FPS FRAMES\n"), at most
// kMaxHeaderLength bytes before its newline whatever the frame count.
std::string header_line(const Header& header);

// The name as the most compatible form needs it: one token, never empty.
std::string compatible_name(std::string_view name);
// The most bytes a name may take in the header of a stream at `frame_rate`, so that the line
// stays within kMaxHeaderLength bytes for any frame count up to kMaxFrameCount.
std::size_t max_name_length(double frame_rate);
// compatible_name(name), shortened on a UTF-8 boundary to max_name_length(frame_rate) bytes.
std::string compatible_name(std::string_view name, double frame_rate);

} // namespace fapgen::fap
