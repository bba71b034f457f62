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

TEST(Model, EverySettingRoundTripsThroughItsText) {
    ModelSettings defaults;
    ModelSettings copy;
    copy.points[2].amp_max = 1;
    copy.seed = 99;
    copy.stress_lexicon = {};
    copy.nominal_syllable = 1;
    for (const SettingInfo& s : setting_table()) {
        std::string text = s.get(defaults, s.index);
        EXPECT_EQ(s.set(copy, s.index, text), std::nullopt) << s.key() << " = " << text;
        EXPECT_EQ(s.get(copy, s.index), text) << s.key();
        EXPECT_FALSE(s.source.empty()) << s.key();
    }
    EXPECT_EQ(copy, defaults);
}

TEST(Model, FileListsEveryKeyWithItsSource) {
    std::string file = format_model_file(ModelSettings{});
    for (const SettingInfo& s : setting_table()) {
        EXPECT_NE(file.find("[" + s.section + "]"), std::string::npos) << s.section;
        EXPECT_NE(file.find(s.name + " = " + s.get(ModelSettings{}, s.index)), std::string::npos)
            << s.key();
    }
    EXPECT_NE(file.find("nominal_syllable = 0.2"), std::string::npos);
    EXPECT_NE(file.find("lexicon = 最 極 极 很 非常"), std::string::npos);
}

TEST(Model, BadValuesSayWhatWasExpected) {
    ModelSettings s;
    auto bad = find_setting("point1.amp_min")->set(s, find_setting("point1.amp_min")->index, "x");
    ASSERT_TRUE(bad);
    EXPECT_NE(bad->find("expected a decimal number, found 'x'"), std::string::npos);
    EXPECT_TRUE(find_setting("tones.yue_falling")->set(s, 0, "7"));
    EXPECT_FALSE(find_setting("tones.yue_falling")->set(s, 0, "4 2"));
    EXPECT_EQ(s.falling_tones_yue, "42");
    ModelSettings swapped;
    swapped.points[1].amp_min = 0.2;
    auto problem = check_settings(swapped);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->key, "point2.amp_max");
    EXPECT_EQ(check_settings(ModelSettings{}), std::nullopt);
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
