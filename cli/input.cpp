#include "input.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

namespace fapgen::cli {

InputFile::InputFile(const std::string& path) {
    if (path == "-") {
        name_ = "<stdin>";
        // Standard input through a buffer of its own (on a duplicate of descriptor 0, which it
        // closes): std::cin, kept in step with C's stdio, hands over one character at a time.
        const int fd = ::dup(STDIN_FILENO);
        if (fd < 0) {
            stream_ = &std::cin;
            return;
        }
        stdin_buffer_ =
            std::make_unique<__gnu_cxx::stdio_filebuf<char>>(fd, std::ios::in, kStdinBufferSize);
        stdin_stream_ = std::make_unique<std::istream>(stdin_buffer_.get());
        stream_ = stdin_stream_.get();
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
