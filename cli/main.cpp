// fapgen: MPEG-4 FAP streams from TTS timing, and tools to check and compare them.
#include "command.hpp"
#include "fapgen/fap/output.hpp"

#include <array>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <exception>
#include <fmt/format.h>
#include <string>
#include <vector>

namespace fapgen::cli {
namespace {

constexpr std::array<Command, 10> kCommands{{
    {"synth", "write a .fap stream from a prosodic-word annotation and its timing", run_synth},
    {"batch", "synthesise the utterances a manifest lists, on several threads or in shards",
     run_batch},
    {"analyze", "measure a stream's head nods per prosodic word and its lips per syllable",
     run_analyze},
    {"plot", "draw a stream's head nods, lips and visemes against its utterance as SVG", run_plot},
    {"preview", "write an HTML page that plays a stream on a face, with its audio", run_preview},
    {"model", "print the model's settings (head and lips) with their sources", run_model},
    {"validate", "check .fap files and report what each player would fail on", run_validate},
    {"info", "summarise a .fap stream: header, FAPs present, value ranges", run_info},
    {"convert", "rewrite a .fap stream in the most compatible form", run_convert},
    {"diff", "compare two .fap streams frame by frame", run_diff},
}};

void print_help() {
    fmt::print("Usage: fapgen COMMAND [options] [args]\n\nCommands:\n");
    for (const Command& c : kCommands)
        fmt::print("  {:<10} {}\n", c.name, c.summary);
    fmt::print("\n'fapgen COMMAND --help' describes a command's options.\n");
}

} // namespace

std::span<const Command> command_table() {
    return kCommands;
}

} // namespace fapgen::cli

int main(int argc, char** argv) {
    using namespace fapgen::cli;
    // Before any thread: a signal removes the temporaries and ends the run (docs/output.md).
    fapgen::fap::install_signal_cleanup();
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        print_help();
        return kExitTrouble;
    }
    const std::string name = args.front();
    if (name == "--help" || name == "-h" || name == "help") {
        print_help();
        return kExitOk;
    }
    if (name == "--version") {
        fmt::print("fapgen {}\n", FAPGEN_VERSION);
        return kExitOk;
    }
    for (const Command& c : command_table()) {
        if (c.name != name) continue;
        args.erase(args.begin());
        try {
            const int status = c.run(args);
            // Reports go through C's stdout; a full disk or closed pipe shows only here.
            if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
                if (errno == EPIPE) fapgen::fap::end_by_signal(SIGPIPE); // quietly, as SIGPIPE
                fmt::print(stderr, "fapgen {}: cannot write to standard output\n", name);
                return kExitTrouble;
            }
            return status;
        } catch (const fapgen::fap::BrokenPipe&) { // nobody reads the output any more
            fapgen::fap::end_by_signal(SIGPIPE);
        } catch (const std::exception& e) {
            fmt::print(stderr, "fapgen {}: {}\n", name, e.what());
            return kExitTrouble;
        }
    }
    fmt::print(stderr, "fapgen: unknown command '{}'\nTry 'fapgen --help'.\n", name);
    return kExitTrouble;
}
