// Phones for syllables whose timing has none: each syllable split into its romanisation's
// initial and the parts of its final, timed by the class-based rule of the lip settings.
#include "fapgen/synth/lips/phone_sets.hpp"
#include "fapgen/synth/utterance.hpp"

namespace fapgen::synth {

std::vector<Timed<Phone>> romanisation_phones(const TimedWord& w, std::size_t first_syllable,
                                              Language language,
                                              const lips::SyllableSplitSettings& settings,
                                              FrameClock clock) {
    std::vector<Timed<Phone>> phones;
    for (std::size_t i = 0; i < w.syllables.size(); ++i) {
        const Syllable& s = w.word.syllables[i];
        SourceLocation where{w.word.where.file, w.word.where.line, s.column};
        for (Timed<std::string>& part :
             lips::split_syllable_phones(s.text, language, w.syllables[i], clock, settings))
            if (!part.time.empty())
                phones.push_back(
                    {part.time, Phone{std::move(part.value), where, first_syllable + i}});
    }
    return phones;
}

void phones_from_romanisation(Utterance& utterance, const lips::SyllableSplitSettings& settings,
                              FrameClock clock) {
    Timeline<Phone> phones;
    std::size_t syllable = 0;
    for (const TimedWord& w : utterance.words) {
        for (Timed<Phone>& p :
             romanisation_phones(w, syllable, utterance.language, settings, clock))
            phones.push_back(std::move(p));
        syllable += w.syllables.size();
    }
    utterance.phones = std::move(phones);
    utterance.phone_origin.format = "romanisation";
}

} // namespace fapgen::synth
