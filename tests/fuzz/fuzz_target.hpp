// The entry point every fuzz target defines: libFuzzer calls it with each input it makes, and the
// regression runner (regression_main.cpp) with each kept input. A target returns 0 for every
// input; a located fapgen::Error is the expected answer to bad input, and anything else (another
// exception, an error without a place in the file read, a sanitizer report) is a bug.
#pragma once

#include "fapgen/fap/diagnostic.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace fapgen::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

// Aborts, showing the diagnostic, unless it is an error with a code and a message at a line and
// column of one of `files`, as every reader promises for bad content.
inline void check_located(const Diagnostic& d, std::initializer_list<std::string_view> files) {
    const bool located = d.severity == Severity::error && !d.code.empty() && !d.message.empty() &&
                         d.where.line >= 1 && d.where.column >= 1 &&
                         std::find(files.begin(), files.end(), d.where.file) != files.end();
    if (located) return;
    std::fprintf(stderr, "an error without a place in the input: [%s] %s\n", d.code.c_str(),
                 render(d).c_str());
    std::abort();
}

} // namespace fapgen::fuzz
