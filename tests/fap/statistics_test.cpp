// fap::FapStatistics: frames, min, max and mean per FAP; FAPs 1 and 2 by their select1.
#include "fapgen/fap/statistics.hpp"
#include "support.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::fap {
namespace {

TEST(FapStatistics, MinMaxMeanAndFramesPerFap) {
    FapStatistics s;
    Frame f0, f1, f2, empty;
    f0.animate(48, 100);
    f0.mask.set(kVisemeFap);
    f0.viseme = {5, 9, 63, 0};
    f1.animate(48, -50);
    f1.animate(3, 7);
    f2.animate(48, 250);
    f2.mask.set(kExpressionFap);
    f2.expression = {4, 60, 1, 10, 0, 0};
    for (const Frame& f : {f0, f1, f2, empty})
        s.add(f);
    EXPECT_EQ(s.frames(), 4);
    EXPECT_EQ(s.animated(), 4u); // 1, 2, 3 and 48
    const ValueStatistics& pitch = s.of(48);
    EXPECT_EQ(pitch.frames, 3);
    EXPECT_EQ(pitch.min, -50.0);
    EXPECT_EQ(pitch.max, 250.0);
    EXPECT_EQ(pitch.mean(), 100.0); // (100 - 50 + 250) / 3
    EXPECT_EQ(s.of(3).frames, 1);
    EXPECT_EQ(s.of(3).min, 7.0);
    EXPECT_EQ(s.of(3).max, 7.0);
    EXPECT_EQ(s.of(kVisemeFap).frames, 1);
    EXPECT_EQ(s.of(kVisemeFap).mean(), 5.0);  // select1, not select2 or blend
    EXPECT_EQ(s.of(kExpressionFap).max, 4.0); // select1, not an intensity
    EXPECT_EQ(s.of(4).frames, 0);
    EXPECT_EQ(s.of(4).mean(), 0.0);
}

TEST(FapStatistics, NegativeOnlyValuesKeepTheirMaximum) {
    ValueStatistics v;
    v.add(-3);
    v.add(-1);
    v.add(-8);
    EXPECT_EQ(v.min, -8.0);
    EXPECT_EQ(v.max, -1.0); // not the 0 it starts from
    EXPECT_EQ(v.mean(), -4.0);
}

TEST(FapStatistics, ReadFromAStream) {
    const std::string text = "2.1 s 25 3\n" + test::mask_line({48}) + "\n0 10\n" +
                             test::mask_line({}) + "\n1\n" + test::mask_line({48, 50}) +
                             "\n2 20 -6\n";
    std::istringstream in(text);
    Reader reader(in, "s.fap");
    FapStatistics s = read_statistics(reader);
    EXPECT_EQ(s.frames(), 3);
    EXPECT_EQ(s.animated(), 2u);
    EXPECT_EQ(s.of(48).frames, 2);
    EXPECT_EQ(s.of(48).mean(), 15.0);
    EXPECT_EQ(s.of(50).min, -6.0);
}

} // namespace
} // namespace fapgen::fap
