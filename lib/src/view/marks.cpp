// The stream's tracks and the utterance's marks, as the plot and the preview draw them.
#include "fapgen/synth/analysis.hpp"
#include "fapgen/synth/head/head.hpp"
#include "fapgen/synth/lips/phone_sets.hpp"
#include "fapgen/synth/view.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace fapgen::synth {

bool FapTrack::any() const {
    return std::find(animated.begin(), animated.end(), true) != animated.end();
}

const FapTrack* StreamTracks::find(int fap) const {
    for (const FapTrack& t : faps)
        if (t.fap == fap) return &t;
    return nullptr;
}

StreamTracks read_tracks(fap::Reader& reader, std::span<const int> faps,
                         const ReadProgress& progress, std::int64_t max_frames) {
    StreamTracks out;
    out.header = reader.header();
    bool want_visemes = false, want_expressions = false;
    for (int fap : faps) {
        if (fap == fap::kVisemeFap)
            want_visemes = true;
        else if (fap == fap::kExpressionFap)
            want_expressions = true;
        else if (fap >= 3 && fap <= fap::kFapCount && !out.find(fap))
            out.faps.push_back(FapTrack{fap, {}, {}});
    }
    constexpr std::int64_t kProgressEvery = 4096;
    std::int64_t read = 0;
    while (auto frame = reader.next()) {
        if (progress && ++read % kProgressEvery == 0) progress(read);
        if (frame->index < 0) continue;
        if (frame->index >= max_frames)
            throw error_at({reader.file_name(), 0, 0}, "", 1, "too-many-frames",
                           fmt::format("expected at most {} frames ({:.0f} min at {} fps) to "
                                       "draw, found frame {}",
                                       max_frames,
                                       static_cast<double>(max_frames) / out.header.frame_rate / 60,
                                       out.header.frame_rate, frame->index));
        const auto k = static_cast<std::size_t>(frame->index);
        // Grown as frames arrive: the header's count alone is no reason to allocate.
        if (frame->index >= out.frames) {
            out.frames = frame->index + 1;
            for (FapTrack& t : out.faps) {
                t.values.resize(k + 1);
                t.animated.resize(k + 1);
            }
            if (want_visemes) out.visemes.resize(k + 1);
            if (want_expressions) out.expressions.resize(k + 1);
        }
        for (FapTrack& t : out.faps) {
            t.animated[k] = frame->mask.test(t.fap);
            t.values[k] = t.animated[k] ? frame->value(t.fap) : 0.0;
        }
        if (want_visemes && frame->mask.test(fap::kVisemeFap)) out.visemes[k] = frame->viseme;
        if (want_expressions && frame->mask.test(fap::kExpressionFap))
            out.expressions[k] = frame->expression;
    }
    if (progress) progress(read);
    return out;
}

UtteranceMarks mark_utterance(const Utterance& utterance, const StreamTracks& tracks,
                              FrameClock clock, const ModelSettings& settings,
                              const DiagnosticSink& warnings) {
    UtteranceMarks out;
    out.end = utterance.end;
    out.gain_au_per_face_height = settings.gain_au_per_face_height;
    const std::string& falling = settings.falling_tones(utterance.language);

    std::vector<std::optional<double>> head_pitch;
    if (const FapTrack* pitch = tracks.find(fap::kHeadPitchFap)) {
        head_pitch.resize(pitch->values.size());
        for (std::size_t k = 0; k < head_pitch.size(); ++k)
            if (pitch->animated[k]) head_pitch[k] = pitch->values[k];
    }
    const StreamAnalysis analysis =
        analyze_head(utterance.words, head_pitch, clock, settings, utterance.language);

    Ticks previous_end = 0;
    for (std::size_t w = 0; w < utterance.words.size(); ++w) {
        const TimedWord& timed = utterance.words[w];
        const WordMeasure& measure = analysis.words[w];
        WordMark mark;
        mark.text = timed.word.text;
        mark.pleasure = timed.word.pleasure;
        mark.arousal = timed.word.arousal;
        mark.span = timed.span();
        for (std::size_t s = 0; s < timed.syllables.size(); ++s) {
            const Syllable& syllable = timed.word.syllables[s];
            const Interval time = timed.syllables[s];
            mark.syllables.push_back(
                {syllable.text, time, syllable.stressed, is_falling(syllable, falling)});
            if (time.start > previous_end) out.pauses.push_back({previous_end, time.start});
            previous_end = std::max(previous_end, time.end);
        }
        mark.rule_syllable = measure.rule_choice.syllable;
        mark.rule = measure.rule_choice.rule;
        if (measure.frames > 0) {
            mark.peak_frame = measure.peak_frame;
            mark.peak_face_heights = measure.lowest;
            mark.peak_syllable = measure.peak_syllable;
        }
        out.words.push_back(std::move(mark));
    }
    if (utterance.end > previous_end) out.pauses.push_back({previous_end, utterance.end});

    const Timeline<lips::MouthShape> shapes =
        lips::mouth_shapes(utterance, lips::choose_phone_set(utterance), warnings, false);
    for (const Timed<lips::MouthShape>& shape : shapes) {
        if (!out.visemes.empty() && out.visemes.back().value == shape.value.viseme &&
            out.visemes.back().end() == shape.start()) {
            out.visemes[out.visemes.size() - 1].time.end = shape.end();
            continue;
        }
        out.visemes.push_back(shape.time, shape.value.viseme);
    }
    return out;
}

} // namespace fapgen::synth
