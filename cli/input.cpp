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

int unnamed_temporary(const std::string& out_path) {
    std::error_code ec;
    const bool beside = out_path != "-" && (!std::filesystem::exists(out_path, ec) ||
                                            std::filesystem::is_regular_file(out_path, ec));
    std::filesystem::path dir = beside ? std::filesystem::path(out_path).parent_path()
                                       : std::filesystem::temp_directory_path();
    if (dir.empty()) dir = ".";
    int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR, 0600);
    if (fd >= 0) return fd;
    std::string pattern = (dir / "fapgen-frames.XXXXXX").string();
    fd = ::mkstemp(pattern.data());
    if (fd < 0)
        throw std::runtime_error(
            fmt::format("{}: cannot create a temporary file for the frames: {}", out_path,
                        std::strerror(errno)));
    ::unlink(pattern.c_str());
    return fd;
}

} // namespace fapgen::cli
