// measure_video: the speaker's head track from a video, read through OpenCV's FFmpeg backend.
#include "face_tracker.hpp"
#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/video_track.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <vector>

namespace fapgen::synth {

namespace {

using video::SpeakerFinder;
using video::UpperFaceMatcher;

Error video_error(const std::string& path, std::string code, std::string message) {
    return error_at({path, 0, 0}, "", 1, std::move(code), std::move(message));
}

// OpenCV and FFmpeg report on standard error through OpenCV's logger; fapgen reports itself.
class QuietOpenCv {
public:
    QuietOpenCv()
        : previous_(cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT)) {}
    ~QuietOpenCv() { cv::utils::logging::setLogLevel(previous_); }
    QuietOpenCv(const QuietOpenCv&) = delete;
    QuietOpenCv& operator=(const QuietOpenCv&) = delete;

private:
    cv::utils::logging::LogLevel previous_;
};

void to_gray(const cv::Mat& frame, cv::Mat& gray) {
    if (frame.channels() == 3)
        cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
    else if (frame.channels() == 4)
        cv::cvtColor(frame, gray, cv::COLOR_BGRA2GRAY);
    else
        frame.copyTo(gray);
    if (gray.depth() != CV_8U) gray.convertTo(gray, CV_8U);
}

// What one frame showed: the speaker's box, and where the upper face matched (refined).
struct FrameSeen {
    std::optional<cv::Rect> box;
    std::optional<double> upper_y;
};

// Thresholds of the refined method's normalized correlation: a match inside the detected face
// counts from 0.5; without a detection (the detector missed the frame) it must reach 0.8.
constexpr double kScoreWithFace = 0.5;
constexpr double kScoreWithoutFace = 0.8;
constexpr std::int64_t kProgressEvery = 25;

} // namespace

HeadTrack measure_video_with_opencv(const std::string& path, const VideoOptions& options) {
    {
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec))
            throw video_error(path, "read-error", "cannot read: it is a directory");
        std::ifstream probe(path, std::ios::binary);
        if (!probe)
            throw video_error(path, "read-error",
                              fmt::format("cannot open: {}", std::strerror(errno)));
    }
    QuietOpenCv quiet;
    // One thread: the cascade's candidates come in the same order, so the same boxes every run.
    cv::setNumThreads(1);
    // FFmpeg's backend only: the others read a file name as a pipeline or an image pattern.
    cv::VideoCapture capture(path, cv::CAP_FFMPEG);
    if (!capture.isOpened())
        throw video_error(path, "read-error",
                          "cannot read: expected a video (any format FFmpeg reads), found none");
    const double fps = capture.get(cv::CAP_PROP_FPS);
    if (!(fps > 0 && fps <= 1000))
        throw video_error(path, "video-frame-rate",
                          fmt::format("expected a frame rate of 0 to 1000 fps, found {}", fps));
    const double count = capture.get(cv::CAP_PROP_FRAME_COUNT);
    const std::int64_t total =
        count > 0 && count < 1e15 ? static_cast<std::int64_t>(std::llround(count)) : 0;

    std::optional<SpeakerFinder> finder;
    try {
        finder.emplace(FAPGEN_FACE_CASCADE, std::max<std::int64_t>(1, std::llround(fps)));
    } catch (const std::exception& e) {
        throw video_error(path, "read-error", e.what());
    }

    const bool refined = options.method == VideoMethod::refined;
    std::vector<FrameSeen> seen;
    std::optional<UpperFaceMatcher> matcher;
    std::optional<double> last_x, last_y; // the last refined match
    int first_height = 0;
    cv::Mat frame, gray, smooth;
    while (capture.read(frame)) {
        if (frame.empty()) break;
        to_gray(frame, gray);
        FrameSeen here;
        here.box = finder->find(gray);
        if (refined && (here.box || matcher)) {
            cv::GaussianBlur(gray, smooth, {5, 5}, 1.0);
            if (!matcher && here.box) {
                matcher.emplace(smooth, *here.box);
                first_height = here.box->height;
            }
            std::optional<UpperFaceMatcher::Match> m;
            if (here.box) {
                const cv::Point2d near = here.box->tl() + matcher->offset();
                m = matcher->match(smooth, near, std::max(3, here.box->height / 5));
                if (m && m->score < kScoreWithFace) m.reset();
            } else if (last_x) {
                m = matcher->match(smooth, {*last_x, *last_y}, std::max(3, first_height / 10));
                if (m && m->score < kScoreWithoutFace) m.reset();
            }
            if (m) {
                here.upper_y = m->y;
                last_x = m->x;
                last_y = m->y;
            }
        }
        seen.push_back(here);
        const auto done = static_cast<std::int64_t>(seen.size());
        if (options.progress && done % kProgressEvery == 0) options.progress(done, total);
    }
    if (seen.empty()) throw video_error(path, "read-error", "cannot read: the video has no frames");
    if (options.progress) options.progress(static_cast<std::int64_t>(seen.size()), total);

    // The reference: the first box's upper edge (box) or the upper face's first place
    // (refined), over the median height of the detected boxes.
    std::vector<int> heights;
    std::optional<int> first_top;
    for (const FrameSeen& f : seen)
        if (f.box) {
            heights.push_back(f.box->height);
            if (!first_top) first_top = f.box->y;
        }
    if (heights.empty())
        throw video_error(
            path, "no-face",
            fmt::format("expected a face, found none in any of its {} frames", seen.size()));
    const auto middle = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2);
    std::nth_element(heights.begin(), middle, heights.end());
    const double reference_height = *middle;
    const double reference_y = refined ? matcher->origin().y : *first_top;

    HeadTrack track;
    track.source = path;
    track.rate = fps;
    track.samples.reserve(seen.size());
    for (std::size_t i = 0; i < seen.size(); ++i) {
        TrackSample s;
        s.time = static_cast<Ticks>(
            std::llround(static_cast<double>(i) * static_cast<double>(kTicksPerSecond) / fps));
        const std::optional<double> y = refined       ? seen[i].upper_y
                                        : seen[i].box ? std::optional<double>(seen[i].box->y)
                                                      : std::nullopt;
        if (y) s.pitch = (*y - reference_y) / reference_height;
        track.samples.push_back(s);
    }
    return track;
}

} // namespace fapgen::synth

// The module's one entry point (module_loader.cpp): the track, or the error as a Diagnostic
// (an exception is not thrown across the module's boundary).
extern "C" __attribute__((visibility("default"))) int
fapgen_video_measure_v1(const std::string* path, const fapgen::synth::VideoOptions* options,
                        fapgen::synth::HeadTrack* track, fapgen::Diagnostic* error) noexcept {
    try {
        *track = fapgen::synth::measure_video_with_opencv(*path, *options);
        return 0;
    } catch (const fapgen::Error& e) {
        *error = e.diagnostic();
    } catch (const std::exception& e) {
        *error = fapgen::Diagnostic{
            fapgen::Severity::error, {*path, 0, 0}, e.what(), "", 1, "read-error"};
    }
    return 1;
}
