// fapgen plot: a stream's tracks as an SVG (or PNG) picture, with its utterance's marks in the
// manner of the paper's Figures 2 and 3 (docs/plot.md).
#include "command.hpp"
#include "fapgen/fap/output.hpp"
#include "fapgen/fap/reader.hpp"
#include "fapgen/synth/plot.hpp"
#include "fapgen/synth/view.hpp"
#include "input.hpp"
#include "options.hpp"
#include "utterance_options.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <iterator>
#include <optional>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace fapgen::cli {
namespace {

using namespace fapgen::synth;
namespace fs = std::filesystem;

enum class PictureFormat { svg, png };

struct PictureFormatInfo {
    PictureFormat format;
    std::string_view key;
};

constexpr std::array<PictureFormatInfo, 2> kPictureFormats{{
    {PictureFormat::svg, "svg"},
    {PictureFormat::png, "png"},
}};

constexpr std::string_view kRenderer = "rsvg-convert";

// The renderer for --format png, found on PATH.
std::optional<fs::path> find_renderer() {
    const char* path = std::getenv("PATH");
    std::string_view dirs = path ? path : "";
    while (true) {
        const std::size_t colon = dirs.find(':');
        const std::string_view dir = dirs.substr(0, colon);
        const fs::path candidate = fs::path(dir.empty() ? "." : std::string(dir)) / kRenderer;
        if (::access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate))
            return candidate;
        if (colon == std::string_view::npos) return std::nullopt;
        dirs.remove_prefix(colon + 1);
    }
}

// The SVG rendered as PNG by rsvg-convert, which reads it on its standard input and writes the
// PNG on its standard output, both unnamed temporaries: nothing to leave behind, however the run
// ends. Throws std::runtime_error when it fails.
std::string render_png(const fs::path& renderer, const std::string& svg) {
    const std::string name = renderer.string();
    fap::Spool in(name), out(name);
    in.stream() << svg;
    in.flush();
    if (::lseek(in.fd(), 0, SEEK_SET) != 0)
        throw std::runtime_error(fmt::format("cannot give the picture to {}", name));
    std::vector<std::string> args{name, "--format", "png"};
    std::vector<char*> argv;
    for (std::string& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    ::posix_spawn_file_actions_init(&actions);
    ::posix_spawn_file_actions_adddup2(&actions, in.fd(), STDIN_FILENO);
    ::posix_spawn_file_actions_adddup2(&actions, out.fd(), STDOUT_FILENO);
    // The renderer starts with the signal mask fapgen was started with, so that it can be
    // interrupted as usual (fapgen blocks the signals it waits for, docs/output.md).
    posix_spawnattr_t attributes;
    ::posix_spawnattr_init(&attributes);
    ::posix_spawnattr_setsigmask(&attributes,
                                 static_cast<const sigset_t*>(fap::original_signal_mask()));
    ::posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
    pid_t pid = 0;
    const int e =
        ::posix_spawn(&pid, renderer.c_str(), &actions, &attributes, argv.data(), environ);
    ::posix_spawn_file_actions_destroy(&actions);
    ::posix_spawnattr_destroy(&attributes);
    if (e != 0) throw std::runtime_error(fmt::format("cannot run {}: {}", name, std::strerror(e)));
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) throw std::runtime_error("cannot wait for " + name);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(fmt::format("{} failed on the picture (status {})", name, status));
    std::string bytes;
    char block[1 << 16];
    for (off_t at = 0;;) {
        const ssize_t n = ::pread(out.fd(), block, sizeof block, at);
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error(
                fmt::format("cannot read the picture {} made: {}", name, std::strerror(errno)));
        }
        bytes.append(block, static_cast<std::size_t>(n));
        at += n;
    }
    return bytes;
}

std::string panel_help() {
    std::string out = "the panels, top to bottom, comma-separated:";
    for (const PanelKeyInfo& k : panel_key_table())
        out += fmt::format("\n  {:<12} {}", k.key, k.description);
    out += "\n  3..68, name  that low-level FAP in its unit (e.g. 3 or open_jaw)"
           "\ndefault: 48 when the stream animates head_pitch, 3,closure when it animates the "
           "lips, 1 when it has FAP 1 or an utterance is given";
    return out;
}

int run_plot_command(const std::vector<std::string>& args) {
    CommandLine cl{
        "plot",
        "fapgen plot STREAM [--pw ANNOTATION [--timing TIMING]] [--faps LIST] [--format svg|png] "
        "[--title TEXT] -o OUT",
        "Draws a stream as an SVG picture in the manner of Figures 2 and 3 of the paper "
        "(docs/plot.md): head_pitch against time, downward positive, in face heights and "
        "degrees; with an utterance, its PWs (boundaries, text, (P,A)), syllables (boundaries, "
        "romanisation, stressed S and falling-tone F), each PW's measured peak point against "
        "the one the paper's rules choose, and the pauses; panels below with the jaw, the lip "
        "closure, any low-level FAP and the visemes. Frames that do not animate a FAP are "
        "bridged, as a player holds the value. --format png renders the SVG with rsvg-convert "
        "(librsvg2-bin)."};
    UtteranceOptions uo;
    std::string stream_path, faps_text, format_text = "svg", title, out_path;
    bool have_faps = false, have_title = false;
    uo.add(cl);
    cl.options.add_options()("faps", po::value(&faps_text), panel_help().c_str())(
        "format", po::value(&format_text)->default_value("svg"),
        ("picture format: " + choices(kPictureFormats)).c_str())(
        "title", po::value(&title), "the picture's title (default: the stream's file name)")(
        "output,o", po::value(&out_path), "the picture to write ('-' is standard output)")(
        "stream", po::value(&stream_path), "the .fap stream to draw");
    cl.positional.add("stream", 1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    have_faps = vm.count("faps") > 0;
    have_title = vm.count("title") > 0;
    if (stream_path.empty()) {
        print_usage_error(cl.command, "expected a STREAM to draw");
        return kExitTrouble;
    }
    if (out_path.empty()) {
        print_usage_error(cl.command, "expected -o OUT (or -o - for standard output)");
        return kExitTrouble;
    }
    std::optional<PictureFormat> format;
    for (const PictureFormatInfo& f : kPictureFormats)
        if (f.key == format_text) format = f.format;
    if (!format) {
        print_usage_error(cl.command, fmt::format("--format: expected {}, found '{}'",
                                                  choices(kPictureFormats), format_text));
        return kExitTrouble;
    }
    std::optional<fs::path> renderer;
    if (*format == PictureFormat::png) {
        renderer = find_renderer();
        if (!renderer) {
            print_usage_error(cl.command, "--format png needs rsvg-convert (Debian package "
                                          "librsvg2-bin), which is not on PATH");
            return kExitTrouble;
        }
    }
    std::vector<PlotPanel> panels;
    if (have_faps) {
        try {
            panels = parse_plot_panels(faps_text, {"--faps", 1, 1});
        } catch (const Error& e) {
            fmt::print(stderr, "{}\n", e.diagnostic());
            return kExitTrouble;
        }
    }
    const bool with_utterance = !uo.pw_path.empty() || !uo.timing_path.empty();
    if (with_utterance)
        if (auto exit = check_utterance_options(cl.command, uo)) return *exit;
    auto language = parse_language(cl.command, uo.lang);
    if (!language) return kExitTrouble;
    try {
        const ModelSettings settings = load_settings(uo.model_path);
        InputFile stream_input(stream_path);
        fap::Reader reader(stream_input.stream(), stream_input.display_name());
        const std::vector<int> faps = plot_faps(have_faps ? panels : default_panel_candidates());
        const StreamTracks tracks = read_tracks(reader, faps);
        std::optional<UtteranceMarks> marks;
        if (with_utterance) {
            const int fps = utterance_fps(tracks.header.frame_rate, stream_input.display_name());
            marks = read_marks(uo, *language, settings, tracks, fps);
        }
        PlotOptions options = plot_options(settings);
        options.panels = have_faps ? panels : default_plot_panels(tracks, marks.has_value());
        options.title =
            have_title ? title : fs::path(stream_input.display_name()).filename().string();
        std::string picture = plot_svg(tracks, marks ? &*marks : nullptr, options);
        if (renderer) picture = render_png(*renderer, picture);
        fap::OutputFile output(out_path);
        output.stream() << picture;
        output.commit();
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }
    return kExitOk;
}

} // namespace

int run_plot(const std::vector<std::string>& args) {
    return run_plot_command(args);
}

} // namespace fapgen::cli
