// `fapgen analyze`, the lips: what each syllable's phones ask of the mouth, and what the stream
// shows over the syllable's frames (docs/analyze.md, "Lips").
#include "fapgen/synth/analysis.hpp"
#include "fapgen/synth/lips/coarticulation.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace fapgen::synth {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

// Frame k shows the phones' time (k + lead) / fps. These find frames by that shown time,
// splitting t * fps / ticks into its whole and fractional parts so that whole-frame times stay
// exact whatever the lead.
struct ShownClock {
    FrameClock clock;
    double lead = 0;

    double frames_from(Ticks t, std::int64_t& whole) const {
        const std::int64_t scaled = t * clock.fps;
        whole = floor_div(scaled, kTicksPerSecond);
        return static_cast<double>(scaled - whole * kTicksPerSecond) / kTicksPerSecond - lead;
    }
    // The first frame whose shown time is at or after t.
    std::int64_t first_at_or_after(Ticks t) const {
        std::int64_t whole = 0;
        double rest = frames_from(t, whole);
        return whole + static_cast<std::int64_t>(std::ceil(rest));
    }
    // The frame whose shown time is nearest t (ties to the later frame).
    std::int64_t nearest(Ticks t) const {
        std::int64_t whole = 0;
        double rest = frames_from(t, whole);
        return whole + static_cast<std::int64_t>(std::floor(rest + 0.5));
    }
    // The last frame whose own time k / fps is at or before t.
    std::int64_t last_at_or_before(Ticks t) const {
        return floor_div(t * clock.fps, kTicksPerSecond);
    }
};

bool closes_lips(const MouthFrame& m, double margin) {
    if (m.lips && -m.opening() >= margin) return true;
    return m.viseme == lips::Viseme::pbm;
}

// The mouth at rest: no gap between the lips, or FAP 1 showing silence or p b m.
bool mouth_closed(const MouthFrame& m) {
    if (m.lips && m.opening() > 0) return false;
    if (m.viseme && *m.viseme != lips::Viseme::sil && *m.viseme != lips::Viseme::pbm) return false;
    return true;
}

} // namespace

MouthFrame mouth_frame(const fap::Frame& frame) {
    MouthFrame m;
    for (int fap : {3, 4, 5})
        if (frame.mask.test(fap)) m.lips = true;
    if (m.lips) {
        if (frame.mask.test(3)) m.open_jaw = frame.value(3);
        if (frame.mask.test(4)) m.lower_t_midlip = frame.value(4);
        if (frame.mask.test(5)) m.raise_b_midlip = frame.value(5);
    }
    if (frame.mask.test(fap::kVisemeFap)) {
        const int select = frame.viseme.blend >= 32 ? frame.viseme.select1 : frame.viseme.select2;
        if (select >= 0 && select < static_cast<int>(lips::kVisemeCount))
            m.viseme = static_cast<lips::Viseme>(select);
    }
    return m;
}

LipAnalysis analyze_lips(const Utterance& utterance, const std::vector<MouthFrame>& mouth,
                         FrameClock clock, const ModelSettings& settings, lips::PhoneSet set,
                         const DiagnosticSink& warnings) {
    LipAnalysis result;
    result.phone_set = set;
    result.closure_margin = settings.lips.closure_margin;
    const ShownClock shown{clock, settings.lips.lead_frames};
    const auto frame_count = static_cast<std::int64_t>(mouth.size());
    for (const MouthFrame& m : mouth) {
        result.lip_frames += m.lips ? 1 : 0;
        result.viseme_frames += m.viseme ? 1 : 0;
    }
    auto at = [&](std::int64_t k) -> const MouthFrame* {
        return k >= 0 && k < frame_count ? &mouth[static_cast<std::size_t>(k)] : nullptr;
    };

    for (std::size_t w = 0; w < utterance.words.size(); ++w) {
        const TimedWord& word = utterance.words[w];
        for (std::size_t i = 0; i < word.syllables.size(); ++i) {
            SyllableLips s;
            s.word_index = w;
            s.syllable = i;
            s.utterance_syllable = result.syllables.size();
            s.time = word.syllables[i];
            s.first_frame = std::max<std::int64_t>(0, shown.first_at_or_after(s.time.start));
            s.last_frame = shown.first_at_or_after(s.time.end) - 1;
            if (s.last_frame < s.first_frame)
                s.first_frame = s.last_frame =
                    std::max<std::int64_t>(0, shown.nearest(s.time.midpoint()));
            for (std::int64_t k = s.first_frame; k <= s.last_frame; ++k) {
                const MouthFrame* m = at(k);
                if (!m) break;
                if (m->lips) {
                    ++s.lip_frames;
                    if (!s.opening || m->opening() > *s.opening) {
                        s.opening = m->opening();
                        s.opening_frame = k;
                    }
                }
                if (m->viseme && (s.shown.empty() || s.shown.back() != *m->viseme))
                    s.shown.push_back(*m->viseme);
            }
            result.syllables.push_back(std::move(s));
        }
    }

    const Timeline<lips::MouthShape> shapes = lips::mouth_shapes(utterance, set, warnings, false);
    std::size_t last_bilabial_phone = lips::MouthShape::kNoPhone;
    for (std::size_t n = 0; n < shapes.size(); ++n) {
        const Timed<lips::MouthShape>& shape = shapes[n];
        if (shape.value.phone_class == lips::PhoneClass::pause) {
            PauseLips p;
            p.time = shape.time;
            p.first_frame = std::max<std::int64_t>(0, shown.first_at_or_after(p.time.start));
            // A final pause runs on to the end of the stream, as the lip layer closes it.
            p.last_frame =
                n + 1 == shapes.size() ? frame_count - 1 : shown.first_at_or_after(p.time.end) - 1;
            if (p.last_frame - p.first_frame + 1 < settings.lips.closed_pause_min_frames) continue;
            // Syllables are in time order: the last one starting before the pause, the first
            // one ending after it.
            const auto& syl = result.syllables;
            auto after = std::partition_point(syl.begin(), syl.end(), [&](const SyllableLips& s) {
                return s.time.start < p.time.start;
            });
            if (after != syl.begin()) p.after = std::prev(after)->utterance_syllable;
            auto before = std::partition_point(syl.begin(), syl.end(), [&](const SyllableLips& s) {
                return s.time.end <= p.time.end;
            });
            if (before != syl.end()) p.before = before->utterance_syllable;
            std::vector<std::int64_t> carrying;
            for (std::int64_t k = p.first_frame; k <= p.last_frame && k < frame_count; ++k)
                if (mouth[static_cast<std::size_t>(k)].any()) carrying.push_back(k);
            if (!carrying.empty()) {
                p.measured = true;
                p.middle_frame = carrying[(carrying.size() - 1) / 2];
                const MouthFrame& m = mouth[static_cast<std::size_t>(p.middle_frame)];
                if (m.lips) p.opening = m.opening();
                p.viseme = m.viseme;
                p.closed = mouth_closed(m);
                ++result.pauses_measured;
                result.pauses_closed += p.closed ? 1 : 0;
            }
            result.pauses.push_back(p);
            continue;
        }
        if (shape.value.phone == lips::MouthShape::kNoPhone) continue;
        const Phone& phone = utterance.phones[shape.value.phone].value;
        if (phone.syllable >= result.syllables.size()) continue;
        SyllableLips& s = result.syllables[phone.syllable];
        if (!s.visemes.empty() && s.visemes.back().viseme == shape.value.viseme &&
            s.visemes.back().time.end == shape.time.start)
            s.visemes.back().time.end = shape.time.end;
        else
            s.visemes.push_back({shape.value.viseme, shape.time});
        if (shape.value.phone_class != lips::PhoneClass::bilabial) continue;
        if (shape.value.phone == last_bilabial_phone && !s.bilabials.empty()) {
            s.bilabials.back().time.end = shape.time.end; // a later step of the same phone
            continue;
        }
        last_bilabial_phone = shape.value.phone;
        s.bilabials.push_back({phone.label, shape.time});
    }

    // Closure is checked once every bilabial has its whole time.
    for (SyllableLips& s : result.syllables) {
        for (BilabialMeasure& b : s.bilabials) {
            // The lip layer closes a frame that shows the phone or the frame before it, `lead`
            // frames early; a stream without a lead closes within the phone's own time.
            b.first_frame = std::max<std::int64_t>(0, shown.first_at_or_after(b.time.start) - 1);
            b.last_frame = shown.last_at_or_before(b.time.end);
            for (std::int64_t k = b.first_frame; k <= b.last_frame; ++k) {
                const MouthFrame* m = at(k);
                if (!m) break;
                if (closes_lips(*m, result.closure_margin)) {
                    b.closed = true;
                    b.closed_frame = k;
                    break;
                }
            }
            ++result.bilabials;
            result.bilabials_closed += b.closed ? 1 : 0;
        }
    }
    return result;
}

} // namespace fapgen::synth
