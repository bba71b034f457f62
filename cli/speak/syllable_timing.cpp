#include "syllable_timing.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <stdexcept>

namespace fapgen::speak {
namespace {

// espeak-ng's word-boundary and pause phonemes all begin with '_'.
bool is_pause(const SpeechEvent& e) {
    return !e.phoneme.empty() && e.phoneme.front() == '_';
}

} // namespace

SpokenText text_for_syllables(const std::vector<std::string>& syllables) {
    SpokenText spoken;
    for (const std::string& s : syllables) {
        if (!spoken.text.empty()) spoken.text += ' ';
        spoken.positions.push_back(spoken.text.size() + 1);
        spoken.text += s;
    }
    return spoken;
}

std::vector<SpokenSyllable> time_syllables(const std::vector<std::string>& syllables,
                                           const SpokenText& spoken, const Speech& speech) {
    std::vector<SpokenSyllable> timed;
    const std::vector<SpeechEvent>& events = speech.events;
    std::size_t e = 0;
    for (std::size_t i = 0; i < syllables.size(); ++i) {
        std::size_t first = spoken.positions[i];
        std::size_t last = first + syllables[i].size(); // one past, in characters
        auto belongs = [&](const SpeechEvent& ev) {
            return ev.text_position >= first && ev.text_position < last;
        };
        while (e < events.size() &&
               !(events[e].kind == SpeechEvent::Kind::word && belongs(events[e])))
            ++e;
        if (e == events.size())
            throw std::runtime_error(fmt::format("espeak-ng did not speak syllable {} '{}' as a "
                                                 "word of its own",
                                                 i + 1, syllables[i]));
        SpokenSyllable s;
        s.label = syllables[i];
        s.samples.start = events[e].sample;
        // Its phonemes, up to the boundary or pause after them; a second WORD event inside the
        // syllable (espeak-ng splitting it) is taken as part of it.
        std::int64_t end = -1;
        for (++e; e < events.size(); ++e) {
            const SpeechEvent& ev = events[e];
            if (ev.kind == SpeechEvent::Kind::word && !belongs(ev)) break;
            if (ev.kind == SpeechEvent::Kind::end ||
                (ev.kind == SpeechEvent::Kind::phoneme && is_pause(ev) && !s.phones.empty())) {
                end = ev.sample;
                break;
            }
            if (ev.kind != SpeechEvent::Kind::phoneme || is_pause(ev)) continue;
            if (!s.phones.empty()) s.phones.back().samples.end = ev.sample;
            std::int64_t start = s.phones.empty() ? s.samples.start : ev.sample;
            s.phones.push_back({ev.phoneme, {start, ev.sample}});
        }
        if (s.phones.empty())
            throw std::runtime_error(fmt::format("espeak-ng spoke no phonemes for syllable {} "
                                                 "'{}'",
                                                 i + 1, syllables[i]));
        if (end < 0) end = e < events.size() ? events[e].sample : std::ssize(speech.pcm);
        s.phones.back().samples.end = end;
        s.samples.end = end;
        timed.push_back(std::move(s));
    }
    return timed;
}

std::int64_t speech_end(const std::vector<std::int16_t>& pcm, double threshold) {
    const double limit = threshold * 32768.0;
    for (std::size_t i = pcm.size(); i > 0; --i)
        if (std::abs(static_cast<double>(pcm[i - 1])) > limit) return static_cast<std::int64_t>(i);
    return 0;
}

} // namespace fapgen::speak
