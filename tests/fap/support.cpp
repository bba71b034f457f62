#include "support.hpp"

#include <algorithm>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <stdlib.h>

namespace fapgen::fap::test {

std::string mask_line(std::initializer_list<int> faps, int tokens) {
    Mask mask;
    for (int fap : faps)
        mask.set(fap);
    return mask_line(mask, tokens);
}

std::string mask_line(const Mask& mask, int tokens) {
    std::string out;
    for (int i = 1; i <= tokens; ++i) {
        if (i > 1) out += ' ';
        out += i <= kFapCount && mask.test(i) ? '1' : '0';
    }
    return out;
}

namespace {

ReadResult read_stream(std::istream& in, std::string name) {
    ReadResult r;
    Reader reader(in, std::move(name), [&](const Diagnostic& d) { r.diagnostics.push_back(d); });
    r.header = reader.header();
    while (auto frame = reader.next())
        r.frames.push_back(*frame);
    return r;
}

} // namespace

ReadResult read_text(std::string_view text, std::string name) {
    std::istringstream in{std::string(text)};
    return read_stream(in, std::move(name));
}

ReadResult read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + path.string());
    return read_stream(in, path.string());
}

Diagnostic read_error(std::string_view text, std::string name) {
    try {
        read_text(text, std::move(name));
    } catch (const Error& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "expected an error reading:\n" << text.substr(0, 400);
    return {};
}

std::vector<std::string> codes(const std::vector<Diagnostic>& diagnostics) {
    std::vector<std::string> out;
    for (const Diagnostic& d : diagnostics)
        out.push_back(d.code);
    return out;
}

std::string write_text(const Header& header, const std::vector<Frame>& frames, WriteOptions options,
                       WriteReport* report) {
    std::ostringstream out;
    Writer writer(out, header, options);
    for (const Frame& f : frames)
        writer.write(f);
    const WriteReport& r = writer.finish();
    if (report) *report = r;
    return out.str();
}

std::filesystem::path corpus_dir() {
    std::filesystem::path dir = FAPGEN_CORPUS_DIR;
    std::error_code ec;
    return std::filesystem::is_directory(dir, ec) ? dir : std::filesystem::path{};
}

std::vector<std::filesystem::path> corpus_files() {
    std::vector<std::filesystem::path> files;
    const auto dir = corpus_dir();
    if (dir.empty()) return files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        if (entry.is_regular_file() && entry.path().extension() == ".fap")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

bool same_animation(const Frame& a, const Frame& b) {
    if (a.mask != b.mask) return false;
    if (a.mask.test(kVisemeFap) && a.viseme != b.viseme) return false;
    if (a.mask.test(kExpressionFap) && a.expression != b.expression) return false;
    for (int fap = 3; fap <= kFapCount; ++fap)
        if (a.mask.test(fap) && a.value(fap) != b.value(fap)) return false;
    return true;
}

TempDir::TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "fap_tests.XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("cannot create a scratch folder");
    path_ = pattern;
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

std::vector<std::string> TempDir::entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace fapgen::fap::test
