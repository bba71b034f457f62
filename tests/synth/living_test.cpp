// The living face's layers through the pipeline, read off the rendered frames: every blink shows
// both eyes fully closed (FAP 19 + FAP 21 = 1024) on some frame at any frame rate, however
// short the closed plateau; closing takes fewer frames than opening; brow raises peak on a
// frame of their syllable after starting before it; --living's choice of modes; each layer's
// seed its own.
#include "fapgen/synth/pipeline.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <set>
#include <string>
#include <vector>

namespace fapgen::synth {
namespace {

// `count` PWs of three 230 ms syllables, the middle one stressed in every other PW, a 400 ms
// pause after every third PW; arousal 0.5.
Utterance utterance(std::size_t count) {
    Utterance u;
    Ticks t = 300 * kTicksPerMillisecond;
    for (std::size_t i = 0; i < count; ++i) {
        TimedWord w;
        w.word.index = i;
        w.word.arousal = 0.5;
        w.word.where = {"generated.pw", i + 1, 1};
        for (int s = 0; s < 3; ++s) {
            Syllable syl;
            syl.text = "si1";
            syl.base = "si";
            syl.tone = 1;
            syl.stressed = s == 1 && i % 2 == 0;
            w.word.syllables.push_back(syl);
            w.syllables.push_back({t, t + 230 * kTicksPerMillisecond});
            t += 230 * kTicksPerMillisecond;
        }
        u.words.push_back(std::move(w));
        if (i % 3 == 2) t += 400 * kTicksPerMillisecond;
    }
    u.end = t + 500 * kTicksPerMillisecond;
    return u;
}

std::vector<fap::Frame> render(const Utterance& u, const ModelSettings& settings, int fps,
                               std::vector<LayerChoice> layers, std::uint64_t seed = 1) {
    SynthesisOptions options;
    options.fps = fps;
    options.seed = seed;
    options.layers = std::move(layers);
    Face face(u, settings, options);
    std::vector<fap::Frame> frames;
    face.render([&](const fap::Frame& f) { frames.push_back(f); });
    return frames;
}

double at(const fap::Frame& f, int fap) {
    return f.mask.test(fap) ? f.value(fap) : 0;
}

struct BlinkRun {
    std::int64_t first = 0, last = 0, closed_first = -1, closed_last = -1;
};

std::vector<BlinkRun> blinks(const std::vector<fap::Frame>& frames) {
    std::vector<BlinkRun> out;
    for (std::size_t k = 0; k < frames.size();) {
        if (at(frames[k], 19) + at(frames[k], 21) <= 0) {
            ++k;
            continue;
        }
        BlinkRun r;
        r.first = static_cast<std::int64_t>(k);
        for (; k < frames.size() && at(frames[k], 19) + at(frames[k], 21) > 0; ++k) {
            const double left = at(frames[k], 19) + at(frames[k], 21);
            const double right = at(frames[k], 20) + at(frames[k], 22);
            if (left == 1024 && right == 1024) {
                if (r.closed_first < 0) r.closed_first = static_cast<std::int64_t>(k);
                r.closed_last = static_cast<std::int64_t>(k);
            }
        }
        r.last = static_cast<std::int64_t>(k) - 1;
        out.push_back(r);
    }
    return out;
}

TEST(Blinks, CloseFullyOnAFrameAtAnyFrameRate) {
    const Utterance u = utterance(60);
    for (double closed_ms : {0.0, 10.0, 66.0})
        for (int fps : {7, 12, 24, 25, 29, 30, 50, 60, 240}) {
            ModelSettings settings;
            settings.blink.closed_ms = closed_ms;
            const auto frames = render(u, settings, fps, {{find_layer("blink"), "conversation"}});
            const auto runs = blinks(frames);
            const std::string what = fmt::format("{} fps, closed {} ms", fps, closed_ms);
            ASSERT_GE(runs.size(), 8u) << what; // 48 s at about 26/min
            std::int64_t closing = 0, opening = 0;
            for (const BlinkRun& r : runs) {
                EXPECT_GE(r.closed_first, 0) << what << ", blink from frame " << r.first;
                if (r.closed_first < 0) continue;
                closing += r.closed_first - r.first;
                opening += r.last - r.closed_last;
                // The top lid does 922 of it, the bottom 102.
                EXPECT_EQ(frames[static_cast<std::size_t>(r.closed_first)].value(19), 922) << what;
                EXPECT_EQ(frames[static_cast<std::size_t>(r.closed_first)].value(21), 102) << what;
            }
            if (fps >= 24) EXPECT_LT(closing, opening) << what;
        }
}

TEST(Brows, PeakWithinTheStressedSyllableAfterStartingBeforeIt) {
    const Utterance u = utterance(60);
    ModelSettings settings;
    settings.brows.stressed_probability = 1; // every stressed syllable, none elsewhere (A 0.5)
    const int fps = 25;
    const FrameClock clock{fps};
    const auto frames = render(u, settings, fps, {{find_layer("brows"), "prosodic"}});
    std::size_t raises = 0;
    for (std::size_t k = 0; k < frames.size();) {
        if (at(frames[k], 33) <= 0) {
            ++k;
            continue;
        }
        const std::size_t first = k;
        std::size_t peak = k;
        for (; k < frames.size() && at(frames[k], 33) > 0; ++k)
            if (at(frames[k], 33) > at(frames[peak], 33)) peak = k;
        const Ticks t = clock.time_of(static_cast<std::int64_t>(peak));
        bool on_stressed = false;
        for (const TimedWord& w : u.words)
            for (std::size_t s = 0; s < w.syllables.size(); ++s)
                if (w.syllables[s].contains(t) && w.word.syllables[s].stressed) {
                    on_stressed = true;
                    EXPECT_LT(clock.time_of(static_cast<std::int64_t>(first)),
                              w.syllables[s].start);
                }
        EXPECT_TRUE(on_stressed) << "raise peaking at frame " << peak;
        // Inner, middle and outer at 1, 0.9 and 0.7 of the raise: 60 + 120 x 0.5 ENS.
        EXPECT_EQ(at(frames[peak], 31), 120);
        EXPECT_EQ(at(frames[peak], 34), 108);
        EXPECT_EQ(at(frames[peak], 36), 84);
        ++raises;
    }
    EXPECT_EQ(raises, 30u); // every other PW has a stressed syllable
}

TEST(Living, SetsTheLivingModesButWhatWasChosen) {
    std::vector<LayerChoice> layers = default_layers();
    const LayerInfo* blink = find_layer("blink");
    ASSERT_NE(blink, nullptr);
    for (LayerChoice& c : layers)
        if (c.layer == blink) c.mode = "none";
    const std::vector<const LayerInfo*> chosen{blink};
    make_living(layers, chosen);
    std::set<std::string> modes;
    for (const LayerChoice& c : layers)
        modes.insert(std::string(c.layer->key) + "=" + c.mode);
    EXPECT_TRUE(modes.count("blink=none"));
    EXPECT_TRUE(modes.count("brows=prosodic"));
    EXPECT_TRUE(modes.count("head=prosodic"));
    EXPECT_TRUE(modes.count("lips=fap"));
    // The default face has no living layer on.
    for (const LayerChoice& c : default_layers())
        if (!c.layer->living_mode.empty()) {
            EXPECT_EQ(c.mode, "none") << c.layer->key;
        }
}

TEST(Living, EachLayerDrawsFromItsOwnSeed) {
    EXPECT_NE(layer_seed(1, "blink"), layer_seed(1, "brows"));
    EXPECT_NE(layer_seed(1, "blink"), layer_seed(2, "blink"));
    EXPECT_EQ(layer_seed(7, "blink"), layer_seed(7, "blink"));
    // The brows with and without the blinks, and with the head's random draws.
    const Utterance u = utterance(40);
    const ModelSettings settings;
    const auto alone = render(u, settings, 25, {{find_layer("brows"), "prosodic"}});
    const auto with = render(u, settings, 25,
                             {{find_layer("head"), "random"},
                              {find_layer("blink"), "conversation"},
                              {find_layer("brows"), "prosodic"}});
    ASSERT_EQ(alone.size(), with.size());
    for (std::size_t k = 0; k < alone.size(); ++k)
        for (int fap = 31; fap <= 36; ++fap)
            ASSERT_EQ(at(alone[k], fap), at(with[k], fap)) << "frame " << k << ", FAP " << fap;
    // Another seed, other blinks.
    const auto a = blinks(render(u, settings, 25, {{find_layer("blink"), "conversation"}}, 1));
    const auto b = blinks(render(u, settings, 25, {{find_layer("blink"), "conversation"}}, 2));
    std::vector<std::int64_t> fa, fb;
    for (const BlinkRun& r : a)
        fa.push_back(r.first);
    for (const BlinkRun& r : b)
        fb.push_back(r.first);
    EXPECT_NE(fa, fb);
}

} // namespace
} // namespace fapgen::synth
