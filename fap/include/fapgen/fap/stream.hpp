// The in-memory model of a FAP stream: a header and a sequence of frames.
#pragma once

#include "fapgen/fap/table.hpp"

#include <array>
#include <bitset>
#include <cmath>
#include <cstdint>
#include <string>

namespace fapgen::fap {

// Limits that the reader enforces and the writer keeps to.
inline constexpr std::int64_t kMaxFrameCount = 1'000'000'000; // 1.3 years at 25 fps
inline constexpr double kMaxValue = 2147483647.0; // values must fit 32-bit integer readers
// Frame rates, in frames per second: at the lowest rate the longest stream still lasts a
// whole number of 100 ns ticks that fits 64 bits (10^9 frames at 0.01 fps: 3.2 millennia).
inline constexpr double kMinFrameRate = 0.01;
inline constexpr double kMaxFrameRate = 1000.0;

struct Header {
    std::string version = "2.1"; // kept as written ("2.0", "2.1", ...)
    std::string name = "fapgen";
    double frame_rate = 25.0; // frames per second, in [kMinFrameRate, kMaxFrameRate]
    std::int64_t frame_count = 0;

    double duration_seconds() const { return static_cast<double>(frame_count) / frame_rate; }
    bool operator==(const Header&) const = default;
};

// FAP 1: two visemes and their blend (0..63; 63 shows viseme 1 alone).
struct Viseme {
    int select1 = 0;
    int select2 = 0;
    int blend = 0;
    int def = 0;
    bool operator==(const Viseme&) const = default;
};

// FAP 2: two expressions with intensities 0..63.
struct Expression {
    int select1 = 0;
    int intensity1 = 0;
    int select2 = 0;
    int intensity2 = 0;
    int init_face = 0;
    int def = 0;
    bool operator==(const Expression&) const = default;
};

// Which FAPs a frame animates; a FAP masked off is "not animated", not zero.
class Mask {
public:
    bool test(int fap) const { return bits_.test(static_cast<std::size_t>(fap - 1)); }
    void set(int fap, bool on = true) { bits_.set(static_cast<std::size_t>(fap - 1), on); }
    std::size_t count() const { return bits_.count(); }
    bool none() const { return bits_.none(); }
    bool operator==(const Mask&) const = default;

private:
    std::bitset<kFapCount> bits_;
};

struct Frame {
    std::int64_t index = 0; // 0-based position in the stream (frame time = index / frame rate)
    Mask mask;
    Viseme viseme;
    Expression expression;

    // Value of a low-level FAP (3..68) in its unit; meaningful only where masked.
    double value(int fap) const { return values_[static_cast<std::size_t>(fap - 3)]; }
    void set_value(int fap, double v) { values_[static_cast<std::size_t>(fap - 3)] = v; }
    // Masks the FAP on and sets its value.
    void animate(int fap, double v) {
        mask.set(fap);
        set_value(fap, v);
    }

    bool operator==(const Frame&) const = default;

private:
    std::array<double, kFapCount - 2> values_{};
};

// std::round(v) (halves away from zero), without the library call: for |v| < 2^52 the
// truncation and the fraction it drops are exact, so the result is the same bit for bit.
inline double round_value(double v) {
    if (!(std::abs(v) < 4503599627370496.0)) return std::round(v); // 2^52, NaN, infinities
    const auto whole = static_cast<std::int64_t>(v);
    const double fraction = v - static_cast<double>(whole);
    if (fraction >= 0.5) return static_cast<double>(whole + 1);
    if (fraction <= -0.5) return static_cast<double>(whole - 1);
    return whole == 0 ? std::copysign(0.0, v) : static_cast<double>(whole);
}

// Number of value tokens a frame's data line carries after its frame number, in the standard
// layout (FAP 1 as 4 tokens, FAP 2 as 6) or the one-token-per-FAP layout some players use.
std::size_t value_token_count(const Mask& mask, bool one_token_per_fap = false);

} // namespace fapgen::fap
