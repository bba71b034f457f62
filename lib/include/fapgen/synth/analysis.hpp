// The paper's Section 4 as a measurement: per PW, the amplitude, average position and peak
// point of head_pitch, and Table 3- and Table 4-like summaries (`fapgen analyze`); and the lips
// measured against the phones: per syllable its visemes, its mouth opening and whether its
// bilabials close, and whether the long pauses close the mouth (docs/analyze.md, "Lips"); and
// the living face: the blinks on FAPs 19-22 and the brow raises on 31-36 against the PWs
// (docs/analyze.md, "Blinks and brows"), and the expression per PW (docs/analyze.md,
// "Expression").
#pragma once

#include "fapgen/fap/stream.hpp"
#include "fapgen/synth/face_expression.hpp"
#include "fapgen/synth/head/head.hpp"
#include "fapgen/synth/lips/phone_sets.hpp"
#include "fapgen/synth/lips/visemes.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/utterance.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace fapgen::synth {

struct WordMeasure {
    std::size_t word_index = 0;
    double pleasure = 0, arousal = 0;
    Interval span;
    std::size_t frames = 0; // frames in the PW that animate head_pitch
    // In face heights (head_pitch / gain), downward positive; meaningful when frames > 0.
    double highest = 0;                       // min of y: the head's highest position
    double lowest = 0;                        // max of y: the head's lowest position
    double amplitude = 0;                     // lowest - highest, as the paper measures it
    double average = 0;                       // mean of y
    std::int64_t peak_frame = 0;              // frame of the lowest position (middle of a tie)
    std::optional<std::size_t> peak_syllable; // the syllable the peak frame falls in, if any
    PeakRule peak_class = PeakRule::other;    // what Table 4 calls that syllable
    PeakChoice rule_choice;                   // what the paper's rules choose
    bool peak_on_rule_syllable = false;
    // Eq. 1 read back: lowest - Avg(P,A), the sine's amplitude, and whether it lies in the
    // Table 5 range of the PW's (P,A) (allowing half an AU of rounding).
    double nod_amp = 0;
    Expressivity model;
    bool nod_amp_in_range = false;
};

struct ExpressivityGroup {
    double pleasure = 0, arousal = 0;
    std::size_t count = 0;
    double amplitude_mean = 0, amplitude_std = 0;
    double average_mean = 0, average_std = 0;
};

struct StreamAnalysis {
    std::vector<WordMeasure> words;
    std::vector<ExpressivityGroup> groups;    // Table 3: by (P,A), in increasing (P,A)
    std::array<std::size_t, 4> peak_counts{}; // Table 4: by PeakRule
    std::size_t peaks_on_rule_syllable = 0;
    std::size_t peaks_in_range = 0;
    // Largest frame-to-frame step of head_pitch (AU) and the slope bound computed from
    // the measured nods: max over PWs of nod_amp · 2π/duration · gain / fps.
    double max_step_au = 0;
    std::int64_t max_step_frame = 0; // the later frame of that step
    double step_bound_au = 0;
};

// `head_pitch[k]` is frame k's head_pitch in AU, or nullopt where the frame does not animate it.
StreamAnalysis analyze_head(const std::vector<TimedWord>& words,
                            const std::vector<std::optional<double>>& head_pitch, FrameClock clock,
                            const ModelSettings& settings, Language language);

// ------------------------------------------------------------------------------------- lips

// What one frame of a stream shows of the mouth: the three FAPs of the opening and FAP 1's
// dominant viseme, all analyze_lips keeps of a frame.
struct MouthFrame {
    bool lips = false; // animates FAP 3, 4 or 5 (a FAP masked off counts as 0, the neutral)
    double open_jaw = 0, lower_t_midlip = 0, raise_b_midlip = 0; // FAPs 3, 4, 5, MNS units
    // FAP 1's dominant viseme: select1 when blend >= 32 (at least half of it shown), else
    // select2; nullopt when the frame does not animate FAP 1 or that select is not 0-14.
    std::optional<lips::Viseme> viseme;

    // Inner-lip opening, MNS: FAP 3 - FAP 4 - FAP 5. 0 is the neutral mouth (lips in
    // contact), positive open, negative pressed; the bilabial closure rule is
    // opening <= -closure_margin.
    double opening() const { return open_jaw - lower_t_midlip - raise_b_midlip; }
    bool any() const { return lips || viseme.has_value(); }
};

// The mouth of a stream frame.
MouthFrame mouth_frame(const fap::Frame& frame);

// A viseme the phones ask for, over its time.
struct VisemeSpan {
    lips::Viseme viseme = lips::Viseme::sil;
    Interval time;
};

// A p, b or m and whether the stream closes the lips for it.
struct BilabialMeasure {
    std::string phone; // the phone's label
    Interval time;
    // The frames searched: from 1 + lead frames before the phone's start to its end, inclusive.
    std::int64_t first_frame = 0, last_frame = -1;
    bool closed = false;
    std::int64_t closed_frame = -1; // the first closing frame, when closed
};

struct SyllableLips {
    std::size_t word_index = 0;         // the PW, from 0
    std::size_t syllable = 0;           // within the PW, from 0
    std::size_t utterance_syllable = 0; // over the utterance, from 0
    Interval time;
    std::vector<VisemeSpan> visemes; // what its phones show, touching repeats merged
    // The frames that show it: those whose shown time (k + lead) / fps lies in it, else the
    // one nearest its middle.
    std::int64_t first_frame = 0, last_frame = -1;
    std::size_t lip_frames = 0;    // of those, how many animate FAPs 3-5
    std::optional<double> opening; // max opening over them (MNS), when lip_frames > 0
    std::int64_t opening_frame = -1;
    std::vector<lips::Viseme> shown; // FAP 1's dominant visemes over them, repeats merged
    std::vector<BilabialMeasure> bilabials;
    bool bilabials_closed() const {
        for (const BilabialMeasure& b : bilabials)
            if (!b.closed) return false;
        return true;
    }
};

// A pause the lip rules close: at least closed_pause_min_frames frames show it.
struct PauseLips {
    Interval time;
    std::int64_t first_frame = 0, last_frame = -1; // a final pause runs to the last frame
    std::optional<std::size_t> after, before;      // the syllables around it (utterance index)
    bool measured = false;                         // some frame of it animates the lips or FAP 1
    std::int64_t middle_frame = -1;                // the middle one of those frames
    bool closed = false;                // opening <= 0, or a dominant viseme sil or pbm there
    std::optional<double> opening;      // at the middle frame, when it animates FAPs 3-5
    std::optional<lips::Viseme> viseme; // at the middle frame, when it animates FAP 1
};

struct LipAnalysis {
    lips::PhoneSet phone_set = lips::PhoneSet::jyutping;
    std::size_t lip_frames = 0, viseme_frames = 0; // frames animating FAPs 3-5, FAP 1
    double closure_margin = 0;
    std::vector<SyllableLips> syllables; // in utterance order
    std::vector<PauseLips> pauses;
    std::size_t bilabials = 0, bilabials_closed = 0;
    std::size_t pauses_measured = 0, pauses_closed = 0;
    bool animated() const { return lip_frames + viseme_frames > 0; }
};

// Measures the lips of a stream against the utterance's phones, read through `set`'s tables
// as the lip layer reads them (mouth_shapes; unknown phones warn to `warnings`). `mouth[k]` is
// frame k of the stream; frames past its end count as not animated. Frame k shows the phones'
// time (k + settings.lips.lead_frames) / fps, as the lip layer leads the sound.
LipAnalysis analyze_lips(const Utterance& utterance, const std::vector<MouthFrame>& mouth,
                         FrameClock clock, const ModelSettings& settings, lips::PhoneSet set,
                         const DiagnosticSink& warnings = {});

// ------------------------------------------------------------------------ blinks and brows

// What one frame of a stream shows of the lids and the brows.
struct LidsBrowsFrame {
    bool lids = false; // animates one of FAPs 19-22 (a FAP masked off counts as 0)
    // Each eye's closure, IRISD units: top lid down plus bottom lid up (FAPs 19 + 21, 20 + 22).
    // 1024 (one IRISD, the neutral opening) closes the eye.
    double closure_left = 0, closure_right = 0;
    bool brows = false;    // animates one of FAPs 31-36
    double brow_raise = 0; // the mean of FAPs 31-36, ENS units
};

LidsBrowsFrame lids_brows_frame(const fap::Frame& frame);

// Where a blink falls against the speech, in this order of precedence (docs/analyze.md):
enum class BlinkPlace : std::uint8_t {
    pause,    // within a pause (or the silence before or after the speech), widened by the window
    boundary, // within the window of a PW boundary with no pause
    stressed, // within a stressed syllable, its start moved earlier by the window
    other,
};

struct BlinkPlaceInfo {
    BlinkPlace place;
    std::string_view key;
    std::string_view description;
};

std::span<const BlinkPlaceInfo> blink_place_table();
const BlinkPlaceInfo& blink_place_info(BlinkPlace place);

// How far (either side) from a boundary or pause a blink still counts as falling there: the
// closure of a blink placed on it lands within a frame or two of it.
inline constexpr Ticks kBlinkPlaceWindow = 100 * kTicksPerMillisecond;
// The closure at which an eye is closed: its lids have moved one IRISD together.
inline constexpr double kClosedEye = 1024;

struct BlinkMeasure {
    std::int64_t first_frame = 0, last_frame = 0; // the frames where an eye is not fully open
    // The frames where both eyes are closed (kClosedEye), when it closes fully.
    std::int64_t closed_first = -1, closed_last = -1;
    bool closes_fully() const { return closed_first >= 0; }
    double closure = 0; // the greatest closure of the less closed eye, IRISD units
    Ticks time = 0;     // the middle of the closed frames, else the frame of greatest closure
    BlinkPlace place = BlinkPlace::other;
    std::optional<std::size_t> word; // the PW its time falls in, if any
};

struct BrowRaiseMeasure {
    std::int64_t first_frame = 0, last_frame = 0; // frames with the brows raised
    std::int64_t peak_frame = 0;                  // the first frame of the highest raise
    double peak = 0;                              // mean of FAPs 31-36 there, ENS
    // The syllable the peak frame's time falls in (PW and syllable, from 0), if any.
    std::optional<std::size_t> word, syllable;
    bool stressed = false;      // that syllable is stressed
    bool starts_before = false; // the first raised frame comes before that syllable starts
    double arousal = 0;         // that syllable's PW's arousal
};

struct FaceAnalysis {
    std::size_t lid_frames = 0, brow_frames = 0; // frames animating FAPs 19-22, 31-36
    double minutes = 0;                          // the frames' length
    std::vector<BlinkMeasure> blinks;
    std::array<std::size_t, 4> blink_places{}; // by BlinkPlace
    std::size_t blinks_closed = 0;
    std::optional<double> smallest_gap; // s, between consecutive blinks' times
    std::size_t smallest_gap_blink = 0; // the later blink of that gap, from 0
    std::vector<BrowRaiseMeasure> raises;
    std::size_t raises_on_stressed = 0, raises_in_syllable = 0, raises_starting_before = 0;
    std::size_t stressed_syllables = 0;
    double blinks_per_minute() const {
        return minutes > 0 ? static_cast<double>(blinks.size()) / minutes : 0;
    }
    bool animated() const { return lid_frames + brow_frames > 0; }
};

// Measures a stream's blinks and brow raises against the utterance (`frames[k]` is frame k;
// pauses are silences of at least settings.blink.pause_min_ms between PWs).
FaceAnalysis analyze_face(const Utterance& utterance, const std::vector<LidsBrowsFrame>& frames,
                          FrameClock clock, const ModelSettings& settings);
// ------------------------------------------------------------------------------- expression

// What one frame of a stream shows of the expression: the means of the smile's, the upper
// lids' and the brows' FAPs (a FAP masked off counts as 0, the neutral), and FAP 2.
struct ExpressionFrame {
    // Animates the cheeks (FAPs 39-42), which only the expression writes: the lips move the
    // corners too, and the blinks and brow raises the lids and brows.
    bool low_level = false;
    double corner_lift = 0; // mean of FAPs 12, 13, 59, 60 (MNS): the lip corners raised
    double lid_raise = 0;   // minus the mean of FAPs 19, 20 (IRISD): positive widens the eyes
    double brow_lift = 0;   // mean of FAPs 31-36 (ENS)
    std::optional<fap::Expression> expression; // FAP 2, when the frame carries it
};

ExpressionFrame expression_frame(const fap::Frame& frame);

// One PW's expression as the stream shows it over the frames whose time lies in the PW.
struct WordExpression {
    std::size_t word_index = 0;
    double pleasure = 0, arousal = 0;
    Interval span;
    std::int64_t first_frame = 0, last_frame = -1;
    std::size_t frames = 0; // of those, how many the stream has
    // Means over those frames.
    double corner_lift = 0, lid_raise = 0, brow_lift = 0;
    // FAP 2: how many of the frames carry it, the expression with the most intensity over them
    // (select1 and select2 alike; neutral when none), its mean intensity over all the PW's
    // frames and its largest.
    std::size_t expression_frames = 0;
    FacialExpression expression = FacialExpression::neutral;
    double intensity_mean = 0;
    int intensity_max = 0;
};

struct ExpressionAnalysis {
    std::vector<WordExpression> words;
    std::size_t low_level_frames = 0, expression_frames = 0;
    bool animated() const { return low_level_frames + expression_frames > 0; }
};

// `frames[k]` is frame k of the stream; frames past its end count as not animated.
ExpressionAnalysis analyze_expression(const std::vector<TimedWord>& words,
                                      const std::vector<ExpressionFrame>& frames, FrameClock clock);

} // namespace fapgen::synth
