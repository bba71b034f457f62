// A progress line on standard error for long runs: drawn only on a terminal, never with --quiet,
// in colour unless NO_COLOR is set, and not at all for a run that ends within a short delay.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <istream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace fapgen::cli {

enum class ProgressUnit { frames, bytes, utterances };

// What a progress line shows at one moment.
struct ProgressFigures {
    std::string_view label;             // the file name
    std::uint64_t done = 0;             // frames, bytes or utterances so far
    std::optional<std::uint64_t> total; // unknown for a pipe
    ProgressUnit unit = ProgressUnit::frames;
    std::optional<double> rate; // per second; nullopt until it can be measured
};

// The line for these figures, at most `width - 1` columns wide (the last column is left free,
// where some terminals wrap): label, percent, done/total (frames or utterances, or MB for
// bytes), rate and time left; without a total, done and rate only. Fields are dropped from the
// right, and the label is shortened from its start, when they do not fit. With `colour`, the
// label is bold and the percent coloured (SGR escapes, which take no columns).
std::string format_progress_line(const ProgressFigures& figures, std::size_t width, bool colour);

// Whether colour is allowed by the NO_COLOR convention: set and non-empty disables it.
bool colour_allowed(const char* no_color);

// Where a progress line is drawn, and its clock: standard error and the steady clock for the
// commands, anything for a test.
struct ProgressOutput {
    using Clock = std::chrono::steady_clock;
    bool enabled = false; // a terminal, and no --quiet
    bool colour = false;
    std::function<std::size_t()> width; // columns, asked at each redraw
    std::function<void(std::string_view)> write;
    std::function<Clock::time_point()> now;
    bool is_stderr = false; // the process's standard error: a signal erases the line there
};

// Standard error: enabled when it is a terminal and not `quiet`; coloured unless NO_COLOR is
// set and non-empty; its width from TIOCGWINSZ, 80 when unknown.
ProgressOutput stderr_progress_output(bool quiet);

class Progress {
public:
    // Nothing is drawn before this long after construction, so quick runs never show a line.
    static constexpr std::chrono::milliseconds kDelay{300};
    // The line is redrawn at most this often.
    static constexpr std::chrono::milliseconds kRedrawInterval{100};
    // update() looks at the clock once in this many calls.
    static constexpr unsigned kCallsPerClockCheck = 64;

    Progress(std::string label, std::optional<std::uint64_t> total, ProgressUnit unit, bool quiet);
    Progress(std::string label, std::optional<std::uint64_t> total, ProgressUnit unit,
             ProgressOutput output);
    ~Progress(); // finish()
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    // For a run that learns its total after it started (synth, once the input is read).
    void set_total(std::optional<std::uint64_t> total) { total_ = total; }

    // `done` so far; cheap enough to call once a frame.
    void update(std::uint64_t done) {
        done_ = done;
        if (!output_.enabled || ++calls_ < kCallsPerClockCheck) return;
        calls_ = 0;
        tick();
    }
    // Adds `n` to what is done and looks at the clock at once: for callers that call it
    // rarely, such as once per buffer of input.
    // Safe to call from several threads at once (two inputs read on two threads), with one
    // another and with clear() and finish(); update() is for one thread alone.
    void advance(std::uint64_t n) {
        std::lock_guard lock(mutex_);
        done_ += n;
        if (output_.enabled) tick();
    }
    // Erases the line until the next redraw, so that a message can be printed on a clean line.
    void clear();
    // Erases the line for good; nothing is drawn after it.
    void finish();

    bool enabled() const { return output_.enabled; }
    std::uint64_t done() const { return done_; }

private:
    std::mutex mutex_; // advance(), clear() and finish()
    void tick();
    void erase(); // clear() without the lock

    std::string label_;
    std::optional<std::uint64_t> total_;
    ProgressUnit unit_;
    ProgressOutput output_;
    ProgressOutput::Clock::time_point start_, last_draw_;
    std::optional<ProgressOutput::Clock::time_point> first_update_;
    std::uint64_t done_ = 0, done_at_first_update_ = 0;
    unsigned calls_ = 0;
    bool drawn_ = false;
};

// The size of a regular file ("-": standard input, when it is a regular file, from its current
// position); nullopt for a pipe, a terminal or a device, whose end is not known.
std::optional<std::uint64_t> regular_file_size(const std::string& path);

// An input stream over another that counts into a Progress the bytes read through it. Its
// buffer is refilled in blocks, so counting costs nothing per byte or per frame.
class CountingInput {
public:
    CountingInput(std::istream& in, Progress& progress);
    ~CountingInput();
    CountingInput(const CountingInput&) = delete;
    CountingInput& operator=(const CountingInput&) = delete;

    std::istream& stream();

private:
    class Buffer;
    std::unique_ptr<Buffer> buffer_;
    std::unique_ptr<std::istream> stream_;
};

} // namespace fapgen::cli
