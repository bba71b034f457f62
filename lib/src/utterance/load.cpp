// An utterance from an annotation and its timing: every input error is raised here, before any
// layer runs or any output is written.
#include "load.hpp"

#include "fapgen/synth/phone_grouping.hpp"
#include "fapgen/synth/readings.hpp"
#include "fapgen/synth/timing_input.hpp"
#include "fapgen/synth/utterance.hpp"

#include <fmt/format.h>

namespace fapgen::synth {

namespace detail {

// The notes a PW's written syllables and readings give.
void note_word(const ProsodicWord& w, const UtteranceInput& input, const DiagnosticSink& note) {
    // Written syllables that their characters cannot be read as are likely typos.
    for (const Diagnostic& d : check_written_syllables(w, input.language))
        note(d);
    if (input.reading_notes)
        for (const Diagnostic& d : reading_choice_notes(w, input.language))
            note(d);
}

// The utterance of read PWs and their timing (none: nominal durations).
Utterance utterance_from(std::optional<Timing> timing, std::vector<ProsodicWord> words,
                         const UtteranceInput& input, const ModelSettings& settings) {
    Utterance u;
    u.language = input.language;
    std::optional<SyllableClock> clock;
    if (!timing) {
        clock = SyllableClock::nominal(settings.nominal_syllable);
    } else {
        // Viseme codes alone cannot spell the annotation's syllables.
        const bool visemes = timing->format == "polly" || timing->format == "azure";
        if (visemes && timing->level == SegmentLevel::phone && input.annotation &&
            !timing->segments.empty()) {
            const TimedSegment& first = timing->segments.front();
            throw error_at(first.where, first.source_line, 1, "visemes-only",
                           fmt::format("expected {} to time the syllables, found viseme events "
                                       "only (viseme codes cannot be grouped into syllables)",
                                       timing->format == "polly"
                                           ? "word marks (\"type\":\"word\")"
                                           : "WordBoundary events (\"Text\", \"Duration\")"));
        }
        u.phone_origin.format = timing->format;
        clock = SyllableClock::from_timing(
            syllable_timing(std::move(*timing), expected_syllables(words), input.language),
            input.timing_name);
    }
    SourceLocation last = words.back().where;
    for (ProsodicWord& w : words)
        u.words.push_back(clock->place(std::move(w)));
    clock->finish(last);
    u.end = clock->end_of_speech();
    check_speech_length(u.end, last);
    if (timing && clock->every_syllable_has_phones()) {
        u.phones = clock->take_phones();
    } else {
        phones_from_romanisation(u, settings.syllable_split, FrameClock{input.fps});
    }
    return u;
}

void check_speech_length(Ticks end, const SourceLocation& where) {
    if (end > kMaxSpeech)
        throw error_at(where, "", 1, "speech-too-long",
                       fmt::format("expected speech of at most {} s (11.6 days), found {:.1f} s",
                                   kMaxSpeech / kTicksPerSecond,
                                   static_cast<double>(end) / kTicksPerSecond));
}

} // namespace detail

Utterance load_utterance(const UtteranceInput& input, const ModelSettings& settings,
                         const DiagnosticSink& notes) {
    auto note = [&](const Diagnostic& d) {
        if (notes) notes(d);
    };
    // The timing is read first, since the syllable-list format carries its own annotation (no
    // annotation file); its format is detected with a note; phone-level timing is grouped into
    // the annotation's syllables.
    std::optional<Timing> timing;
    if (input.timing) {
        std::optional<std::string_view> forced;
        if (input.timing_format) forced = *input.timing_format;
        timing = read_timing(*input.timing, input.timing_name, forced, input.timing_options, note);
    }
    std::vector<ProsodicWord> words;
    if (!input.annotation) {
        words = annotation_from_timing(*timing, input.language);
    } else {
        words = read_annotation(*input.annotation, input.annotation_name, input.language, settings);
        for (const ProsodicWord& w : words)
            detail::note_word(w, input, note);
    }
    return detail::utterance_from(std::move(timing), std::move(words), input, settings);
}

} // namespace fapgen::synth
