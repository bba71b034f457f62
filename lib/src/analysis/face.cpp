// `fapgen analyze`, the living face: the blinks on FAPs 19-22 and the brow raises on FAPs 31-36,
// read from the stream and placed against the PWs, pauses and stressed syllables
// (docs/analyze.md, "Blinks and brows").
#include "fapgen/synth/analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fapgen::synth {
namespace {

constexpr std::array<BlinkPlaceInfo, 4> kPlaces{{
    {BlinkPlace::pause, "pause", "in a pause"},
    {BlinkPlace::boundary, "boundary", "at a PW boundary"},
    {BlinkPlace::stressed, "stressed", "on a stressed syllable"},
    {BlinkPlace::other, "other", "elsewhere"},
}};

// The silences and boundaries between PWs, and the stressed syllables.
struct SpeechMap {
    std::vector<Interval> pauses;
    std::vector<Ticks> boundaries;
    std::vector<Interval> stressed;
};

SpeechMap map_speech(const Utterance& u, Ticks stream_end, Ticks pause_min) {
    SpeechMap m;
    Ticks previous = 0;
    bool first = true;
    for (const TimedWord& w : u.words) {
        const Ticks start = w.syllables.front().start;
        if (start - previous >= pause_min)
            m.pauses.push_back({previous, start});
        else if (!first)
            m.boundaries.push_back(previous + (start - previous) / 2);
        for (std::size_t i = 0; i < w.syllables.size(); ++i)
            if (w.word.syllables[i].stressed) m.stressed.push_back(w.syllables[i]);
        previous = w.syllables.back().end;
        first = false;
    }
    const Ticks end = std::max(stream_end, u.end);
    if (!u.words.empty() && end - previous >= pause_min) m.pauses.push_back({previous, end});
    return m;
}

BlinkPlace place_of(const SpeechMap& m, Ticks t) {
    const Ticks w = kBlinkPlaceWindow;
    for (const Interval& p : m.pauses)
        if (p.start - w <= t && t < p.end + w) return BlinkPlace::pause;
    for (Ticks b : m.boundaries)
        if (b - w <= t && t <= b + w) return BlinkPlace::boundary;
    for (const Interval& s : m.stressed)
        if (s.start - w <= t && t < s.end) return BlinkPlace::stressed;
    return BlinkPlace::other;
}

// The PW and syllable whose time holds t.
std::optional<std::pair<std::size_t, std::size_t>> syllable_at(const Utterance& u, Ticks t) {
    auto word =
        std::upper_bound(u.words.begin(), u.words.end(), t,
                         [](Ticks x, const TimedWord& w) { return x < w.syllables.front().start; });
    if (word == u.words.begin()) return std::nullopt;
    --word;
    for (std::size_t i = 0; i < word->syllables.size(); ++i)
        if (word->syllables[i].contains(t))
            return std::pair{static_cast<std::size_t>(word - u.words.begin()), i};
    return std::nullopt;
}

} // namespace

std::span<const BlinkPlaceInfo> blink_place_table() {
    return kPlaces;
}
const BlinkPlaceInfo& blink_place_info(BlinkPlace place) {
    return kPlaces[static_cast<std::size_t>(place)];
}

LidsBrowsFrame lids_brows_frame(const fap::Frame& frame) {
    LidsBrowsFrame f;
    auto at = [&](int fap) { return frame.mask.test(fap) ? frame.value(fap) : 0.0; };
    for (int fap = 19; fap <= 22; ++fap)
        f.lids = f.lids || frame.mask.test(fap);
    f.closure_left = at(19) + at(21);
    f.closure_right = at(20) + at(22);
    double sum = 0;
    for (int fap = 31; fap <= 36; ++fap) {
        f.brows = f.brows || frame.mask.test(fap);
        sum += at(fap);
    }
    f.brow_raise = sum / 6;
    return f;
}

FaceAnalysis analyze_face(const Utterance& utterance, const std::vector<LidsBrowsFrame>& frames,
                          FrameClock clock, const ModelSettings& settings) {
    FaceAnalysis a;
    const auto count = static_cast<std::int64_t>(frames.size());
    a.minutes = static_cast<double>(count) / clock.fps / 60;
    const Ticks pause_min =
        std::llround(settings.blink.pause_min_ms * static_cast<double>(kTicksPerMillisecond));
    const SpeechMap speech = map_speech(utterance, clock.time_of(count), pause_min);
    for (const TimedWord& w : utterance.words)
        for (const Syllable& s : w.word.syllables)
            a.stressed_syllables += s.stressed ? 1 : 0;

    auto closure = [](const LidsBrowsFrame& f) {
        return std::min(f.closure_left, f.closure_right);
    };
    auto any_closed = [](const LidsBrowsFrame& f) {
        return f.closure_left > 0 || f.closure_right > 0;
    };
    for (std::int64_t k = 0; k < count;) {
        const LidsBrowsFrame& f = frames[static_cast<std::size_t>(k)];
        a.lid_frames += f.lids ? 1 : 0;
        a.brow_frames += f.brows ? 1 : 0;
        if (!any_closed(f)) {
            ++k;
            continue;
        }
        BlinkMeasure b;
        b.first_frame = k;
        std::int64_t deepest = k;
        for (; k < count && any_closed(frames[static_cast<std::size_t>(k)]); ++k) {
            const LidsBrowsFrame& g = frames[static_cast<std::size_t>(k)];
            if (k > b.first_frame) {
                a.lid_frames += g.lids ? 1 : 0;
                a.brow_frames += g.brows ? 1 : 0;
            }
            const double c = closure(g);
            if (c > b.closure) {
                b.closure = c;
                deepest = k;
            }
            if (c >= kClosedEye) {
                if (b.closed_first < 0) b.closed_first = k;
                b.closed_last = k;
            }
        }
        b.last_frame = k - 1;
        b.time = b.closes_fully()
                     ? (clock.time_of(b.closed_first) + clock.time_of(b.closed_last)) / 2
                     : clock.time_of(deepest);
        b.place = place_of(speech, b.time);
        if (auto s = syllable_at(utterance, b.time)) b.word = s->first;
        a.blink_places[static_cast<std::size_t>(b.place)] += 1;
        a.blinks_closed += b.closes_fully() ? 1 : 0;
        if (!a.blinks.empty()) {
            const double gap = static_cast<double>(b.time - a.blinks.back().time) / kTicksPerSecond;
            if (!a.smallest_gap || gap < *a.smallest_gap) {
                a.smallest_gap = gap;
                a.smallest_gap_blink = a.blinks.size();
            }
        }
        a.blinks.push_back(b);
    }

    for (std::int64_t k = 0; k < count;) {
        if (frames[static_cast<std::size_t>(k)].brow_raise <= 0) {
            ++k;
            continue;
        }
        BrowRaiseMeasure r;
        r.first_frame = k;
        for (; k < count && frames[static_cast<std::size_t>(k)].brow_raise > 0; ++k)
            if (frames[static_cast<std::size_t>(k)].brow_raise > r.peak) {
                r.peak = frames[static_cast<std::size_t>(k)].brow_raise;
                r.peak_frame = k;
            }
        r.last_frame = k - 1;
        if (auto s = syllable_at(utterance, clock.time_of(r.peak_frame))) {
            r.word = s->first;
            r.syllable = s->second;
            const TimedWord& w = utterance.words[s->first];
            r.stressed = w.word.syllables[s->second].stressed;
            r.arousal = w.word.arousal;
            r.starts_before = clock.frame_before(r.first_frame, w.syllables[s->second].start);
            a.raises_in_syllable += 1;
            a.raises_on_stressed += r.stressed ? 1 : 0;
            a.raises_starting_before += r.starts_before ? 1 : 0;
        }
        a.raises.push_back(r);
    }
    return a;
}

} // namespace fapgen::synth
