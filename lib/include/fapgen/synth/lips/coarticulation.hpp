// The lip layer's coarticulation: a timeline of mouth shapes becomes lip FAP values for every
// frame (Cohen & Massaro's dominance blend per articulatory group, then hard rules for bilabial
// closure, labiodentals, pauses and the visual lead), or FAP 1 visemes for `--lips viseme`.
// docs/lips.md gives every number with its unit and source.
#pragma once

#include "fapgen/synth/lips/visemes.hpp"
#include "fapgen/synth/time.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth::lips {

// The lip FAPs the layer writes, in this order in every sampled frame. FAPs 14 and 15 (thrust
// and shift the jaw) are not written because Xface's faces ignore them and speech does not need
// them; FAP 18 (depress_chin) is not written because no player moves anything with it.
inline constexpr std::array<int, 23> kLipFaps{3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 16,
                                              17, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60};
inline constexpr std::size_t kLipFapCount = kLipFaps.size();
using LipFrame = std::array<double, kLipFapCount>; // FAP units, in kLipFaps' order

// Position of a FAP within kLipFaps, or nullopt for a FAP the layer does not write.
constexpr std::optional<std::size_t> lip_fap_index(int fap) {
    for (std::size_t i = 0; i < kLipFaps.size(); ++i)
        if (kLipFaps[i] == fap) return i;
    return std::nullopt;
}

// The articulatory groups that coarticulate separately: each has its own dominance per phone
// class, so that, say, rounding spreads further than opening.
enum class LipGroup : std::uint8_t {
    opening,    // FAPs 3, 4, 5 and those derived from 4 and 5
    width,      // FAPs 6, 7 and 53, 54
    protrusion, // FAPs 16, 17
    corners,    // FAPs 12, 13 and 59, 60
};
inline constexpr std::size_t kLipGroupCount = 4;

struct LipGroupInfo {
    LipGroup group;
    std::string_view key; // settings and messages
    std::string_view faps;
};

inline constexpr std::array<LipGroupInfo, kLipGroupCount> kLipGroups{{
    {LipGroup::opening, "opening", "3 4 5 8 9 10 11 51 52 55 56 57 58"},
    {LipGroup::width, "width", "6 7 53 54"},
    {LipGroup::protrusion, "protrusion", "16 17"},
    {LipGroup::corners, "corners", "12 13 59 60"},
}};

constexpr std::span<const LipGroupInfo> lip_group_table() {
    return kLipGroups;
}
constexpr const LipGroupInfo& lip_group_info(LipGroup g) {
    return kLipGroups[static_cast<std::size_t>(g)];
}

// The seven lip parameters a viseme sets, in FAP units from the neutral face (MPEG-4's neutral
// mouth: lips closed and in contact). The other lip FAPs are derived from them (LipTrack).
struct LipTargets {
    double open_jaw = 0;          // FAP 3, MNS, + jaw down
    double lower_t_midlip = 0;    // FAP 4, MNS, + upper lip down (towards the lower one)
    double raise_b_midlip = 0;    // FAP 5, MNS, + lower lip up (towards the upper one)
    double stretch_cornerlip = 0; // FAPs 6 = 7, MW, + each corner outwards: wider mouth
    double raise_cornerlip = 0;   // FAPs 12 = 13, MNS, + up
    double push_b_lip = 0;        // FAP 16, MNS, + lower lip forward
    double push_t_lip = 0;        // FAP 17, MNS, + upper lip forward
    bool operator==(const LipTargets&) const = default;
};

// The target parameters, for settings keys, messages and docs.
struct LipTargetInfo {
    double LipTargets::*member;
    std::string_view key;
    std::string_view faps;
    std::string_view unit;
};

inline constexpr std::array<LipTargetInfo, 7> kLipTargetParams{{
    {&LipTargets::open_jaw, "open_jaw", "3", "MNS"},
    {&LipTargets::lower_t_midlip, "lower_t_midlip", "4", "MNS"},
    {&LipTargets::raise_b_midlip, "raise_b_midlip", "5", "MNS"},
    {&LipTargets::stretch_cornerlip, "stretch_cornerlip", "6 7", "MW"},
    {&LipTargets::raise_cornerlip, "raise_cornerlip", "12 13", "MNS"},
    {&LipTargets::push_b_lip, "push_b_lip", "16", "MNS"},
    {&LipTargets::push_t_lip, "push_t_lip", "17", "MNS"},
}};

// Default targets per viseme. Shapes: the jaw follows the viseme's openness (open vowel 260,
// mid vowels 170-190, close vowels 80-90, consonants 30-100); on every open shape the lower lip
// drops with the jaw, FAP 5 = -1.2 x FAP 3 (Xface's own streams), and the upper lip rises by an
// eighth of that, FAP 4 = -0.15 x FAP 3 (the upper/lower opening ratio of Greta's lip data).
// Size: Xface-like, FAP 5 near -310 on the open vowel (inner lips about 10 mm apart with a
// 30 mm MNS); Greta's stressed [a] opens the jaw by 251. Width and protrusion follow the signs
// and proportions of Greta's lip data (rounding: FAP 6 < 0 with FAPs 16, 17 > 0).
inline constexpr std::array<LipTargets, kVisemeCount> kDefaultLipTargets{{
    // jaw, F4, F5, width, corners, F16, F17
    {0, 0, 0, 0, 0, 0, 0}, // sil: the neutral mouth
    // p b m: jaw barely open (Greta's bilabials: 35-38) while the lips press together by far
    // more than it opens (F4 + F5 = 100 = jaw + 70; Greta's: about 116 against 36).
    {30, 20, 80, 0, 0, 0, 0},
    // f v: the lower lip pulled back under the upper teeth (Greta's FAP 16: -161), jaw nearly
    // closed, upper lip slightly raised to bare the teeth.
    {50, -10, 10, 20, 0, -150, 0},
    {80, -12, -96, 20, 0, 0, 0},   // T D: room for the tongue tip between the teeth
    {60, -9, -72, 20, 0, 0, 0},    // t d
    {100, -15, -120, 15, 0, 0, 0}, // k g: velars leave the jaw freest of the consonants
    // tS dZ S: teeth nearly together, lips rounded and pushed out (Greta's tS: protrusion
    // 67 / 103, width -31).
    {50, -8, -60, -90, 0, 65, 100},
    {30, -5, -36, 30, 0, 0, 0},       // s z: teeth together for the groove, lips slightly spread
    {80, -12, -96, 20, 0, 0, 0},      // n l
    {70, -11, -84, -30, 0, 30, 45},   // r: slightly rounded
    {260, -39, -312, 40, 0, 0, 0},    // A: the widest opening of the table
    {170, -26, -204, 60, 10, 0, 0},   // e
    {90, -14, -108, 70, 20, 0, 0},    // I: spread lips, corners slightly up
    {190, -29, -228, -30, 0, 30, 45}, // Q: open and rounded (Greta's o: 30 / 45)
    {80, -12, -96, -100, 0, 70, 100}, // U: close, narrow and pushed out (Greta's u: 67 / 98)
}};

// Cohen & Massaro's dominance of one phone class over one group: how strongly its shapes hold
// their targets against their neighbours (alpha) and how fast that hold falls off before the
// shape (theta_before, anticipation) and after it (theta_after, carry-over).
struct Dominance {
    double alpha = 1;        // dimensionless, > 0
    double theta_before = 1; // 1/s, > 0
    double theta_after = 1;  // 1/s, > 0
    bool operator==(const Dominance&) const = default;
};

using ClassDominance = std::array<Dominance, kLipGroupCount>; // by LipGroup
// Defaults per phone class and group (opening, width, protrusion, corners). Sizes follow common
// Cohen-Massaro practice: bilabials and labiodentals strongly dominant and short-reaching on
// opening (they always close), vowels moderate (1, 12/s), tongue consonants weak on the lips
// (they borrow the vowel's shape), h nearly transparent. Rounded vowels and w reach 6/s ahead on
// width and protrusion: their pull is still 0.3 of full strength 150 ms ahead, the time over
// which anticipatory rounding is published (Rhubarb caps vowel anticipation at 200 ms).
inline constexpr std::array<ClassDominance, kPhoneClassCount> kDefaultDominance{{
    // pause: weaker than the vowels so that a pause under 3 frames keeps most of the blend
    // (Rhubarb holds the shape through pauses under 120 ms); longer ones are closed by rule.
    {{{0.5, 20, 20}, {0.5, 20, 20}, {0.5, 20, 20}, {0.5, 20, 20}}},
    // vowel
    {{{1, 12, 12}, {1, 12, 12}, {1, 12, 12}, {1, 12, 12}}},
    // rounded: early, strong rounding (width and protrusion)
    {{{1, 12, 12}, {2, 6, 12}, {2, 6, 12}, {1, 12, 12}}},
    // bilabial: dominant and steep on opening, weak elsewhere (p, b, m take the vowel's
    // rounding)
    {{{5, 40, 40}, {0.3, 25, 25}, {0.3, 25, 25}, {0.3, 25, 25}}},
    // labiodental: dominant on opening and on the lower lip's retraction (protrusion)
    {{{3, 35, 35}, {0.3, 25, 25}, {3, 35, 35}, {0.3, 25, 25}}},
    // postalveolar: protruded and narrowed
    {{{0.7, 25, 25}, {2, 25, 25}, {2, 25, 25}, {0.5, 25, 25}}},
    // sibilant: holds the jaw high
    {{{1, 25, 25}, {0.5, 25, 25}, {0.5, 25, 25}, {0.5, 25, 25}}},
    // tongue
    {{{0.5, 25, 25}, {0.3, 25, 25}, {0.2, 25, 25}, {0.3, 25, 25}}},
    // glottal
    {{{0.1, 25, 25}, {0.1, 25, 25}, {0.1, 25, 25}, {0.1, 25, 25}}},
}};

struct LipSettings {
    // Targets per viseme (in Viseme's order), scaled by each shape's amplitude.
    std::array<LipTargets, kVisemeCount> targets = kDefaultLipTargets;
    // Dominance per phone class (in PhoneClass's order) and group.
    std::array<ClassDominance, kPhoneClassCount> dominance = kDefaultDominance;
    // Cohen & Massaro's exponent c on the distance: 1, the exponential of common practice.
    double dominance_exponent = 1.0;
    // A shape pulls on frames up to this far outside its interval (its dominance is lowered so
    // that it reaches 0 there, without a jump): 300 ms, past the 200 ms of anticipation.
    Ticks window = 300 * kTicksPerMillisecond;
    // Bilabial closure: FAP 4 + FAP 5 >= FAP 3 + margin (MNS) on its closure frames, so that
    // the lips meet whether a player takes lip FAPs as absolute (the standard's wording) or as
    // riding on the jaw. 20: Greta's bilabials keep far more (about 80).
    double closure_margin = 20.0;
    // Frames of closure per bilabial, however short: 1, the least that cannot be missed at
    // 25 fps (a 10 ms p falls between frames) ...
    int closure_frames = 1;
    // ... and 2 when the phone and the pause right before it last long_closure_min together
    // (a stop's silent closure often sits in that gap; espeak-ng's gaps before stops run
    // 32-39 ms; 80 ms = 2 frames at 25 fps is the shortest shape that registers, Rhubarb).
    int long_closure_frames = 2;
    Ticks long_closure_min = 60 * kTicksPerMillisecond;
    // A bilabial right before a pause (a final -p, unreleased in Cantonese) keeps the closure
    // over the pause's first frames, up to this many (after them a long pause is closed anyway).
    int final_closure_hold_frames = 1;
    // Labiodentals: FAP 16 at most this (MNS) at the phone's centre frame, the lower lip back
    // under the upper teeth; about half of Greta's f/v retraction (-161).
    double labiodental_push_b_max = -80.0;
    // Pauses of at least this many frames are closed: all lip FAPs 0 from their second frame to
    // their second-to-last; shorter ones keep the blend (Rhubarb holds the shape through pauses
    // under 120 ms, 3 frames at 25 fps).
    int closed_pause_min_frames = 3;
    // The mouth leads the sound by this share of a frame, 0 to 1: every shape is shown this much
    // earlier than its audio time. ITU-R BT.1359: sound lagging the picture is noticed from
    // about 125 ms, sound leading it from about 45 ms, so the mouth may lead, never lag.
    double lead_frames = 1.0;
    // Outer lower lip (FAPs 52, 57, 58) = this share of FAP 5: the outer contour moves half as
    // much as the inner one (Greta's lip-to-FAP rule).
    double outer_lower_lip_share = 0.5;
    // Vowel apex: on the frame nearest a vowel's centre the mouth is at least this share of the
    // vowel's own opening (jaw, upper and lower lip), as a vowel's apex key in Greta's lip model
    // holds its target (and less of it on the frames around, easing off); 1 makes every open
    // vowel reach the table's widest opening however its
    // neighbours pull, 0 leaves the blend alone. A bilabial's closure frame keeps its closure.
    double vowel_apex_share = 1.0;

    bool operator==(const LipSettings&) const = default;
};

// Checks every setting's range (alpha > 0, theta > 0, margin >= 0, lead within a frame,
// targets within +-1000 FAP units, ...). Returns the first problem as "expected <setting> ...,
// found ...", naming the setting as "targets.aa.open_jaw", "dominance.rounded.width.alpha",
// "closure.margin", ...
std::optional<std::string> check_lip_settings(const LipSettings& settings);

// FAP 1 for `--lips viseme`: the dominant viseme, the other of the two strongest, and how much
// of the first to show (32-63: at least half, so that both the standard and Xface show select1).
struct VisemeValue {
    Viseme select1 = Viseme::sil;
    Viseme select2 = Viseme::sil;
    int blend = 63; // 0-63; 63 shows select1 alone
    bool operator==(const VisemeValue&) const = default;
};

// The lip FAPs of an utterance, frame by frame. Built once from the mouth shapes (sorted, not
// overlapping; gaps allowed; zero-length shapes allowed: a 0 ms final -p still closes); the hard
// rules' frames are found at construction. Sampling is cheapest when frames come in increasing
// order (a cursor follows them); any order gives the same values. A LipTrack keeps that cursor,
// so one track serves one thread.
class LipTrack {
public:
    // Throws std::invalid_argument when the settings fail check_lip_settings, the clock's rate
    // is not positive or the shapes overlap or go backwards.
    LipTrack(const Timeline<MouthShape>& shapes, const LipSettings& settings, FrameClock clock);

    // The lip FAP values of a frame, in kLipFaps' order and FAP units, after the hard rules.
    void sample(std::int64_t frame, LipFrame& out) const;
    // FAP 1 of a frame: viseme 0 alone in a closed pause and where no shape reaches.
    VisemeValue viseme(std::int64_t frame) const;

    FrameClock clock() const { return clock_; }
    const LipSettings& settings() const { return settings_; }

private:
    struct Shape {
        double start = 0, end = 0, centre = 0; // audio time, seconds
        PhoneClass phone_class = PhoneClass::pause;
        Viseme viseme = Viseme::sil;
        std::array<double, 7> target{}; // amplitude x the viseme's targets, kLipTargetParams order
    };
    struct FrameRange {
        std::int64_t first = 0;
        std::int64_t last = -1;
    };
    // A pause of at least closed_pause_min_frames frames: its frames, and its shape.
    struct ClosedPause {
        std::int64_t first = 0;
        std::int64_t last = -1;
        std::size_t shape = 0;
    };
    // The shapes a frame hears: [begin, end) for every group, [open_first, open_last] of those
    // for the opening group; `closed` for the middle frames of a closed pause.
    struct Reach {
        std::size_t begin = 0, end = 0, open_first = 0, open_last = 0;
        bool closed = false;
    };
    struct Cursor {
        double time = -1e300;    // led time of the last frame asked for, seconds
        std::size_t shape = 0;   // first shape whose reach has not ended before that time
        std::size_t closure = 0; // first closure range not ended before the frame
        std::size_t closed = 0;  // first closed-pause span not ended before the frame
        std::size_t labial = 0;  // first labiodental centre frame not before the frame
        std::size_t apex = 0;    // first vowel apex not before the frame
        std::int64_t frame = -1;
    };
    struct Params {
        double alpha, theta, floor, scale; // D(d) = scale * (exp(-theta d^c) - floor)
    };

    void seek(std::int64_t frame, double time) const;
    Reach reach(std::int64_t frame, double time) const;
    bool in_ranges(const std::vector<FrameRange>& ranges, std::size_t& cursor,
                   std::int64_t frame) const;
    double led_time(std::int64_t frame) const;
    std::int64_t first_led_frame_at_or_after(Ticks t) const;
    std::int64_t nearest_led_frame(Ticks t) const;
    double dominance(const Params& p, double distance) const;
    void find_rule_frames(const Timeline<MouthShape>& shapes);

    LipSettings settings_;
    FrameClock clock_;
    double window_ = 0; // seconds
    bool exponential_ = true;
    // By phone class, group, side (0 before the shape, 1 after it).
    std::array<std::array<std::array<Params, 2>, kLipGroupCount>, kPhoneClassCount> params_{};
    // The distinct rates of a class on one side, so that sampling takes each exponential once.
    struct Rates {
        std::size_t count = 0;
        std::array<double, kLipGroupCount> theta{};
        std::array<std::uint8_t, kLipGroupCount> slot{}; // by group: which of theta
    };
    std::array<std::array<Rates, 2>, kPhoneClassCount> rates_{};
    std::vector<Shape> shapes_;
    std::vector<FrameRange> closure_;  // bilabial closure frames, sorted, disjoint
    std::vector<ClosedPause> closed_;  // sorted, disjoint
    std::vector<std::int64_t> labial_; // labiodental centre frames, sorted
    // Vowel apexes: the frame nearest each vowel's centre, and the shape that opens it there.
    struct Apex {
        std::int64_t frame = 0;
        std::size_t shape = 0;
    };
    std::vector<Apex> apex_;         // sorted by frame, one per frame
    double closure_top_share_ = 0.2; // share of a closure's missing travel given to FAP 4
    mutable Cursor cursor_;
};

} // namespace fapgen::synth::lips
