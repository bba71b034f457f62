// The render loop's fast paths against the plain computations they stand for: the exact
// rounding against std::round, a reused frame against a new one.
#include "fapgen/fap/stream.hpp"
#include "fapgen/fap/writer.hpp"
#include "fapgen/synth/face.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace fapgen {
namespace {

// Same value and same sign of zero (the bit pattern), as std::round gives it.
void expect_same_bits(double v) {
    const double want = std::round(v);
    const double got = fap::round_value(v);
    if (std::isnan(want)) {
        EXPECT_TRUE(std::isnan(got)) << v;
        return;
    }
    std::uint64_t a = 0, b = 0;
    std::memcpy(&a, &want, sizeof a);
    std::memcpy(&b, &got, sizeof b);
    EXPECT_EQ(a, b) << "round(" << v << "): std::round " << want << ", round_value " << got;
}

TEST(RoundValue, MatchesStdRoundOnHalvesAndTheirNeighbours) {
    for (int i = -2000; i <= 2000; ++i) {
        const double half = i + 0.5;
        expect_same_bits(half);
        expect_same_bits(std::nextafter(half, -INFINITY));
        expect_same_bits(std::nextafter(half, INFINITY));
        expect_same_bits(static_cast<double>(i));
    }
    expect_same_bits(0.0);
    expect_same_bits(-0.0);
    expect_same_bits(-0.3);
    expect_same_bits(0.49999999999999994);
    expect_same_bits(-0.49999999999999994);
}

TEST(RoundValue, MatchesStdRoundAtTheEdgesOfTheFastRange) {
    const double two52 = 4503599627370496.0;
    for (double v :
         {two52, -two52, two52 - 0.5, -(two52 - 0.5), two52 + 1, 2147483647.5, -2147483648.5, 1e300,
          -1e300, std::numeric_limits<double>::denorm_min(),
          std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::quiet_NaN()}) {
        expect_same_bits(v);
        expect_same_bits(std::nextafter(v, 0.0));
    }
}

TEST(RoundValue, MatchesStdRoundOnRandomValues) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> small(-5000.0, 5000.0);
    std::uniform_real_distribution<double> wide(-1e17, 1e17);
    for (int i = 0; i < 200000; ++i) {
        expect_same_bits(small(rng));
        expect_same_bits(wide(rng));
    }
}

// A frame filled the plain way: a new frame, the channels masked on, values rounded.
fap::Frame plain_frame(const synth::FaceFrame& face, std::int64_t index) {
    fap::Frame f;
    f.index = index;
    if (face.viseme()) {
        f.mask.set(fap::kVisemeFap);
        f.viseme = *face.viseme();
    }
    if (face.expression()) {
        f.mask.set(fap::kExpressionFap);
        f.expression = *face.expression();
    }
    for (int fap = 3; fap <= fap::kFapCount; ++fap)
        if (face.animates(fap)) f.animate(fap, std::round(face.value(fap)));
    return f;
}

TEST(FaceFrame, ReusedFrameEqualsANewOneAsTheMaskChanges) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> value(-300.0, 300.0);
    synth::FaceFrame face;
    fap::Frame reused;
    for (std::int64_t k = 0; k < 3000; ++k) {
        face.clear();
        // Phases like the lip layer's "both" mode: visemes on some frames, lip FAPs on others,
        // and FAP sets that grow, shrink and move.
        const int phase = static_cast<int>(k / 7 % 4);
        if (phase == 1 || k % 5 == 0)
            face.set_viseme({static_cast<int>(k % 15), 3, static_cast<int>(k % 64), 0});
        if (phase == 3) face.set_expression({1, 20, 2, 40, 0, 0});
        for (int fap = 3; fap <= fap::kFapCount; ++fap)
            if ((fap + k) % (phase + 2) == 0 || (phase == 0 && fap == 48))
                face.add(fap, value(rng));
        face.to_frame(k, reused);
        const fap::Frame want = plain_frame(face, k);
        ASSERT_EQ(reused, want) << "frame " << k;
    }
}

// Every value token as fmt writes the integer, across the digit counts and signs, with a mask
// that changes between frames.
TEST(Writer, WritesEachValueAsItsDecimalInteger) {
    std::vector<std::int64_t> values;
    for (std::int64_t v = -12000; v <= 12000; ++v)
        values.push_back(v);
    for (std::int64_t v : {99999LL, 100000LL, -100000LL, 123456789LL, 2147483647LL, -2147483647LL})
        values.push_back(v);
    const std::vector<int> faps{3, 19, 48, 68};
    fap::Header header;
    header.frame_count = static_cast<std::int64_t>((values.size() + 3) / 4);
    std::ostringstream out;
    fap::Writer writer(out, header);
    std::string want = "2.1 fapgen 25 " + std::to_string(header.frame_count) + "\n";
    for (std::int64_t k = 0; k < header.frame_count; ++k) {
        fap::Frame f;
        f.index = k;
        std::string mask(2 * fap::kFapCount - 1, ' ');
        for (int fap = 1; fap <= fap::kFapCount; ++fap)
            mask[static_cast<std::size_t>(2 * (fap - 1))] = '0';
        std::string data = std::to_string(k);
        for (std::size_t i = 0; i < faps.size(); ++i) {
            const std::size_t at = static_cast<std::size_t>(k) * 4 + i;
            if (at >= values.size() || (k % 3 == 1 && i == 1)) continue;
            f.animate(faps[i], static_cast<double>(values[at]));
            mask[static_cast<std::size_t>(2 * (faps[i] - 1))] = '1';
            data += fmt::format(" {}", values[at]);
        }
        writer.write(f);
        want += mask + "\n" + data + "\n";
    }
    writer.finish();
    EXPECT_EQ(out.str(), want);
}

} // namespace
} // namespace fapgen
