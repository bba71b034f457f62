// OutputFile: complete or absent.
#include "fapgen/fap/output.hpp"
#include "support.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <iostream>
#include <sstream>
#include <stdlib.h>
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
        const auto entries = dir.entries();
        ASSERT_EQ(entries.size(), 1u); // only the temporary, beside it
        EXPECT_TRUE(entries[0].starts_with("out.fap.tmp.")) << entries[0];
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

// Standard output receives the stream at commit only, and the temporary goes away.
TEST(OutputFile, DashWritesToStdoutAtCommitOnly) {
    TempDir dir;
    const char* old_tmpdir = ::getenv("TMPDIR");
    const std::string saved = old_tmpdir ? old_tmpdir : "";
    ::setenv("TMPDIR", dir.path().c_str(), 1);
    std::ostringstream captured;
    std::streambuf* old = std::cout.rdbuf(captured.rdbuf());
    {
        OutputFile out("-");
        EXPECT_TRUE(out.to_stdout());
        out.stream() << "2.1 a 25 0\n";
        out.stream().flush();
        EXPECT_EQ(captured.str(), "");
        EXPECT_EQ(dir.entries().size(), 1u); // the temporary
        out.commit();
        EXPECT_EQ(captured.str(), "2.1 a 25 0\n");
    }
    {
        OutputFile out("-");
        out.stream() << "never shown";
    }
    std::cout.rdbuf(old);
    if (old_tmpdir)
        ::setenv("TMPDIR", saved.c_str(), 1);
    else
        ::unsetenv("TMPDIR");
    EXPECT_EQ(captured.str(), "2.1 a 25 0\n");
    EXPECT_TRUE(dir.entries().empty());
}

} // namespace
} // namespace fapgen::fap
