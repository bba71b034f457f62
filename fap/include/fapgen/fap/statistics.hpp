// Per-FAP statistics of a stream, accumulated frame by frame: how many frames animate each FAP
// and its min, max and mean there (for FAPs 1 and 2, of their select1 field).
#pragma once

#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/stream.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace fapgen::fap {

struct ValueStatistics {
    std::int64_t frames = 0;
    double min = 0, max = 0, sum = 0;

    void add(double value);
    double mean() const; // 0 without frames
};

class FapStatistics {
public:
    // Counts the frame, and each FAP it animates.
    void add(const Frame& frame);

    const ValueStatistics& of(int fap) const { return faps_[static_cast<std::size_t>(fap)]; }
    std::int64_t frames() const { return frames_; } // frames added
    std::size_t animated() const;                   // FAPs animated in at least one frame

private:
    std::array<ValueStatistics, kFapCount + 1> faps_{}; // index 1..68
    std::int64_t frames_ = 0;
};

// The statistics of the rest of a stream; throws fapgen::Error on malformed input.
FapStatistics read_statistics(Reader& reader);

} // namespace fapgen::fap
