// An output file that is complete or absent: written to a temporary beside it, renamed at commit.
// Standard output ("-") and special files such as /dev/null or a FIFO receive the whole stream at
// commit, from a temporary in the temporary directory.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

namespace fapgen::fap {

class OutputFile {
public:
    // Throws std::runtime_error naming the path when the temporary cannot be created.
    explicit OutputFile(std::string path);
    ~OutputFile(); // removes the temporary unless committed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream();
    // Appends the bytes of the open file `fd` from `offset` to its end, in constant memory
    // (copy_file_range where the kernel can, read and write otherwise). Throws on failure.
    void append_from(int fd, std::int64_t offset);
    // Flushes, then renames the temporary over the destination. Throws on failure.
    void commit();
    const std::string& path() const { return path_; }
    bool to_stdout() const { return path_ == "-"; }

private:
    void copy_out();

    std::string path_;
    std::filesystem::path temporary_;
    std::ofstream file_;
    bool copy_at_commit_ = false;
    bool committed_ = false;
};

} // namespace fapgen::fap
