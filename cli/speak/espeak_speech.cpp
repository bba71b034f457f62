#include "espeak_speech.hpp"

#include <espeak-ng/speak_lib.h>
#include <fmt/format.h>
#include <stdexcept>
#include <string>

namespace fapgen::speak {
namespace {

// espeak-ng hands audio and events to this callback, with our Speech as the events' user data.
int collect(short* wav, int samples, espeak_EVENT* events) {
    auto* speech = static_cast<Speech*>(events->user_data);
    if (wav && samples > 0) speech->pcm.insert(speech->pcm.end(), wav, wav + samples);
    for (espeak_EVENT* e = events; e->type != espeakEVENT_LIST_TERMINATED; ++e) {
        SpeechEvent event;
        switch (e->type) {
        case espeakEVENT_WORD:
            event.kind = SpeechEvent::Kind::word;
            break;
        case espeakEVENT_PHONEME:
            event.kind = SpeechEvent::Kind::phoneme;
            // The name fills all 8 bytes when it needs them, without a terminating zero.
            event.phoneme.assign(e->id.string, strnlen(e->id.string, sizeof e->id.string));
            break;
        case espeakEVENT_END:
        case espeakEVENT_MSG_TERMINATED:
            event.kind = SpeechEvent::Kind::end;
            break;
        default:
            continue;
        }
        event.text_position = static_cast<std::size_t>(e->text_position);
        event.length = static_cast<std::size_t>(e->length);
        event.time = speech->time_of(e->sample); // the one conversion from samples
        speech->events.push_back(std::move(event));
    }
    return 0; // continue synthesis
}

// The library keeps global state: initialise it once per process.
int initialise() {
    static const int sample_rate = [] {
        int rate = espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, nullptr,
                                     espeakINITIALIZE_PHONEME_EVENTS | espeakINITIALIZE_DONT_EXIT);
        if (rate <= 0)
            throw std::runtime_error("expected libespeak-ng to initialise, found an error (is "
                                     "espeak-ng-data installed?)");
        espeak_SetSynthCallback(collect);
        return rate;
    }();
    return sample_rate;
}

} // namespace

synth::Ticks ticks_of_samples(std::int64_t samples, int sample_rate) {
    return (samples * synth::kTicksPerSecond + sample_rate / 2) / sample_rate;
}

Speech speak(std::string_view text, const std::string& voice, int rate_wpm) {
    Speech speech;
    speech.sample_rate = initialise();
    if (espeak_SetVoiceByName(voice.c_str()) != EE_OK)
        throw std::runtime_error(fmt::format("expected espeak-ng voice '{}', found none of that "
                                             "name (see 'espeak-ng --voices')",
                                             voice));
    if (rate_wpm > 0 && espeak_SetParameter(espeakRATE, rate_wpm, 0) != EE_OK)
        throw std::runtime_error(fmt::format("espeak-ng refused the rate {} wpm", rate_wpm));
    std::string buffer(text);
    espeak_ERROR status = espeak_Synth(buffer.c_str(), buffer.size() + 1, 0, POS_CHARACTER, 0,
                                       espeakCHARS_UTF8, nullptr, &speech);
    if (status != EE_OK || espeak_Synchronize() != EE_OK)
        throw std::runtime_error("expected espeak-ng to synthesise the text, found an error");
    return speech;
}

} // namespace fapgen::speak
