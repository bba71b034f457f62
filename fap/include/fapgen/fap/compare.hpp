// Comparing two FAP streams frame by frame: per-FAP value differences against tolerances, mask
// differences (a FAP masked off is "not animated", never compared as 0) and header
// differences. With different frame rates, each frame of A is compared with the frame of B
// shown at that time (sample and hold). Frames are read one at a time, so memory does not grow
// with the streams.
#pragma once

#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/stream.hpp"

#include <array>
#include <bitset>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fapgen::fap {

// Allowed absolute difference per FAP, in its FAP unit (index 1..68; index 0 unused). For FAPs
// 1 and 2 it bounds each of their fields.
struct Tolerances {
    std::array<double, kFapCount + 1> by_fap{};

    static Tolerances uniform(double tolerance);
    double of(int fap) const { return by_fap[static_cast<std::size_t>(fap)]; }
    void set(int fap, double tolerance) { by_fap[static_cast<std::size_t>(fap)] = tolerance; }
};

// How one FAP differs between the streams over the frames compared.
struct FapDifference {
    // Frames where both streams animate the FAP, and their absolute differences there.
    std::int64_t compared = 0;
    double max = 0;
    double sum_squares = 0;
    std::int64_t beyond = 0;        // frames whose difference exceeds the tolerance
    std::int64_t first_beyond = -1; // position (frame of A) of the first of them, -1 if none
    // Frames where only one stream animates it.
    std::int64_t mask_only_a = 0;
    std::int64_t mask_only_b = 0;
    std::int64_t first_mask = -1; // position of the first mask difference, -1 if none
    // The same for the values as the players of StreamDifference::scaled_by show them.
    double scaled_max = 0;
    std::int64_t scaled_beyond = 0;
    std::int64_t scaled_first_beyond = -1;

    double rms() const;
    bool mask_differs() const { return mask_only_a + mask_only_b > 0; }
};

enum class HeaderField { version, name, frame_rate, frame_count };

// A header field that differs, as text ("25", "2.1"). The name does not count: streams that
// differ only there are equal. Nor does the version, unless a player scales the values of one
// stream and not the other's (VREng, version 2.0) and they differ as it shows them.
struct HeaderDifference {
    HeaderField field;
    std::string a, b;
    bool counts = false;
};

// Stable key of a header field in reports: "version", "name", "frame_rate", "frame_count".
std::string_view header_field_key(HeaderField field);

struct StreamDifference {
    Header a, b;
    Tolerances tolerances;
    // The player whose view of the values was compared (VREng divides those of a version 2.0
    // stream by 20); none: the values as written, which every other player shows.
    std::optional<Player> shown_by;
    std::int64_t frames_compared = 0;
    std::array<FapDifference, kFapCount + 1> faps{}; // index 1..68
    // Without shown_by: the players that scale the low-level values of one stream and not the
    // other's (shown_scale); FapDifference::scaled_* say how the values differ as they show them.
    PlayerSet scaled_by;

    const FapDifference& of(int fap) const { return faps[static_cast<std::size_t>(fap)]; }
    bool rate_differs() const { return a.frame_rate != b.frame_rate; }
    bool count_differs() const { return a.frame_count != b.frame_count; }
    bool values_differ() const; // some FAP beyond its tolerance, as written or as shown
    // Over every FAP: values beyond tolerance as the players of scaled_by show them, the first
    // position of one (-1 if none), and the largest difference there.
    std::int64_t scaled_beyond() const;
    std::int64_t scaled_first_beyond() const;
    double scaled_max() const;
    bool masks_differ() const;
    // Same frame rate and count, every value within tolerance, the same masks.
    bool equal() const;
    // The fields that differ, in the order version, name, frame rate, frame count.
    std::vector<HeaderDifference> header_differences() const;
    // Forgets every FAP outside `faps` (indexed by FAP number), as if neither stream animated
    // it: `fapgen diff --only`.
    void keep_only(const std::bitset<kFapCount + 1>& faps);
};

// The largest absolute difference between the FAP's fields in two frames: its value for FAPs
// 3-68; for FAPs 1 and 2, the largest over all their fields.
double field_difference(const Frame& a, const Frame& b, int fap);

// Accumulates the comparison of two streams with these headers, one position at a time.
// Positions are the frames of A; with equal frame rates, also the frames of B past A's end.
class StreamComparer {
public:
    // With `shown_by`, values are compared as that player shows them (shown_scale).
    StreamComparer(const Header& a, const Header& b, const Tolerances& tolerances,
                   std::optional<Player> shown_by = std::nullopt);

    // Positions to compare, 0 to positions() - 1.
    std::int64_t positions() const;
    // The frame of B compared at `position`: the same index with equal rates, else the latest
    // frame of B starting at or before A's frame time. nullopt once that is past B's end,
    // where the comparison stops.
    std::optional<std::int64_t> b_index(std::int64_t position) const;
    // Compares frame `a` of A with frame `b` of B at `position` (increasing); a frame past the
    // end of its stream, or skipped in the file, is an empty frame (nothing masked).
    void compare(std::int64_t position, const Frame& a, const Frame& b);
    // The same two frames at `count` positions from `position`, as `count` calls of compare()
    // would find them (exactly so when they compare no values, as where `a` is empty); for
    // the stretches a file skips, which are counted rather than visited.
    void compare(std::int64_t position, const Frame& a, const Frame& b, std::int64_t count);
    // The first position from `from` at which b_index() reaches `b_frame` or beyond.
    std::int64_t first_position_showing(std::int64_t b_frame, std::int64_t from) const;

    const StreamDifference& result() const { return result_; }

private:
    StreamDifference result_;
    double scale_a_ = 1, scale_b_ = 1; // of the compared view
    // The other views to check: each player's scales of A and B, where they differ.
    std::vector<std::pair<double, double>> scaled_views_;
};

// Compares two streams from their readers, pulling one frame at a time from each. Reads both to
// the end, so a malformed tail past the compared range still throws fapgen::Error. With
// `read_ahead`, B is read on a second thread, ahead of the comparison, with the same result and
// the same error: only for inputs that cannot block for good (regular files), and B's reader
// must not share unsynchronised state with A's (its sink, its stream).
StreamDifference compare_streams(Reader& a, Reader& b, const Tolerances& tolerances,
                                 bool read_ahead = false,
                                 std::optional<Player> shown_by = std::nullopt);

} // namespace fapgen::fap
