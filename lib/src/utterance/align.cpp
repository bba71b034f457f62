// Annotation syllables paired with times.
#include "common/text.hpp"
#include "fapgen/fap/utf8.hpp"
#include "fapgen/synth/utterance.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <utility>

namespace fapgen::synth {
namespace {

using text::lower;
using text::upper;

// A timing label names a syllable when its letters match and its tone digit, if any, too, or
// when it is the syllable's character (as Azure and Polly word events carry the text spoken):
// `character` is the PW's character for this syllable, empty when the PW's text does not have
// one character per syllable.
bool label_matches(std::string_view label, const Syllable& syllable, std::string_view character) {
    if (!character.empty() && label == character) return true;
    std::string l = lower(label);
    if (!l.empty() && l.back() == '*') l.pop_back();
    if (!l.empty() && l.back() >= '0' && l.back() <= '9') {
        if (l.back() - '0' != syllable.tone) return false;
        l.pop_back();
    }
    return l == lower(syllable.base);
}

Error timing_error(const TimedSegment& segment, std::string code, std::string message) {
    std::size_t span = std::max<std::size_t>(1, segment.label.size());
    return error_at(segment.where, segment.source_line, span, std::move(code), std::move(message));
}

} // namespace

SyllableClock SyllableClock::from_timing(Timing timing, std::string timing_file) {
    SyllableClock clock;
    clock.timing_ = std::move(timing);
    clock.timing_file_ = std::move(timing_file);
    return clock;
}

SyllableClock SyllableClock::nominal(Ticks syllable_duration) {
    SyllableClock clock;
    clock.nominal_duration_ = syllable_duration;
    return clock;
}

SyllableClock SyllableClock::from_reader(std::function<std::optional<TimedSegment>()> next,
                                         std::string timing_file) {
    SyllableClock clock;
    clock.pull_ = std::move(next);
    clock.timing_file_ = std::move(timing_file);
    return clock;
}

const TimedSegment* SyllableClock::next_segment() {
    if (timing_) {
        const std::vector<TimedSegment>& segments = timing_->segments;
        return next_segment_ < segments.size() ? &segments[next_segment_++] : nullptr;
    }
    if (pulled_) last_pulled_ = std::move(pulled_);
    pulled_ = pull_();
    if (!pulled_) return nullptr;
    ++pulled_count_;
    if (!is_silence_label(pulled_->label)) ++spoken_pulled_;
    pulled_end_ = std::max(pulled_end_, pulled_->time.end);
    return &*pulled_;
}

TimedWord SyllableClock::place(ProsodicWord word) {
    TimedWord timed;
    timed.syllables.reserve(word.syllables.size());
    if (!timing_ && !pull_) {
        for (std::size_t i = 0; i < word.syllables.size(); ++i) {
            timed.syllables.push_back({nominal_time_, nominal_time_ + nominal_duration_});
            nominal_time_ += nominal_duration_;
            ++syllables_placed_;
            ++syllables_without_phones_;
        }
        timed.word = std::move(word);
        return timed;
    }
    std::vector<std::string_view> characters = fap::utf8::split(word.text);
    if (characters.size() != word.syllables.size()) characters.clear();
    for (std::size_t i = 0; i < word.syllables.size(); ++i) {
        const Syllable& syllable = word.syllables[i];
        const TimedSegment* next = next_segment();
        while (next && is_silence_label(next->label))
            next = next_segment();
        if (!next && !timing_) {
            // At the timing's last segment, as the grouping of a whole timing reports it.
            const TimedSegment* last = last_pulled_ ? &*last_pulled_ : nullptr;
            std::string message = fmt::format(
                "expected the syllable '{}' of the annotation ({}), found the end of the timing "
                "after its {} syllables",
                syllable.text, word.syllable_position(i), spoken_pulled_);
            if (!last)
                throw word.error(syllable.column, syllable.text.size(), "count-mismatch",
                                 fmt::format("{} in {}", message, timing_file_));
            throw timing_error(*last, "count-mismatch", message);
        }
        if (!next) {
            const std::vector<TimedSegment>& segments = timing_->segments;
            std::size_t paired = 0;
            for (const TimedSegment& s : segments)
                paired += is_silence_label(s.label) ? 0 : 1;
            throw word.error(
                syllable.column, syllable.text.size() + (syllable.stressed ? 1 : 0),
                "count-mismatch",
                fmt::format("expected a timed syllable for '{}' in {}, found the "
                            "end of that timing after its {} syllables{}",
                            syllable.text, timing_file_, paired,
                            segments.empty()
                                ? std::string()
                                : fmt::format(" (last at line {})", segments.back().where.line)));
        }
        const TimedSegment& segment = *next;
        if (!label_matches(segment.label, syllable,
                           characters.empty() ? std::string_view() : characters[i]))
            throw timing_error(segment, "label-mismatch",
                               fmt::format("expected the syllable '{}' of the annotation ({}), "
                                           "found the label '{}'",
                                           syllable.text, word.syllable_position(i),
                                           segment.label));
        if (segment.time.end <= segment.time.start)
            throw timing_error(segment, "empty-interval",
                               fmt::format("expected a positive duration for the syllable '{}' "
                                           "({}), found {} s to {} s",
                                           syllable.text, word.syllable_position(i),
                                           text::format_seconds(segment.time.start),
                                           text::format_seconds(segment.time.end)));
        timed.syllables.push_back(segment.time);
        if (segment.phones.empty()) ++syllables_without_phones_;
        for (const TimedPhone& p : segment.phones)
            if (p.time.end >= p.time.start) // a final stop of 0 ms still closes the lips
                phones_.push_back(p.time, Phone{p.label, p.where, syllables_placed_});
        ++syllables_placed_;
        if (pull_)
            last_syllable_ = fmt::format("'{}' ({})", syllable.text, word.syllable_position(i));
    }
    timed.word = std::move(word);
    return timed;
}

void SyllableClock::finish(const SourceLocation& annotation_end) {
    if (pull_) {
        while (const TimedSegment* s = next_segment()) {
            if (is_silence_label(s->label)) continue;
            throw timing_error(*s, "count-mismatch",
                               fmt::format("expected no more syllables after the last syllable "
                                           "{}, found '{}'",
                                           last_syllable_, s->label));
        }
        return;
    }
    if (!timing_) return;
    const std::vector<TimedSegment>& segments = timing_->segments;
    for (std::size_t i = next_segment_; i < segments.size(); ++i) {
        if (is_silence_label(segments[i].label)) continue;
        throw timing_error(segments[i], "count-mismatch",
                           fmt::format("expected no more syllables, since the annotation {} ends "
                                       "at line {}, found the label '{}'",
                                       annotation_end.file, annotation_end.line,
                                       segments[i].label));
    }
}

Ticks SyllableClock::end_of_speech() const {
    if (pull_) return pulled_end_;
    if (!timing_) return nominal_time_;
    Ticks end = 0;
    for (const TimedSegment& s : timing_->segments)
        end = std::max(end, s.time.end);
    return end;
}

} // namespace fapgen::synth
