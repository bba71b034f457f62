// An utterance as every layer sees it: its prosodic words with a time for each syllable, the
// phones of those syllables with their times, its language and where the speech ends.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/time.hpp"
#include "fapgen/synth/timing.hpp"

#include <functional>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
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

// Pairs annotation syllables with timing: the non-silent segments of a timing file in order,
// or back-to-back syllables of a nominal duration.
class SyllableClock {
public:
    // `timing_file` names the timing in messages.
    static SyllableClock from_timing(Timing timing, std::string timing_file);
    static SyllableClock nominal(Ticks syllable_duration);
    // Segments pulled one at a time from `next` (nullopt at the end of the timing), so that a PW
    // is timed as soon as its syllables have arrived. The timing is syllable-level: messages
    // about a timing that ends early or goes on point at its segments.
    static SyllableClock from_reader(std::function<std::optional<TimedSegment>()> next,
                                     std::string timing_file);

    // Times the next PW. Throws fapgen::Error on a label or count mismatch, naming both files.
    TimedWord place(ProsodicWord word);
    // Checks that the timing has no syllables left; `annotation_end` names where the
    // annotation ended. Throws fapgen::Error otherwise.
    void finish(const SourceLocation& annotation_end);
    // End of the speech: the last segment of the timing (silences included), or of the last
    // nominal syllable placed.
    Ticks end_of_speech() const;
    // The phones the timing gave the syllables placed so far (none for nominal timing or
    // syllable-level timing), and whether every syllable placed had some.
    Timeline<Phone> take_phones() { return std::exchange(phones_, {}); }
    bool every_syllable_has_phones() const { return syllables_without_phones_ == 0; }

private:
    SyllableClock() = default;
    // The next segment, or nullptr at the end of the timing.
    const TimedSegment* next_segment();
    std::optional<Timing> timing_;
    std::function<std::optional<TimedSegment>()> pull_;
    std::optional<TimedSegment> pulled_;
    std::size_t pulled_count_ = 0, spoken_pulled_ = 0;
    Ticks pulled_end_ = 0;
    std::optional<TimedSegment> last_pulled_; // for "the timing ended here"
    std::string last_syllable_;               // "'si6' (two-pw.pw:2:9)"
    std::string timing_file_;
    std::size_t next_segment_ = 0;
    Ticks nominal_duration_ = 0;
    Ticks nominal_time_ = 0;
    std::size_t syllables_placed_ = 0;
    std::size_t syllables_without_phones_ = 0;
    Timeline<Phone> phones_;
};

// Where an utterance is read from: an annotation and/or a timing (the syllable-list format
// carries its own annotation), with the names that messages give them.
struct UtteranceInput {
    std::istream* annotation = nullptr; // a .pw; may be null when the timing carries its own
    std::string annotation_name;
    std::istream* timing = nullptr; // null: every syllable lasts timing.nominal_syllable
    std::string timing_name;
    std::optional<std::string> timing_format; // forced; otherwise detected
    TimingOptions timing_options;
    Language language = Language::yue;
    bool reading_notes = false; // note which reading was chosen for characters with several
    // The frame rate the utterance is for: phones split from syllables last at least a frame
    // where they must (a bilabial's closure).
    int fps = 25;
};

// The longest speech an utterance may carry: a billion frames (the .fap limit) at 1000 fps. It
// also keeps tick arithmetic (ticks x fps) far from overflow.
inline constexpr Ticks kMaxSpeech = 1'000'000 * kTicksPerSecond;

// Reads and times the whole utterance: annotation, timing, pairing, phones. Every input error
// is raised here, as a fapgen::Error located in the file it concerns; warnings and notes (the
// detected timing format, written syllables their characters cannot be read as) go to `notes`.
Utterance load_utterance(const UtteranceInput& input, const ModelSettings& settings,
                         const DiagnosticSink& notes = {});

// An utterance read one PW at a time. The annotation is read a line at a time; the timing,
// when it is a syllable-level Audacity or HTK label file, a segment at a time, so that each PW
// comes out as soon as its last syllable's segment has arrived (HTK in UTF-8 only);
// other timing formats, and labels whose first PW's labels are not its syllables (phones, to
// be grouped), are read whole first (load_utterance). Errors are raised as load_utterance raises
// them, each before the PW it concerns is given out.
struct UtterancePiece {
    TimedWord word;
    std::vector<Timed<Phone>> phones; // of the PW's syllables, in time order
};

class UtteranceStream {
public:
    // The timing's format is detected from its first 4 KiB (read before the first PW) unless
    // input.timing_format forces it.
    UtteranceStream(const UtteranceInput& input, const ModelSettings& settings,
                    const DiagnosticSink& notes = {});
    ~UtteranceStream();
    UtteranceStream(const UtteranceStream&) = delete;
    UtteranceStream& operator=(const UtteranceStream&) = delete;

    // The utterance's language and phone origin, for Face::streamed (no words or phones).
    const Utterance& start() const;
    // The next PW, or nullopt after the last one. Throws fapgen::Error on bad input.
    std::optional<UtterancePiece> next();
    // The end of the speech, once next() has returned nullopt.
    Ticks end() const;
    // Whether the PWs are read as they come (false: the input was read whole first).
    bool incremental() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// The phones of a timed word from its syllables' romanisation (as phones_from_romanisation
// makes them); `first_syllable` is the word's first syllable counted over the utterance.
std::vector<Timed<Phone>> romanisation_phones(const TimedWord& word, std::size_t first_syllable,
                                              Language language,
                                              const lips::SyllableSplitSettings& settings,
                                              FrameClock clock);

// The phones of timed words that carry none, from their syllables' romanisation: each
// syllable's initial and the parts of its final, timed by `settings` (docs/phone-sets.md,
// "Splitting syllables"; p b m last at least a frame of `clock`). Replaces `utterance.phones`.
void phones_from_romanisation(Utterance& utterance, const lips::SyllableSplitSettings& settings,
                              FrameClock clock);

} // namespace fapgen::synth
