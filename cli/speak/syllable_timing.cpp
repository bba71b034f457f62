#include "syllable_timing.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <optional>
#include <stdexcept>

namespace fapgen::speak {
namespace {

// espeak-ng's word-boundary and pause phonemes all begin with '_'.
bool is_pause(const SpeechEvent& e) {
    return !e.phoneme.empty() && e.phoneme.front() == '_';
}

} // namespace

SpokenText text_for_syllables(const std::vector<std::string>& syllables,
                              const std::vector<bool>& pause_after) {
    SpokenText spoken;
    for (std::size_t i = 0; i < syllables.size(); ++i) {
        if (!spoken.text.empty()) spoken.text += ' ';
        spoken.positions.push_back(spoken.text.size() + 1);
        spoken.text += syllables[i];
        if (i + 1 < syllables.size() && i < pause_after.size() && pause_after[i])
            spoken.text += ',';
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
        const synth::Ticks start = events[e].time;
        // Its phonemes, up to the boundary or pause after them; a second WORD event inside the
        // syllable (espeak-ng splitting it) is taken as part of it.
        std::vector<synth::Timed<std::string>> phones;
        std::optional<synth::Ticks> end;
        for (++e; e < events.size(); ++e) {
            const SpeechEvent& ev = events[e];
            if (ev.kind == SpeechEvent::Kind::word && !belongs(ev)) break;
            if (ev.kind == SpeechEvent::Kind::end ||
                (ev.kind == SpeechEvent::Kind::phoneme && is_pause(ev) && !phones.empty())) {
                end = ev.time;
                break;
            }
            if (ev.kind != SpeechEvent::Kind::phoneme || is_pause(ev)) continue;
            if (!phones.empty()) phones.back().time.end = ev.time;
            phones.push_back({{phones.empty() ? start : ev.time, ev.time}, ev.phoneme});
        }
        if (phones.empty())
            throw std::runtime_error(fmt::format("espeak-ng spoke no phonemes for syllable {} "
                                                 "'{}'",
                                                 i + 1, syllables[i]));
        if (!end) end = e < events.size() ? events[e].time : speech.duration();
        phones.back().time.end = *end;
        SpokenSyllable s{{{start, *end}, syllables[i]},
                         synth::Timeline<std::string>(std::move(phones))};
        timed.push_back(std::move(s));
    }
    return timed;
}

synth::Ticks speech_end(const Speech& speech, double threshold) {
    const double limit = threshold * 32768.0;
    for (std::size_t i = speech.pcm.size(); i > 0; --i)
        if (std::abs(static_cast<double>(speech.pcm[i - 1])) > limit)
            return speech.time_of(static_cast<std::int64_t>(i));
    return 0;
}

} // namespace fapgen::speak
