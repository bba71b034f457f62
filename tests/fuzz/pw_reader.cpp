// The .pw annotation reader, in both languages, with the default model's stress lexicon.
#include "fapgen/synth/annotation.hpp"
#include "fuzz_target.hpp"

#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace fapgen;
    static const synth::ModelSettings settings;
    const std::string text(fuzz::as_text(data, size));
    for (synth::Language language : {synth::Language::yue, synth::Language::cmn}) {
        std::istringstream in(text);
        try {
            synth::read_annotation(in, "fuzz.pw", language, settings);
        } catch (const Error& e) {
            fuzz::check_located(e.diagnostic(), {"fuzz.pw"});
        }
    }
    return 0;
}
