// Opening the files named on the command line ("-" is standard input).
#pragma once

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
    std::unique_ptr<std::ifstream> file_;
    std::istream* stream_ = nullptr;
    std::string name_;
};

} // namespace fapgen::cli
