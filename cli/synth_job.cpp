#include "synth_job.hpp"

#include "fapgen/fap/output.hpp"
#include "fapgen/fap/writer.hpp"
#include "fapgen/synth/pipeline.hpp"
#include "progress.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <mutex>

namespace fapgen::cli {

using namespace fapgen::synth;

namespace {

// fap::OutputFile reads the umask by setting it and putting it back, and the umask belongs to
// the process: two jobs creating their outputs at once could leave it at 0.
std::mutex output_creation;

} // namespace

void synthesize(const SynthJob& job, const DiagnosticSink& warnings) {
    // Started before the input is read, so that a run that is quick as a whole never shows
    // a line; frames are counted once the face knows how many it renders.
    Progress progress(job.output == "-" ? "<stdout>" : job.output, std::nullopt,
                      ProgressUnit::frames, job.quiet);
    auto warn = [&](const Diagnostic& d) {
        progress.clear();
        if (warnings) warnings(d);
    };
    ModelSettings settings = load_settings(job.input.model_path);
    Utterance utterance = read_utterance(job.input, job.language, settings, job.fps, warn);
    SynthesisOptions options;
    options.fps = job.fps;
    options.seed = job.seed.value_or(settings.seed);
    options.layers = job.layers;
    options.strict = job.strict;
    Face face(utterance, settings, options, [&](const Diagnostic& d) {
        Diagnostic shown = d;
        if (shown.where.file.empty()) shown.where.file = job.input.pw_path;
        warn(shown);
    });

    fap::Header header;
    header.name = !job.stream_name.empty() ? fap::compatible_name(job.stream_name)
                  : job.output == "-"      ? "fapgen.fap"
                                           : std::filesystem::path(job.output).filename().string();
    header.frame_rate = job.fps;
    header.frame_count = face.frame_count();
    std::unique_lock creating(output_creation);
    fap::OutputFile output(job.output);
    creating.unlock();
    // Visemes (and expressions) stay in the stream, in the layout of the players that show
    // them (docs/lips.md, "Visemes").
    fap::WriteOptions write_options;
    write_options.keep_high_level =
        face.channels().writes(fap::kVisemeFap) || face.channels().writes(fap::kExpressionFap);
    fap::Writer writer(output.stream(), header, write_options);
    progress.set_total(static_cast<std::uint64_t>(face.frame_count()));
    std::uint64_t rendered = 0;
    face.render([&](const fap::Frame& f) {
        writer.write(f);
        progress.update(++rendered);
    });
    progress.finish();
    writer.finish();
    output.commit();
}

} // namespace fapgen::cli
