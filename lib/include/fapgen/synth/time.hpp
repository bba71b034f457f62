// fapgen's one time vocabulary: integer 100 ns ticks, intervals, values with a time, timelines
// of them, and the frame clock that turns ticks into frame numbers. Every stage of the
// synthesis, from the timing readers to the renderer, speaks in these types.
#pragma once

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

namespace fapgen::synth {

// Integer time base: 100 ns ticks (HTK's unit), so that seconds, milliseconds and HTK times
// convert exactly and hours of speech fit easily in 64 bits.
using Ticks = std::int64_t;
inline constexpr Ticks kTicksPerSecond = 10'000'000;
inline constexpr Ticks kTicksPerMillisecond = 10'000;

// [start, end) on the tick base.
struct Interval {
    Ticks start = 0;
    Ticks end = 0;
    constexpr Ticks duration() const { return end - start; }
    constexpr Ticks midpoint() const { return start + (end - start) / 2; }
    constexpr bool contains(Ticks t) const { return start <= t && t < end; }
    constexpr bool empty() const { return end <= start; }
    bool operator==(const Interval&) const = default;
};

// A value that holds over an interval: a syllable, a phone, a viseme.
template <class T>
struct Timed {
    Interval time;
    T value{};
    constexpr Ticks start() const { return time.start; }
    constexpr Ticks end() const { return time.end; }
    bool operator==(const Timed&) const = default;
};

// Timed values in time order (intervals may touch, never overlap or go backwards).
template <class T>
class Timeline {
public:
    using value_type = Timed<T>;
    using const_iterator = typename std::vector<Timed<T>>::const_iterator;

    Timeline() = default;
    explicit Timeline(std::vector<Timed<T>> items) : items_(std::move(items)) {}

    // Appends an item that starts at or after the end of the last one.
    void push_back(Timed<T> item) { items_.push_back(std::move(item)); }
    void push_back(Interval time, T value) { items_.push_back({time, std::move(value)}); }

    bool empty() const { return items_.empty(); }
    std::size_t size() const { return items_.size(); }
    const Timed<T>& operator[](std::size_t i) const { return items_[i]; }
    Timed<T>& operator[](std::size_t i) { return items_[i]; }
    const Timed<T>& front() const { return items_.front(); }
    const Timed<T>& back() const { return items_.back(); }
    const_iterator begin() const { return items_.begin(); }
    const_iterator end() const { return items_.end(); }
    auto begin() { return items_.begin(); }
    auto end() { return items_.end(); }

    // First start to last end; empty for an empty timeline.
    Interval span() const {
        return items_.empty() ? Interval{} : Interval{items_.front().start(), items_.back().end()};
    }
    // The item whose interval contains t, or end() when none does.
    const_iterator find(Ticks t) const {
        auto it = std::upper_bound(items_.begin(), items_.end(), t,
                                   [](Ticks v, const Timed<T>& item) { return v < item.start(); });
        if (it == items_.begin()) return items_.end();
        --it;
        return it->time.contains(t) ? it : items_.end();
    }
    const std::vector<Timed<T>>& items() const { return items_; }

private:
    std::vector<Timed<T>> items_;
};

// Frame k of a stream at `fps` frames per second is at exactly k/fps s on the tick base.
struct FrameClock {
    int fps = 25;
    // Time of frame k, rounded to the nearest tick.
    constexpr Ticks time_of(std::int64_t frame) const {
        return (frame * kTicksPerSecond + fps / 2) / fps;
    }
    // First frame at or after t.
    constexpr std::int64_t first_at_or_after(Ticks t) const {
        return (t * fps + kTicksPerSecond - 1) / kTicksPerSecond;
    }
    // The frame nearest to t (ties to the later frame).
    constexpr std::int64_t nearest(Ticks t) const {
        return (t * fps + kTicksPerSecond / 2) / kTicksPerSecond;
    }
    // Number of frames needed to show [0, end]: frames 0..floor(end*fps).
    constexpr std::int64_t frames_to_show(Ticks end) const {
        return end * fps / kTicksPerSecond + 1;
    }
    // Frames whose exact time lies in [interval.start, interval.end): first and last, empty
    // (first > last) when no frame does.
    constexpr std::pair<std::int64_t, std::int64_t> frames_within(Interval interval) const {
        return {first_at_or_after(interval.start), first_at_or_after(interval.end) - 1};
    }
    // Whether frame k's exact time lies before t (compared exactly, without rounding).
    constexpr bool frame_before(std::int64_t frame, Ticks t) const {
        return frame * kTicksPerSecond < t * fps;
    }
};

} // namespace fapgen::synth
