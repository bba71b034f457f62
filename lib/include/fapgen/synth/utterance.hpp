// An utterance as every layer sees it: its prosodic words with a time for each syllable, the
// phones of those syllables with their times, its language and where the speech ends.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/time.hpp"

#include <string>
#include <vector>

namespace fapgen::synth {

// A PW with a time for each syllable.
struct TimedWord {
    ProsodicWord word;
    std::vector<Interval> syllables; // parallel to word.syllables
    Interval span() const { return {syllables.front().start, syllables.back().end}; }
};

// One phone of a syllable.
struct Phone {
    // As the timing wrote it ("aa", "t", "AY1", a Polly viseme "p"), or, when the timing has
    // syllables only, a part of the romanised syllable ("g", "w", "o", "ng").
    std::string label;
    SourceLocation where;     // where the phone, or its syllable, was read
    std::size_t syllable = 0; // its syllable, counted over the utterance from 0
};

// Where an utterance's phones come from, which tells the lip layer how to read their labels.
struct PhoneOrigin {
    // The timing format's key ("textgrid", "htk", "pho", "polly", "azure", ...), or
    // "romanisation" when the phones were split from syllable timing.
    std::string format;
    bool from_timing() const { return format != "romanisation"; }
};

struct Utterance {
    Language language = Language::yue;
    std::vector<TimedWord> words;
    // Every phone of every syllable in time order; the gaps between them are pauses.
    Timeline<Phone> phones;
    PhoneOrigin phone_origin{"romanisation"};
    Ticks end = 0; // end of speech: the last segment of the timing, silences included
    std::size_t syllable_count() const {
        std::size_t n = 0;
        for (const TimedWord& w : words)
            n += w.syllables.size();
        return n;
    }
};

} // namespace fapgen::synth
