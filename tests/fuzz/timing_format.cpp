// One timing format's reader, the one named by FAPGEN_FUZZ_TIMING_FORMAT (the build makes a
// target per row of timing_formats()), as `--timing-format` forces it; detection looks at the
// same input.
#include "fapgen/synth/timing.hpp"
#include "fuzz_target.hpp"

#include <cstdlib>
#include <sstream>
#include <string>

#ifndef FAPGEN_FUZZ_TIMING_FORMAT
#error "FAPGEN_FUZZ_TIMING_FORMAT names the timing format this target reads"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace fapgen;
    static const synth::TimingFormat* const format = [] {
        const synth::TimingFormat* f = synth::find_timing_format(FAPGEN_FUZZ_TIMING_FORMAT);
        if (!f) std::abort(); // the build named a format the table lacks
        return f;
    }();
    const std::string text(fuzz::as_text(data, size));
    format->detect(std::string_view(text).substr(0, synth::kTimingDetectionHead));
    std::istringstream in(text);
    try {
        synth::read_timing(in, "fuzz.timing", format->key);
    } catch (const Error& e) {
        fuzz::check_located(e.diagnostic(), {"fuzz.timing"});
    }
    return 0;
}
