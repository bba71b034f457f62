#include "synth_test_support.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::synth {
namespace {

Timing read(const std::string& text) {
    std::istringstream in(text);
    const TimingFormat* format = find_timing_format("audacity");
    EXPECT_NE(format, nullptr);
    return format->read(in, "t.txt", TimingOptions{});
}

Diagnostic error_of(const std::string& text) {
    try {
        read(text);
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().where.file, "t.txt");
        return e.diagnostic();
    }
    ADD_FAILURE() << "no error for: " << text;
    return {};
}

TEST(Audacity, ReadsSecondsExactlyAsTicks) {
    Timing t = read("0.000000\t0.300000\tsil\n0.300000\t0.510000\ttaai3\n"
                    "\\\t100.0\t2000.0\n" // spectral selection row
                    "0.51\t0.7400001\tping4\n0.7400001\t0.75\n");
    EXPECT_EQ(t.format, "audacity");
    ASSERT_EQ(t.segments.size(), 4u);
    EXPECT_EQ(t.segments[1].time.start, 3'000'000);
    EXPECT_EQ(t.segments[1].time.end, 5'100'000);
    EXPECT_EQ(t.segments[1].label, "taai3");
    EXPECT_EQ(t.segments[1].where.line, 2u);
    EXPECT_EQ(t.segments[1].where.column, 19u); // the label's column
    EXPECT_EQ(t.segments[2].time.end, 7'400'001);
    EXPECT_EQ(t.segments[2].where.line, 4u);
    EXPECT_EQ(t.segments[3].label, "");
    EXPECT_TRUE(is_silence_label(t.segments[3].label));
}

TEST(Audacity, LabelsMayHoldSpacesAndLinesCrlf) {
    Timing t = read("0\t1.5\thello world\r\n");
    EXPECT_EQ(t.segments[0].label, "hello world");
    EXPECT_EQ(t.segments[0].time.end, 15'000'000);
}

TEST(Audacity, Detects) {
    const TimingFormat* f = find_timing_format("audacity");
    EXPECT_TRUE(f->detect("\n0.000000\t0.300000\tsil\n"));
    EXPECT_FALSE(f->detect("File type = \"ooTextFile\"\n"));
    EXPECT_FALSE(f->detect("0 3000000 sil\n"));
}

TEST(Audacity, RejectsBackwardAndOverlappingIntervals) {
    Diagnostic d = error_of("0.0\t0.3\tsil\n0.5\t0.4\tping4\n");
    EXPECT_EQ(d.code, "backward-interval");
    EXPECT_EQ(d.where.line, 2u);
    EXPECT_EQ(d.where.column, 5u);
    d = error_of("0.0\t0.3\tsil\n0.2\t0.4\tping4\n");
    EXPECT_EQ(d.code, "overlapping-interval");
    EXPECT_EQ(d.where.line, 2u);
    EXPECT_EQ(d.where.column, 1u);
    d = error_of("0.0\tabc\tsil\n");
    EXPECT_EQ(d.code, "bad-time");
    EXPECT_EQ(d.where.column, 5u);
    d = error_of("-1\t0.5\tsil\n");
    EXPECT_EQ(d.code, "negative-time");
}

} // namespace
} // namespace fapgen::synth
