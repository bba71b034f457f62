#include "input.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <stdexcept>

namespace fapgen::cli {

InputFile::InputFile(const std::string& path) {
    if (path == "-") {
        stream_ = &std::cin;
        name_ = "<stdin>";
        return;
    }
    name_ = path;
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw std::runtime_error(fmt::format("{}: cannot read: is a directory", path));
    file_ = std::make_unique<std::ifstream>(path, std::ios::binary);
    if (!*file_)
        throw std::runtime_error(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
    stream_ = file_.get();
}

} // namespace fapgen::cli
