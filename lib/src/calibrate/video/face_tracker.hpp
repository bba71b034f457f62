// The two stages of measure_video: finding the speaker's face box frame by frame (SpeakerFinder)
// and locating the upper part of the first face to a fraction of a pixel (UpperFaceMatcher).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>
#include <optional>
#include <string>

namespace fapgen::synth::video {

// The speaker's face box in each frame: the largest face of the first frame that shows one,
// then the face nearest the last box, searched for around it (half a box each way, at 0.8 to
// 1.25 times its size, on the frame scaled so that the face is at most 100 pixels high). After
// `lost_after` frames without the speaker, the whole frame is searched again at that size, for
// the face nearest the last box.
class SpeakerFinder {
public:
    // Throws std::runtime_error when the cascade cannot be loaded.
    explicit SpeakerFinder(const std::string& cascade_path, std::int64_t lost_after);

    // The speaker's box in `gray` (8-bit), or nullopt when it shows no face. Faces are looked
    // for in the frame equalized, and a box whose gray levels in `gray` deviate by less than
    // 8 (a plain background) is no face.
    std::optional<cv::Rect> find(const cv::Mat& gray);

private:
    // The faces in `region` of `gray`, looked for in it scaled by `scale` (when under 1), of
    // `min_size` to `max_size` (none: no limit) in the frame's pixels, in sizes `step` apart.
    std::vector<cv::Rect> detect(const cv::Mat& gray, cv::Rect region, double scale,
                                 cv::Size min_size, cv::Size max_size, double step, int neighbours);

    cv::CascadeClassifier cascade_;
    cv::Mat equalized_, scaled_;
    std::optional<cv::Rect> last_;
    std::int64_t misses_ = 0;
    std::int64_t lost_after_;
};

// Where the upper part of the first face (brows and eyes, from 5 % to 50 % of the box's height
// and 15 % to 85 % of its width) is in later frames, by normalized cross-correlation, refined
// to a fraction of a pixel by a parabola through the correlation's peak and its neighbours.
class UpperFaceMatcher {
public:
    // `gray` is the first frame with a face, `box` its face.
    UpperFaceMatcher(const cv::Mat& gray, cv::Rect box);

    struct Match {
        double x = 0, y = 0; // the template's top-left corner in the frame, sub-pixel
        double score = 0;    // peak normalized correlation, -1 to 1
    };
    // The best match whose top-left corner lies within `margin` pixels of `near`; nullopt when
    // that window leaves the frame entirely.
    std::optional<Match> match(const cv::Mat& gray, cv::Point2d near, int margin) const;

    // The template's top-left corner in the first frame, and its offset from the face box.
    cv::Point origin() const { return origin_; }
    cv::Point offset() const { return offset_; }

private:
    cv::Mat template_;
    cv::Point origin_;
    cv::Point offset_;
};

} // namespace fapgen::synth::video
