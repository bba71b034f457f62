// A measured head track: the vertical head movement of a speaker over time, as `fapgen
// calibrate` reads it from a video (video_track.hpp), a tracker's CSV or a .fap stream's FAP 48,
// before it measures the prosodic words on it.
#pragma once

#include "fapgen/synth/time.hpp"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace fapgen::synth {

// One sample of the track. `pitch` is the head's vertical position in face heights, downward
// positive (as head_pitch / gain in synth), relative to the track's reference; nullopt is a gap
// (no face found, a tracker's failed frame): a gap is never read as 0.
struct TrackSample {
    Ticks time = 0;
    std::optional<double> pitch;
};

struct HeadTrack {
    std::string source;               // the file it was read from, for messages
    double rate = 0;                  // nominal samples per second (a video's frame rate)
    std::vector<TrackSample> samples; // in increasing time
};

// The track CSV that `fapgen calibrate --dump-track` writes and `--track` reads back:
//
//   time,pitch_face_heights
//   0.000000,0.000000
//   0.040000,
//   0.080000,0.012345
//
// a header line `time,pitch_face_heights` (which tells it from a plain `time,pitch` CSV in
// degrees), then one row per sample: the time in seconds with six decimals
// and the pitch in face heights (downward positive) with six decimals, empty for a gap. Lines
// end in "\n". Writes all of `track` to `out`.
void write_track_csv(const HeadTrack& track, std::ostream& out);

} // namespace fapgen::synth
