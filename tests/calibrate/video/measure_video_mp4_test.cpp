// measure_video on the face video encoded by ffmpeg as H.264 in MP4, as phones and cameras
// record: built when ffmpeg is found (the fixture encodes it then).
#include "video_test_support.hpp"

namespace fapgen::synth::video_test {
namespace {

TEST(MeasureVideo, ReadsH264InMp4) {
    const auto truth = true_pitch();
    const HeadTrack track = measure("speaker.mp4", VideoMethod::refined);
    ASSERT_EQ(track.samples.size(), truth.size());
    const Errors e = compare(track, truth);
    report("refined-h264", e, jitter(track, truth));
    EXPECT_EQ(e.measured, e.frames);
    EXPECT_LT(e.rms, 0.3);
}

} // namespace
} // namespace fapgen::synth::video_test
