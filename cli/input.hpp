// Opening the files named on the command line ("-" is standard input).
#pragma once

#include <ext/stdio_filebuf.h>
#include <fstream>
#include <istream>
#include <memory>
#include <string>

namespace fapgen::cli {

class InputFile {
public:
    // Throws std::runtime_error naming the path when it cannot be opened.
    explicit InputFile(const std::string& path);
    std::istream& stream() { return *stream_; }
    // The name used in messages: the path, or "<stdin>".
    const std::string& display_name() const { return name_; }

private:
    static constexpr std::size_t kStdinBufferSize = 1 << 16;
    std::unique_ptr<std::ifstream> file_;
    std::unique_ptr<__gnu_cxx::stdio_filebuf<char>> stdin_buffer_;
    std::unique_ptr<std::istream> stdin_stream_;
    std::istream* stream_ = nullptr;
    std::string name_;
};

// An unnamed temporary file for frames whose count is not known yet: beside `out_path` (so
// that a full disk shows there), or in the temporary directory for standard output and
// special files. It is gone when closed, whatever happens. Throws std::runtime_error naming
// `out_path`.
int unnamed_temporary(const std::string& out_path);

} // namespace fapgen::cli
