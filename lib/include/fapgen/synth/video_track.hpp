// The head track of a speaker in a video (the paper's §4.1): face detection per frame, the
// vertical movement as the displacement of the face's upper edge over the reference face height.
// Built only with the optional video component (CMake option FAPGEN_BUILD_VIDEO, OpenCV); the
// macro FAPGEN_HAVE_VIDEO is defined for code linked with it.
#pragma once

#include "fapgen/synth/head_track.hpp"

#include <cstdint>
#include <functional>
#include <string>

namespace fapgen::synth {

enum class VideoMethod {
    box,     // the detector's box upper edge, frame by frame (the paper's literal method)
    refined, // the box refined by template matching on the upper part of the first face
};

struct VideoOptions {
    VideoMethod method = VideoMethod::refined;
    // Called now and then with the frames read so far and the video's frame count (0 when
    // the container does not say).
    std::function<void(std::int64_t done, std::int64_t total)> progress;
};

// Reads the video at `path` and measures the head track of its speaker (the largest face, then
// the face nearest its last position). Throws fapgen::Error naming the file when it cannot be
// read or shows no face at all.
HeadTrack measure_video(const std::string& path, const VideoOptions& options);

} // namespace fapgen::synth
