// OutputFile: complete or absent.
#include "fapgen/fap/output.hpp"
#include "support.hpp"

#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <iostream>
#include <sstream>
#include <stdlib.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fapgen::fap {
namespace {

using test::TempDir;

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(OutputFile, CommitRenamesTheTemporary) {
    TempDir dir;
    const auto dest = dir.path() / "out.fap";
    {
        OutputFile out(dest.string());
        EXPECT_EQ(out.path(), dest.string());
        EXPECT_FALSE(out.to_stdout());
        out.stream() << "2.1 a 25 0\n";
        EXPECT_FALSE(std::filesystem::exists(dest)); // nothing at the destination yet
        // The temporary beside it has no name (O_TMPFILE), or one of its own where the file
        // system cannot make unnamed files.
        for (const std::string& e : dir.entries())
            EXPECT_TRUE(e.starts_with("out.fap.tmp.")) << e;
        out.commit();
    }
    EXPECT_EQ(slurp(dest), "2.1 a 25 0\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.fap"});
}

TEST(OutputFile, WithoutCommitLeavesNothing) {
    TempDir dir;
    const auto dest = dir.path() / "out.fap";
    {
        OutputFile out(dest.string());
        out.stream() << "half a stream";
    }
    EXPECT_TRUE(dir.entries().empty());
}

TEST(OutputFile, WithoutCommitKeepsTheOldFile) {
    TempDir dir;
    const auto dest = dir.path() / "out.fap";
    std::ofstream(dest) << "old\n";
    {
        OutputFile out(dest.string());
        out.stream() << "new\n";
        EXPECT_EQ(slurp(dest), "old\n");
    }
    EXPECT_EQ(slurp(dest), "old\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.fap"});
    {
        OutputFile out(dest.string());
        out.stream() << "new\n";
        out.commit();
    }
    EXPECT_EQ(slurp(dest), "new\n");
}

TEST(OutputFile, FileGetsTheUsualPermissions) {
    TempDir dir;
    const auto dest = dir.path() / "out.fap";
    const mode_t old = ::umask(022);
    {
        OutputFile out(dest.string());
        out.commit();
    }
    ::umask(old);
    using std::filesystem::perms;
    EXPECT_EQ(std::filesystem::status(dest).permissions() & perms::all,
              perms::owner_read | perms::owner_write | perms::group_read | perms::others_read);
}

TEST(OutputFile, UncreatableFileThrowsNamingThePath) {
    TempDir dir;
    const std::string dest = (dir.path() / "missing" / "out.fap").string();
    try {
        OutputFile out(dest);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(dest), std::string::npos) << e.what();
    }
}

// Standard output receives the stream at commit only, through descriptor 1, from a spool that
// has no name.
TEST(OutputFile, DashWritesToStdoutAtCommitOnly) {
    TempDir dir;
    const char* old_tmpdir = ::getenv("TMPDIR");
    const std::string saved = old_tmpdir ? old_tmpdir : "";
    ::setenv("TMPDIR", dir.path().c_str(), 1);
    const auto captured = dir.path() / "stdout";
    std::fflush(stdout);
    const int saved_stdout = ::dup(STDOUT_FILENO);
    const int file = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ASSERT_GE(file, 0);
    ::dup2(file, STDOUT_FILENO);
    ::close(file);
    std::string before_commit;
    std::size_t entries_before_commit = 0;
    {
        OutputFile out("-");
        EXPECT_TRUE(out.to_stdout());
        out.stream() << "2.1 a 25 0\n";
        out.stream().flush();
        before_commit = slurp(captured);
        entries_before_commit = dir.entries().size();
        out.commit();
    }
    {
        OutputFile out("-");
        out.stream() << "never shown";
    }
    ::dup2(saved_stdout, STDOUT_FILENO);
    ::close(saved_stdout);
    if (old_tmpdir)
        ::setenv("TMPDIR", saved.c_str(), 1);
    else
        ::unsetenv("TMPDIR");
    EXPECT_EQ(before_commit, "");
    EXPECT_EQ(entries_before_commit, 1u); // "stdout" alone: the spool has no name
    EXPECT_EQ(slurp(captured), "2.1 a 25 0\n");
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"stdout"});
}

TEST(OutputFile, ResolvesLinksDescriptorsAndDevices) {
    TempDir dir;
    EXPECT_EQ(resolve_output("-").kind, OutputTarget::Kind::descriptor);
    const OutputTarget out = resolve_output("/dev/stdout");
    EXPECT_EQ(out.kind, OutputTarget::Kind::descriptor);
    EXPECT_EQ(out.descriptor, 1);
    EXPECT_EQ(resolve_output("/dev/fd/2").descriptor, 2);
    EXPECT_EQ(resolve_output("/dev/null").kind, OutputTarget::Kind::special);
    const auto link = dir.path() / "link";
    std::filesystem::create_symlink("sub/../target.fap", link);
    std::filesystem::create_directory(dir.path() / "sub");
    const OutputTarget through = resolve_output(link.string());
    EXPECT_EQ(through.kind, OutputTarget::Kind::file);
    EXPECT_FALSE(through.exists);
    EXPECT_EQ(std::filesystem::weakly_canonical(through.path), dir.path() / "target.fap");
    for (const std::string& bad : {dir.path().string(), (dir.path() / "sub").string() + "/",
                                   (dir.path() / "none" / "x.fap").string()})
        EXPECT_THROW(resolve_output(bad), std::runtime_error) << bad;
    std::ofstream(dir.path() / "locked.fap") << "x";
    std::filesystem::permissions(dir.path() / "locked.fap", std::filesystem::perms::owner_read);
    try {
        resolve_output((dir.path() / "locked.fap").string());
        FAIL() << "a read-only file accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("read-only"), std::string::npos) << e.what();
    }
}

// What the signal thread does, in a child process: the registered temporaries go, and the
// child dies by the signal, as its parent sees it.
int child_status(const std::function<void()>& body) {
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
        body();
        ::_exit(99); // the signal did not end it
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return status;
}

TEST(SignalCleanup, SignalsRemoveTemporariesAndEndTheProcessByThem) {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
        TempDir dir;
        const std::string file = (dir.path() / "out.fap.tmp.abc").string();
        const std::string folder = (dir.path() / "folder").string();
        const int status = child_status([&] {
            install_signal_cleanup();
            {
                auto held = Temporaries::lock();
                ::mkdir(folder.c_str(), 0700);
                Temporaries::add(folder, true);
                std::ofstream(file) << "half";
                Temporaries::add(file);
                std::ofstream(folder + "/inside") << "x";
                Temporaries::add(folder + "/inside");
            }
            if (sig == SIGPIPE) { // raised by the write, in this thread
                int fds[2];
                if (::pipe(fds) != 0) ::_exit(98);
                ::close(fds[0]);
                [[maybe_unused]] ssize_t n = ::write(fds[1], "x", 1);
            } else {
                ::kill(::getpid(), sig);
            }
            for (int i = 0; i < 1000; ++i)
                ::usleep(10000);
        });
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig)
            << "signal " << sig << ": status " << status;
        EXPECT_TRUE(dir.entries().empty()) << "signal " << sig << ": " << dir.entries().size();
    }
}

TEST(SignalCleanup, SignalIgnoredAtStartStaysIgnored) {
    TempDir dir;
    const std::string file = (dir.path() / "kept").string();
    const int status = child_status([&] {
        ::signal(SIGHUP, SIG_IGN); // as nohup starts a program
        install_signal_cleanup();
        ::kill(::getpid(), SIGHUP);
        ::usleep(100000);
        {
            auto held = Temporaries::lock();
            std::ofstream(file) << "x";
            Temporaries::add(file);
        }
        ::kill(::getpid(), SIGTERM);
        for (int i = 0; i < 1000; ++i)
            ::usleep(10000);
    });
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
    EXPECT_TRUE(dir.entries().empty());
}

} // namespace
} // namespace fapgen::fap
