// The whole path from input files to an utterance: the annotation and the timing read, the timing
// detected or forced, phone-level timing grouped into the annotation's syllables, the pairing,
// and the phones split from syllables; load_utterance at once, then UtteranceStream a PW at a
// time, which must agree with it.
//
// Input: one byte of settings, then the annotation, a NUL byte, and the timing.
//   bits 0-3  0: the timing's format detected; 1 to 10: forced, the row of timing_formats();
//             11 to 15: no timing (nominal durations)
//   bit 4     the language: 0 Cantonese, 1 Mandarin
//   bit 5     no annotation: the timing carries its own (the syllable list)
//   bits 6-7  the frame rate: 25, 1, 30 or 1000
// Without a NUL byte the whole input after the settings byte is the annotation.
#include "fapgen/synth/utterance.hpp"
#include "fuzz_target.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace {

using namespace fapgen;
using namespace fapgen::synth;

// What both ways of reading must agree on: every syllable's time and the end of the speech.
struct Outcome {
    bool ok = false;
    std::vector<Interval> syllables;
    std::size_t phones = 0;
    Ticks end = 0;
};

struct Input {
    std::string annotation, timing;
    UtteranceInput input;
    bool has_annotation = true, has_timing = true;
};

Input parse(std::string_view data) {
    Input in;
    const unsigned settings = data.empty() ? 0u : static_cast<unsigned char>(data[0]);
    if (!data.empty()) data.remove_prefix(1);
    const std::size_t nul = data.find('\0');
    in.annotation = std::string(data.substr(0, nul));
    if (nul != std::string_view::npos) in.timing = std::string(data.substr(nul + 1));
    const unsigned format = settings & 0x0f;
    const auto formats = timing_formats();
    in.has_timing = format <= formats.size();
    if (format >= 1 && format <= formats.size())
        in.input.timing_format = std::string(formats[format - 1].key);
    in.input.language = settings & 0x10 ? Language::cmn : Language::yue;
    in.has_annotation = !(settings & 0x20) || !in.has_timing;
    static constexpr int kRates[] = {25, 1, 30, 1000};
    in.input.fps = kRates[settings >> 6];
    in.input.annotation_name = "fuzz.pw";
    in.input.timing_name = "fuzz.timing";
    return in;
}

Outcome load_whole(const Input& in, const ModelSettings& settings) {
    std::istringstream annotation(in.annotation), timing(in.timing);
    UtteranceInput input = in.input;
    if (in.has_annotation) input.annotation = &annotation;
    if (in.has_timing) input.timing = &timing;
    Outcome o;
    try {
        const Utterance u = load_utterance(input, settings, [](const Diagnostic&) {});
        for (const TimedWord& w : u.words)
            o.syllables.insert(o.syllables.end(), w.syllables.begin(), w.syllables.end());
        o.phones = u.phones.size();
        o.end = u.end;
        o.ok = true;
    } catch (const Error& e) {
        fuzz::check_located(e.diagnostic(), {"fuzz.pw", "fuzz.timing"});
    }
    return o;
}

Outcome load_streamed(const Input& in, const ModelSettings& settings) {
    std::istringstream annotation(in.annotation), timing(in.timing);
    UtteranceInput input = in.input;
    if (in.has_annotation) input.annotation = &annotation;
    if (in.has_timing) input.timing = &timing;
    Outcome o;
    try {
        UtteranceStream stream(input, settings, [](const Diagnostic&) {});
        while (auto piece = stream.next()) {
            o.syllables.insert(o.syllables.end(), piece->word.syllables.begin(),
                               piece->word.syllables.end());
            o.phones += piece->phones.size();
        }
        o.end = stream.end();
        o.ok = true;
    } catch (const Error& e) {
        fuzz::check_located(e.diagnostic(), {"fuzz.pw", "fuzz.timing"});
    }
    return o;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ModelSettings settings;
    const Input in = parse(fuzz::as_text(data, size));
    const Outcome whole = load_whole(in, settings);
    const Outcome streamed = load_streamed(in, settings);
    // The two readings are one behaviour: the same inputs refused, the same times given.
    if (whole.ok != streamed.ok ||
        (whole.ok && (whole.syllables != streamed.syllables || whole.end != streamed.end ||
                      whole.phones != streamed.phones))) {
        std::fprintf(stderr,
                     "load_utterance %s (%zu syllables, %zu phones, end %lld) but UtteranceStream "
                     "%s (%zu syllables, %zu phones, end %lld)\n",
                     whole.ok ? "read it" : "refused it", whole.syllables.size(), whole.phones,
                     static_cast<long long>(whole.end), streamed.ok ? "read it" : "refused it",
                     streamed.syllables.size(), streamed.phones,
                     static_cast<long long>(streamed.end));
        std::abort();
    }
    return 0;
}
