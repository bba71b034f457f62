// The options of the commands that read an utterance (synth, analyze, plot, preview): where
// the PWs and their times come from, the language and the model file.
#pragma once

#include "fapgen/synth/model.hpp"
#include "fapgen/synth/utterance.hpp"
#include "fapgen/synth/view.hpp"
#include "input.hpp"
#include "options.hpp"

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace fapgen::cli {

// "a|b|c": the keys of a table's rows, for help and messages.
template <class Table>
std::string choices(const Table& table) {
    std::string out;
    for (const auto& row : table)
        out += (out.empty() ? "" : "|") + std::string(row.key);
    return out;
}

// The options synth, analyze, plot and preview share: where the PWs and their times come from.
struct UtteranceOptions {
    std::string pw_path, timing_path, timing_format = "auto", lang = "yue", model_path;
    std::string tier; // TextGrid tier
    bool verbose = false;
    // Adds --pw, --timing, --timing-format, --tier, --lang, --model and --verbose.
    void add(CommandLine& cl);
};

// Reads --model FILE over the defaults (the defaults for ""); throws fapgen::Error with the
// file, line and column.
synth::ModelSettings load_settings(const std::string& path);

// --lang's language, or nullopt after a usage error.
std::optional<synth::Language> parse_language(std::string_view command, const std::string& text);

// Reads and times the whole utterance: every input error is raised here, before any output.
// Warnings and notes go to `notes`, or to standard error when it is empty.
synth::Utterance read_utterance(const UtteranceOptions& o, synth::Language language,
                                const synth::ModelSettings& settings, int fps,
                                const DiagnosticSink& notes = {});

// The marks of the utterance the options name over a stream of it at `fps` (plot, preview);
// throws fapgen::Error as read_utterance does.
synth::UtteranceMarks read_marks(const UtteranceOptions& o, synth::Language language,
                                 const synth::ModelSettings& settings,
                                 const synth::StreamTracks& tracks, int fps);

// A stream's frame rate as the whole number of frames per second its utterance is timed at;
// throws fapgen::Error ("fractional-fps") at the stream's header otherwise.
int utterance_fps(double frame_rate, const std::string& stream_name);

// The utterance of the options read one PW at a time (synth): the open files and the stream.
class UtteranceSource {
public:
    // Notes (the timing format detected, readings) go to `notes`, or to stderr without one.
    UtteranceSource(const UtteranceOptions& o, synth::Language language,
                    const synth::ModelSettings& settings, int fps,
                    const DiagnosticSink& notes = {});
    synth::UtteranceStream& stream() { return *stream_; }
    // The share of the annotation read so far (of the timing, without one), 0 to 1, when it
    // is a regular file; for progress lines.
    std::optional<double> share_read();

private:
    std::optional<InputFile> timing_, pw_;
    std::optional<std::uint64_t> size_; // of the file share_read() follows
    std::unique_ptr<synth::UtteranceStream> stream_;
};

// Usage checks shared by the commands that read an utterance; returns an exit status on
// trouble.
// Standard input ('-') can be read once: named for two of the inputs (the STREAM, when the
// command reads one, --pw, --timing, --model) it is a usage error naming both.
std::optional<int> check_utterance_options(std::string_view command, const UtteranceOptions& o,
                                           std::string_view stream_path = {});

} // namespace fapgen::cli
