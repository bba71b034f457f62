// fapgen-speak's timing: sample positions to ticks, syllables and phones from espeak-ng's
// events, and the labels printed with `sil` in the gaps. Expected times are worked out by hand.
#include "espeak_speech.hpp"
#include "syllable_timing.hpp"
#include "timing_output.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::speak {
namespace {

TEST(SpeakTime, SamplesBecomeTheNearestTick) {
    EXPECT_EQ(ticks_of_samples(11025, 22050), 5'000'000); // half a second, exactly
    EXPECT_EQ(ticks_of_samples(5065, 22050), 2'297'052);  // 2297052.15 ticks
    EXPECT_EQ(ticks_of_samples(3, 22050), 1'361);         // 1360.54 ticks
    EXPECT_EQ(ticks_of_samples(1, 20'000'000), 1);        // half a tick rounds up
    EXPECT_EQ(seconds(ticks_of_samples(5065, 22050)), "0.2297052");
    EXPECT_EQ(seconds(12 * synth::kTicksPerSecond + 5), "12.0000005");
}

SpeechEvent event(SpeechEvent::Kind kind, std::size_t position, synth::Ticks time,
                  std::string phoneme = {}) {
    SpeechEvent e;
    e.kind = kind;
    e.text_position = position;
    e.time = time;
    e.phoneme = std::move(phoneme);
    return e;
}

// "taai3 ping4": taai3 from 1000 to the pause at 4000, ping4 from 5000 to the end at 9000, in a
// speech of 10000 ticks (1 ms).
std::vector<SpokenSyllable> two_syllables() {
    using K = SpeechEvent::Kind;
    const std::vector<std::string> syllables{"taai3", "ping4"};
    SpokenText text = text_for_syllables(syllables);
    EXPECT_EQ(text.text, "taai3 ping4");
    EXPECT_EQ(text.positions, (std::vector<std::size_t>{1, 7}));
    Speech speech;
    speech.sample_rate = 10'000'000; // one sample a tick
    speech.pcm.assign(10'000, 0);
    speech.events = {event(K::word, 1, 1000),
                     event(K::phoneme, 1, 1000, "t"),
                     event(K::phoneme, 2, 1500, "aai"),
                     event(K::phoneme, 5, 4000, "_"),
                     event(K::word, 7, 5000),
                     event(K::phoneme, 7, 5000, "p"),
                     event(K::phoneme, 8, 5600, "i"),
                     event(K::phoneme, 9, 6000, "N"),
                     event(K::end, 12, 9000)};
    return time_syllables(syllables, text, speech);
}

TEST(SpeakTime, SyllablesAndPhonesFromTheEvents) {
    std::vector<SpokenSyllable> s = two_syllables();
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].syllable, (synth::Timed<std::string>{{1000, 4000}, "taai3"}));
    EXPECT_EQ(s[1].syllable, (synth::Timed<std::string>{{5000, 9000}, "ping4"}));
    std::vector<synth::Timed<std::string>> first{{{1000, 1500}, "t"}, {{1500, 4000}, "aai"}};
    EXPECT_EQ(s[0].phones.items(), first);
    std::vector<synth::Timed<std::string>> second{
        {{5000, 5600}, "p"}, {{5600, 6000}, "i"}, {{6000, 9000}, "N"}};
    EXPECT_EQ(s[1].phones.items(), second);
}

TEST(SpeakTime, AudacityLabelsTileTheSpeech) {
    std::ostringstream out;
    find_timing_output_format("audacity")->write(out, two_syllables(), 10'000);
    EXPECT_EQ(out.str(), "0.0000000\t0.0001000\tsil\n"
                         "0.0001000\t0.0004000\ttaai3\n"
                         "0.0004000\t0.0005000\tsil\n"
                         "0.0005000\t0.0009000\tping4\n"
                         "0.0009000\t0.0010000\tsil\n");
}

TEST(SpeakTime, TextGridPhonesTier) {
    std::ostringstream out;
    find_timing_output_format("textgrid")->write(out, two_syllables(), 10'000);
    const std::string text = out.str();
    const std::size_t phones = text.find("name = \"phones\"");
    ASSERT_NE(phones, std::string::npos);
    // sil, t, aai, sil, p, i, N, sil.
    EXPECT_NE(text.find("intervals: size = 8", phones), std::string::npos);
    EXPECT_NE(text.find("xmin = 0.0001500\n            xmax = 0.0004000\n            "
                        "text = \"aai\"",
                        phones),
              std::string::npos);
}

} // namespace
} // namespace fapgen::speak
