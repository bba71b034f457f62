// The readers of each track format (track_read.cpp dispatches on the format).
#pragma once

#include "calibrate/csv.hpp"
#include "fapgen/synth/calibrate.hpp"

#include <istream>
#include <numbers>

namespace fapgen::synth::track_readers {

// Face heights per radian at a gain of `gain` AU per face height (1 AU = 1e-5 rad).
inline double face_heights_per_radian(double gain) {
    return 100'000.0 / gain;
}

// `lines` has read the header line, whose cells are `header`.
HeadTrack read_track_csv(csv::Lines& lines, const std::vector<csv::Cell>& header,
                         const TrackReadOptions& options);
HeadTrack read_degrees_csv(csv::Lines& lines, const std::vector<csv::Cell>& header,
                           const TrackReadOptions& options);
HeadTrack read_openface_csv(csv::Lines& lines, const std::vector<csv::Cell>& header,
                            const TrackReadOptions& options);
// `first_line` is the stream's first line, for the message when no frame animates FAP 48.
HeadTrack read_fap_track(std::istream& in, const std::string& file_name,
                         const TrackReadOptions& options, const std::string& first_line);

} // namespace fapgen::synth::track_readers
