// The stages of `fapgen synth` (head + lips, the defaults) one by one, on the bundled example
// repeated for an hour: reading the input, building the layers, and the frame loop writing to a
// stream that discards its bytes. Prints frames per second for each; asserts nothing.
//   cmake --build build --target synth_bench && build/tests/bench/synth_bench
#include "fapgen/fap/writer.hpp"
#include "fapgen/synth/pipeline.hpp"
#include "fapgen/synth/utterance.hpp"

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

// Discards what it is given, as writing to /dev/null would, without the system call.
class NullBuffer : public std::streambuf {
protected:
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
};

void set_frame_rate(benchmark::State& state, std::int64_t frames) {
    state.counters["frames/s"] = benchmark::Counter(static_cast<double>(frames),
                                                    benchmark::Counter::kIsIterationInvariantRate);
    state.counters["frames"] = static_cast<double>(frames);
}

void BM_LoadUtterance(benchmark::State& state) {
    const synth::ModelSettings settings;
    std::int64_t frames = 0;
    for (auto _ : state) {
        synth::Utterance u = load(settings);
        frames = synth::FrameClock{25}.frames_to_show(u.end);
        benchmark::DoNotOptimize(u);
    }
    set_frame_rate(state, frames);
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
    set_frame_rate(state, frames);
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
    set_frame_rate(state, frames);
}

BENCHMARK(BM_LoadUtterance)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildLayers)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderAndWrite)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
