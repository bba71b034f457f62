// Option parsing shared by the subcommands: --help, usage errors, exit statuses.
#pragma once

#include "fapgen/fap/diagnostic.hpp"

#include <boost/program_options.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::cli {

namespace po = boost::program_options;

struct CommandLine {
    CommandLine(std::string_view command_name, std::string_view usage_line,
                std::string_view about_text)
        : command(command_name), usage(usage_line), about(about_text) {}

    std::string_view command; // "validate"
    std::string_view usage;   // "fapgen validate [options] FILE..."
    std::string_view about;   // one paragraph shown by --help
    po::options_description options{"Options"};
    po::positional_options_description positional;
};

// Parses args into `vm`. Prints help and returns kExitOk for --help; prints a usage error and
// returns kExitTrouble for bad options; returns nullopt when the command should run.
std::optional<int> parse_command_line(CommandLine& cl, const std::vector<std::string>& args,
                                      po::variables_map& vm);

// The exit status for an input error: 2 (I/O trouble) when reading failed ("read-error"),
// else 1 (the input is malformed).
int error_exit_status(const Error& e);

// `fapgen CMD: message` on stderr.
void print_usage_error(std::string_view command, std::string_view message);

// --max-frames N: the most frames a command keeps or writes of a stream, so that its work
// follows the frames a file holds and not the count its header announces (docs/fap-format.md,
// "Work and limits"). Adds the option with `fallback` as its default.
void add_max_frames_option(CommandLine& cl, std::int64_t& max_frames, std::int64_t fallback,
                           std::string_view what);
// False, with a usage error, for a limit below 1 or past the format's 1,000,000,000 frames.
bool check_max_frames(std::string_view command, std::int64_t max_frames);
// The error for a frame past the limit: at its frame number, naming the option.
Error frame_limit_error(const SourceLocation& where, const std::string& source_line,
                        std::int64_t frame, std::int64_t max_frames, double fps,
                        std::string_view what);

enum class ReportFormat { text, json };
// Adds `--format text|json` to the options.
void add_format_option(CommandLine& cl, std::string& format);
std::optional<ReportFormat> parse_format(std::string_view command, const std::string& format);

} // namespace fapgen::cli
