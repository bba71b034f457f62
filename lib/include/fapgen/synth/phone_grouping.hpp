// Phone-level timing grouped into the annotation's syllables (docs/timing-formats.md,
// "Phone-level timing"). Jyutping and Pinyin syllables are split into initial and final, and
// the phone labels of espeak-ng's `yue` and `cmn-latn-pinyin` voices, X-SAMPA, ARPAbet and
// plain Jyutping/Pinyin initials and finals (with or without tone digits) are recognised.
#pragma once

#include "fapgen/synth/model.hpp"
#include "fapgen/synth/timing.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

// A syllable of the annotation, romanised with its tone digit ("taai3"), and where it was
// written ("FILE:LINE:COL", may be empty) for messages.
struct ExpectedSyllable {
    std::string text;
    std::string position;
};

// A romanised syllable split as its romanisation's tables split it: "gwong2" -> "gw" + "ong",
// tone 2; Pinyin finals are spelled out in full ("shui4" -> "sh" + "uei", "yu2" -> "" + "ü").
struct SyllableParts {
    std::string initial; // empty for a zero initial
    std::string final;
    int tone = 0; // 0 when the syllable has no tone digit
};
std::optional<SyllableParts> split_syllable(std::string_view syllable, Language language);

// Syllable-level timing: each syllable spans its first phone's start to its last phone's end
// and keeps its phones; silences stay silences. Throws fapgen::Error at the phone where no
// grouping fits, naming the syllable and the phones.
Timing group_phones(const Timing& phones, const std::vector<ExpectedSyllable>& syllables,
                    Language language);

// The timing as syllables: unchanged when its non-silent labels already are the syllables (as
// the pairing with the annotation checks them: letters, and the tone digit where written),
// grouped otherwise.
Timing syllable_timing(Timing timing, const std::vector<ExpectedSyllable>& syllables,
                       Language language);

} // namespace fapgen::synth
