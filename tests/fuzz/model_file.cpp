// The model file reader (`--model FILE`, TOML as `fapgen model` prints it, or fapgen 0.1's INI).
#include "fapgen/synth/settings.hpp"
#include "fuzz_target.hpp"

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace fapgen;
    try {
        synth::read_model_text(fuzz::as_text(data, size), "fuzz.toml");
    } catch (const Error& e) {
        fuzz::check_located(e.diagnostic(), {"fuzz.toml"});
    }
    return 0;
}
