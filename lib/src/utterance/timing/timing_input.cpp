#include "fapgen/synth/timing_input.hpp"

#include <fmt/format.h>

namespace fapgen::synth {

std::vector<ExpectedSyllable> expected_syllables(const std::vector<ProsodicWord>& words) {
    std::vector<ExpectedSyllable> out;
    for (const ProsodicWord& w : words)
        for (std::size_t i = 0; i < w.syllables.size(); ++i)
            out.push_back({w.syllables[i].text, w.syllable_position(i)});
    return out;
}

bool carries_annotation(const Timing& timing) {
    for (const TimedSegment& s : timing.segments)
        if (!is_silence_label(s.label)) return s.annotation.has_value();
    return false;
}

std::vector<ProsodicWord> annotation_from_timing(const Timing& timing, Language language) {
    std::vector<ProsodicWord> words;
    const LanguageInfo& info = language_info(language);
    for (const TimedSegment& s : timing.segments) {
        if (is_silence_label(s.label)) continue;
        if (!s.annotation)
            throw error_at(s.where, s.source_line, std::max<std::size_t>(1, s.label.size()),
                           "missing-annotation",
                           fmt::format("expected a syllable with its PW annotation (the "
                                       "syllable-list format), found '{}' without: give --pw",
                                       s.label));
        const SyllableAnnotation& a = *s.annotation;
        if (info.tones.find(static_cast<char>('0' + a.tone)) == std::string_view::npos)
            throw error_at(s.where, s.source_line, std::max<std::size_t>(1, s.label.size()),
                           "unknown-tone",
                           fmt::format("expected a {} tone ({}), found tone {} in '{}' (--lang {})",
                                       info.romanisation, info.tones, a.tone, s.label, info.key));
        if (a.starts_word || words.empty()) {
            ProsodicWord w;
            w.pleasure = a.pleasure;
            w.arousal = a.arousal;
            w.where = {s.where.file, s.where.line, 1};
            w.source_line = s.source_line;
            w.index = words.size();
            words.push_back(std::move(w));
        }
        ProsodicWord& w = words.back();
        Syllable syllable;
        syllable.text = s.label;
        syllable.base = s.label.substr(0, s.label.size() - 1);
        syllable.tone = a.tone;
        syllable.stressed = a.stressed;
        syllable.column = s.where.column;
        w.text += (w.text.empty() ? "" : " ") + syllable.base;
        w.syllables.push_back(std::move(syllable));
    }
    if (words.empty()) {
        // At the last silence, or at the start of a timing without segments.
        const TimedSegment* last = timing.segments.empty() ? nullptr : &timing.segments.back();
        throw error_at(last ? last->where : SourceLocation{"", 1, 1}, last ? last->source_line : "",
                       1, "missing-annotation",
                       "expected annotated syllables (the syllable-list format), found only "
                       "silences: give --pw");
    }
    return words;
}

} // namespace fapgen::synth
