// Timing meets annotation: the syllables phone-level timing is grouped into, and the PWs of a
// timing that carries its own annotation (the original system's syllable list).
#pragma once

#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/phone_grouping.hpp"
#include "fapgen/synth/timing.hpp"

#include <vector>

namespace fapgen::synth {

// Every syllable of the PWs, in order, with its place in the annotation for messages.
std::vector<ExpectedSyllable> expected_syllables(const std::vector<ProsodicWord>& words);

// Whether the timing's syllables carry their PW boundaries and (P,A), so no .pw is needed.
bool carries_annotation(const Timing& timing);

// The PWs the annotated syllables describe: a PW starts at each pw_boundary; its text is its
// syllables. Stress is as the list marks it (the lexicon needs characters, which the list does
// not have). Throws fapgen::Error at a syllable whose tone is not one of `language`'s.
std::vector<ProsodicWord> annotation_from_timing(const Timing& timing, Language language);

} // namespace fapgen::synth
