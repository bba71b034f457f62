// measure_video on videos of a real face moved by a known head track (make_face_video, run by
// the video.make_videos fixture): the measured track against the stream's own FAP 48, for both
// methods, with a second face in view, and the errors of files that are no video or show no
// face.
#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/video_track.hpp"
#include "video_test_support.hpp"

#include <gtest/gtest.h>
#include <string>
#include <utility>
#include <vector>

namespace fapgen::synth::video_test {
namespace {

TEST(MeasureVideo, RefinedFollowsTheTrackToAFewTenthsOfAPercent) {
    const auto truth = true_pitch();
    const HeadTrack track = measure("speaker.avi", VideoMethod::refined);
    ASSERT_EQ(track.samples.size(), truth.size());
    EXPECT_EQ(track.rate, 25);
    EXPECT_EQ(track.samples[25].time, 10'000'000); // frame 25 at 1 s
    EXPECT_EQ(track.source, kWork + "/speaker.avi");
    const Errors e = compare(track, truth);
    report("refined", e, jitter(track, truth));
    // The oracle moves enough for the thresholds to mean something: a flat track would fail.
    ASSERT_GT(e.truth_rms, 1.0);
    EXPECT_EQ(e.measured, e.frames);
    EXPECT_LT(e.rms, 0.3);
    EXPECT_LT(e.worst, 1.0);
}

TEST(MeasureVideo, BoxMethodIsReportedAgainstTheRefinedThresholds) {
    const auto truth = true_pitch();
    const HeadTrack track = measure("speaker.avi", VideoMethod::box);
    ASSERT_EQ(track.samples.size(), truth.size());
    const Errors e = compare(track, truth);
    report("box", e, jitter(track, truth));
    // The paper's literal method: its error is reported, not held to the refined thresholds;
    // it must still be the speaker's track (most frames, well under the track's own size).
    EXPECT_GE(e.measured, e.frames * 9 / 10);
    EXPECT_LT(e.rms, e.truth_rms / 2);
}

TEST(MeasureVideo, FollowsTheSpeakerPastASecondStillFace) {
    const auto truth = true_pitch();
    const HeadTrack track = measure("two-faces.avi", VideoMethod::refined);
    const Errors e = compare(track, truth);
    report("two-faces", e, jitter(track, truth));
    // The still face would measure 0 throughout: an RMS error of the truth's own RMS.
    ASSERT_GT(e.truth_rms, 1.0);
    EXPECT_EQ(e.measured, e.frames);
    EXPECT_LT(e.rms, 0.3);
    const HeadTrack box = measure("two-faces.avi", VideoMethod::box);
    EXPECT_LT(compare(box, truth).rms, e.truth_rms / 2);
}

TEST(MeasureVideo, SameVideoSameTrack) {
    const HeadTrack a = measure("speaker.avi", VideoMethod::refined);
    const HeadTrack b = measure("speaker.avi", VideoMethod::refined);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        EXPECT_EQ(a.samples[i].time, b.samples[i].time);
        EXPECT_EQ(a.samples[i].pitch, b.samples[i].pitch) << "frame " << i;
    }
}

TEST(MeasureVideo, ProgressCountsTheFrames) {
    std::vector<std::pair<std::int64_t, std::int64_t>> calls;
    VideoOptions o;
    o.method = VideoMethod::box;
    o.progress = [&](std::int64_t done, std::int64_t total) { calls.emplace_back(done, total); };
    const HeadTrack track = measure_video(kWork + "/speaker.avi", o);
    ASSERT_FALSE(calls.empty());
    for (std::size_t i = 1; i < calls.size(); ++i)
        EXPECT_LE(calls[i - 1].first, calls[i].first);
    EXPECT_EQ(calls.back().first, static_cast<std::int64_t>(track.samples.size()));
    EXPECT_EQ(calls.back().second, static_cast<std::int64_t>(track.samples.size()));
}

// The error a file gives, with its code and the file it names.
Diagnostic error_of(const std::string& path) {
    try {
        measure_video(path, {});
    } catch (const Error& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << path << " was measured";
    return {};
}

TEST(MeasureVideo, NoFaceInAnyFrameIsAnError) {
    const std::string path = kWork + "/background.avi";
    const Diagnostic d = error_of(path);
    EXPECT_EQ(d.code, "no-face");
    EXPECT_EQ(d.where.file, path);
    EXPECT_NE(d.message.find("25 frames"), std::string::npos) << d.message;
    EXPECT_NE(render(d).find(path), std::string::npos);
}

TEST(MeasureVideo, AFileThatIsNoVideoIsAReadError) {
    const std::string path = kWork + "/not-a-video.avi";
    const Diagnostic d = error_of(path);
    EXPECT_EQ(d.code, "read-error");
    EXPECT_EQ(d.where.file, path);
    EXPECT_NE(d.message.find("expected a video"), std::string::npos) << d.message;
}

TEST(MeasureVideo, AMissingFileIsAReadError) {
    const std::string path = kWork + "/no-such-video.avi";
    const Diagnostic d = error_of(path);
    EXPECT_EQ(d.code, "read-error");
    EXPECT_EQ(d.where.file, path);
    EXPECT_NE(d.message.find("No such file"), std::string::npos) << d.message;
}

} // namespace
} // namespace fapgen::synth::video_test
