// Builders for the synth tests: PWs and timed utterances without files.
#pragma once

#include "fapgen/synth/head/head.hpp"
#include "fapgen/synth/pipeline.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace fapgen::synth::testing {

inline std::vector<ProsodicWord> parse_pw(const std::string& text,
                                          Language language = Language::yue,
                                          const ModelSettings& settings = {}) {
    std::istringstream in(text);
    return read_annotation(in, "test.pw", language, settings);
}

// A small deterministic generator of plausible utterances.
struct UtteranceGenerator {
    UniformSource uniform{12345};
    int between(int lo, int hi) { return lo + static_cast<int>(uniform.next() * (hi - lo + 1)); }

    // `count` PWs with the given (P,A), 1-6 syllables of 120-350 ms, random tones and stress,
    // and pauses of 0 or 50-600 ms between PWs.
    std::vector<TimedWord> make(std::size_t count, const std::vector<std::pair<double, double>>& pa,
                                std::size_t first_index = 0) {
        std::vector<TimedWord> words;
        Ticks t = 3 * kTicksPerSecond / 10;
        for (std::size_t i = 0; i < count; ++i) {
            TimedWord w;
            w.word.index = first_index + i;
            w.word.text = "PW";
            w.word.where = {"generated.pw", i + 1, 1};
            auto [p, a] = pa[i % pa.size()];
            w.word.pleasure = p;
            w.word.arousal = a;
            int syllables = between(1, 6);
            int stressed = uniform.next() < 0.2 ? between(0, syllables - 1) : -1;
            for (int s = 0; s < syllables; ++s) {
                Syllable syl;
                syl.tone = between(1, 6);
                syl.base = "ba";
                syl.text = "ba" + std::to_string(syl.tone);
                syl.stressed = s == stressed;
                syl.column = static_cast<std::size_t>(s + 1);
                w.word.syllables.push_back(syl);
                Ticks d = between(120, 350) * kTicksPerMillisecond;
                w.syllables.push_back({t, t + d});
                t += d;
            }
            words.push_back(std::move(w));
            if (uniform.next() < 0.4) t += between(50, 600) * kTicksPerMillisecond;
        }
        return words;
    }
};

struct Synthesized {
    std::vector<fap::Frame> frames;
    std::vector<Nod> nods;
    std::vector<std::optional<double>> head_pitch;
    std::int64_t frame_count = 0;
    std::size_t warnings = 0;
};

// The head layer's settings in a test.
struct HeadOptions {
    HeadMode mode = HeadMode::prosodic;
    Language language = Language::yue;
    int fps = 25;
    std::uint64_t seed = 1;
};

// The utterance of timed words that ends 0.4 s after its last syllable.
inline Utterance utterance_of(const std::vector<TimedWord>& words,
                              Language language = Language::yue) {
    Utterance u;
    u.language = language;
    u.words = words;
    u.end = words.back().span().end + 4 * kTicksPerSecond / 10;
    return u;
}

// The stream of the head layer alone over the words.
inline Synthesized synthesize(const std::vector<TimedWord>& words, const ModelSettings& settings,
                              HeadOptions options = {}) {
    Synthesized out;
    Utterance u = utterance_of(words, options.language);
    SynthesisOptions so;
    so.fps = options.fps;
    so.seed = options.seed;
    so.layers = {{find_layer("head"), std::string(head_mode_info(options.mode).key)}};
    Face face(u, settings, so, [&](const Diagnostic&) { ++out.warnings; });
    out.frame_count = face.frame_count();
    face.render([&](const fap::Frame& f) { out.frames.push_back(f); });
    if (const auto* head = dynamic_cast<const HeadLayerTrack*>(face.track("head")))
        out.nods = head->nods();
    for (const fap::Frame& f : out.frames)
        out.head_pitch.push_back(f.mask.test(fap::kHeadPitchFap)
                                     ? std::optional(f.value(fap::kHeadPitchFap))
                                     : std::nullopt);
    return out;
}

// The slope bound over a whole stream: max over PWs of Amp·2π/duration, per frame, in AU.
inline double step_bound_au(const std::vector<Nod>& nods, double gain, int fps) {
    double bound = 0;
    for (const Nod& n : nods)
        bound = std::max(bound, n.max_slope);
    return bound * gain / fps;
}

} // namespace fapgen::synth::testing
