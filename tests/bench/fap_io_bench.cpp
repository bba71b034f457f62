// Throughput and memory of the .fap reader and writer, against a baseline measured in the same
// run: a plain line count over the same bytes (the least any reader must do). Prints figures;
// asserts nothing, so it never fails on a busy machine.
//   fap_io_bench [FRAMES]      (default 200000 frames of 66 FAPs, about 70 MB)
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/writer.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <sys/resource.h>

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

long peak_rss_kib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// A stream that produces a generated .fap on the fly, so that reading it needs no copy of it.
class GeneratedStream : public std::streambuf {
public:
    explicit GeneratedStream(std::int64_t frames) : frames_(frames) {
        line_ = "2.1 bench 25 " + std::to_string(frames) + "\n";
        setg(line_.data(), line_.data(), line_.data() + line_.size());
    }

protected:
    int_type underflow() override {
        if (next_ >= frames_) return traits_type::eof();
        line_.clear();
        line_ += "0 0";
        for (int fap = 3; fap <= fapgen::fap::kFapCount; ++fap)
            line_ += " 1";
        line_ += "\n" + std::to_string(next_);
        for (int fap = 3; fap <= fapgen::fap::kFapCount; ++fap)
            line_ += " " + std::to_string((next_ * 7 + fap * 13) % 2001 - 1000);
        line_ += "\n";
        ++next_;
        setg(line_.data(), line_.data(), line_.data() + line_.size());
        return traits_type::to_int_type(line_[0]);
    }

private:
    std::int64_t frames_;
    std::int64_t next_ = 0;
    std::string line_;
};

} // namespace

int main(int argc, char** argv) {
    const std::int64_t frames = argc > 1 ? std::atoll(argv[1]) : 200000;
    const long rss_start = peak_rss_kib();

    // Baseline: count the lines of the generated stream.
    auto start = Clock::now();
    std::int64_t lines = 0, bytes = 0;
    {
        GeneratedStream gen(frames);
        for (int c = gen.sbumpc(); c != std::char_traits<char>::eof(); c = gen.sbumpc()) {
            ++bytes;
            lines += c == '\n';
        }
    }
    const double baseline = seconds_since(start);

    // Reader over the same bytes, frame by frame.
    start = Clock::now();
    double checksum = 0;
    {
        GeneratedStream gen(frames);
        std::istream in(&gen);
        fapgen::fap::Reader reader(in, "bench.fap");
        while (auto frame = reader.next())
            checksum += frame->value(48);
    }
    const double reading = seconds_since(start);
    const long rss_after_read = peak_rss_kib();

    // Writer of the same frames into a discarding stream.
    struct Null : std::streambuf {
        int_type overflow(int_type c) override { return c; }
        std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
    } null;
    std::ostream out(&null);
    start = Clock::now();
    {
        fapgen::fap::Header header;
        header.frame_count = frames;
        fapgen::fap::Writer writer(out, header);
        fapgen::fap::Frame frame;
        for (std::int64_t i = 0; i < frames; ++i) {
            frame.index = i;
            for (int fap = 3; fap <= fapgen::fap::kFapCount; ++fap)
                frame.animate(fap, static_cast<double>((i * 7 + fap * 13) % 2001 - 1000));
            writer.write(frame);
        }
        writer.finish();
    }
    const double writing = seconds_since(start);

    const double mb = static_cast<double>(bytes) / 1e6;
    std::printf("stream: %lld frames, %lld lines, %.1f MB (checksum %.0f)\n",
                static_cast<long long>(frames), static_cast<long long>(lines), mb, checksum);
    std::printf("baseline line count: %8.3f s  %8.1f MB/s\n", baseline, mb / baseline);
    std::printf("fap::Reader:         %8.3f s  %8.1f MB/s  %6.1fx baseline\n", reading,
                mb / reading, reading / baseline);
    std::printf("fap::Writer:         %8.3f s  %8.1f MB/s  %6.1fx baseline\n", writing,
                mb / writing, writing / baseline);
    std::printf("peak RSS: %ld KiB at start, %ld KiB after reading %.1f MB\n", rss_start,
                rss_after_read, mb);
    return 0;
}
