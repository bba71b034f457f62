#include "options.hpp"

#include "command.hpp"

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

int error_exit_status(const Error& e) {
    return e.diagnostic().code == "read-error" ? kExitTrouble : kExitFailed;
}

} // namespace fapgen::cli
