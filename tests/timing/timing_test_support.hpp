// Helpers of the timing tests: reading samples and comparing timings by their times and labels.
#pragma once

#include "fapgen/synth/timing.hpp"

#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>

namespace fapgen::synth::testing {

inline std::string data_path(const std::string& name) {
    return std::string(FAPGEN_TIMING_DATA) + "/" + name;
}

inline Timing read_file(const std::string& name, std::optional<std::string_view> format = {},
                        const TimingOptions& options = {}, std::string* note = nullptr) {
    std::ifstream in(data_path(name), std::ios::binary);
    EXPECT_TRUE(in) << name;
    return read_timing(in, name, format, options, [&](const Diagnostic& d) {
        if (note) *note = d.message;
    });
}

inline Timing read_text(const std::string& content, const std::string& file_name,
                        std::optional<std::string_view> format = {},
                        const TimingOptions& options = {}) {
    std::istringstream in(content);
    return read_timing(in, file_name, format, options);
}

// Start, end and label of each spoken segment; silences as "sil" (each format spells them
// differently).
struct Span {
    Ticks start, end;
    std::string label;
    bool operator==(const Span&) const = default;
};
inline std::ostream& operator<<(std::ostream& out, const Span& s) {
    return out << "[" << s.start << "," << s.end << " " << s.label << "]";
}

inline std::vector<Span> spans(const Timing& t, bool with_silences = true) {
    std::vector<Span> out;
    for (const TimedSegment& s : t.segments) {
        bool silent = is_silence_label(s.label);
        if (silent && !with_silences) continue;
        out.push_back({s.time.start, s.time.end, silent ? "sil" : s.label});
    }
    return out;
}

// The rendered error of `read`, or "" when it does not throw.
template <class F>
std::string error_of(F&& read) {
    try {
        read();
    } catch (const Error& e) {
        return render(e.diagnostic());
    }
    return "";
}

} // namespace fapgen::synth::testing
