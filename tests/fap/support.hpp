// Helpers shared by the FAP format tests: building streams as text and reading them back.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/stream.hpp"
#include "fapgen/fap/writer.hpp"

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::fap::test {

// A mask line of `tokens` tokens (68 unless testing the Greta Java dialect) with `faps` on.
std::string mask_line(std::initializer_list<int> faps, int tokens = kFapCount);
std::string mask_line(const Mask& mask, int tokens = kFapCount);

struct ReadResult {
    Header header;
    std::vector<Frame> frames;
    std::vector<Diagnostic> diagnostics; // warnings and notes, as the sink received them
};

// Reads a whole stream; throws fapgen::Error as the reader does.
ReadResult read_text(std::string_view text, std::string name = "test.fap");
ReadResult read_file(const std::filesystem::path& path);

// Reads a stream that must be malformed and returns its error; fails the test otherwise.
Diagnostic read_error(std::string_view text, std::string name = "test.fap");

// The codes of the diagnostics, in the order reported.
std::vector<std::string> codes(const std::vector<Diagnostic>& diagnostics);

// Writes the stream in the form `options` asks for.
std::string write_text(const Header& header, const std::vector<Frame>& frames,
                       WriteOptions options = {}, WriteReport* report = nullptr);

// The folder of real-world files, or an empty path when it is absent.
std::filesystem::path corpus_dir();
std::vector<std::filesystem::path> corpus_files();

// Whether two frames carry the same animation (mask and every masked value).
bool same_animation(const Frame& a, const Frame& b);

// A scratch folder, removed with its contents when the object goes.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::filesystem::path& path() const { return path_; }
    std::vector<std::string> entries() const; // file names, sorted

private:
    std::filesystem::path path_;
};

} // namespace fapgen::fap::test
