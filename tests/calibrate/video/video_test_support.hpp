// What the video tests share: the true track of the test videos (the stream they were made
// from), and the measured track's error against it.
#pragma once

#include "fapgen/fap/reader.hpp"
#include "fapgen/synth/video_track.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fapgen::synth::video_test {

inline const std::string kWork = FAPGEN_VIDEO_WORK;
constexpr double kGain = 50000; // head_pitch AU per face height, the model's default

// The truth: FAP 48 of the stream the video was made from, in face heights.
inline std::vector<double> true_pitch() {
    std::ifstream in(kWork + "/speaker.fap", std::ios::binary);
    fap::Reader reader(in, "speaker.fap");
    std::vector<double> pitch;
    while (auto frame = reader.next())
        pitch.push_back(frame->value(48) / kGain);
    return pitch;
}

struct Errors {
    std::size_t measured = 0, frames = 0;
    double rms = 0, worst = 0; // in % of the face height
    double truth_rms = 0;      // the true track's own RMS about its first frame, in %
};

// The measured track against the truth, both relative to the first frame measured (the
// track's reference).
inline Errors compare(const HeadTrack& track, const std::vector<double>& truth) {
    Errors e;
    e.frames = truth.size();
    const std::size_t n = std::min(truth.size(), track.samples.size());
    std::size_t first = 0;
    while (first < n && !track.samples[first].pitch)
        ++first;
    const double reference = first < n ? truth[first] : truth[0];
    double sum = 0, truth_sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double expected = truth[i] - reference;
        truth_sum += expected * expected;
        if (!track.samples[i].pitch) continue;
        const double error = *track.samples[i].pitch - expected;
        sum += error * error;
        e.worst = std::max(e.worst, std::abs(error) * 100);
        ++e.measured;
    }
    e.rms = e.measured ? std::sqrt(sum / static_cast<double>(e.measured)) * 100 : 0;
    e.truth_rms = std::sqrt(truth_sum / static_cast<double>(truth.size())) * 100;
    return e;
}

// Frame-to-frame jitter: the RMS of the second difference of the error, in %.
inline double jitter(const HeadTrack& track, const std::vector<double>& truth) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 2; i < std::min(truth.size(), track.samples.size()); ++i) {
        const auto& s = track.samples;
        if (!s[i].pitch || !s[i - 1].pitch || !s[i - 2].pitch) continue;
        const double e0 = *s[i - 2].pitch - truth[i - 2], e1 = *s[i - 1].pitch - truth[i - 1],
                     e2 = *s[i].pitch - truth[i];
        sum += (e2 - 2 * e1 + e0) * (e2 - 2 * e1 + e0) / 6; // white noise: var(e)·6
        ++n;
    }
    return n ? std::sqrt(sum / static_cast<double>(n)) * 100 : 0;
}

inline void report(const char* what, const Errors& e, double jit) {
    fmt::print("{}: {} of {} frames measured, error RMS {:.3f} % and worst {:.3f} % of the face "
               "height, jitter {:.3f} % (the true track's RMS: {:.3f} %)\n",
               what, e.measured, e.frames, e.rms, e.worst, jit, e.truth_rms);
    ::testing::Test::RecordProperty(std::string(what) + "_rms_percent",
                                    fmt::format("{:.3f}", e.rms));
    ::testing::Test::RecordProperty(std::string(what) + "_worst_percent",
                                    fmt::format("{:.3f}", e.worst));
}

inline HeadTrack measure(const std::string& name, VideoMethod method) {
    VideoOptions o;
    o.method = method;
    return measure_video(kWork + "/" + name, o);
}

} // namespace fapgen::synth::video_test
