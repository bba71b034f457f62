#include "plain_text_words.hpp"

#include <fmt/format.h>

namespace fapgen::speak {

std::vector<bool> breaks_in_text(std::string_view text,
                                 const std::vector<synth::TextSyllable>& syllables) {
    std::vector<bool> breaks(syllables.size(), false);
    for (std::size_t i = 0; i + 1 < syllables.size(); ++i) {
        const synth::DecodedCharacter& c = syllables[i].character;
        const std::size_t from = c.column - 1 + c.length;
        const std::size_t to = syllables[i + 1].character.column - 1;
        // Anything between two sounded characters is punctuation or a space.
        breaks[i] = to > from && to <= text.size();
    }
    return breaks;
}

std::vector<PlainWord> plain_text_words(std::string_view text,
                                        const std::vector<synth::TextSyllable>& syllables,
                                        const std::vector<bool>& breaks,
                                        const std::vector<SpokenSyllable>& timed) {
    std::vector<PlainWord> words;
    for (std::size_t i = 0; i < syllables.size(); ++i) {
        if (words.empty()) words.push_back({"", i, 0});
        PlainWord& w = words.back();
        const synth::DecodedCharacter& c = syllables[i].character;
        w.text += text.substr(c.column - 1, c.length);
        ++w.count;
        if (i + 1 == syllables.size()) break;
        const bool pause = i + 1 < timed.size() &&
                           timed[i + 1].syllable.start() - timed[i].syllable.end() >= kPwPause;
        if (breaks[i] || pause) words.push_back({"", i + 1, 0});
    }
    return words;
}

void write_plain_text_pw(std::ostream& out, const std::vector<PlainWord>& words,
                         const std::vector<synth::TextSyllable>& syllables) {
    out << "# fapgen-speak --text: one PW between punctuation or pauses, (P,A) neutral (0,0),\n"
           "# the syllables as spoken\n";
    for (const PlainWord& w : words) {
        out << fmt::format("{} {} {}", w.text, kNeutralPleasure, kNeutralArousal);
        for (std::size_t k = w.first; k < w.first + w.count; ++k)
            out << ' ' << syllables[k].syllable;
        out << '\n';
    }
}

} // namespace fapgen::speak
