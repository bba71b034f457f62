#include "progress.hpp"

#include "fapgen/fap/output.hpp"
#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <streambuf>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace fapgen::cli {
namespace {

namespace utf8 = fap::utf8;

constexpr std::string_view kBold = "\x1b[1m";
constexpr std::string_view kCyan = "\x1b[36m";
constexpr std::string_view kReset = "\x1b[0m";
constexpr std::string_view kEraseToEnd = "\x1b[K";
constexpr double kBytesPerMegabyte = 1e6;

// The label as it can be shown: control characters and bytes that are not UTF-8 become '?', so
// a file name cannot move the cursor or colour the terminal.
std::string printable(std::string_view text) {
    std::string out;
    for (std::string_view piece : utf8::split(text)) {
        const utf8::Sequence s = utf8::decode_first(piece);
        const bool control = s.code_point < 0x20 || (s.code_point >= 0x7F && s.code_point < 0xA0);
        out += s.fault != utf8::Fault::none || control ? std::string_view("?") : piece;
    }
    return out;
}

// The end of `text` in at most `columns` columns, after "...".
std::string shortened(std::string_view text, std::size_t columns) {
    constexpr std::string_view kEllipsis = "...";
    if (columns < kEllipsis.size()) return std::string(kEllipsis.substr(0, columns));
    const std::vector<std::string_view> pieces = utf8::split(text);
    std::size_t used = kEllipsis.size(), first = pieces.size();
    while (first > 0 && used + utf8::column_width(pieces[first - 1]) <= columns)
        used += utf8::column_width(pieces[--first]);
    std::string out(kEllipsis);
    for (std::size_t i = first; i < pieces.size(); ++i)
        out += pieces[i];
    return out;
}

// "812", "812k", "1.8M": a rate of frames.
std::string compact(double value) {
    if (value < 1e3) return fmt::format("{:.0f}", value);
    if (value < 1e6) return fmt::format("{:.0f}k", value / 1e3);
    return fmt::format("{:.1f}M", value / 1e6);
}

// "12 s", "3:05", "1:02:03", rounded up: a run is never said to be done before it is.
std::string duration_text(double seconds) {
    const auto s = static_cast<std::uint64_t>(std::ceil(std::max(0.0, seconds)));
    if (s < 60) return fmt::format("{} s", s);
    if (s < 3600) return fmt::format("{}:{:02}", s / 60, s % 60);
    return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

std::string megabytes(std::uint64_t bytes) {
    return fmt::format("{:.1f}", static_cast<double>(bytes) / kBytesPerMegabyte);
}

struct Field {
    std::string text;
    bool coloured = false;
};

} // namespace

bool colour_allowed(const char* no_color) {
    return no_color == nullptr || *no_color == '\0';
}

std::string format_progress_line(const ProgressFigures& f, std::size_t width, bool colour) {
    const bool bytes = f.unit == ProgressUnit::bytes;
    const std::string_view things = f.unit == ProgressUnit::utterances ? "utterances" : "frames";
    const std::uint64_t done = f.total ? std::min(f.done, *f.total) : f.done;
    std::vector<Field> fields;
    if (f.total) {
        const std::uint64_t percent = *f.total == 0 ? 100 : done * 100 / *f.total;
        fields.push_back({fmt::format("{}%", percent), true});
        fields.push_back({bytes ? fmt::format("{}/{} MB", megabytes(done), megabytes(*f.total))
                                : fmt::format("{}/{} {}", done, *f.total, things)});
    } else {
        fields.push_back(
            {bytes ? fmt::format("{} MB", megabytes(done)) : fmt::format("{} {}", done, things)});
    }
    if (f.rate && *f.rate > 0) {
        fields.push_back({bytes ? fmt::format("{:.1f} MB/s", *f.rate / kBytesPerMegabyte)
                          : f.unit == ProgressUnit::utterances && *f.rate < 10
                              ? fmt::format("{:.1f} {}/s", *f.rate, things) // long ones: 0.4/s
                              : fmt::format("{} {}/s", compact(*f.rate), things)});
        if (f.total && done < *f.total)
            fields.push_back({fmt::format(
                "{} left", duration_text(static_cast<double>(*f.total - done) / *f.rate))});
    }

    constexpr std::size_t kGap = 2, kShortestLabel = 8;
    const std::size_t columns = width > 0 ? width - 1 : 0;
    const std::string label = printable(f.label);
    const std::size_t label_width = utf8::display_width(label);
    auto figures_width = [&] {
        std::size_t w = 0;
        for (const Field& field : fields)
            w += (w > 0 ? kGap : 0) + field.text.size();
        return w;
    };
    // Fields go from the right until the label fits, whole or shortened to kShortestLabel.
    while (fields.size() > 1 &&
           figures_width() + kGap + std::min(label_width, kShortestLabel) > columns)
        fields.pop_back();
    std::string shown_label;
    if (figures_width() + kGap + std::min(label_width, kShortestLabel) <= columns)
        shown_label = label_width + kGap + figures_width() <= columns
                          ? label
                          : shortened(label, columns - kGap - figures_width());
    else if (figures_width() > columns)
        return {};

    std::string line;
    if (!shown_label.empty()) {
        if (colour) line += kBold;
        line += shown_label;
        if (colour) line += kReset;
    }
    for (const Field& field : fields) {
        if (!line.empty()) line.append(kGap, ' ');
        if (colour && field.coloured) line += kCyan;
        line += field.text;
        if (colour && field.coloured) line += kReset;
    }
    return line;
}

ProgressOutput stderr_progress_output(bool quiet) {
    ProgressOutput out;
    out.enabled = !quiet && isatty(STDERR_FILENO) == 1;
    out.colour = out.enabled && colour_allowed(std::getenv("NO_COLOR"));
    out.is_stderr = true;
    out.width = [] {
        winsize size{};
        if (ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0)
            return static_cast<std::size_t>(size.ws_col);
        return std::size_t{80};
    };
    out.write = [](std::string_view bytes) {
        std::fwrite(bytes.data(), 1, bytes.size(), stderr);
        std::fflush(stderr);
    };
    out.now = [] { return ProgressOutput::Clock::now(); };
    return out;
}

Progress::Progress(std::string label, std::optional<std::uint64_t> total, ProgressUnit unit,
                   bool quiet)
    : Progress(std::move(label), total, unit, stderr_progress_output(quiet)) {}

Progress::Progress(std::string label, std::optional<std::uint64_t> total, ProgressUnit unit,
                   ProgressOutput output)
    : label_(std::move(label)), total_(total), unit_(unit), output_(std::move(output)) {
    if (output_.enabled && (!output_.write || !output_.now)) output_.enabled = false;
    if (output_.enabled) start_ = output_.now();
    last_draw_ = start_ - kRedrawInterval;
}

Progress::~Progress() {
    try {
        finish();
    } catch (...) { // a destructor that unwinds must not throw; the line stays
    }
}

void Progress::tick() {
    const ProgressOutput::Clock::time_point now = output_.now();
    if (!first_update_) {
        first_update_ = now;
        done_at_first_update_ = done_;
    }
    if (now - start_ < kDelay || now - last_draw_ < kRedrawInterval) return;
    last_draw_ = now;
    std::optional<double> rate;
    const std::chrono::duration<double> measured = now - *first_update_;
    if (measured >= kRedrawInterval && done_ > done_at_first_update_)
        rate = static_cast<double>(done_ - done_at_first_update_) / measured.count();
    const std::size_t width = output_.width ? output_.width() : 80;
    const std::string line =
        format_progress_line({label_, done_, total_, unit_, rate}, width, output_.colour);
    std::string bytes = "\r" + line;
    bytes += kEraseToEnd;
    output_.write(bytes);
    drawn_ = true;
    if (output_.is_stderr) fap::set_progress_line_drawn(true);
}

void Progress::clear() {
    std::lock_guard lock(mutex_);
    erase();
}

void Progress::erase() {
    if (!drawn_) return;
    drawn_ = false;
    if (output_.is_stderr) fap::set_progress_line_drawn(false);
    std::string bytes = "\r";
    bytes += kEraseToEnd;
    output_.write(bytes);
}

void Progress::finish() {
    std::lock_guard lock(mutex_);
    erase();
    output_.enabled = false;
}

std::optional<std::uint64_t> regular_file_size(const std::string& path) {
    struct stat st {};
    if (path == "-") {
        if (fstat(STDIN_FILENO, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
        const off_t at = lseek(STDIN_FILENO, 0, SEEK_CUR);
        return static_cast<std::uint64_t>(std::max<off_t>(0, st.st_size - std::max<off_t>(0, at)));
    }
    if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    return static_cast<std::uint64_t>(st.st_size);
}

// Reads its source in blocks into its own buffer, counting each block into the Progress.
class CountingInput::Buffer : public std::streambuf {
public:
    Buffer(std::streambuf* source, Progress& progress) : source_(source), progress_(progress) {}

protected:
    int_type underflow() override {
        if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
        if (!source_) return traits_type::eof();
        const std::streamsize n = source_->sgetn(block_.data(), kBlock);
        if (n <= 0) return traits_type::eof();
        setg(block_.data(), block_.data(), block_.data() + n);
        progress_.advance(static_cast<std::uint64_t>(n));
        return traits_type::to_int_type(*gptr());
    }

private:
    static constexpr std::streamsize kBlock = 1 << 16;
    std::streambuf* source_;
    Progress& progress_;
    std::array<char, kBlock> block_{};
};

CountingInput::CountingInput(std::istream& in, Progress& progress)
    : buffer_(std::make_unique<Buffer>(in.rdbuf(), progress)),
      stream_(std::make_unique<std::istream>(buffer_.get())) {}

CountingInput::~CountingInput() = default;

std::istream& CountingInput::stream() {
    return *stream_;
}

} // namespace fapgen::cli
