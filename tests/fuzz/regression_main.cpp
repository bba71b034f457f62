// Runs a fuzz target's entry point over kept inputs, for builds without libFuzzer (gcc, and the
// sanitizer build): every crash found once stays a test.
//   fuzz_TARGET --root DIR ITEM...
// An ITEM is a file, a folder (every file in it, recursively, in name order) or @LIST, a seed
// list (tests/fuzz/seeds/*.list): one seed a line, made of parts joined together, each a path
// relative to DIR or %HH for one byte; a line of a single path may be a glob, each match a seed.
// Blank lines and lines starting with '#' are skipped. Exits 0 when every input ran and there
// was at least one; a crash ends the run with the input's name on standard error.
#include "fuzz_target.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <glob.h>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Seed {
    std::string name;
    std::string bytes;
};

bool read_file(const fs::path& path, std::string& bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return !in.bad();
}

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "fuzz regressions: %s\n", message.c_str());
    std::exit(2);
}

void add_file(const fs::path& path, std::vector<Seed>& seeds) {
    Seed s{path.string(), {}};
    if (!read_file(path, s.bytes)) fail("cannot read " + s.name);
    seeds.push_back(std::move(s));
}

void add_folder(const fs::path& folder, std::vector<Seed>& seeds) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::recursive_directory_iterator(folder))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files)
        add_file(f, seeds);
}

std::vector<std::string> matches(const std::string& pattern) {
    glob_t g{};
    std::vector<std::string> found;
    if (::glob(pattern.c_str(), 0, nullptr, &g) == 0)
        for (std::size_t i = 0; i < g.gl_pathc; ++i)
            found.emplace_back(g.gl_pathv[i]);
    ::globfree(&g);
    return found;
}

void add_list(const fs::path& list, const fs::path& root, std::vector<Seed>& seeds) {
    std::ifstream in(list);
    if (!in) fail("cannot read " + list.string());
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
        ++number;
        std::istringstream fields(line);
        std::vector<std::string> parts{std::istream_iterator<std::string>(fields), {}};
        if (parts.empty() || parts[0][0] == '#') continue;
        const std::string where = list.string() + ":" + std::to_string(number);
        if (parts.size() == 1) {
            const std::vector<std::string> found = matches((root / parts[0]).string());
            if (found.empty()) fail(where + ": nothing matches " + parts[0]);
            for (const std::string& f : found)
                add_file(f, seeds);
            continue;
        }
        Seed s{where, {}};
        for (const std::string& part : parts) {
            if (part.size() == 3 && part[0] == '%') {
                s.bytes += static_cast<char>(std::stoi(part.substr(1), nullptr, 16));
            } else {
                std::string bytes;
                if (!read_file(root / part, bytes)) fail(where + ": cannot read " + part);
                s.bytes += bytes;
            }
        }
        seeds.push_back(std::move(s));
    }
}

} // namespace

int main(int argc, char** argv) {
    fs::path root = ".";
    std::vector<Seed> seeds;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--root" && i + 1 < argc) {
            root = argv[++i];
        } else if (arg.starts_with("@")) {
            add_list(arg.substr(1), root, seeds);
        } else if (fs::is_directory(arg)) {
            add_folder(arg, seeds);
        } else if (fs::exists(arg)) {
            add_file(arg, seeds);
        }
        // A target's regressions folder exists once a crash has been kept in it.
    }
    if (seeds.empty()) fail("no inputs");
    for (const Seed& s : seeds) {
        std::fprintf(stderr, "%s (%zu bytes)\n", s.name.c_str(), s.bytes.size());
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(s.bytes.data()),
                               s.bytes.size());
    }
    std::fprintf(stderr, "fuzz regressions: %zu inputs ran\n", seeds.size());
    return 0;
}
