#include "utterance_options.hpp"

#include "command.hpp"
#include "fapgen/synth/settings.hpp"
#include "fapgen/synth/timing.hpp"
#include "fapgen/synth/timing_input.hpp"
#include "fapgen/synth/view.hpp"
#include "input.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace fapgen::cli {

using namespace fapgen::synth;

namespace {

std::string language_help() {
    std::string out = "language of the syllables: " + choices(language_table());
    for (const LanguageInfo& l : language_table())
        out += fmt::format("\n  {}  {}, {} tones {}", l.key, l.name, l.romanisation, l.tones);
    return out;
}

} // namespace

void UtteranceOptions::add(CommandLine& cl) {
    cl.options.add_options()("pw", po::value(&pw_path),
                             "prosodic-word annotation (.pw, see docs/pw-format.md)")(
        "timing", po::value(&timing_path),
        "syllable or phone timing ('-' is standard input); without it every syllable lasts "
        "timing.nominal_syllable (0.2 s)")(
        "timing-format", po::value(&timing_format)->default_value("auto"),
        ("timing format: auto (detected) or one of " + timing_format_keys()).c_str())(
        "tier", po::value(&tier),
        "TextGrid tier to read (default: a syllable-like tier, else a phone-like one, else "
        "the first interval tier)")("lang", po::value(&lang)->default_value("yue"),
                                    language_help().c_str())(
        "model", po::value(&model_path), "model settings file (TOML, as `fapgen model` prints it)")(
        "verbose,v", po::bool_switch(&verbose),
        "also say which reading was used for characters that have several");
}

// Reads --model FILE over the defaults; throws fapgen::Error with the file, line and column.
ModelSettings load_settings(const std::string& path) {
    if (path.empty()) return ModelSettings{};
    InputFile input(path);
    return read_model_file(input.stream(), input.display_name());
}

std::optional<Language> parse_language(std::string_view command, const std::string& text) {
    if (auto l = find_language(text)) return l;
    print_usage_error(
        command, fmt::format("--lang: expected {}, found '{}'", choices(language_table()), text));
    return std::nullopt;
}

namespace {

// The input the options name, the files opened into `timing` and `pw`.
UtteranceInput utterance_input(const UtteranceOptions& o, Language language, int fps,
                               std::optional<InputFile>& timing, std::optional<InputFile>& pw) {
    UtteranceInput input;
    input.fps = fps;
    input.language = language;
    input.reading_notes = o.verbose;
    input.timing_options.tier = o.tier;
    if (o.timing_format != "auto") input.timing_format = o.timing_format;
    if (!o.timing_path.empty()) {
        timing.emplace(o.timing_path);
        input.timing = &timing->stream();
        input.timing_name = timing->display_name();
    }
    if (!o.pw_path.empty()) {
        pw.emplace(o.pw_path);
        input.annotation = &pw->stream();
        input.annotation_name = pw->display_name();
    }
    return input;
}

// `notes`, or standard error without one.
DiagnosticSink notes_or_stderr(const DiagnosticSink& notes) {
    if (notes) return notes;
    return [](const Diagnostic& d) { fmt::print(stderr, "{}\n", d); };
}

} // namespace

// Reads and times the whole utterance: every input error is raised here, before any output.
Utterance read_utterance(const UtteranceOptions& o, Language language,
                         const ModelSettings& settings, int fps, const DiagnosticSink& notes) {
    std::optional<InputFile> timing_input, pw_input;
    const UtteranceInput input = utterance_input(o, language, fps, timing_input, pw_input);
    return load_utterance(input, settings, notes_or_stderr(notes));
}

UtteranceMarks read_marks(const UtteranceOptions& o, Language language,
                          const ModelSettings& settings, const StreamTracks& tracks, int fps) {
    const Utterance utterance = read_utterance(o, language, settings, fps);
    return mark_utterance(utterance, tracks, FrameClock{fps}, settings, notes_or_stderr({}));
}

UtteranceSource::UtteranceSource(const UtteranceOptions& o, Language language,
                                 const ModelSettings& settings, int fps,
                                 const DiagnosticSink& notes) {
    const UtteranceInput input = utterance_input(o, language, fps, timing_, pw_);
    const std::string& followed = !o.pw_path.empty() ? o.pw_path : o.timing_path;
    std::error_code ec;
    if (followed != "-" && std::filesystem::is_regular_file(followed, ec))
        if (const auto size = std::filesystem::file_size(followed, ec); !ec && size > 0)
            size_ = size;
    stream_ = std::make_unique<UtteranceStream>(input, settings, notes_or_stderr(notes));
}

std::optional<double> UtteranceSource::share_read() {
    if (!size_) return std::nullopt;
    std::istream& in = pw_ ? pw_->stream() : timing_->stream();
    const std::streamoff at = in.tellg();
    if (at < 0) return std::nullopt;
    return std::min(1.0, static_cast<double>(at) / static_cast<double>(*size_));
}

// Usage checks shared by synth and analyze; returns an exit status on trouble.
std::optional<int> check_utterance_options(std::string_view command, const UtteranceOptions& o,
                                           std::string_view stream_path) {
    const std::array<std::pair<std::string_view, std::string_view>, 4> inputs{{
        {"STREAM", stream_path},
        {"--pw", o.pw_path},
        {"--timing", o.timing_path},
        {"--model", o.model_path},
    }};
    std::vector<std::string_view> from_stdin;
    for (const auto& [name, path] : inputs)
        if (path == "-") from_stdin.push_back(name);
    if (from_stdin.size() > 1) {
        print_usage_error(command, fmt::format("expected at most one input to be '-', found {} "
                                               "(standard input can be read once)",
                                               fmt::join(from_stdin, " and ")));
        return kExitTrouble;
    }
    if (o.pw_path.empty() && o.timing_path.empty()) { // a syllable list needs no --pw
        print_usage_error(command, "expected --pw ANNOTATION, or a --timing that carries its "
                                   "own (the syllable-list format)");
        return kExitTrouble;
    }
    if (o.timing_format != "auto" && !find_timing_format(o.timing_format)) {
        print_usage_error(command, fmt::format("--timing-format: expected auto or one of {}, "
                                               "found '{}'",
                                               timing_format_keys(), o.timing_format));
        return kExitTrouble;
    }
    return std::nullopt;
}

int utterance_fps(double frame_rate, const std::string& stream_name) {
    if (frame_rate != std::round(frame_rate))
        throw error_at(
            {stream_name, 1, 1}, "", 1, "fractional-fps",
            fmt::format("expected a whole number of frames per second, found {}", frame_rate));
    return static_cast<int>(frame_rate);
}

} // namespace fapgen::cli
