// The coarticulation engine on hand-made mouth-shape timelines: bilabial closure however short
// the phone, labiodentals, open vowels, pauses, the visual lead, FAP 1 visemes, determinism.
// The checks read the sampled FAP values and compute frame times from k/fps themselves.
#include "fapgen/synth/lips/coarticulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <gtest/gtest.h>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace fapgen::synth;
using namespace fapgen::synth::lips;

constexpr Ticks ms(double v) {
    return static_cast<Ticks>(v * kTicksPerMillisecond);
}

struct Seg {
    Viseme viseme;
    PhoneClass phone_class;
    Ticks duration;
    double amplitude = 1.0;
};

Seg pause(double d) {
    return {Viseme::sil, PhoneClass::pause, ms(d)};
}
Seg p(double d) {
    return {Viseme::pbm, PhoneClass::bilabial, ms(d)};
}
Seg aa(double d) {
    return {Viseme::aa, PhoneClass::vowel, ms(d)};
}
Seg ii(double d) {
    return {Viseme::i, PhoneClass::vowel, ms(d)};
}
Seg uu(double d) {
    return {Viseme::u, PhoneClass::rounded, ms(d)};
}
Seg t(double d) {
    return {Viseme::td, PhoneClass::tongue, ms(d)};
}
Seg f(double d) {
    return {Viseme::fv, PhoneClass::labiodental, ms(d)};
}
Seg s(double d) {
    return {Viseme::sz, PhoneClass::sibilant, ms(d)};
}

Timeline<MouthShape> timeline(const std::vector<Seg>& segs) {
    Timeline<MouthShape> out;
    Ticks at = 0;
    std::size_t phone = 0;
    for (const Seg& g : segs) {
        MouthShape m{g.viseme, g.amplitude, g.phone_class,
                     g.phone_class == PhoneClass::pause ? MouthShape::kNoPhone : phone++};
        out.push_back({at, at + g.duration}, m);
        at += g.duration;
    }
    return out;
}

// Frame times, from k/fps exactly: whether frame k's time lies in [from, to).
bool frame_in(std::int64_t k, int fps, Ticks from, Ticks to) {
    return k * kTicksPerSecond >= from * fps && k * kTicksPerSecond < to * fps;
}
// Whether frame k's time lies within [from, to) or at most one frame before `from`.
bool frame_near(std::int64_t k, int fps, Ticks from, Ticks to) {
    return (k + 1) * kTicksPerSecond >= from * fps && k * kTicksPerSecond < to * fps;
}
// n frame periods, to the tick below.
Ticks frames(int n, int fps) {
    return n * kTicksPerSecond / fps;
}

std::size_t at(int fap) {
    return *lip_fap_index(fap);
}

struct Sampled {
    std::vector<LipFrame> frames;
    std::vector<VisemeValue> visemes;
};

Sampled sample_all(const Timeline<MouthShape>& shapes, const LipSettings& settings, int fps) {
    LipTrack track(shapes, settings, FrameClock{fps});
    Sampled out;
    std::int64_t n = FrameClock{fps}.frames_to_show(shapes.span().end);
    out.frames.resize(static_cast<std::size_t>(n));
    for (std::int64_t k = 0; k < n; ++k)
        track.sample(k, out.frames[static_cast<std::size_t>(k)]);
    LipTrack again(shapes, settings, FrameClock{fps});
    for (std::int64_t k = 0; k < n; ++k)
        out.visemes.push_back(again.viseme(k));
    return out;
}

bool closed(const LipFrame& v, double margin) {
    return v[at(4)] + v[at(5)] >= v[at(3)] + margin;
}
bool all_zero(const LipFrame& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
}

// Every bilabial has a frame within it, or at most one frame before it, where the lips meet.
void expect_every_bilabial_closes(const Timeline<MouthShape>& shapes, const Sampled& sampled,
                                  int fps, double margin, const std::string& what) {
    for (const Timed<MouthShape>& shape : shapes) {
        if (shape.value.phone_class != PhoneClass::bilabial) continue;
        bool found = false;
        for (std::size_t k = 0; k < sampled.frames.size() && !found; ++k)
            found = frame_near(static_cast<std::int64_t>(k), fps, shape.start(), shape.end()) &&
                    closed(sampled.frames[k], margin);
        EXPECT_TRUE(found) << what << ": bilabial at [" << shape.start() << ", " << shape.end()
                           << ") ticks, " << fps << " fps";
    }
}

// A small deterministic generator, so that the random timelines are the same everywhere.
struct Lcg {
    std::uint64_t state;
    std::uint32_t next() {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<std::uint32_t>(state >> 33);
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * (next() / 2147483648.0); }
};

// Fast CV speech: consonants 5-60 ms, vowels 30-120 ms, now and then a pause of 20-300 ms.
std::vector<Seg> fast_speech(std::uint64_t seed, int syllables) {
    Lcg rng{seed};
    const Seg consonants[] = {p(0),
                              f(0),
                              t(0),
                              s(0),
                              {Viseme::kg, PhoneClass::tongue, 0},
                              {Viseme::ch, PhoneClass::postalveolar, 0},
                              {Viseme::kg, PhoneClass::glottal, 0},
                              p(0)};
    const Seg vowels[] = {aa(0),
                          ii(0),
                          uu(0),
                          {Viseme::e, PhoneClass::vowel, 0},
                          {Viseme::o, PhoneClass::rounded, 0}};
    std::vector<Seg> out{pause(200)};
    for (int i = 0; i < syllables; ++i) {
        Seg c = consonants[rng.next() % 8];
        c.duration = ms(rng.uniform(5, 60));
        Seg v = vowels[rng.next() % 5];
        v.duration = ms(rng.uniform(30, 120));
        if (rng.next() % 4 == 0) v.amplitude = 0.7;
        out.push_back(c);
        out.push_back(v);
        if (rng.next() % 3 == 0) out.push_back(p(rng.uniform(0, 40))); // a coda -p or -m
        if (rng.next() % 5 == 0) out.push_back(pause(rng.uniform(20, 300)));
    }
    out.push_back(pause(300));
    return out;
}

static_assert(std::is_aggregate_v<LipSettings>);

TEST(LipSettings, DefaultsAreValidAndComparable) {
    LipSettings a;
    EXPECT_EQ(check_lip_settings(a), std::nullopt);
    LipSettings b{};
    EXPECT_EQ(a, b);
    b.targets[static_cast<std::size_t>(Viseme::aa)].open_jaw = 250;
    EXPECT_NE(a, b);
    EXPECT_EQ(kLipFaps.size(), 23u);
    for (int absent : {1, 2, 14, 15, 18, 48})
        EXPECT_FALSE(lip_fap_index(absent)) << absent;
}

TEST(LipSettings, OutOfRangeValuesAreNamed) {
    struct Case {
        void (*change)(LipSettings&);
        const char* key;
    };
    const Case cases[] = {
        {[](LipSettings& s) { s.dominance[3][0].alpha = 0; }, "dominance.bilabial.opening.alpha"},
        {[](LipSettings& s) { s.dominance[2][2].theta_before = -6; },
         "dominance.rounded.protrusion.theta_before"},
        {[](LipSettings& s) { s.dominance[0][3].theta_after = 0; },
         "dominance.pause.corners.theta_after"},
        {[](LipSettings& s) { s.closure_margin = -1; }, "closure.margin"},
        {[](LipSettings& s) { s.lead_frames = 1.5; }, "lead.frames"},
        {[](LipSettings& s) { s.lead_frames = -0.1; }, "lead.frames"},
        {[](LipSettings& s) { s.targets[10].open_jaw = 1200; }, "targets.aa.open_jaw"},
        {[](LipSettings& s) { s.targets[2].push_b_lip = -1001; }, "targets.fv.push_b_lip"},
        {[](LipSettings& s) { s.closure_frames = 0; }, "closure.frames"},
        {[](LipSettings& s) { s.long_closure_frames = 0; }, "closure.long_frames"},
        {[](LipSettings& s) { s.closed_pause_min_frames = 2; }, "pause.closed_min_frames"},
        {[](LipSettings& s) { s.labiodental_push_b_max = 10; }, "labiodental.push_b_max"},
        {[](LipSettings& s) { s.window = 0; }, "dominance.window"},
    };
    for (const Case& c : cases) {
        LipSettings settings;
        c.change(settings);
        auto problem = check_lip_settings(settings);
        ASSERT_TRUE(problem) << c.key;
        EXPECT_EQ(problem->rfind("expected ", 0), 0u) << *problem;
        EXPECT_NE(problem->find(c.key), std::string::npos) << *problem;
        EXPECT_NE(problem->find(", found "), std::string::npos) << *problem;
        EXPECT_THROW(LipTrack(timeline({pause(100)}), settings, FrameClock{25}),
                     std::invalid_argument)
            << c.key;
    }
}

TEST(LipTrack, RefusesOverlappingShapes) {
    Timeline<MouthShape> shapes;
    shapes.push_back({0, ms(100)}, MouthShape{});
    shapes.push_back({ms(90), ms(200)}, MouthShape{});
    EXPECT_THROW(LipTrack(shapes, LipSettings{}, FrameClock{25}), std::invalid_argument);
    EXPECT_THROW(LipTrack(timeline({pause(100)}), LipSettings{}, FrameClock{0}),
                 std::invalid_argument);
}

TEST(LipTrack, BilabialsCloseInCvSyllables) {
    const LipSettings settings;
    auto shapes = timeline(
        {pause(300), p(80), aa(180), p(40), aa(160), p(25), ii(150), p(90), uu(200), pause(300)});
    for (int fps : {25, 30, 60}) {
        Sampled out = sample_all(shapes, settings, fps);
        expect_every_bilabial_closes(shapes, out, fps, settings.closure_margin, "CV");
        // The vowels in between are open: closure is not true of every frame.
        std::size_t open = 0;
        for (const LipFrame& v : out.frames)
            open += v[at(4)] + v[at(5)] < 0 ? 1 : 0;
        EXPECT_GT(open, out.frames.size() / 3) << fps;
    }
}

TEST(LipTrack, TenMillisecondBilabialBetweenFramesCloses) {
    const LipSettings settings;
    // At 25 fps frames fall at 0, 40, 80, ... ms: the p at [250, 260) ms contains none.
    auto shapes = timeline({pause(200), aa(50), p(10), aa(190), pause(300)});
    Sampled out = sample_all(shapes, settings, 25);
    expect_every_bilabial_closes(shapes, out, 25, settings.closure_margin, "10 ms p");
    // The one frame within a frame before it is the frame at 240 ms (frame 6).
    EXPECT_TRUE(closed(out.frames[6], settings.closure_margin));
    EXPECT_LT(out.frames[6][at(3)], 1000);
    // Without a lead the same frame (at most one frame before the phone) is still chosen.
    LipSettings no_lead;
    no_lead.lead_frames = 0;
    Sampled plain = sample_all(shapes, no_lead, 25);
    expect_every_bilabial_closes(shapes, plain, 25, no_lead.closure_margin, "10 ms p, no lead");
}

TEST(LipTrack, ZeroLengthFinalStopCloses) {
    const LipSettings settings;
    // espeak-ng gives Cantonese final stops 0 ms: "sap" = s, a, p of 0 ms, then silence.
    auto shapes = timeline({pause(200), s(73), aa(132), p(0), pause(300), aa(150), pause(200)});
    for (int fps : {25, 60}) {
        Sampled out = sample_all(shapes, settings, fps);
        expect_every_bilabial_closes(shapes, out, fps, settings.closure_margin, "0 ms -p");
    }
}

TEST(LipTrack, FinalBilabialHoldsClosureIntoTheGap) {
    LipSettings settings;
    // "aap" and a short gap, then the next syllable: p at [300, 340) ms, gap [340, 420) ms.
    auto shapes = timeline({pause(100), aa(200), p(40), pause(80), aa(200), pause(200)});
    const int fps = 25;
    // The frame that shows the gap's start: the first frame at or after 340 ms less the lead.
    const std::int64_t gap_frame = (340 - 40 + 39) / 40;
    Sampled out = sample_all(shapes, settings, fps);
    EXPECT_TRUE(closed(out.frames[gap_frame], settings.closure_margin));
    expect_every_bilabial_closes(shapes, out, fps, settings.closure_margin, "-ap");
    // Without the hold that frame opens towards the next vowel: the rule is what shuts it.
    settings.final_closure_hold_frames = 0;
    Sampled released = sample_all(shapes, settings, fps);
    EXPECT_FALSE(closed(released.frames[gap_frame], settings.closure_margin));
}

TEST(LipTrack, BilabialAfterAGapClosesForTwoFrames) {
    const LipSettings settings;
    // A 40 ms stop gap and a 30 ms p: 70 ms together, so two frames of closure.
    auto shapes = timeline({pause(200), aa(150), pause(40), p(30), aa(180), pause(200)});
    for (int fps : {25, 60}) {
        Sampled out = sample_all(shapes, settings, fps);
        const Ticks gap = ms(350), end = ms(420);
        int n = 0;
        for (std::size_t k = 0; k < out.frames.size(); ++k)
            if (frame_near(static_cast<std::int64_t>(k), fps, gap, end) &&
                closed(out.frames[k], settings.closure_margin))
                ++n;
        EXPECT_GE(n, 2) << fps;
    }
}

TEST(LipTrack, FastSpeechClosesEveryBilabial) {
    const LipSettings settings;
    for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
        auto shapes = timeline(fast_speech(seed, 120));
        for (int fps : {25, 60}) {
            Sampled out = sample_all(shapes, settings, fps);
            expect_every_bilabial_closes(shapes, out, fps, settings.closure_margin,
                                         "seed " + std::to_string(seed));
        }
    }
}

TEST(LipTrack, ClosureSurvivesRoundingToWholeUnits) {
    const LipSettings settings;
    auto shapes = timeline(fast_speech(9, 80));
    Sampled out = sample_all(shapes, settings, 25);
    for (const Timed<MouthShape>& shape : shapes) {
        if (shape.value.phone_class != PhoneClass::bilabial) continue;
        bool found = false;
        for (std::size_t k = 0; k < out.frames.size() && !found; ++k) {
            const LipFrame& v = out.frames[k];
            found = frame_near(static_cast<std::int64_t>(k), 25, shape.start(), shape.end()) &&
                    static_cast<double>(std::lround(v[at(4)]) + std::lround(v[at(5)])) >=
                        static_cast<double>(std::lround(v[at(3)])) + settings.closure_margin;
        }
        EXPECT_TRUE(found) << shape.start();
    }
}

TEST(LipTrack, LabiodentalsBringTheLowerLipToTheTeeth) {
    const LipSettings settings;
    for (double d : {5.0, 15.0, 40.0, 90.0}) {
        // A reduced f too: half its target would not reach the teeth without the rule.
        Seg reduced = f(d);
        reduced.amplitude = 0.5;
        for (Seg middle : {f(d), reduced}) {
            auto shapes = timeline({pause(200), aa(150), middle, aa(150), pause(200)});
            for (int fps : {25, 60}) {
                Sampled out = sample_all(shapes, settings, fps);
                // Centre of the f less the lead of one frame, to the nearest frame.
                const Ticks centre = ms(350 + d / 2) - frames(1, fps);
                const std::int64_t k = FrameClock{fps}.nearest(centre);
                EXPECT_LE(out.frames[static_cast<std::size_t>(k)][at(16)],
                          settings.labiodental_push_b_max)
                    << d << " ms at " << fps << " fps, amplitude " << middle.amplitude;
            }
        }
    }
}

TEST(LipTrack, LongOpenVowelReachesTheWidestJaw) {
    const LipSettings settings;
    double widest = 0;
    for (const LipTargets& target : settings.targets)
        widest = std::max(widest, target.open_jaw);
    ASSERT_GT(widest, 0);
    // t aa t with a 300 ms aa: its middle frame opens the jaw (almost) fully.
    auto shapes = timeline({pause(200), t(60), aa(300), t(60), pause(200)});
    for (int fps : {25, 60}) {
        Sampled out = sample_all(shapes, settings, fps);
        const Ticks middle = ms(260 + 150) - frames(1, fps);
        const std::size_t k = static_cast<std::size_t>(FrameClock{fps}.nearest(middle));
        EXPECT_GE(out.frames[k][at(3)], 0.97 * widest) << fps;
        double top = 0;
        for (const LipFrame& v : out.frames)
            top = std::max(top, v[at(3)]);
        EXPECT_LE(top, widest + 1e-9);
        EXPECT_DOUBLE_EQ(top, out.frames[k][at(3)]);
        // The lips open with it: lower lip down, upper lip up.
        EXPECT_LT(out.frames[k][at(5)], -widest);
        EXPECT_LT(out.frames[k][at(4)], 0);
    }
    // A 60 ms aa in fast speech: the neighbours pull the blend back, but the vowel's apex
    // frame still opens fully (lips.vowel.apex_share 1); with the apex rule off it does not.
    auto fast = timeline({pause(200), t(40), aa(60), t(40), pause(200)});
    for (double share : {1.0, 0.0}) {
        LipSettings s = settings;
        s.vowel_apex_share = share;
        Sampled out = sample_all(fast, s, 25);
        double top = 0;
        for (const LipFrame& v : out.frames)
            top = std::max(top, v[at(3)]);
        if (share == 1.0) {
            EXPECT_DOUBLE_EQ(top, widest);
        } else {
            EXPECT_LT(top, 0.97 * widest);
            EXPECT_GT(top, 0.3 * widest);
        }
    }
}

// The frames that show a shape: frame k shows audio time (k + 1) / fps with the default lead.
std::vector<std::size_t> led_frames(const Timed<MouthShape>& shape, int fps, std::size_t n) {
    std::vector<std::size_t> out;
    for (std::size_t k = 0; k < n; ++k)
        if (frame_in(static_cast<std::int64_t>(k) + 1, fps, shape.start(), shape.end()))
            out.push_back(k);
    return out;
}

TEST(LipTrack, LongPausesAreClosedInTheMiddle) {
    const LipSettings settings;
    for (int fps : {25, 60}) {
        // Pauses of exactly 3 frames, of 5 frames and of 400 ms.
        for (Ticks length : {frames(3, fps), frames(5, fps), ms(400)}) {
            auto shapes = timeline({pause(200),
                                    aa(200),
                                    {Viseme::sil, PhoneClass::pause, length},
                                    ii(200),
                                    pause(200)});
            Sampled out = sample_all(shapes, settings, fps);
            auto frames = led_frames(shapes[2], fps, out.frames.size());
            ASSERT_GE(frames.size(), 3u);
            for (std::size_t i = 1; i + 1 < frames.size(); ++i) {
                EXPECT_TRUE(all_zero(out.frames[frames[i]])) << fps << " fps, frame " << frames[i];
                EXPECT_EQ(out.visemes[frames[i]].select1, Viseme::sil);
                EXPECT_EQ(out.visemes[frames[i]].select2, Viseme::sil);
            }
            // The first and last frames are the blend, on their way to and from the vowels.
            EXPECT_GT(out.frames[frames.front()][at(3)], 0);
            EXPECT_GT(out.frames[frames.back()][at(3)], 0);
        }
    }
}

TEST(LipTrack, AClosedPauseSeparatesWhatComesBeforeFromWhatFollows) {
    const LipSettings settings;
    for (int fps : {25, 60}) {
        const Seg gap{Viseme::sil, PhoneClass::pause, frames(3, fps)};
        auto base = timeline({pause(200), aa(200), gap, ii(200), pause(200)});
        auto other_before = timeline({pause(200), uu(200), gap, ii(200), pause(200)});
        auto other_after = timeline({pause(200), aa(200), gap, uu(200), pause(200)});
        Sampled a = sample_all(base, settings, fps);
        Sampled b = sample_all(other_before, settings, fps);
        Sampled c = sample_all(other_after, settings, fps);
        auto frames = led_frames(base[2], fps, a.frames.size());
        ASSERT_EQ(frames.size(), 3u);
        // The pause's last frame moves towards what follows only; its first frame away from
        // what came before only.
        EXPECT_EQ(a.frames[frames.back()], b.frames[frames.back()]) << fps;
        EXPECT_EQ(a.visemes[frames.back()], b.visemes[frames.back()]) << fps;
        EXPECT_EQ(a.frames[frames.front()], c.frames[frames.front()]) << fps;
        EXPECT_EQ(a.visemes[frames.front()], c.visemes[frames.front()]) << fps;
        // ... and they do move: the neighbour on their own side shows.
        EXPECT_NE(a.frames[frames.front()], b.frames[frames.front()]) << fps;
        EXPECT_NE(a.frames[frames.back()], c.frames[frames.back()]) << fps;
    }
}

TEST(LipTrack, ShortPausesKeepTheBlend) {
    const LipSettings settings;
    for (int fps : {25, 60}) {
        for (Ticks length : {frames(1, fps), frames(2, fps)}) {
            auto shapes = timeline({pause(200),
                                    aa(200),
                                    {Viseme::sil, PhoneClass::pause, length},
                                    aa(200),
                                    pause(200)});
            Sampled out = sample_all(shapes, settings, fps);
            auto frames = led_frames(shapes[2], fps, out.frames.size());
            ASSERT_FALSE(frames.empty());
            for (std::size_t k : frames) {
                const LipFrame& v = out.frames[k];
                EXPECT_GT(v[at(3)], 0.5 * settings.targets[10].open_jaw) << fps << " " << k;
                EXPECT_LT(v[at(4)] + v[at(5)], 0) << "lips apart";
                EXPECT_NE(out.visemes[k].select1, Viseme::sil);
            }
        }
    }
}

TEST(LipTrack, SpeechStartsAndEndsAtRest) {
    const LipSettings settings;
    auto shapes = timeline({pause(200), aa(200), pause(400), ii(200), pause(250)});
    for (int fps : {25, 60}) {
        Sampled out = sample_all(shapes, settings, fps);
        EXPECT_TRUE(all_zero(out.frames.front())) << fps;
        EXPECT_TRUE(all_zero(out.frames.back())) << fps;
        EXPECT_EQ(out.visemes.front(), (VisemeValue{Viseme::sil, Viseme::sil, 63}));
        // Across each closed pause the jaw only closes, then only opens: no bump.
        for (std::size_t i : {0u, 2u, 4u}) {
            auto frames = led_frames(shapes[i], fps, out.frames.size());
            std::size_t k = 0;
            while (k + 1 < frames.size() &&
                   out.frames[frames[k + 1]][at(3)] <= out.frames[frames[k]][at(3)])
                ++k;
            for (; k + 1 < frames.size(); ++k)
                EXPECT_GE(out.frames[frames[k + 1]][at(3)], out.frames[frames[k]][at(3)])
                    << fps << " fps, pause " << i << ", frame " << frames[k + 1];
        }
    }
}

// -(F4 + F5): how far apart the lips are, in MNS.
double aperture(const LipFrame& v) {
    return -(v[at(4)] + v[at(5)]);
}

TEST(LipTrack, LipsCloseTowardsABilabialAndOpenFromIt) {
    const LipSettings settings;
    for (int fps : {25, 60}) {
        for (Seg first : {pause(300), aa(200), ii(250)}) {
            auto shapes = timeline({pause(200), first, p(40), aa(220), pause(200)});
            Sampled out = sample_all(shapes, settings, fps);
            // From the middle of what comes before to the closure, the lips only close; from
            // the closure to the vowel's middle they only open.
            auto before = led_frames(shapes[1], fps, out.frames.size());
            auto after = led_frames(shapes[3], fps, out.frames.size());
            // From the widest frame of what comes before to that of the vowel after.
            auto widest_of = [&](const std::vector<std::size_t>& ks) {
                std::size_t best = ks.front();
                for (std::size_t k : ks)
                    if (aperture(out.frames[k]) > aperture(out.frames[best])) best = k;
                return best;
            };
            std::size_t from = widest_of(before), to = widest_of(after);
            std::size_t shut = from;
            while (shut < to && !closed(out.frames[shut], settings.closure_margin))
                ++shut;
            ASSERT_LT(shut, to) << fps;
            for (std::size_t k = from; k < shut; ++k)
                EXPECT_GE(aperture(out.frames[k]) + 1e-9, aperture(out.frames[k + 1]))
                    << fps << " fps, frame " << k;
            std::size_t open = shut;
            while (closed(out.frames[open + 1], settings.closure_margin))
                ++open;
            for (std::size_t k = open; k < to; ++k)
                EXPECT_LE(aperture(out.frames[k]), aperture(out.frames[k + 1]) + 1e-9)
                    << fps << " fps, frame " << k;
        }
    }
}

// The frame where F3 peaks around a lone open vowel.
std::int64_t jaw_apex(const Sampled& out) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < out.frames.size(); ++k)
        if (out.frames[k][at(3)] > out.frames[best][at(3)]) best = k;
    return static_cast<std::int64_t>(best);
}

TEST(LipTrack, TheMouthLeadsTheSoundByAtMostOneFrame) {
    // An aa whose audio apex (its centre) is at 360 ms, and one centred between frames.
    struct Case {
        int fps;
        double before, length;
    };
    for (Case c : {Case{25, 300, 120}, Case{60, 300, 130}, Case{25, 290, 90}, Case{30, 310, 70}}) {
        auto shapes = timeline({pause(c.before), aa(c.length), pause(400)});
        const Ticks centre = shapes[1].time.midpoint();
        const std::int64_t audio = FrameClock{c.fps}.nearest(centre);
        const LipSettings settings;
        std::int64_t apex = jaw_apex(sample_all(shapes, settings, c.fps));
        EXPECT_LE(apex, audio) << c.fps << ": the mouth must not lag the sound";
        EXPECT_GE(apex, audio - 1) << c.fps << ": the mouth leads by one frame at most";
        EXPECT_EQ(apex, audio - 1) << c.fps << ": the default lead is one frame";
        // The lead is really there: with no lead the apex is the audio's frame.
        LipSettings no_lead;
        no_lead.lead_frames = 0;
        EXPECT_EQ(jaw_apex(sample_all(shapes, no_lead, c.fps)), audio) << c.fps;
    }
}

TEST(LipTrack, DerivedFapsFollowTheBaseOnesInTheirOwnDirections) {
    const LipSettings settings;
    auto shapes = timeline({pause(200), ii(250), pause(100), uu(250), pause(200)});
    Sampled out = sample_all(shapes, settings, 25);
    for (const LipFrame& v : out.frames) {
        EXPECT_EQ(v[at(6)], v[at(7)]);
        EXPECT_EQ(v[at(53)], v[at(6)]);
        EXPECT_EQ(v[at(54)], v[at(7)]);
        for (int fap : {8, 9, 51, 55, 56})
            EXPECT_EQ(v[at(fap)], v[at(4)]) << fap;
        for (int fap : {10, 11})
            EXPECT_EQ(v[at(fap)], v[at(5)]) << fap;
        for (int fap : {52, 57, 58})
            EXPECT_DOUBLE_EQ(v[at(fap)], 0.5 * v[at(5)]) << fap;
        for (int fap : {13, 59, 60})
            EXPECT_EQ(v[at(fap)], v[at(12)]) << fap;
    }
    // [i] spreads: both corners outwards (+6 to the left, +7 to the right). [u] rounds: both
    // corners inwards and both lips forward.
    const LipFrame& i = out.frames[(200 + 125 - 40) / 40];
    EXPECT_GT(i[at(6)], 0);
    EXPECT_GT(i[at(7)], 0);
    EXPECT_GT(i[at(12)], 0);
    const LipFrame& u = out.frames[(550 + 125 - 40) / 40];
    EXPECT_LT(u[at(6)], 0);
    EXPECT_LT(u[at(7)], 0);
    EXPECT_GT(u[at(16)], 0);
    EXPECT_GT(u[at(17)], 0);
}

TEST(LipTrack, RoundingIsAnticipated) {
    const LipSettings settings;
    // t t u after a: the rounding shows before the u while the opening still follows the t.
    auto shapes = timeline({pause(200), aa(200), t(60), s(60), uu(200), pause(200)});
    Sampled out = sample_all(shapes, settings, 25);
    // The frame showing the middle of the s (audio 490 ms, shown at 450 ms).
    const LipFrame& v = out.frames[450 / 40];
    EXPECT_GT(v[at(17)], 0.4 * settings.targets[14].push_t_lip);
    EXPECT_LT(v[at(6)], 0);
}

// Share of viseme `y` in a FAP 1 value whose two visemes are x and y.
int share_of(const VisemeValue& v, Viseme y) {
    return v.select1 == y ? v.blend : 63 - v.blend;
}

void expect_visemes_well_formed(const Timeline<MouthShape>& shapes, const Sampled& out, int fps,
                                const std::string& what) {
    for (std::size_t k = 0; k < out.visemes.size(); ++k) {
        const VisemeValue& v = out.visemes[k];
        EXPECT_LE(viseme_number(v.select1), 14) << what;
        EXPECT_LE(viseme_number(v.select2), 14) << what;
        EXPECT_GE(v.blend, 32) << what << " frame " << k;
        EXPECT_LE(v.blend, 63) << what << " frame " << k;
    }
    // Between the (led) centres of two consecutive shapes, while the two visemes shown are
    // theirs, the share of the second never goes back.
    for (std::size_t i = 0; i + 1 < shapes.size(); ++i) {
        Viseme x = shapes[i].value.viseme, y = shapes[i + 1].value.viseme;
        if (x == y) continue;
        const Ticks from = shapes[i].time.midpoint(), to = shapes[i + 1].time.midpoint();
        int last = -1;
        for (std::size_t k = 0; k < out.visemes.size(); ++k) {
            if (!frame_in(static_cast<std::int64_t>(k) + 1, fps, from, to)) continue;
            const VisemeValue& v = out.visemes[k];
            bool pair = (v.select1 == x && v.select2 == y) || (v.select1 == y && v.select2 == x);
            if (!pair) continue;
            int share = share_of(v, y);
            EXPECT_GE(share, last) << what << ": " << viseme_info(x).key << " -> "
                                   << viseme_info(y).key << " at frame " << k;
            last = share;
        }
    }
}

TEST(LipTrack, VisemesShowTheDominantShape) {
    const LipSettings settings;
    auto shapes =
        timeline({pause(300), p(80), aa(200), t(60), ii(200), f(80), uu(200), pause(300)});
    for (int fps : {25, 60}) {
        Sampled out = sample_all(shapes, settings, fps);
        expect_visemes_well_formed(shapes, out, fps, "CV");
        // Each long vowel's middle frame shows it first.
        for (std::size_t i : {2u, 4u, 6u}) {
            auto frames = led_frames(shapes[i], fps, out.frames.size());
            ASSERT_FALSE(frames.empty());
            EXPECT_EQ(out.visemes[frames[frames.size() / 2]].select1, shapes[i].value.viseme) << i;
        }
        // Silence before speech: viseme 0.
        EXPECT_EQ(out.visemes[2].select1, Viseme::sil);
        EXPECT_EQ(out.visemes[2].blend, 63);
        // Where the FAP track closes for the p, FAP 1 shows p b m alone.
        bool shown = false;
        for (std::size_t k = 0; k < out.frames.size(); ++k)
            if (frame_near(static_cast<std::int64_t>(k), fps, shapes[1].start(), shapes[1].end()) &&
                closed(out.frames[k], settings.closure_margin))
                shown =
                    shown || (out.visemes[k].select1 == Viseme::pbm && out.visemes[k].blend == 63);
        EXPECT_TRUE(shown) << fps;
    }
}

TEST(LipTrack, VisemeBlendsMoveOneWayInFastSpeech) {
    const LipSettings settings;
    for (std::uint64_t seed : {5u, 6u, 7u}) {
        auto shapes = timeline(fast_speech(seed, 100));
        for (int fps : {25, 60}) {
            Sampled out = sample_all(shapes, settings, fps);
            expect_visemes_well_formed(shapes, out, fps, "seed " + std::to_string(seed));
        }
    }
}

TEST(LipTrack, VisemeBlendsMoveOneWayAroundVeryShortVowels) {
    const LipSettings settings;
    // Vowels of a few milliseconds between consonants that fall off faster than vowels do.
    std::vector<Seg> segs{pause(200)};
    for (double d : {1.0, 2.0, 3.0, 5.0, 8.0}) {
        for (Seg c : {t(40), s(40), {Viseme::kg, PhoneClass::tongue, ms(40)}}) {
            segs.push_back(c);
            segs.push_back(aa(d));
            segs.push_back(c);
            segs.push_back(ii(d));
        }
    }
    segs.push_back(pause(200));
    auto shapes = timeline(segs);
    for (int fps : {25, 60, 100}) {
        Sampled out = sample_all(shapes, settings, fps);
        expect_visemes_well_formed(shapes, out, fps, "short vowels");
    }
}

TEST(LipTrack, SameInputSameValuesInAnyOrder) {
    const LipSettings settings;
    auto shapes = timeline(fast_speech(11, 60));
    Sampled a = sample_all(shapes, settings, 25);
    Sampled b = sample_all(shapes, settings, 25);
    ASSERT_EQ(a.frames.size(), b.frames.size());
    EXPECT_EQ(std::memcmp(a.frames.data(), b.frames.data(), a.frames.size() * sizeof(LipFrame)), 0);
    EXPECT_EQ(a.visemes, b.visemes);
    // Backwards and jumping about, one track gives the same values.
    LipTrack track(shapes, settings, FrameClock{25});
    const std::size_t n = a.frames.size();
    for (std::size_t i = 0; i < n; ++i) {
        std::size_t k = (i % 2 == 0) ? n - 1 - i / 2 : (i * 7919) % n;
        LipFrame v;
        track.sample(static_cast<std::int64_t>(k), v);
        EXPECT_EQ(std::memcmp(v.data(), a.frames[k].data(), sizeof(LipFrame)), 0) << k;
        EXPECT_EQ(track.viseme(static_cast<std::int64_t>(k)), a.visemes[k]) << k;
    }
}

TEST(LipTrack, AmplitudeScalesTheTargets) {
    const LipSettings settings;
    auto full = timeline({pause(300), aa(400), pause(300)});
    Seg reduced = aa(400);
    reduced.amplitude = 0.7;
    auto partial = timeline({pause(300), reduced, pause(300)});
    Sampled a = sample_all(full, settings, 25);
    Sampled b = sample_all(partial, settings, 25);
    const std::size_t k = (300 + 200 - 40) / 40;
    EXPECT_NEAR(b.frames[k][at(3)], 0.7 * a.frames[k][at(3)], 1e-9);
    EXPECT_NEAR(b.frames[k][at(5)], 0.7 * a.frames[k][at(5)], 1e-9);
}

} // namespace
