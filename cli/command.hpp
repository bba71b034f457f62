// The subcommands of `fapgen`, kept in one table (see main.cpp).
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::cli {

// Exit statuses shared by every subcommand, as diff(1) uses them.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;  // invalid input, or streams that differ
inline constexpr int kExitTrouble = 2; // usage or I/O trouble

struct Command {
    std::string_view name;
    std::string_view summary;
    int (*run)(const std::vector<std::string>& args); // args exclude the subcommand name
};

std::span<const Command> command_table();

int run_validate(const std::vector<std::string>& args);
int run_info(const std::vector<std::string>& args);
int run_convert(const std::vector<std::string>& args);
int run_diff(const std::vector<std::string>& args);
int run_synth(const std::vector<std::string>& args);
int run_batch(const std::vector<std::string>& args);
int run_analyze(const std::vector<std::string>& args);
int run_model(const std::vector<std::string>& args);
int run_plot(const std::vector<std::string>& args);
int run_preview(const std::vector<std::string>& args);
int run_calibrate(const std::vector<std::string>& args);

} // namespace fapgen::cli
