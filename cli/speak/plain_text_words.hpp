// The prosodic words of plain text as fapgen-speak speaks it (--text ... --pw-out FILE): a
// `.pw` annotation whose syllables are the ones spoken, so that `fapgen synth` reads it with
// the timing fapgen-speak prints, syllable for syllable.
#pragma once

#include "fapgen/synth/readings.hpp"
#include "syllable_timing.hpp"

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::speak {

// A PW of the text: its characters and its syllables (indices into the text's syllables).
struct PlainWord {
    std::string text;
    std::size_t first = 0, count = 0; // syllables [first, first + count)
};

// Whether the text has punctuation (or a space) between syllable i and syllable i + 1: a PW
// ends there, and the speech pauses (fapgen-speak speaks a comma there).
std::vector<bool> breaks_in_text(std::string_view text,
                                 const std::vector<synth::TextSyllable>& syllables);

// The shortest gap between two spoken syllables that ends a PW where the text has no
// punctuation: a pause espeak-ng makes, longer than the gaps it leaves between words.
inline constexpr synth::Ticks kPwPause = 100 * synth::kTicksPerMillisecond;

// The PWs: cut where `breaks` says and where the speech pauses for kPwPause or longer.
std::vector<PlainWord> plain_text_words(std::string_view text,
                                        const std::vector<synth::TextSyllable>& syllables,
                                        const std::vector<bool>& breaks,
                                        const std::vector<SpokenSyllable>& timed);

// The neutral expressivity every PW of plain text gets: (P,A) = (0,0), the calmest of the
// paper's four measured combinations, whose nods are the smallest and whose average position
// is nearly the rest position (docs/speak.md).
inline constexpr std::string_view kNeutralPleasure = "0", kNeutralArousal = "0";

// Writes the annotation: a comment naming where it comes from, then `TEXT 0 0 SYLLABLE...`.
void write_plain_text_pw(std::ostream& out, const std::vector<PlainWord>& words,
                         const std::vector<synth::TextSyllable>& syllables);

} // namespace fapgen::speak
