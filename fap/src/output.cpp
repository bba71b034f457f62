#include "fapgen/fap/output.hpp"

#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <iostream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace fapgen::fap {

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    // The temporary lives beside the destination so that the final rename stays on one file
    // system and is atomic. Standard output gets a temporary too, copied out at commit, so
    // that a failed run prints nothing rather than half a stream.
    std::string pattern = to_stdout()
                              ? (std::filesystem::temp_directory_path() / "fapgen.XXXXXX").string()
                              : path_ + ".tmp.XXXXXX";
    int fd = ::mkstemp(pattern.data());
    if (fd < 0)
        throw std::runtime_error(
            fmt::format("{}: cannot create the output file: {}", path_, std::strerror(errno)));
    // mkstemp creates the file 0600; give it the mode a plain open would have.
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, static_cast<mode_t>(0666 & ~mask));
    ::close(fd);
    temporary_ = pattern;
    file_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!file_) {
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
        throw std::runtime_error(fmt::format("{}: cannot open the output file", path_));
    }
}

OutputFile::~OutputFile() {
    if (committed_) return;
    file_.close();
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
}

std::ostream& OutputFile::stream() {
    return file_;
}

void OutputFile::commit() {
    file_.flush();
    const bool written = static_cast<bool>(file_);
    file_.close();
    if (!written || file_.fail())
        throw std::runtime_error(fmt::format("{}: cannot write the output file", path_));
    if (to_stdout()) {
        std::ifstream in(temporary_, std::ios::binary);
        std::cout << in.rdbuf();
        std::cout.flush();
        if (!std::cout) throw std::runtime_error("cannot write to standard output");
        std::error_code ignored;
        std::filesystem::remove(temporary_, ignored);
        committed_ = true;
        return;
    }
    std::error_code ec;
    std::filesystem::rename(temporary_, path_, ec);
    if (ec)
        throw std::runtime_error(
            fmt::format("{}: cannot replace the output file: {}", path_, ec.message()));
    committed_ = true;
}

} // namespace fapgen::fap
