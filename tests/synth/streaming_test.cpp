// A face fed one PW at a time renders, frame for frame, what the face of the whole utterance
// renders: every head mode, every way of writing the lips, phones split from syllables, phones
// whose labels decide the phone set, Polly and Azure visemes, nominal timing, several seeds
// and frame rates, with and without the living face's blinks and brows. And it does so as the PWs
// come, keeping a window, not the utterance.
#include "fapgen/synth/head/head.hpp"
#include "fapgen/synth/lips/layer.hpp"
#include "fapgen/synth/pipeline.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fapgen::synth {
namespace {

enum class Phones { romanisation, labels, polly, azure };
const char* phones_name(Phones p) {
    switch (p) {
    case Phones::romanisation:
        return "romanisation";
    case Phones::labels:
        return "labels";
    case Phones::polly:
        return "polly";
    default:
        return "azure";
    }
}

// Jyutping syllables with bilabials, labiodentals, h (transparent), rounded and open vowels,
// stop codas.
const std::vector<std::string> kSyllables{
    "baa1", "maa5",  "faa1", "hoi2", "gwong2", "zi2",   "sik6", "jyut6", "hou2",
    "ngo5", "pun4",  "sap6", "lok6", "wu4",    "cyun4", "mui4", "paak3", "fu6",
    "hap6", "heoi3", "aa3",  "m4",   "si1",    "tung4", "bei2", "ham6"};
const std::vector<std::string> kPolly{"p", "t", "S", "T", "f", "k", "i", "r",  "s",
                                      "u", "@", "a", "e", "E", "o", "O", "sil"};

struct Generator {
    UniformSource uniform;
    explicit Generator(std::uint64_t seed) : uniform(seed) {}
    int between(int lo, int hi) { return lo + static_cast<int>(uniform.next() * (hi - lo + 1)); }

    // `count` PWs, with measured syllables (and pauses of 1 frame to 0.6 s) or nominal ones.
    Utterance make(std::size_t count, bool nominal, Phones phones, const ModelSettings& settings,
                   int fps) {
        Utterance u;
        u.language = Language::yue;
        Ticks t = nominal ? 0 : between(0, 400) * kTicksPerMillisecond;
        for (std::size_t i = 0; i < count; ++i) {
            TimedWord w;
            w.word.index = i;
            w.word.where = {"generated.pw", i + 1, 1};
            w.word.pleasure = between(-10, 10) / 10.0;
            w.word.arousal = between(-10, 10) / 10.0;
            const int n = between(1, 5);
            const int stressed = uniform.next() < 0.3 ? between(0, n - 1) : -1;
            for (int s = 0; s < n; ++s) {
                Syllable syl;
                syl.text = kSyllables[static_cast<std::size_t>(
                    between(0, static_cast<int>(kSyllables.size()) - 1))];
                syl.tone = syl.text.back() - '0';
                syl.base = syl.text.substr(0, syl.text.size() - 1);
                syl.stressed = s == stressed;
                syl.column = static_cast<std::size_t>(2 * s + 1);
                w.word.text += syl.base;
                w.word.syllables.push_back(syl);
                const Ticks d =
                    nominal ? settings.nominal_syllable : between(60, 380) * kTicksPerMillisecond;
                w.syllables.push_back({t, t + d});
                t += d;
            }
            u.words.push_back(std::move(w));
            if (!nominal && uniform.next() < 0.5) {
                // Pauses of one or two frames (kept open), and longer ones (closed).
                t += uniform.next() < 0.4 ? between(1, 2) * kTicksPerSecond / fps
                                          : between(50, 600) * kTicksPerMillisecond;
            }
        }
        u.end = t + (nominal ? 0 : between(0, 500) * kTicksPerMillisecond);
        if (phones == Phones::romanisation || phones == Phones::labels) {
            phones_from_romanisation(u, settings.syllable_split, FrameClock{fps});
            // Labelled by a timing format: the phone set is chosen over all the labels.
            if (phones == Phones::labels) u.phone_origin.format = "htk";
            return u;
        }
        // Visemes of random durations tiling each syllable, some of none.
        std::size_t syllable = 0;
        for (const TimedWord& w : u.words)
            for (const Interval& iv : w.syllables) {
                const int parts = between(1, 4);
                Ticks start = iv.start;
                for (int p = 0; p < parts; ++p) {
                    Ticks end =
                        p + 1 == parts ? iv.end : start + (iv.end - start) * between(0, 60) / 100;
                    std::string label = phones == Phones::polly
                                            ? kPolly[static_cast<std::size_t>(
                                                  between(0, static_cast<int>(kPolly.size()) - 1))]
                                            : std::to_string(between(0, 21));
                    u.phones.push_back({start, end}, Phone{label, w.word.where, syllable});
                    start = end;
                }
                ++syllable;
            }
        u.phone_origin.format = phones == Phones::polly ? "polly" : "azure";
        return u;
    }
};

struct Rendered {
    std::vector<fap::Frame> frames;
    std::int64_t frame_count = 0;
    std::int64_t before_last_pw = 0; // frames rendered before the last PW was pushed
};

Rendered whole(const Utterance& u, const ModelSettings& settings, const SynthesisOptions& options) {
    Rendered run;
    Face face(u, settings, options);
    run.frame_count = face.frame_count();
    face.render([&](const fap::Frame& f) { run.frames.push_back(f); });
    return run;
}

// The utterance's PWs pushed one at a time, rendering what is ready after each.
Rendered streamed(const Utterance& u, const ModelSettings& settings,
                  const SynthesisOptions& options) {
    Rendered run;
    Utterance start;
    start.language = u.language;
    start.phone_origin = u.phone_origin;
    Face face = Face::streamed(start, settings, options);
    auto sink = [&](const fap::Frame& f) { run.frames.push_back(f); };
    std::span<const Timed<Phone>> phones = u.phones.items();
    std::size_t syllable = 0;
    for (std::size_t i = 0; i < u.words.size(); ++i) {
        syllable += u.words[i].syllables.size();
        std::size_t n = 0;
        while (n < phones.size() && phones[n].value.syllable < syllable)
            ++n;
        if (i + 1 == u.words.size()) run.before_last_pw = face.render_ready(sink);
        face.push(u.words[i], phones.first(n));
        phones = phones.subspan(n);
        face.render_ready(sink);
    }
    face.finish(u.end);
    run.frame_count = face.frame_count();
    face.render_ready(sink);
    return run;
}

// Lip settings far from the defaults: a longer reach, more closure frames, a part-frame lead.
ModelSettings unusual_lips() {
    ModelSettings s;
    s.lips.window = 600 * kTicksPerMillisecond;
    s.lips.closure_frames = 2;
    s.lips.long_closure_frames = 4;
    s.lips.final_closure_hold_frames = 3;
    s.lips.closed_pause_min_frames = 5;
    s.lips.lead_frames = 0.4;
    s.lips.dominance_exponent = 1.5;
    return s;
}

TEST(Streaming, UnusualLipSettingsRenderAsTheWholeUtterance) {
    const ModelSettings settings = unusual_lips();
    ASSERT_FALSE(lips::check_lip_settings(settings.lips).has_value());
    for (Phones phones : {Phones::romanisation, Phones::polly, Phones::azure})
        for (int fps : {25, 60})
            for (std::uint64_t seed : {3u, 11u}) {
                Generator generator(seed + static_cast<std::uint64_t>(fps));
                const Utterance u = generator.make(40, false, phones, settings, fps);
                for (const char* lips : {"fap", "viseme", "both"}) {
                    SynthesisOptions options;
                    options.fps = fps;
                    options.seed = seed;
                    options.layers = {{find_layer("head"), "prosodic"}, {find_layer("lips"), lips}};
                    const Rendered a = whole(u, settings, options);
                    const Rendered b = streamed(u, settings, options);
                    const std::string what = fmt::format("{} phones, {} fps, seed {}, --lips {}",
                                                         phones_name(phones), fps, seed, lips);
                    ASSERT_EQ(a.frames.size(), b.frames.size()) << what;
                    for (std::size_t k = 0; k < a.frames.size(); ++k)
                        ASSERT_EQ(a.frames[k], b.frames[k]) << what << ", frame " << k;
                    EXPECT_GT(b.before_last_pw, a.frame_count / 2) << what;
                }
            }
}

TEST(Streaming, EveryModeRendersAsTheWholeUtterance) {
    const ModelSettings settings;
    std::size_t cases = 0;
    for (Phones phones : {Phones::romanisation, Phones::labels, Phones::polly, Phones::azure})
        for (bool nominal : {false, true})
            for (int fps : {25, 30})
                for (std::uint64_t seed : {7u, 12345u}) {
                    Generator generator(seed * 31 + static_cast<std::uint64_t>(fps));
                    const Utterance u = generator.make(24, nominal, phones, settings, fps);
                    for (const char* head : {"prosodic", "random", "none"})
                        for (const char* lips : {"fap", "viseme", "both", "none"}) {
                            SynthesisOptions options;
                            options.fps = fps;
                            options.seed = seed;
                            options.layers = {{find_layer("head"), head},
                                              {find_layer("lips"), lips}};
                            const Rendered a = whole(u, settings, options);
                            const Rendered b = streamed(u, settings, options);
                            const std::string what =
                                fmt::format("{} phones, {} timing, {} fps, seed {}, --head {} "
                                            "--lips {}",
                                            phones_name(phones), nominal ? "nominal" : "measured",
                                            fps, seed, head, lips);
                            ASSERT_EQ(a.frame_count, b.frame_count) << what;
                            ASSERT_EQ(a.frames.size(), b.frames.size()) << what;
                            for (std::size_t k = 0; k < a.frames.size(); ++k)
                                ASSERT_EQ(a.frames[k], b.frames[k]) << what << ", frame " << k;
                            // The frames come out before the end, unless the lips wait for
                            // every label to choose the phone set, or nothing moves.
                            const bool waits =
                                phones == Phones::labels && std::string(lips) != "none";
                            const bool moves =
                                std::string(head) != "none" || std::string(lips) != "none";
                            if (!waits && moves) {
                                EXPECT_GT(b.before_last_pw, a.frame_count / 2) << what;
                            }
                            if (waits) {
                                EXPECT_EQ(b.before_last_pw, 0) << what;
                            }
                            ++cases;
                        }
                }
    EXPECT_EQ(cases, 4u * 2 * 2 * 2 * 12);
}

// The living face's layers, alone and over the head and the lips: blinks and brow raises drawn
// as the PWs come land where the whole utterance puts them.
TEST(Streaming, LivingFaceRendersAsTheWholeUtterance) {
    const ModelSettings settings;
    std::size_t cases = 0;
    for (Phones phones : {Phones::romanisation, Phones::polly})
        for (bool nominal : {false, true})
            for (int fps : {25, 30, 24})
                for (std::uint64_t seed : {7u, 12345u}) {
                    Generator generator(seed * 17 + static_cast<std::uint64_t>(fps));
                    const Utterance u = generator.make(48, nominal, phones, settings, fps);
                    struct Modes {
                        const char *head, *lips, *blink, *brows;
                    };
                    for (Modes m : {Modes{"prosodic", "fap", "conversation", "none"},
                                    Modes{"random", "both", "none", "prosodic"},
                                    Modes{"prosodic", "viseme", "conversation", "prosodic"},
                                    Modes{"none", "none", "conversation", "prosodic"}}) {
                        SynthesisOptions options;
                        options.fps = fps;
                        options.seed = seed;
                        options.layers = {{find_layer("head"), m.head},
                                          {find_layer("lips"), m.lips},
                                          {find_layer("blink"), m.blink},
                                          {find_layer("brows"), m.brows}};
                        const Rendered a = whole(u, settings, options);
                        const Rendered b = streamed(u, settings, options);
                        const std::string what = fmt::format(
                            "{} phones, {} timing, {} fps, seed {}, --head {} --lips {} --blink "
                            "{} --brows {}",
                            phones_name(phones), nominal ? "nominal" : "measured", fps, seed,
                            m.head, m.lips, m.blink, m.brows);
                        ASSERT_EQ(a.frame_count, b.frame_count) << what;
                        ASSERT_EQ(a.frames.size(), b.frames.size()) << what;
                        for (std::size_t k = 0; k < a.frames.size(); ++k)
                            ASSERT_EQ(a.frames[k], b.frames[k]) << what << ", frame " << k;
                        // They come out as the PWs come, not at the end.
                        EXPECT_GT(b.before_last_pw, a.frame_count / 2) << what;
                        ++cases;
                    }
                }
    EXPECT_EQ(cases, 2u * 2 * 3 * 2 * 4);
}

// Over a long utterance the layers keep a window: the head's knots and nods and the lips'
// shapes stay few however many PWs have gone by.
TEST(Streaming, LayersKeepAWindowNotTheUtterance) {
    const ModelSettings settings;
    Generator generator(99);
    const Utterance u = generator.make(4000, false, Phones::romanisation, settings, 25);
    Utterance start;
    start.phone_origin = u.phone_origin;
    SynthesisOptions options;
    Face face = Face::streamed(start, settings, options);
    const auto* head = dynamic_cast<const HeadTrack*>(face.track("head"));
    const auto* lips = dynamic_cast<const lips::LipsTrack*>(face.track("lips"));
    ASSERT_NE(head, nullptr);
    ASSERT_NE(lips, nullptr);
    std::span<const Timed<Phone>> phones = u.phones.items();
    std::size_t syllable = 0, most_knots = 0, most_nods = 0, most_shapes = 0, total_shapes = 0;
    std::int64_t frames = 0;
    for (const TimedWord& w : u.words) {
        syllable += w.syllables.size();
        std::size_t n = 0;
        while (n < phones.size() && phones[n].value.syllable < syllable)
            ++n;
        face.push(w, phones.first(n));
        total_shapes += n;
        phones = phones.subspan(n);
        frames = face.render_ready([](const fap::Frame&) {});
        most_knots = std::max(most_knots, head->knots().size());
        most_nods = std::max(most_nods, head->nods().size());
        most_shapes = std::max(most_shapes, lips->shapes().size());
    }
    // 4000 PWs make about 14,000 knots and 30,000 phones.
    EXPECT_GT(head->knots().size() + 0, 0u);
    EXPECT_GT(total_shapes, 20000u);
    EXPECT_LT(most_knots, 4200u);
    EXPECT_LT(most_nods, 1100u);
    EXPECT_LT(most_shapes, 100u);
    EXPECT_GT(frames, 0);
}

} // namespace
} // namespace fapgen::synth
