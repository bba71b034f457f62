#include "options.hpp"

#include "command.hpp"
#include "fapgen/fap/stream.hpp"

#include <fmt/format.h>
#include <iostream>

namespace fapgen::cli {

void print_usage_error(std::string_view command, std::string_view message) {
    fmt::print(stderr, "fapgen {}: {}\nTry 'fapgen {} --help'.\n", command, message, command);
}

std::optional<int> parse_command_line(CommandLine& cl, const std::vector<std::string>& args,
                                      po::variables_map& vm) {
    cl.options.add_options()("help,h", "show this help and exit");
    try {
        po::store(po::command_line_parser(args)
                      .options(cl.options)
                      .positional(cl.positional)
                      .style(po::command_line_style::default_style &
                             ~po::command_line_style::allow_guessing)
                      .run(),
                  vm);
        if (vm.count("help")) {
            std::cout << "Usage: " << cl.usage << "\n\n" << cl.about << "\n\n" << cl.options;
            return kExitOk;
        }
        po::notify(vm);
    } catch (const po::error& e) {
        print_usage_error(cl.command, e.what());
        return kExitTrouble;
    }
    return std::nullopt;
}

void add_format_option(CommandLine& cl, std::string& format) {
    cl.options.add_options()("format", po::value(&format)->default_value("text"),
                             "report format: text or json");
}

std::optional<ReportFormat> parse_format(std::string_view command, const std::string& format) {
    if (format == "text") return ReportFormat::text;
    if (format == "json") return ReportFormat::json;
    print_usage_error(command, fmt::format("--format: expected text or json, found '{}'", format));
    return std::nullopt;
}

void add_max_frames_option(CommandLine& cl, std::int64_t& max_frames, std::int64_t fallback,
                           std::string_view what) {
    cl.options.add_options()("max-frames", po::value(&max_frames)->default_value(fallback),
                             fmt::format("refuse a stream that would make this command {} more "
                                         "than N frames",
                                         what)
                                 .c_str());
}

bool check_max_frames(std::string_view command, std::int64_t max_frames) {
    if (max_frames >= 1 && max_frames <= fap::kMaxFrameCount) return true;
    print_usage_error(command, fmt::format("--max-frames: expected 1 to {}, found {}",
                                           fap::kMaxFrameCount, max_frames));
    return false;
}

Error frame_limit_error(const SourceLocation& where, const std::string& source_line,
                        std::int64_t frame, std::int64_t max_frames, double fps,
                        std::string_view what) {
    const std::size_t digits = fmt::format("{}", frame).size();
    return error_at(where, source_line, digits, "too-many-frames",
                    fmt::format("expected at most {} frames ({:.1f} h at {} fps) to {}, found "
                                "frame {}; --max-frames N raises the limit",
                                max_frames, static_cast<double>(max_frames) / fps / 3600, fps, what,
                                frame));
}

int error_exit_status(const Error& e) {
    return e.diagnostic().code == "read-error" ? kExitTrouble : kExitFailed;
}

} // namespace fapgen::cli
