#include "fapgen/fap/output.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <iostream>
#include <linux/magic.h>
#include <optional>
#include <pthread.h>
#include <stdexcept>
#include <streambuf>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/statfs.h>
#include <system_error>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

namespace fapgen::fap {

namespace fs = std::filesystem;

// ------------------------------------------------------------------------ named temporaries

namespace {

struct Registry {
    std::mutex mutex;
    std::vector<std::pair<std::string, bool>> entries; // path, folder
};

// Never destroyed: the signal thread may use it while the process exits.
Registry& registry() {
    static Registry* r = new Registry;
    return *r;
}

void remove_registered() {
    Registry& r = registry();
    for (const auto& [path, folder] : r.entries)
        if (!folder) ::unlink(path.c_str());
    for (auto it = r.entries.rbegin(); it != r.entries.rend(); ++it)
        if (it->second) ::rmdir(it->first.c_str());
    r.entries.clear();
}

std::atomic<bool> progress_line_drawn{false};

} // namespace

std::unique_lock<std::mutex> Temporaries::lock() {
    return std::unique_lock(registry().mutex);
}

void Temporaries::add(const std::string& path, bool folder) {
    registry().entries.emplace_back(path, folder);
}

void Temporaries::forget(const std::string& path) {
    auto& entries = registry().entries;
    std::erase_if(entries, [&](const auto& e) { return e.first == path; });
}

void Temporaries::remove_all() {
    auto held = lock();
    remove_registered();
}

void set_progress_line_drawn(bool drawn) {
    progress_line_drawn.store(drawn, std::memory_order_relaxed);
}

// ---------------------------------------------------------------------------------- signals

namespace {

sigset_t mask_before_install;
pthread_t signal_thread;
std::atomic<bool> installed{false};

// SIGPIPE is raised in the thread whose write found the pipe closed: it is handed to the
// signal thread, and this thread waits to be ended with the process.
void forward_broken_pipe(int) {
    ::pthread_kill(signal_thread, SIGPIPE);
    for (;;)
        ::pause();
}

} // namespace

[[noreturn]] void end_by_signal(int signal) {
    auto held = Temporaries::lock(); // kept: nothing is created from here on
    remove_registered();
    if (progress_line_drawn.load(std::memory_order_relaxed)) {
        constexpr char kErase[] = "\r\x1b[K";
        [[maybe_unused]] ssize_t n = ::write(STDERR_FILENO, kErase, sizeof kErase - 1);
    }
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    ::sigemptyset(&action.sa_mask);
    ::sigaction(signal, &action, nullptr);
    sigset_t only;
    ::sigemptyset(&only);
    ::sigaddset(&only, signal);
    ::pthread_sigmask(SIG_UNBLOCK, &only, nullptr);
    ::raise(signal);
    ::_exit(128 + signal); // not reached: the default action of these signals ends the process
}

void install_signal_cleanup() {
    if (installed.exchange(true)) return;
    ::pthread_sigmask(SIG_SETMASK, nullptr, &mask_before_install);
    sigset_t waited;
    ::sigemptyset(&waited);
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        ::sigaction(s, nullptr, &old);
        if (old.sa_handler != SIG_IGN) ::sigaddset(&waited, s);
    }
    ::sigaddset(&waited, SIGPIPE);
    // The signal thread starts with every waited signal blocked, SIGPIPE included; the other
    // threads block all but SIGPIPE, which they take with forward_broken_pipe.
    ::pthread_sigmask(SIG_BLOCK, &waited, nullptr);
    try {
        std::thread waiter([waited] {
            int signal = 0;
            while (::sigwait(&waited, &signal) != 0) {
            }
            end_by_signal(signal);
        });
        signal_thread = waiter.native_handle();
        waiter.detach();
    } catch (const std::system_error&) { // no thread to be had: the default actions stay
        ::pthread_sigmask(SIG_SETMASK, &mask_before_install, nullptr);
        return;
    }
    struct sigaction pipe_action {};
    pipe_action.sa_handler = forward_broken_pipe;
    ::sigemptyset(&pipe_action.sa_mask);
    ::sigaction(SIGPIPE, &pipe_action, nullptr);
    sigset_t pipe_only;
    ::sigemptyset(&pipe_only);
    ::sigaddset(&pipe_only, SIGPIPE);
    ::pthread_sigmask(SIG_UNBLOCK, &pipe_only, nullptr);
}

const void* original_signal_mask() {
    if (!installed.load()) ::pthread_sigmask(SIG_SETMASK, nullptr, &mask_before_install);
    return &mask_before_install;
}

// ------------------------------------------------------------------------------- utilities

namespace {

std::string error_text(int e) {
    return std::strerror(e);
}

// A name for a new file beside `target`: "TARGET.tmp.XXXXXX".
std::string temporary_name(const std::string& target) {
    static std::atomic<std::uint64_t> counter{0};
    const auto now =
        static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
    std::uint64_t x = now ^ (static_cast<std::uint64_t>(::getpid()) << 32) ^
                      (counter.fetch_add(1) * 0x9E3779B97F4A7C15ull);
    x ^= x >> 29;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 32;
    return fmt::format("{}.tmp.{:06x}", target, x & 0xFFFFFF);
}

// Creates a new named file beside `target` (O_EXCL), registered as a temporary; the lock is held
// by the caller. Returns the descriptor, or -1 with errno set.
int create_named(const std::string& target, mode_t mode, std::string& name) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        name = temporary_name(target);
        const int fd = ::open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, mode);
        if (fd >= 0) {
            Temporaries::add(name);
            return fd;
        }
        if (errno != EEXIST) return -1;
    }
    errno = EEXIST;
    return -1;
}

// O_TMPFILE is not supported by every file system (and was refused with EISDIR before Linux
// 3.11): then a named file, removed at once, stands in.
bool no_unnamed_files(int e) {
    return e == EOPNOTSUPP || e == EISDIR || e == EINVAL || e == ENOSYS;
}

// An unnamed file in `dir`, or -1 with errno set.
int unnamed_in(const fs::path& dir) {
    int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_EXCL | O_CLOEXEC, 0600);
    if (fd >= 0 || !no_unnamed_files(errno)) return fd;
    auto held = Temporaries::lock();
    std::string name;
    fd = create_named((dir / "fapgen-spool").string(), 0600, name);
    if (fd < 0) return -1;
    ::unlink(name.c_str());
    Temporaries::forget(name);
    return fd;
}

fs::path parent_of(const std::string& path) {
    fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? fs::path(".") : parent;
}

bool same_file(const struct stat& a, const char* path) {
    struct stat b {};
    return ::stat(path, &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// The descriptor a link such as /proc/self/fd/1 (where /dev/stdout leads) stands for.
std::optional<int> descriptor_link(const std::string& link) {
    const fs::path p(link);
    const std::string name = p.filename().string();
    if (name.empty() || name.size() > 9 ||
        !std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    struct stat dir {};
    if (::stat(parent_of(link).c_str(), &dir) != 0) return std::nullopt;
    if (!same_file(dir, "/proc/self/fd") && !same_file(dir, "/proc/thread-self/fd"))
        return std::nullopt;
    return std::stoi(name);
}

bool on_procfs(const fs::path& dir) {
    struct statfs fsinfo {};
    return ::statfs(dir.c_str(), &fsinfo) == 0 && fsinfo.f_type == PROC_SUPER_MAGIC;
}

// Whether the file or folder may be written: access(2) agrees, and some write permission bit
// is set (root passes access(2) whatever the bits say).
std::optional<std::string> unwritable(const std::string& path, const struct stat& st, int how) {
    if (::access(path.c_str(), how) != 0) return error_text(errno);
    if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
        return fmt::format("no write permission (mode {:04o})", st.st_mode & 07777);
    return std::nullopt;
}

std::string leads_to(const std::string& path, const std::string& target) {
    return path == target ? path : fmt::format("{} (a link to {})", path, target);
}

void check_directory(const std::string& path, const std::string& target) {
    const fs::path dir = parent_of(target);
    struct stat st {};
    if (::stat(dir.c_str(), &st) != 0)
        throw std::runtime_error(fmt::format("{}: cannot create the output file: {}: {}",
                                             leads_to(path, target), dir.string(),
                                             error_text(errno)));
    if (!S_ISDIR(st.st_mode))
        throw std::runtime_error(fmt::format("{}: cannot create the output file: {} is not a "
                                             "directory",
                                             leads_to(path, target), dir.string()));
    if (auto why = unwritable(dir.string(), st, W_OK | X_OK))
        throw std::runtime_error(fmt::format("{}: cannot create the output file: the directory "
                                             "{} is not writable: {}",
                                             leads_to(path, target), dir.string(), *why));
}

// Copies `fd` from `from` to its end into `out` at `to` (-1: at out's current offset, for pipes
// and devices), in constant memory; throws naming `what`, BrokenPipe on EPIPE.
void copy_bytes(int fd, off_t from, int out, off_t to, const std::string& what) {
    bool kernel_copy = to >= 0;
    for (;;) {
        ssize_t n = -1;
        if (kernel_copy) {
            n = ::copy_file_range(fd, &from, out, &to, std::size_t{1} << 30, 0);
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
                    const std::size_t left = static_cast<std::size_t>(n - done);
                    const ssize_t w = to >= 0 ? ::pwrite(out, buffer + done, left, to)
                                              : ::write(out, buffer + done, left);
                    if (w < 0) {
                        if (errno == EINTR) continue;
                        if (errno == EPIPE) throw BrokenPipe();
                        throw std::runtime_error(fmt::format("{}: {}", what, error_text(errno)));
                    }
                    done += w;
                    if (to >= 0) to += w;
                }
                from += n;
            }
        }
        if (n == 0) return;
        if (n < 0) {
            if (errno == EINTR) continue;
            if (errno == EPIPE) throw BrokenPipe();
            throw std::runtime_error(fmt::format("{}: {}", what, error_text(errno)));
        }
    }
}

} // namespace

void write_all(int fd, std::string_view bytes, std::string_view what) {
    while (!bytes.empty()) {
        const ssize_t w = ::write(fd, bytes.data(), bytes.size());
        if (w < 0) {
            if (errno == EINTR) continue;
            if (errno == EPIPE) throw BrokenPipe();
            throw std::runtime_error(fmt::format("{}: {}", what, error_text(errno)));
        }
        bytes.remove_prefix(static_cast<std::size_t>(w));
    }
}

// ------------------------------------------------------------------------------------ spool

// A buffered stream into the spool's descriptor, at its current offset. A failed write (a full
// disk, the memory limit) is kept, and thrown as std::runtime_error out of the stream's
// operations (its exception mask has badbit), through whatever writes into it.
class Spool::Buffer : public std::streambuf {
public:
    Buffer(int fd, std::uint64_t limit, std::string what)
        : fd_(fd), limit_(limit), what_(std::move(what)) {
        setp(block_.data(), block_.data() + block_.size());
    }
    int error() const { return error_; }
    void set_limit_reached() { error_ = EFBIG; }
    bool in_memory() const { return limit_ != UINT64_MAX; }
    void set_what(std::string what) { what_ = std::move(what); }
    std::string message() const {
        if (error_ == EFBIG && in_memory())
            return fmt::format("{}: no temporary directory takes a file ($TMPDIR, /tmp, "
                               "/dev/shm), and the output is larger than the {} MB kept in "
                               "memory instead; set TMPDIR to a writable directory",
                               what_, kMemorySpoolLimit >> 20);
        return fmt::format("{}: {}", what_, error_text(error_));
    }

protected:
    int_type overflow(int_type c) override {
        drain();
        if (!traits_type::eq_int_type(c, traits_type::eof())) {
            *pptr() = traits_type::to_char_type(c);
            pbump(1);
        }
        return traits_type::not_eof(c);
    }
    int sync() override {
        drain();
        return 0;
    }

private:
    void drain() {
        if (error_ != 0) throw std::runtime_error(message());
        const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
        if (written_ + n > limit_) {
            error_ = EFBIG;
            throw std::runtime_error(message());
        }
        std::string_view bytes(pbase(), n);
        while (!bytes.empty()) {
            const ssize_t w = ::write(fd_, bytes.data(), bytes.size());
            if (w < 0) {
                if (errno == EINTR) continue;
                error_ = errno;
                throw std::runtime_error(message());
            }
            bytes.remove_prefix(static_cast<std::size_t>(w));
        }
        written_ += n;
        setp(block_.data(), block_.data() + block_.size());
    }

    int fd_;
    std::uint64_t limit_;
    std::string what_;
    std::uint64_t written_ = 0;
    int error_ = 0;
    std::array<char, 1 << 16> block_{};
};

Spool::Spool(std::string owner, const fs::path& dir) : owner_(std::move(owner)) {
    int first_error = 0;
    if (!dir.empty()) {
        fd_ = unnamed_in(dir);
        if (fd_ < 0)
            throw std::runtime_error(fmt::format("{}: cannot create a temporary file in {}: {}",
                                                 owner_, dir.string(), error_text(errno)));
    } else {
        std::vector<fs::path> candidates;
        if (const char* t = std::getenv("TMPDIR"); t && *t) candidates.emplace_back(t);
        candidates.emplace_back("/tmp");
        candidates.emplace_back("/dev/shm");
        for (const fs::path& d : candidates) {
            fd_ = unnamed_in(d);
            if (fd_ >= 0) break;
            if (first_error == 0) first_error = errno;
        }
        if (fd_ < 0) {
            fd_ = ::memfd_create("fapgen-spool", MFD_CLOEXEC);
            if (fd_ < 0)
                throw std::runtime_error(fmt::format(
                    "{}: cannot create a temporary file ($TMPDIR, /tmp, /dev/shm: {}) nor keep "
                    "the output in memory: {}",
                    owner_, error_text(first_error), error_text(errno)));
            in_memory_ = true;
        }
    }
    buffer_ = std::make_unique<Buffer>(fd_, in_memory_ ? kMemorySpoolLimit : UINT64_MAX,
                                       fmt::format("{}: cannot write a temporary file", owner_));
    stream_ = std::make_unique<std::ostream>(buffer_.get());
    stream_->exceptions(std::ios::badbit);
}

Spool::Spool(std::string owner, int fd) : owner_(std::move(owner)), fd_(fd) {
    buffer_ = std::make_unique<Buffer>(fd_, UINT64_MAX,
                                       fmt::format("{}: cannot write the output file", owner_));
    stream_ = std::make_unique<std::ostream>(buffer_.get());
    stream_->exceptions(std::ios::badbit);
}

void Spool::set_write_error(std::string what) {
    buffer_->set_what(std::move(what));
}

Spool::~Spool() {
    stream_.reset();
    buffer_.reset();
    if (fd_ >= 0) ::close(fd_);
}

std::ostream& Spool::stream() {
    return *stream_;
}

std::optional<std::string> Spool::failure() {
    try {
        stream_->flush();
    } catch (const std::exception&) { // kept in the buffer's error
    }
    if (in_memory_) {
        struct stat st {};
        if (::fstat(fd_, &st) == 0 && static_cast<std::uint64_t>(st.st_size) > kMemorySpoolLimit)
            buffer_->set_limit_reached();
    }
    if (buffer_->error() != 0) return buffer_->message();
    if (!*stream_) return fmt::format("{}: cannot write", owner_);
    return std::nullopt;
}

void Spool::flush() {
    if (auto why = failure()) throw std::runtime_error(*why);
}

// --------------------------------------------------------------------------- output target

OutputTarget resolve_output(const std::string& path) {
    OutputTarget t;
    if (path == "-") {
        t.kind = OutputTarget::Kind::descriptor;
        t.descriptor = STDOUT_FILENO;
        return t;
    }
    if (path.empty()) throw std::runtime_error("expected an output path, found ''");
    if (path.back() == '/')
        throw std::runtime_error(fmt::format("{}: is a directory, not a file to write", path));
    std::string p = path;
    for (int hops = 0;; ++hops) {
        if (hops > 40)
            throw std::runtime_error(
                fmt::format("{}: cannot write the output file: too many symbolic links", path));
        struct stat st {};
        if (::lstat(p.c_str(), &st) != 0) {
            if (errno != ENOENT)
                throw std::runtime_error(fmt::format("{}: cannot write the output file: {}",
                                                     leads_to(path, p), error_text(errno)));
            check_directory(path, p);
            t.kind = OutputTarget::Kind::file;
            t.path = p;
            return t;
        }
        if (S_ISLNK(st.st_mode)) {
            if (auto fd = descriptor_link(p)) {
                const int flags = ::fcntl(*fd, F_GETFL);
                if (flags < 0 || (flags & O_ACCMODE) == O_RDONLY)
                    throw std::runtime_error(fmt::format(
                        "{}: cannot write the output file: descriptor {} is not open for writing",
                        path, *fd));
                t.kind = OutputTarget::Kind::descriptor;
                t.descriptor = *fd;
                return t;
            }
            if (on_procfs(parent_of(p))) { // another process's descriptor: written through
                t.kind = OutputTarget::Kind::special;
                t.path = p;
                return t;
            }
            std::vector<char> text(PATH_MAX + 1);
            const ssize_t n = ::readlink(p.c_str(), text.data(), text.size() - 1);
            if (n < 0)
                throw std::runtime_error(fmt::format("{}: cannot write the output file: {}",
                                                     leads_to(path, p), error_text(errno)));
            const fs::path to(std::string(text.data(), static_cast<std::size_t>(n)));
            p = (to.is_absolute() ? to : fs::path(p).parent_path() / to).string();
            if (p.empty() || p.back() == '/')
                throw std::runtime_error(
                    fmt::format("{}: is a directory, not a file to write", leads_to(path, p)));
            continue;
        }
        if (S_ISDIR(st.st_mode))
            throw std::runtime_error(
                fmt::format("{}: is a directory, not a file to write", leads_to(path, p)));
        if (S_ISREG(st.st_mode)) {
            check_directory(path, p);
            if (auto why = unwritable(p, st, W_OK))
                throw std::runtime_error(fmt::format(
                    "{}: will not replace a read-only file: {}; make it writable (chmod u+w) "
                    "or remove it first",
                    leads_to(path, p), *why));
            t.kind = OutputTarget::Kind::file;
            t.path = p;
            t.exists = true;
            return t;
        }
        if (::access(p.c_str(), W_OK) != 0)
            throw std::runtime_error(fmt::format("{}: cannot write the output file: {}",
                                                 leads_to(path, p), error_text(errno)));
        t.kind = OutputTarget::Kind::special;
        t.path = p;
        return t;
    }
}

// ------------------------------------------------------------------------------ output file

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    target_ = resolve_output(path_);
    const std::string owner = to_stdout() ? std::string("standard output") : path_;
    const std::string what = to_stdout() ? std::string("cannot write to standard output")
                                         : fmt::format("{}: cannot write the output file", path_);
    if (target_.kind != OutputTarget::Kind::file) {
        spool_ = std::make_unique<Spool>(owner);
        spool_->set_write_error(what);
        return;
    }
    // Beside the file it replaces, so that the rename stays on one file system and is atomic,
    // and unnamed until then: linked under a name only at commit.
    const fs::path dir = parent_of(target_.path);
    int fd = ::open(dir.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0666);
    std::string name;
    if (fd < 0 && no_unnamed_files(errno)) {
        auto held = Temporaries::lock();
        fd = create_named(target_.path, 0666, name);
    }
    if (fd < 0)
        throw std::runtime_error(fmt::format("{}: cannot create the output file: {}",
                                             leads_to(path_, target_.path), error_text(errno)));
    // A file replaced keeps its permissions.
    struct stat old {};
    if (target_.exists && ::stat(target_.path.c_str(), &old) == 0)
        ::fchmod(fd, old.st_mode & 07777);
    spool_ = std::make_unique<Spool>(owner, fd);
    spool_->set_write_error(what);
    named_ = name;
}

OutputFile::~OutputFile() {
    if (committed_ || named_.empty()) return;
    auto held = Temporaries::lock();
    ::unlink(named_.c_str());
    Temporaries::forget(named_);
}

std::ostream& OutputFile::stream() {
    return spool_->stream();
}

void OutputFile::append_from(int fd, std::int64_t offset) {
    spool_->flush();
    const int out = spool_->fd();
    const off_t to = ::lseek(out, 0, SEEK_END);
    if (to < 0)
        throw std::runtime_error(
            fmt::format("{}: cannot write the output file: {}", path_, error_text(errno)));
    copy_bytes(fd, static_cast<off_t>(offset), out, to,
               fmt::format("{}: cannot write the output file", path_));
    // The stream writes after what was appended.
    if (::lseek(out, 0, SEEK_END) < 0)
        throw std::runtime_error(
            fmt::format("{}: cannot write the output file: {}", path_, error_text(errno)));
    if (spool_->in_memory()) spool_->flush(); // the limit
}

void OutputFile::commit() {
    const std::string what = to_stdout() ? std::string("cannot write to standard output")
                                         : fmt::format("{}: cannot write the output file", path_);
    if (auto why = spool_->failure()) throw std::runtime_error(*why);
    switch (target_.kind) {
    case OutputTarget::Kind::file:
        link_into_place();
        break;
    case OutputTarget::Kind::descriptor:
        if (target_.descriptor == STDOUT_FILENO) { // after what went through C++ or C before
            std::cout.flush();
            std::fflush(stdout);
        }
        copy_bytes(spool_->fd(), 0, target_.descriptor, -1, what);
        break;
    case OutputTarget::Kind::special: {
        const int out = ::open(target_.path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (out < 0) throw std::runtime_error(fmt::format("{}: {}", what, error_text(errno)));
        struct stat st {};
        if (::fstat(out, &st) == 0 && S_ISREG(st.st_mode)) ::ftruncate(out, 0);
        try {
            copy_bytes(spool_->fd(), 0, out, -1, what);
        } catch (...) {
            ::close(out);
            throw;
        }
        if (::close(out) != 0 && errno != EINTR)
            throw std::runtime_error(fmt::format("{}: {}", what, error_text(errno)));
        break;
    }
    }
    committed_ = true;
}

void OutputFile::link_into_place() {
    const std::string what = fmt::format("{}: cannot replace the output file", path_);
    auto held = Temporaries::lock();
    if (named_.empty()) {
        // The unnamed file gets a name beside the target for as long as the rename takes.
        const std::string proc = fmt::format("/proc/self/fd/{}", spool_->fd());
        for (int attempt = 0; attempt < 100 && named_.empty(); ++attempt) {
            std::string name = temporary_name(target_.path);
            if (::linkat(AT_FDCWD, proc.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0 ||
                ::linkat(spool_->fd(), "", AT_FDCWD, name.c_str(), AT_EMPTY_PATH) == 0) {
                named_ = name;
                Temporaries::add(named_);
            } else if (errno != EEXIST) {
                break;
            }
        }
        if (named_.empty()) { // no /proc, no privilege to link by descriptor: a copy
            struct stat st {};
            ::fstat(spool_->fd(), &st);
            std::string name;
            const int fd = create_named(target_.path, st.st_mode & 07777, name);
            if (fd < 0) throw std::runtime_error(fmt::format("{}: {}", what, error_text(errno)));
            named_ = name;
            try {
                copy_bytes(spool_->fd(), 0, fd, 0,
                           fmt::format("{}: cannot write the output file", path_));
            } catch (...) {
                ::close(fd);
                ::unlink(named_.c_str());
                Temporaries::forget(named_);
                named_.clear();
                throw;
            }
            ::close(fd);
        }
    }
    if (::rename(named_.c_str(), target_.path.c_str()) != 0) {
        const int e = errno;
        ::unlink(named_.c_str());
        Temporaries::forget(named_);
        named_.clear();
        throw std::runtime_error(fmt::format("{}: {}", what, error_text(e)));
    }
    Temporaries::forget(named_);
    named_.clear();
}

} // namespace fapgen::fap
