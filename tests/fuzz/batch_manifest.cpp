// The batch manifest parser, which reports bad lines in its result and never throws for them;
// and `--shard K/N` on each line's text.
#include "fapgen/synth/batch.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace fapgen;
    const std::string_view text = fuzz::as_text(data, size);
    for (const char* folder : {"folder", ""})
        for (const Diagnostic& d : synth::parse_manifest(text, "fuzz.list", folder).errors)
            fuzz::check_located(d, {"fuzz.list"});
    synth::parse_shard(text.substr(0, text.find('\n')));
    return 0;
}
