#include "synth_job.hpp"

#include "fapgen/fap/output.hpp"
#include "fapgen/fap/writer.hpp"
#include "fapgen/synth/pipeline.hpp"
#include "input.hpp"
#include "progress.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ext/stdio_filebuf.h>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>
#include <utility>

namespace fapgen::cli {

using namespace fapgen::synth;

namespace {

// Synthesis as the PWs arrive (docs/streaming.md): each PW's frames are made as soon as every
// layer has them final. The header's frame count is known only at the end, so the frames go
// to an unnamed temporary, and the output (complete or not written at all) gets the header
// and then the frames, copied in constant memory. --live instead announces kMaxFrameCount
// ("until the stream ends") and writes and flushes the frames as they are made; frames
// written before an input error stay written.
void write_synthesis(UtteranceStream& input, const ModelSettings& settings,
                     const SynthesisOptions& options, const DiagnosticSink& warnings,
                     const std::string& out_path, const std::string& name, bool live,
                     std::optional<fap::Player> player,
                     const std::function<void(std::int64_t frames)>& rendered) {
    Face face = Face::streamed(input.start(), settings, options, warnings);
    fap::Header header;
    header.name = name;
    header.frame_rate = options.fps;
    header.frame_count = fap::kMaxFrameCount;
    // Visemes (and expressions) stay in the stream, in the layout of the players that show
    // them (docs/lips.md, "Visemes").
    fap::WriteOptions write_options;
    write_options.keep_high_level =
        face.channels().writes(fap::kVisemeFap) || face.channels().writes(fap::kExpressionFap);
    write_options.target = player;
    // What the writer left out for the target, said once the stream is complete.
    auto report_limits = [&](const fap::WriteReport& report) {
        if (report.high_level_past_limit == 0 || !warnings) return;
        Diagnostic d;
        d.severity = Severity::warning;
        d.where.file = out_path == "-" ? "<stdout>" : out_path;
        d.code = "high-level-past-frame-8000";
        d.message = fmt::format(
            "FAPs 1 and 2 masked off in the {} frames after the first {}: Greta holds them for "
            "{} frames only and crashes past them (--lips fap and --expression fap move the "
            "face throughout)",
            report.high_level_past_limit, fap::kGretaHighLevelFrames, fap::kGretaHighLevelFrames);
        warnings(d);
    };
    auto synthesize = [&](fap::Writer& writer, bool flush) {
        std::int64_t made = 0;
        auto sink = [&](const fap::Frame& f) {
            writer.write(f);
            if (rendered) rendered(++made);
        };
        std::int64_t written = 0;
        std::size_t pushed = 0;
        while (std::optional<UtterancePiece> piece = input.next()) {
            face.push(piece->word, piece->phones);
            // Live, every PW's frames at once; otherwise every 64 PWs, which keeps memory
            // constant and spares the layers most of the work of moving their windows.
            if (!flush && ++pushed % 64 != 0) continue;
            std::int64_t now = face.render_ready(sink);
            if (flush && now > written) writer.flush();
            written = now;
        }
        face.finish(input.end());
        face.render_ready(sink);
        report_limits(writer.finish(face.frame_count()));
    };
    // Checked before anything is read: a read-only file, a directory, a missing directory.
    const fap::OutputTarget target = fap::resolve_output(out_path);
    if (live) {
        // Straight into what the path leads to: the file at the end of its links, or the
        // descriptor /dev/stdout names.
        std::ofstream file;
        std::unique_ptr<__gnu_cxx::stdio_filebuf<char>> descriptor;
        std::optional<std::ostream> through;
        std::ostream* out = &std::cout;
        if (target.kind == fap::OutputTarget::Kind::descriptor &&
            target.descriptor != STDOUT_FILENO) {
            descriptor = std::make_unique<__gnu_cxx::stdio_filebuf<char>>(
                ::dup(target.descriptor), std::ios::out | std::ios::binary, 1 << 16);
            out = &through.emplace(descriptor.get());
        } else if (target.kind != fap::OutputTarget::Kind::descriptor) {
            file.open(target.path, std::ios::binary | std::ios::trunc);
            if (!file)
                throw std::runtime_error(fmt::format("{}: cannot open the output file: {}",
                                                     out_path, std::strerror(errno)));
            out = &file;
        }
        try {
            fap::Writer writer(*out, header, write_options);
            writer.flush();
            synthesize(writer, true);
        } catch (const Error&) {
            throw;
        } catch (const std::runtime_error& e) { // the writer's: name what it wrote to
            throw std::runtime_error(
                fmt::format("{}: {}", out_path == "-" ? "standard output" : out_path, e.what()));
        }
        return;
    }
    // The frames wait in an unnamed temporary: beside the output file (so that a full disk
    // shows there), or for standard output and devices in the first temporary directory that
    // takes one, or in memory up to a bound (docs/output.md).
    std::filesystem::path beside;
    if (target.kind == fap::OutputTarget::Kind::file) {
        beside = std::filesystem::path(target.path).parent_path();
        if (beside.empty()) beside = ".";
    }
    fap::Spool frames(out_path == "-" ? std::string("standard output") : out_path, beside);
    frames.set_write_error(out_path == "-" ? std::string("standard output: cannot write the frames")
                                           : fmt::format("{}: cannot write the frames", out_path));
    fap::Writer writer(frames.stream(), header, write_options);
    synthesize(writer, false);
    frames.flush();
    const std::size_t announced = fap::header_line(header).size();
    header.frame_count = face.frame_count();
    if (player == fap::Player::vreng && header.frame_count > fap::kVrengMaxFrameCount)
        throw Error(Diagnostic{
            Severity::error,
            {out_path == "-" ? "<stdout>" : out_path, 0, 0},
            fmt::format("expected at most {} frames for VREng, found {} ({:.1f} s at {} fps): "
                        "it stores the frame count in 16 bits and would play {}; nothing "
                        "written",
                        fap::kVrengMaxFrameCount, header.frame_count,
                        static_cast<double>(header.frame_count) / header.frame_rate,
                        header.frame_rate, header.frame_count % (fap::kVrengMaxFrameCount + 1)),
            "",
            1,
            "frame-count-over-65535"});
    fap::OutputFile output(out_path);
    output.stream() << fap::header_line(header);
    output.append_from(frames.fd(), static_cast<std::int64_t>(announced));
    output.commit();
}

} // namespace

namespace {

// --live writes into its output while the input is still being read: an output that is one of
// the inputs would be destroyed before it is read.
void refuse_output_among_inputs(const SynthJob& job) {
    if (!job.live || job.output == "-") return;
    const std::pair<const char*, const std::string*> inputs[] = {
        {"--pw", &job.input.pw_path},
        {"--timing", &job.input.timing_path},
        {"--model", &job.input.model_path}};
    for (const auto& [option, path] : inputs) {
        std::error_code ec;
        if (path->empty() || *path == "-" || !std::filesystem::equivalent(job.output, *path, ec))
            continue;
        throw std::runtime_error(fmt::format("{}: is also the {} input, which --live would "
                                             "overwrite before reading it",
                                             job.output, option));
    }
}

// What the header must hold: an explicit --name within what every player reads (a derived
// name is shortened instead), and for VREng a frame count it can store.
void refuse_unplayable_header(const SynthJob& job) {
    if (!job.stream_name.empty()) {
        const std::string name = fap::compatible_name(job.stream_name);
        const std::size_t limit = fap::max_name_length(job.fps);
        if (name.size() > limit)
            throw std::runtime_error(fmt::format(
                "--name: expected at most {} bytes at {} fps, found {}: VREng reads the header "
                "line into {} bytes",
                limit, job.fps, name.size(), fap::kVrengHeaderBuffer));
    }
    if (job.live && job.target == fap::Player::vreng)
        throw std::runtime_error(fmt::format(
            "--live announces {} frames, and VREng stores the frame count in 16 bits (at most "
            "{}): --target vreng needs the stream's own count",
            fap::kMaxFrameCount, fap::kVrengMaxFrameCount));
}

} // namespace

void synthesize(const SynthJob& job, const DiagnosticSink& warnings) {
    refuse_output_among_inputs(job);
    refuse_unplayable_header(job);
    // Started before the input is read, so that a run that is quick as a whole never shows
    // a line; frames are counted as they are made.
    Progress progress(job.output == "-" ? "<stdout>" : job.output, std::nullopt,
                      ProgressUnit::frames, job.quiet);
    auto warn = [&](const Diagnostic& d) {
        progress.clear();
        if (warnings) warnings(d);
    };
    ModelSettings settings = load_settings(job.input.model_path);
    UtteranceSource source(job.input, job.language, settings, job.fps, warn);
    SynthesisOptions options;
    options.fps = job.fps;
    options.seed = job.seed.value_or(settings.seed);
    options.layers = job.layers;
    options.strict = job.strict;
    auto layer_warnings = [&](const Diagnostic& d) {
        Diagnostic shown = d;
        if (shown.where.file.empty()) shown.where.file = job.input.pw_path;
        warn(shown);
    };
    const std::string name = !job.stream_name.empty() ? fap::compatible_name(job.stream_name)
                             : job.output == "-"
                                 ? "fapgen.fap"
                                 : std::filesystem::path(job.output).filename().string();
    // The frames' total is known only at the end: until then it is estimated from the share
    // of the input read.
    auto rendered = [&](std::int64_t frames) {
        if (frames % 4096 == 0 && progress.enabled())
            if (auto share = source.share_read(); share && *share > 0)
                progress.set_total(static_cast<std::uint64_t>(
                    std::max(static_cast<double>(frames), static_cast<double>(frames) / *share)));
        progress.update(static_cast<std::uint64_t>(frames));
    };
    write_synthesis(source.stream(), settings, options, layer_warnings, job.output, name, job.live,
                    job.target, rendered);
    progress.finish();
}

} // namespace fapgen::cli
