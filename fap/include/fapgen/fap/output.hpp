// Outputs that are complete or absent, and temporaries that nothing leaves behind (docs/output.md).
//
// An output path is resolved before anything is written: symbolic links are followed (a
// dangling one names the file to create), and the file they end at is replaced by a temporary
// written beside it and renamed over it, so the links stay links. Standard output ("-"),
// /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N, and any device, FIFO or socket, are
// written directly, at commit, from a spool: nothing is renamed over them, and a failed run
// writes nothing to them. A directory, a missing directory, a directory without write
// permission and an existing file without write permission are refused before anything is
// written (permission bits count even for root, whom access(2) lets write anything).
//
// Signals: install_signal_cleanup() blocks SIGINT, SIGTERM and SIGHUP in every thread and
// leaves them to one thread that waits for them with sigwait(2). That thread is an ordinary
// thread, not a signal handler, so it may take the lock of the registry of named temporaries
// (Temporaries), under which every named temporary is created, renamed and removed: a file is
// either registered or does not exist when the thread removes them all. It then erases the
// progress line and ends the process by the same signal with its default action, so that the
// parent sees a death by signal (a shell reports 128 + the signal: 130, 143, 129). SIGPIPE is
// synchronous, raised in the thread that wrote: a handler forwards it to the waiting thread and
// waits there to be ended (141). Most temporaries have no name at all (O_TMPFILE, memfd) and
// vanish with the process whatever ends it; names exist only where a file must be renamed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace fapgen::fap {

// Starts the thread that removes the named temporaries on SIGINT, SIGTERM, SIGHUP and SIGPIPE
// and ends the process by that signal. Call once, first thing in main(), before any other
// thread exists: the threads started after it inherit the blocked signals. A signal that the
// process was started with ignored (nohup's SIGHUP, a background job's SIGINT) stays ignored;
// SIGPIPE is always taken, so that a closed pipe ends the run quietly. Programs that never call
// it keep the default actions.
void install_signal_cleanup();

// The signal mask of the process before install_signal_cleanup(), for a child process to
// start with (posix_spawnattr_setsigmask), so that it can be interrupted as usual.
const void* original_signal_mask(); // a sigset_t*

// On a signal, erases the progress line when `drawn`: the bytes `\r\e[K` go to standard error.
void set_progress_line_drawn(bool drawn);

// Named files and folders the process is making, removed when a signal ends it. Create, rename
// and remove each of them with the lock held, and register it (add) once it exists, forget it
// once it is gone or renamed: the signal thread takes the same lock.
class Temporaries {
public:
    static std::unique_lock<std::mutex> lock();
    // A file, or a folder (removed after the files, with rmdir).
    static void add(const std::string& path, bool folder = false);
    static void forget(const std::string& path);
    // Removes every registered file and folder; the signal thread calls it.
    static void remove_all();
};

// The bytes fapgen keeps in memory for a spool when no temporary directory takes a file.
inline constexpr std::uint64_t kMemorySpoolLimit = std::uint64_t{256} << 20;

// An unnamed temporary file, gone when closed or when the process ends, however it ends. In
// `dir` when one is given (beside an output, so that a full disk shows there), otherwise in the
// first of $TMPDIR, /tmp and /dev/shm that takes one, otherwise in memory (memfd) up to
// kMemorySpoolLimit bytes: past that, writing fails with an error naming `owner`.
class Spool {
public:
    // Throws std::runtime_error naming `owner` (the output it is for) when it cannot be made.
    explicit Spool(std::string owner, const std::filesystem::path& dir = {});
    // Takes `fd`, a file open for reading and writing, as the spool.
    Spool(std::string owner, int fd);
    ~Spool();
    Spool(const Spool&) = delete;
    Spool& operator=(const Spool&) = delete;

    std::ostream& stream();
    // Flushes the stream; throws std::runtime_error naming the owner when a write failed.
    void flush();
    // What an error writing to it starts with (default: "OWNER: cannot write a temporary
    // file"); writes that fail throw std::runtime_error out of stream() with it.
    void set_write_error(std::string what);
    // Flushes the stream; why a write failed (a full disk, the memory limit), if one did.
    std::optional<std::string> failure();
    int fd() const { return fd_; }
    bool in_memory() const { return in_memory_; }

private:
    class Buffer;
    std::string owner_;
    int fd_ = -1;
    bool in_memory_ = false;
    std::unique_ptr<Buffer> buffer_;
    std::unique_ptr<std::ostream> stream_;
};

// Where an output path leads, as OutputFile resolves it.
struct OutputTarget {
    enum class Kind {
        file,       // a regular file, existing or to create: a temporary renamed over it
        descriptor, // an open descriptor: "-" (1), /dev/stdout, /dev/fd/N, /proc/self/fd/N
        special,    // a device, FIFO or socket (or a link through /proc): opened and written
    };
    Kind kind = Kind::file;
    std::string path;    // the file at the end of the links (kind file or special)
    int descriptor = -1; // kind descriptor
    bool exists = false; // kind file: there is a file to replace
};

// Resolves `path` as described at the top; throws std::runtime_error naming `path` when it is
// a directory, lies in a missing directory, or cannot be written.
OutputTarget resolve_output(const std::string& path);

class OutputFile {
public:
    // Throws std::runtime_error naming the path when it cannot be written (see above) or the
    // temporary cannot be created.
    explicit OutputFile(std::string path);
    ~OutputFile(); // drops what was written unless committed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream();
    // Appends the bytes of the open file `fd` from `offset` to its end, in constant memory
    // (copy_file_range where the kernel can, read and write otherwise). Throws on failure.
    void append_from(int fd, std::int64_t offset);
    // Flushes, then renames the temporary over the destination, or copies the spool into it.
    // Throws std::runtime_error naming the path on failure (a full disk), and BrokenPipe when
    // the destination is a pipe that nobody reads any more.
    void commit();
    const std::string& path() const { return path_; }
    bool to_stdout() const { return path_ == "-"; }
    const OutputTarget& target() const { return target_; }

private:
    void link_into_place();

    std::string path_;
    OutputTarget target_;
    std::unique_ptr<Spool> spool_;
    std::string named_; // the temporary's name beside the target, while it has one
    bool committed_ = false;
};

// A write to a pipe whose reader has gone (EPIPE): the run ends quietly, by SIGPIPE.
class BrokenPipe : public std::runtime_error {
public:
    BrokenPipe() : std::runtime_error("broken pipe") {}
};

// Ends the process by `signal` with its default action, after removing the temporaries (what
// the signal thread does; for EPIPE seen by a program that cannot rely on SIGPIPE).
[[noreturn]] void end_by_signal(int signal);

// Writes all of `bytes` to `fd`; throws BrokenPipe on EPIPE, std::runtime_error naming `what`
// on any other failure.
void write_all(int fd, std::string_view bytes, std::string_view what);

} // namespace fapgen::fap
