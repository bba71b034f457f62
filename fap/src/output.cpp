#include "fapgen/fap/output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <iostream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace fapgen::fap {
namespace {

// A device, a pipe or a socket at the destination (/dev/null, a FIFO) must be written into,
// not replaced by a renamed file.
bool is_special_file(const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    return !ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
           !std::filesystem::is_directory(status);
}

} // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    // A regular file is written to a temporary beside it, so that the final rename stays on one
    // file system and is atomic. Standard output, devices and pipes get a temporary in the
    // temporary directory, copied out at commit, so that a failed run writes nothing to them
    // rather than half a stream.
    copy_at_commit_ = to_stdout() || is_special_file(path_);
    std::string pattern = copy_at_commit_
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
    if (copy_at_commit_) {
        copy_out();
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

void OutputFile::append_from(int fd, std::int64_t offset) {
    file_.flush();
    if (!file_) throw std::runtime_error(fmt::format("{}: cannot write the output file", path_));
    // Not O_APPEND, which copy_file_range refuses: the copy goes at the end by offset.
    int out = ::open(temporary_.c_str(), O_WRONLY);
    if (out < 0)
        throw std::runtime_error(
            fmt::format("{}: cannot write the output file: {}", path_, std::strerror(errno)));
    auto fail = [&](const char* what) {
        int e = errno;
        ::close(out);
        throw std::runtime_error(fmt::format("{}: cannot {}: {}", path_, what, std::strerror(e)));
    };
    off_t from = static_cast<off_t>(offset);
    off_t to = ::lseek(out, 0, SEEK_END);
    if (to < 0) fail("write the output file");
    bool kernel_copy = true;
    for (;;) {
        ssize_t n = -1;
        if (kernel_copy) {
            n = ::copy_file_range(fd, &from, out, &to, 1 << 30, 0);
            if (n < 0 && (errno == EXDEV || errno == EINVAL || errno == ENOSYS ||
                          errno == EOPNOTSUPP || errno == EBADF)) {
                kernel_copy = false;
                continue;
            }
        } else {
            char buffer[1 << 16];
            n = ::pread(fd, buffer, sizeof buffer, from);
            if (n > 0) {
                for (ssize_t done = 0; done < n;) {
                    ssize_t w =
                        ::pwrite(out, buffer + done, static_cast<std::size_t>(n - done), to);
                    if (w < 0) {
                        if (errno == EINTR) continue;
                        fail("write the output file");
                    }
                    done += w;
                    to += w;
                }
                from += n;
            }
        }
        if (n == 0) break;
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("copy the stream into the output file");
        }
    }
    if (::close(out) != 0) fail("write the output file");
    // The stream writes after what was appended.
    file_.seekp(0, std::ios::end);
}

void OutputFile::copy_out() {
    std::ifstream in(temporary_, std::ios::binary);
    if (to_stdout()) {
        std::cout << in.rdbuf();
        std::cout.flush();
        // std::cout writes through C's stdout: its errors (a full disk) show only there.
        if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
            throw std::runtime_error("cannot write to standard output");
        return;
    }
    std::ofstream out(path_, std::ios::binary);
    out << in.rdbuf();
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write the output file", path_));
}

} // namespace fapgen::fap
