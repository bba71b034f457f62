// fapgen preview: one self-contained HTML page that plays a stream on a face (docs/preview.md).
#include "command.hpp"
#include "fapgen/fap/output.hpp"
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/text_input.hpp"
#include "fapgen/synth/plot.hpp"
#include "fapgen/synth/preview.hpp"
#include "fapgen/synth/view.hpp"
#include "input.hpp"
#include "options.hpp"
#include "utterance_options.hpp"

#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>

namespace fapgen::cli {

using namespace fapgen::synth;

namespace {

// The bytes of a file, at most fap::kMaxWholeFileBytes; std::runtime_error naming it when it
// cannot be opened.
std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(fmt::format("cannot open '{}'", path));
    return fap::read_whole(in, path);
}

int run_preview_command(const std::vector<std::string>& args) {
    CommandLine cl{
        "preview",
        "fapgen preview STREAM [--wav AUDIO] [--pw ANNOTATION --timing TIMING] [--title TEXT] "
        "-o OUT.html",
        "Writes one self-contained HTML page (docs/preview.md) that plays the stream on a "
        "front-view face drawn in SVG: the head nods, turns and tilts with FAPs 48-50, the jaw "
        "and lips move with the lip FAPs or FAP 1's visemes (drawn with the lip layer's viseme "
        "shapes), the eyelids and brows with FAPs 19-22 and 31-36. Play, pause, a scrubber, "
        "frame steps (arrow keys), speed 0.25x-2x and the current FAP values; with --wav the "
        "speech is embedded and the face follows its clock; with --pw (and --timing) the "
        "current prosodic word, syllable and viseme are shown. Under the face, the plot "
        "`fapgen plot` draws by default, with a cursor at the current frame. The page loads "
        "nothing: "
        "everything is inlined, the audio as a data: URL, and window.fapgen lets scripts seek "
        "it and read back what it drew."};
    UtteranceOptions uo;
    std::string stream_path, out_path, wav_path, title;
    uo.add(cl);
    cl.options.add_options()("output,o", po::value(&out_path), "the HTML page to write")(
        "wav", po::value(&wav_path), "speech to embed and play (a RIFF/WAVE file)")(
        "title", po::value(&title), "the page's title (default: the stream's name)")(
        "stream", po::value(&stream_path), "the .fap stream to preview");
    cl.positional.add("stream", 1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    if (stream_path.empty()) {
        print_usage_error(cl.command, "expected a STREAM to preview");
        return kExitTrouble;
    }
    if (out_path.empty()) {
        print_usage_error(cl.command, "expected -o OUT.html");
        return kExitTrouble;
    }
    const bool with_utterance = !uo.pw_path.empty() || !uo.timing_path.empty();
    if (with_utterance)
        if (auto exit = check_utterance_options(cl.command, uo, stream_path)) return *exit;
    auto language = parse_language(cl.command, uo.lang);
    if (!language) return kExitTrouble;
    try {
        ModelSettings settings = load_settings(uo.model_path);
        PreviewInput input;
        input.title = title;
        input.lips = settings.lips;
        if (!wav_path.empty()) {
            input.wav = read_bytes(wav_path);
            check_wav(input.wav, wav_path);
        }
        InputFile stream_input(stream_path);
        input.stream_name = stream_input.display_name();
        fap::Reader reader(stream_input.stream(), stream_input.display_name());
        const int fps =
            with_utterance ? utterance_fps(reader.header().frame_rate, input.stream_name) : 0;
        // The face's FAPs and those of the plot drawn under it.
        std::vector<int> faps(preview_faps().begin(), preview_faps().end());
        for (int fap : plot_faps(default_panel_candidates()))
            faps.push_back(fap);
        // Refused at the first frame past what a page holds, before anything is drawn.
        const StreamTracks tracks = read_tracks(reader, faps, {}, kPreviewMaxFrames);
        std::optional<UtteranceMarks> marks;
        if (with_utterance) {
            marks = read_marks(uo, *language, settings, tracks, fps);
        }
        // The plot `fapgen plot` draws by default, under the face, with the page's cursor.
        PlotOptions plot = plot_options(settings);
        plot.panels = default_plot_panels(tracks, marks.has_value());
        input.plot_svg = plot_svg(tracks, marks ? &*marks : nullptr, plot);
        const std::string page = preview_html(tracks, marks ? &*marks : nullptr, input);
        fap::OutputFile output(out_path);
        output.stream() << page;
        output.commit();
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }
    return kExitOk;
}

} // namespace

int run_preview(const std::vector<std::string>& args) {
    return run_preview_command(args);
}

} // namespace fapgen::cli
