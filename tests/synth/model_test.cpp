#include "synth_test_support.hpp"

#include <gtest/gtest.h>

namespace fapgen::synth {
namespace {

TEST(Model, DefaultsAreTable5) {
    ModelSettings s;
    Expressivity e = expressivity_at(s, 0, 0.5);
    EXPECT_EQ(e.amp_min, 0.033);
    EXPECT_EQ(e.amp_max, 0.082);
    EXPECT_EQ(e.avg, -0.025);
    e = expressivity_at(s, 1, 1);
    EXPECT_EQ(e.amp_min, 0.043);
    EXPECT_EQ(e.amp_max, 0.118);
    EXPECT_EQ(e.avg, -0.012);
    EXPECT_EQ(s.gain_au_per_face_height, 50000);
}

TEST(Model, InterpolatesBetweenTheMeasuredPoints) {
    ModelSettings s;
    // Between (0,0) and (0,0.5): within the span of the four points, nearer the closer ones.
    Expressivity e = expressivity_at(s, 0, 0.25);
    EXPECT_GT(e.amp_min, 0.025);
    EXPECT_LT(e.amp_min, 0.043);
    EXPECT_LT(e.avg, -0.004);
    EXPECT_GT(e.avg, -0.025);
    // Continuous: close to a point is close to its values.
    Expressivity near = expressivity_at(s, 1e-4, 0.5);
    EXPECT_NEAR(near.amp_max, 0.082, 1e-5);
    // The corners not measured lie within the range of all four points.
    for (auto [p, a] : {std::pair{1.0, 0.0}, std::pair{0.0, 1.0}, std::pair{0.5, 0.5}}) {
        Expressivity c = expressivity_at(s, p, a);
        EXPECT_GE(c.amp_min, 0.025);
        EXPECT_LE(c.amp_max, 0.118);
        EXPECT_LE(c.amp_min, c.amp_max);
    }
}

TEST(Model, TablesDriveEnums) {
    EXPECT_EQ(find_head_mode("random"), HeadMode::random);
    EXPECT_EQ(find_head_mode("sine"), std::nullopt);
    EXPECT_EQ(find_language("cmn"), Language::cmn);
    EXPECT_EQ(language_info(Language::yue).tones, "123456");
    EXPECT_EQ(peak_rule_info(PeakRule::falling_tone).key, "falling-tone");
}

} // namespace
} // namespace fapgen::synth
