#include "face_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace fapgen::synth::video {

namespace {

cv::Point2d centre(cv::Rect r) {
    return {r.x + r.width / 2.0, r.y + r.height / 2.0};
}

double distance(cv::Point2d a, cv::Point2d b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

// The face nearest `to`; the first in the detector's order among equals.
cv::Rect nearest(const std::vector<cv::Rect>& faces, cv::Point2d to) {
    return *std::min_element(faces.begin(), faces.end(), [&](cv::Rect a, cv::Rect b) {
        return distance(centre(a), to) < distance(centre(b), to);
    });
}

cv::Size scaled(cv::Size s, double factor) {
    return {static_cast<int>(std::lround(s.width * factor)),
            static_cast<int>(std::lround(s.height * factor))};
}

// The vertex of the parabola through (-1, l), (0, c), (1, r), within half a sample of 0.
double parabola_peak(double l, double c, double r) {
    const double curvature = l - 2 * c + r;
    if (!(curvature < 0)) return 0;
    return std::clamp((l - r) / (2 * curvature), -0.5, 0.5);
}

constexpr int kAcquireNeighbours = 8;
constexpr int kFollowNeighbours = 3;
constexpr double kFollowHeight = 100;
constexpr double kLeastContrast = 8; // standard deviation of the gray levels in the box

} // namespace

SpeakerFinder::SpeakerFinder(const std::string& cascade_path, std::int64_t lost_after)
    : lost_after_(lost_after) {
    if (!cascade_.load(cascade_path))
        throw std::runtime_error("cannot load the face cascade " + cascade_path);
}

std::vector<cv::Rect> SpeakerFinder::detect(const cv::Mat& gray, cv::Rect region, double scale,
                                            cv::Size min_size, cv::Size max_size, double step,
                                            int neighbours) {
    cv::Mat image = gray(region);
    if (scale < 1) {
        cv::resize(image, scaled_, {}, scale, scale, cv::INTER_AREA);
        image = scaled_;
    }
    const double k = std::min(scale, 1.0);
    std::vector<cv::Rect> faces;
    cascade_.detectMultiScale(image, faces, step, neighbours, 0, scaled(min_size, k),
                              max_size.empty() ? cv::Size() : scaled(max_size, k));
    for (cv::Rect& f : faces) {
        if (k < 1)
            f = cv::Rect(static_cast<int>(std::lround(f.x / k)),
                         static_cast<int>(std::lround(f.y / k)),
                         static_cast<int>(std::lround(f.width / k)),
                         static_cast<int>(std::lround(f.height / k)));
        f += region.tl();
    }
    return faces;
}

std::optional<cv::Rect> SpeakerFinder::find(const cv::Mat& frame_gray) {
    cv::equalizeHist(frame_gray, equalized_);
    const cv::Mat& gray = equalized_;
    const cv::Rect frame(0, 0, gray.cols, gray.rows);
    // Equalizing stretches a plain background's noise into face-like patterns: a face must
    // have some contrast in the frame as it is.
    const auto flat = [&](cv::Rect r) {
        cv::Scalar mean, deviation;
        cv::meanStdDev(frame_gray(r), mean, deviation);
        return deviation[0] < kLeastContrast;
    };
    if (!last_) {
        // The whole frame at most 240 pixels across its smaller side, for faces of a tenth
        // of it or more, with more neighbours than when following: fewer false faces.
        const int side = std::min(gray.cols, gray.rows);
        const int smallest = std::max(24, side / 10);
        auto faces =
            detect(gray, frame, 240.0 / side, {smallest, smallest}, {}, 1.1, kAcquireNeighbours);
        std::erase_if(faces, flat);
        if (faces.empty()) return std::nullopt;
        last_ = *std::max_element(faces.begin(), faces.end(),
                                  [](cv::Rect a, cv::Rect b) { return a.area() < b.area(); });
        return last_;
    }
    const cv::Rect last = *last_;
    const cv::Size min_size = scaled(last.size(), 0.8), max_size = scaled(last.size(), 1.25);
    cv::Rect region = frame;
    if (misses_ < lost_after_) {
        const int dx = last.width / 2, dy = last.height / 2;
        region =
            cv::Rect(last.x - dx, last.y - dy, last.width + 2 * dx, last.height + 2 * dy) & frame;
    }
    // Faces are looked for at kFollowHeight pixels high at most.
    const double scale = std::min(1.0, kFollowHeight / last.height);
    auto faces = detect(gray, region, scale, min_size, max_size, 1.05, kFollowNeighbours);
    std::erase_if(faces, flat);
    if (faces.empty()) {
        ++misses_;
        return std::nullopt;
    }
    misses_ = 0;
    last_ = nearest(faces, centre(last));
    return last_;
}

UpperFaceMatcher::UpperFaceMatcher(const cv::Mat& gray, cv::Rect box) {
    const int x0 = box.x + static_cast<int>(std::lround(0.15 * box.width));
    const int x1 = box.x + static_cast<int>(std::lround(0.85 * box.width));
    const int y0 = box.y + static_cast<int>(std::lround(0.05 * box.height));
    const int y1 = box.y + static_cast<int>(std::lround(0.50 * box.height));
    const cv::Rect part = cv::Rect(x0, y0, x1 - x0, y1 - y0) & cv::Rect(0, 0, gray.cols, gray.rows);
    template_ = gray(part).clone();
    origin_ = part.tl();
    offset_ = part.tl() - box.tl();
}

std::optional<UpperFaceMatcher::Match> UpperFaceMatcher::match(const cv::Mat& gray,
                                                               cv::Point2d near, int margin) const {
    const int left = static_cast<int>(std::lround(near.x)) - margin;
    const int top = static_cast<int>(std::lround(near.y)) - margin;
    const cv::Rect window =
        cv::Rect(left, top, template_.cols + 2 * margin, template_.rows + 2 * margin) &
        cv::Rect(0, 0, gray.cols, gray.rows);
    if (window.width < template_.cols || window.height < template_.rows) return std::nullopt;
    cv::Mat score;
    cv::matchTemplate(gray(window), template_, score, cv::TM_CCOEFF_NORMED);
    double best = 0;
    cv::Point at;
    cv::minMaxLoc(score, nullptr, &best, nullptr, &at);
    const auto s = [&](int y, int x) { return static_cast<double>(score.at<float>(y, x)); };
    double dx = 0, dy = 0;
    if (at.x > 0 && at.x + 1 < score.cols)
        dx = parabola_peak(s(at.y, at.x - 1), best, s(at.y, at.x + 1));
    if (at.y > 0 && at.y + 1 < score.rows)
        dy = parabola_peak(s(at.y - 1, at.x), best, s(at.y + 1, at.x));
    return Match{window.x + at.x + dx, window.y + at.y + dy, best};
}

} // namespace fapgen::synth::video
