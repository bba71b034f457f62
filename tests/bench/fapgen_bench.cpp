// The kernels of fapgen, each with a baseline measured in the same run (Google Benchmark):
//   - the reader of a .fap stream against counting the lines of the same bytes in memory (the
//     least any reader must do), the writer, the comparison `diff` makes and the statistics
//     `info` gathers, over a generated stream of 66 FAPs per frame;
//   - the stages of `fapgen synth` (head + lips, the defaults) on the bundled example repeated
//     for an hour: reading the input, building the layers, the frame loop writing to a stream
//     that discards its bytes.
// Prints figures (bytes/s, frames/s); asserts nothing.
//   cmake --build build --target fapgen_bench && build/tests/bench/fapgen_bench
#include "fapgen/fap/compare.hpp"
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/statistics.hpp"
#include "fapgen/fap/writer.hpp"
#include "fapgen/synth/pipeline.hpp"
#include "fapgen/synth/utterance.hpp"

#include <algorithm>
#include <benchmark/benchmark.h>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace fapgen;

// Discards what it is given, as writing to /dev/null would, without the system call.
class NullBuffer : public std::streambuf {
protected:
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
};

void count_frames(benchmark::State& state, std::int64_t frames) {
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames),
                                                    benchmark::Counter::kIsIterationInvariantRate);
    state.counters["frames"] = static_cast<double>(frames);
}

// ------------------------------------------------------------------------- the format layer

constexpr std::int64_t kStreamFrames = 20000; // 66 FAPs each: about 7 MB

fap::Frame generated_frame(std::int64_t i) {
    fap::Frame frame;
    frame.index = i;
    for (int fap = 3; fap <= fap::kFapCount; ++fap)
        frame.animate(fap, static_cast<double>((i * 7 + fap * 13) % 2001 - 1000));
    return frame;
}

// A stream as fapgen writes it, in memory.
const std::string& stream_text() {
    static const std::string text = [] {
        std::ostringstream out;
        fap::Header header;
        header.frame_count = kStreamFrames;
        fap::Writer writer(out, header);
        for (std::int64_t i = 0; i < kStreamFrames; ++i)
            writer.write(generated_frame(i));
        writer.finish();
        return out.str();
    }();
    return text;
}

void count_bytes(benchmark::State& state) {
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(stream_text().size()));
}

// Baseline: the lines of the same bytes, counted in memory.
void BM_Baseline_LineCount(benchmark::State& state) {
    const std::string& text = stream_text();
    for (auto _ : state)
        benchmark::DoNotOptimize(std::count(text.begin(), text.end(), '\n'));
    count_bytes(state);
}

void BM_ReadStream(benchmark::State& state) {
    for (auto _ : state) {
        std::istringstream in(stream_text());
        fap::Reader reader(in, "bench.fap");
        double checksum = 0;
        while (auto frame = reader.next())
            checksum += frame->value(48);
        benchmark::DoNotOptimize(checksum);
    }
    count_bytes(state);
    count_frames(state, kStreamFrames);
}

void BM_WriteStream(benchmark::State& state) {
    std::vector<fap::Frame> frames;
    for (std::int64_t i = 0; i < kStreamFrames; ++i)
        frames.push_back(generated_frame(i));
    for (auto _ : state) {
        NullBuffer null;
        std::ostream out(&null);
        fap::Header header;
        header.frame_count = kStreamFrames;
        fap::Writer writer(out, header);
        for (const fap::Frame& f : frames)
            writer.write(f);
        writer.finish();
    }
    count_bytes(state);
    count_frames(state, kStreamFrames);
}

// What `fapgen diff A A` does: both streams read and compared frame by frame.
void BM_CompareStreams(benchmark::State& state) {
    for (auto _ : state) {
        std::istringstream a_in(stream_text()), b_in(stream_text());
        fap::Reader a(a_in, "a.fap"), b(b_in, "b.fap");
        benchmark::DoNotOptimize(fap::compare_streams(a, b, fap::Tolerances{}));
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * 2 *
                            static_cast<std::int64_t>(stream_text().size()));
    count_frames(state, kStreamFrames);
}

// What `fapgen info` does: the stream read and its values summarised.
void BM_Statistics(benchmark::State& state) {
    for (auto _ : state) {
        std::istringstream in(stream_text());
        fap::Reader reader(in, "bench.fap");
        benchmark::DoNotOptimize(fap::read_statistics(reader));
    }
    count_bytes(state);
    count_frames(state, kStreamFrames);
}

// ---------------------------------------------------------------------------------- synthesis

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The example's annotation and Audacity timing, `copies` times, each copy's times shifted by
// the example's length (its last segment's end), as tests/bench/synth_speed.sh makes them.
struct Input {
    std::string pw;
    std::string timing;
};

Input repeated_example(int copies) {
    const std::string dir = FAPGEN_EXAMPLES_DIR;
    std::vector<std::string> words;
    std::istringstream pw(read_text(dir + "/victoria-peak.pw"));
    for (std::string line; std::getline(pw, line);)
        if (!line.empty() && line[0] != '#') words.push_back(line);
    struct Segment {
        double start, end;
        std::string label;
    };
    std::vector<Segment> segments;
    std::istringstream timing(read_text(dir + "/victoria-peak.txt"));
    for (Segment s; timing >> s.start >> s.end >> s.label;)
        segments.push_back(s);
    const double length = segments.back().end;
    Input out;
    char line[128];
    for (int i = 0; i < copies; ++i) {
        for (const std::string& w : words)
            out.pw += w + "\n";
        for (const Segment& s : segments) {
            std::snprintf(line, sizeof line, "%.6f\t%.6f\t%s\n", s.start + i * length,
                          s.end + i * length, s.label.c_str());
            out.timing += line;
        }
    }
    return out;
}

const Input& hour_input() {
    static const Input input = repeated_example(486); // 486 x 7.41 s: just over an hour
    return input;
}

synth::Utterance load(const synth::ModelSettings& settings) {
    std::istringstream pw(hour_input().pw), timing(hour_input().timing);
    synth::UtteranceInput in;
    in.annotation = &pw;
    in.annotation_name = "h1.pw";
    in.timing = &timing;
    in.timing_name = "h1.txt";
    in.timing_format = "audacity";
    return synth::load_utterance(in, settings);
}

// Baseline: writing as many bytes as the hour's stream has, frame by frame, to the same
// discarding stream (what `cat` of the output to /dev/null is to the whole program).
void BM_Baseline_CopyOutput(benchmark::State& state) {
    const synth::ModelSettings settings;
    const synth::Utterance u = load(settings);
    synth::Face face(u, settings, synth::SynthesisOptions{});
    std::vector<std::string> lines;
    {
        std::ostringstream out;
        fap::Header header;
        header.frame_count = face.frame_count();
        fap::Writer writer(out, header);
        face.render([&](const fap::Frame& f) { writer.write(f); });
        writer.finish();
        std::istringstream in(out.str());
        for (std::string line; std::getline(in, line);)
            lines.push_back(line + "\n");
    }
    for (auto _ : state) {
        NullBuffer null;
        std::ostream out(&null);
        for (const std::string& line : lines)
            out.write(line.data(), static_cast<std::streamsize>(line.size()));
    }
    count_frames(state, static_cast<std::int64_t>(lines.size() / 2));
}

void BM_LoadUtterance(benchmark::State& state) {
    const synth::ModelSettings settings;
    std::int64_t frames = 0;
    for (auto _ : state) {
        synth::Utterance u = load(settings);
        frames = synth::FrameClock{25}.frames_to_show(u.end);
        benchmark::DoNotOptimize(u);
    }
    count_frames(state, frames);
}

void BM_BuildLayers(benchmark::State& state) {
    const synth::ModelSettings settings;
    const synth::Utterance u = load(settings);
    std::int64_t frames = 0;
    for (auto _ : state) {
        synth::Face face(u, settings, synth::SynthesisOptions{});
        frames = face.frame_count();
        benchmark::DoNotOptimize(face);
    }
    count_frames(state, frames);
}

void BM_RenderAndWrite(benchmark::State& state) {
    const synth::ModelSettings settings;
    const synth::Utterance u = load(settings);
    std::int64_t frames = 0;
    for (auto _ : state) {
        state.PauseTiming();
        synth::Face face(u, settings, synth::SynthesisOptions{});
        NullBuffer null;
        std::ostream out(&null);
        fap::Header header;
        header.frame_count = face.frame_count();
        fap::Writer writer(out, header);
        state.ResumeTiming();
        face.render([&](const fap::Frame& f) { writer.write(f); });
        writer.finish();
        frames = face.frame_count();
    }
    count_frames(state, frames);
}

BENCHMARK(BM_Baseline_LineCount)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadStream)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteStream)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompareStreams)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Statistics)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_CopyOutput)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadUtterance)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildLayers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderAndWrite)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
