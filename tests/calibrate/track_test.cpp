// The head track's CSV form (head_track.hpp) written and read back byte for byte, every
// reader's errors at their line and column with their codes, the resampling onto a frame
// clock, and the half-sample mode worked by hand.
#include "fapgen/synth/calibrate.hpp"

#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::synth {
namespace {

std::string data(const std::string& name) {
    return std::string(FAPGEN_CALIBRATE_DATA) + "/" + name;
}

HeadTrack read_text(const std::string& text, TrackReadOptions options = {},
                    TrackFormat* format = nullptr) {
    std::istringstream in(text);
    return read_track(in, "t.csv", options, format);
}

TEST(TrackCsv, WritesTheHeadersFormat) {
    HeadTrack track;
    track.samples = {{0, 0.0},
                     {400'000, std::nullopt},
                     {800'000, 0.012345},
                     {1'200'005, -0.0000001}, // rounds to the microsecond and to no negative zero
                     {36'000'000'000, -0.25}};
    std::ostringstream out;
    write_track_csv(track, out);
    EXPECT_EQ(out.str(), "time,pitch_face_heights\n"
                         "0.000000,0.000000\n"
                         "0.040000,\n"
                         "0.080000,0.012345\n"
                         "0.120001,0.000000\n"
                         "3600.000000,-0.250000\n");
}

TEST(TrackCsv, ReadsBackWhatItWrote) {
    HeadTrack track;
    for (int k = 0; k < 50; ++k)
        track.samples.push_back(
            {k * 333'667, k % 7 == 3 ? std::nullopt : std::optional<double>(0.001 * k - 0.02)});
    std::ostringstream out;
    write_track_csv(track, out);
    TrackFormat format = TrackFormat::fap;
    HeadTrack back = read_text(out.str(), {}, &format);
    EXPECT_EQ(format, TrackFormat::track);
    ASSERT_EQ(back.samples.size(), track.samples.size());
    for (std::size_t i = 0; i < track.samples.size(); ++i) {
        EXPECT_LE(std::abs(back.samples[i].time - track.samples[i].time), 5) << i;
        ASSERT_EQ(back.samples[i].pitch.has_value(), track.samples[i].pitch.has_value()) << i;
        if (track.samples[i].pitch) {
            EXPECT_NEAR(*back.samples[i].pitch, *track.samples[i].pitch, 5e-7);
        }
    }
    // The median interval, of times written to the microsecond: 0.033367 s.
    EXPECT_NEAR(back.rate, 1e7 / 333'670, 1e-9);
    std::ostringstream again;
    write_track_csv(back, again);
    EXPECT_EQ(again.str(), out.str());
}

TEST(TrackFormats, SniffedFromTheHeader) {
    EXPECT_EQ(sniff_track_format("time,pitch_face_heights", "t"), TrackFormat::track);
    EXPECT_EQ(sniff_track_format("time, pitch", "t"), TrackFormat::degrees);
    EXPECT_EQ(sniff_track_format("frame, face_id, timestamp, confidence, success, pose_Rx", "t"),
              TrackFormat::openface);
    EXPECT_EQ(sniff_track_format("2.1 stream 25 100", "t"), TrackFormat::fap);
    EXPECT_THROW(sniff_track_format("a,b", "t"), Error);
}

TEST(TrackFormats, AnglesThroughTheGain) {
    // 1 degree at 50,000 AU per face height: pi/180 rad = 1745.33 AU = 0.0349066 face heights.
    HeadTrack deg = read_text("time,pitch\n0,1\n0.1,-2\n");
    EXPECT_NEAR(*deg.samples[0].pitch, 0.0349066, 1e-7);
    EXPECT_NEAR(*deg.samples[1].pitch, -0.0698132, 1e-7);
    TrackReadOptions options;
    options.gain_au_per_face_height = 100'000;
    options.invert = true;
    HeadTrack up = read_text("time,pitch\n0,1\n", options);
    EXPECT_NEAR(*up.samples[0].pitch, -0.0174533, 1e-7);
}

TEST(TrackFormats, OpenFaceTakesTheFaceAskedFor) {
    std::ifstream in(data("openface.csv"));
    TrackReadOptions options;
    options.face_id = 1;
    HeadTrack face1 = read_track(in, "openface.csv", options);
    ASSERT_EQ(face1.samples.size(), 2u);
    EXPECT_NEAR(*face1.samples[0].pitch, 0.6, 1e-12); // 0.3 rad at 50,000 AU per face height
    EXPECT_FALSE(face1.samples[1].pitch);             // success 0
}

struct ErrorCase {
    std::string file, code;
    std::size_t line, column;
};

class TrackErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(TrackErrors, LocatedWithTheirCode) {
    const ErrorCase& c = GetParam();
    std::ifstream in(data(c.file));
    ASSERT_TRUE(in) << c.file;
    try {
        read_track(in, c.file, {});
        FAIL() << c.file << " was read";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, c.code) << c.file << ": " << e.what();
        EXPECT_EQ(e.diagnostic().where.file, c.file);
        EXPECT_EQ(e.diagnostic().where.line, c.line) << c.file << ": " << e.what();
        EXPECT_EQ(e.diagnostic().where.column, c.column) << c.file << ": " << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Files, TrackErrors,
    ::testing::Values(ErrorCase{"err-number.csv", "track-number", 3, 5},
                      ErrorCase{"err-backwards.csv", "track-time-order", 4, 1},
                      ErrorCase{"err-empty.csv", "track-empty", 1, 1},
                      ErrorCase{"err-no-samples.csv", "track-no-samples", 4, 1},
                      ErrorCase{"err-short-row.csv", "track-cell", 3, 4},
                      ErrorCase{"err-header.csv", "track-format", 1, 1},
                      ErrorCase{"err-openface-column.csv", "track-column", 1, 65},
                      ErrorCase{"err-openface-success.csv", "track-number", 3, 20}),
    [](const ::testing::TestParamInfo<ErrorCase>& param) {
        std::string name = param.param.file.substr(4, param.param.file.size() - 8); // err-X.csv
        for (char& c : name)
            if (c == '-') c = '_';
        return name;
    });

TEST(TrackErrors, FapWithoutHeadPitch) {
    std::string mask(135, ' ');
    for (std::size_t i = 0; i < 68; ++i)
        mask[2 * i] = '0';
    try {
        read_text("2.1 none 25 2\n" + mask + "\n0\n" + mask + "\n1\n");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "track-no-samples");
    }
}

TEST(Resample, SamplesInterpolatesAndKeepsGaps) {
    HeadTrack track;
    track.rate = 10;
    track.samples = {
        {0, 0.01},         {1'000'000, 0.03}, {2'000'000, std::nullopt}, {3'000'000, 0.02},
        {4'000'000, 0.04}, {8'000'000, 0.0}}; // 0.4 s after the one before: a gap between them
    const auto y = resample_track(track, FrameClock{20}, 0, 50'000);
    ASSERT_EQ(y.size(), 17u); // frames 0 ... 16 (0.8 s)
    EXPECT_DOUBLE_EQ(*y[0], 500);
    EXPECT_DOUBLE_EQ(*y[1], 1000); // halfway between 0.01 and 0.03
    EXPECT_DOUBLE_EQ(*y[2], 1500);
    EXPECT_FALSE(y[3]); // next to the gap
    EXPECT_FALSE(y[4]);
    EXPECT_FALSE(y[5]);
    EXPECT_DOUBLE_EQ(*y[6], 1000);
    EXPECT_DOUBLE_EQ(*y[7], 1500);
    EXPECT_DOUBLE_EQ(*y[8], 2000);
    EXPECT_FALSE(y[9]);
    EXPECT_FALSE(y[15]);
    EXPECT_DOUBLE_EQ(*y[16], 0);
    // With the timing's time 0 at 0.1 s of the track, frame 0 is the second sample.
    const auto shifted = resample_track(track, FrameClock{10}, 1'000'000, 50'000);
    ASSERT_EQ(shifted.size(), 8u);
    EXPECT_DOUBLE_EQ(*shifted[0], 1500);
    EXPECT_FALSE(shifted[1]);
}

TEST(Estimators, HalfSampleModeByHand) {
    EXPECT_FALSE(half_sample_mode({}));
    EXPECT_EQ(*half_sample_mode({2.5}), 2.5);
    EXPECT_EQ(*half_sample_mode({1, 4, 4.5, 5, 20}), 4.5);
    // [3, 3.25, 3.5, 3.625] is the shortest half, then [3.5, 3.625].
    EXPECT_EQ(*half_sample_mode({10, 0, 3, 3.25, 3.5, 3.625, 9}), 3.5625);
    // A cluster of a third of the values wins over a median pulled to one side.
    EXPECT_EQ(*half_sample_mode({-5, -4, -3, -2, 1, 1, 1, 1, 1, 7, 8, 9}), 1);
}

TEST(Estimators, Tables) {
    EXPECT_EQ(find_amp_estimator("order"), AmpEstimator::order);
    EXPECT_EQ(find_amp_estimator("sd"), AmpEstimator::sd);
    EXPECT_FALSE(find_amp_estimator("range"));
    EXPECT_EQ(find_avg_estimator("mode"), AvgEstimator::mode);
    EXPECT_EQ(find_track_format("openface"), TrackFormat::openface);
    EXPECT_EQ(track_format_info(TrackFormat::degrees).key, "degrees");
}

} // namespace
} // namespace fapgen::synth
