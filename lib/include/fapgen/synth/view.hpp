// What `fapgen plot` and `fapgen preview` show of a stream (docs/plot.md, docs/preview.md): its
// FAP tracks frame by frame and, given its utterance, the marks the paper's Figures 2 and 3
// draw over them: each PW with its text and (P,A), its syllables with the stressed and
// falling-tone ones, the peak point measured on the stream; the pauses; and the visemes the
// phones ask for.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/stream.hpp"
#include "fapgen/synth/lips/visemes.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/time.hpp"
#include "fapgen/synth/utterance.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fapgen::synth {

// One low-level FAP (3..68) over the frames of a stream.
struct FapTrack {
    int fap = 0;
    std::vector<double> values; // per frame, in the FAP's unit; 0 where the frame leaves it
    std::vector<bool> animated; // whether frame k animates the FAP
    bool any() const;           // whether some frame does
};

struct StreamTracks {
    fap::Header header;
    std::int64_t frames = 0;    // frames read: 1 + the highest frame number
    std::vector<FapTrack> faps; // the low-level FAPs asked for, in the order asked
    // FAP 1 and FAP 2 per frame, when asked for: the frame's values, or nullopt where the
    // frame does not animate them (empty when not asked for).
    std::vector<std::optional<fap::Viseme>> visemes;
    std::vector<std::optional<fap::Expression>> expressions;

    const FapTrack* find(int fap) const; // nullptr when not asked for
    double seconds(std::int64_t frame) const {
        return static_cast<double>(frame) / header.frame_rate;
    }
};

// Called as frames are read, with the number read so far (every few thousand frames).
using ReadProgress = std::function<void(std::int64_t frames)>;

// The most frames the plot keeps of a stream: 11 hours at 25 fps.
inline constexpr std::int64_t kViewMaxFrames = 1'000'000;

// Reads every frame of `reader`, keeping the FAPs listed in `faps` (1, 2 or 3..68; repeats
// and order as given, a repeat kept once). Memory grows with the frames the stream holds,
// not with its header's count, and a frame numbered `max_frames` or beyond is refused
// ("too-many-frames") before anything is kept for it. Throws fapgen::Error on malformed
// input, as the reader does.
StreamTracks read_tracks(fap::Reader& reader, std::span<const int> faps,
                         const ReadProgress& progress = {},
                         std::int64_t max_frames = kViewMaxFrames);

struct SyllableMark {
    std::string text; // as the annotation writes it, without the stress mark: "zeoi3"
    Interval time;
    bool stressed = false;
    bool falling = false; // a falling tone of the language (ModelSettings::falling_tones)
};

struct WordMark {
    std::string text; // the PW's characters
    double pleasure = 0, arousal = 0;
    Interval span;
    std::vector<SyllableMark> syllables;
    // The syllable the paper's rules put the nod's peak on, and which rule chose it.
    std::size_t rule_syllable = 0;
    PeakRule rule = PeakRule::first;
    // The peak point measured on the stream: the frame of the head's lowest position in the
    // PW and head_pitch there in face heights (downward positive); nullopt when no frame of
    // the PW animates head_pitch.
    std::optional<std::int64_t> peak_frame;
    double peak_face_heights = 0;
    std::optional<std::size_t> peak_syllable; // the syllable that frame falls in, if any
};

struct UtteranceMarks {
    std::vector<WordMark> words;
    std::vector<Interval> pauses;   // the gaps before, between and after the syllables
    Timeline<lips::Viseme> visemes; // what the phones ask for, touching repeats merged
    Ticks end = 0;                  // end of speech
    double gain_au_per_face_height = 0;
};

// The marks of `utterance` over a stream of it at `clock` (the peak points are measured on
// `tracks`' FAP 48 when it was read, as `fapgen analyze` measures them). Phones the lip tables
// do not know warn to `warnings` and show as pauses.
UtteranceMarks mark_utterance(const Utterance& utterance, const StreamTracks& tracks,
                              FrameClock clock, const ModelSettings& settings,
                              const DiagnosticSink& warnings = {});

} // namespace fapgen::synth
