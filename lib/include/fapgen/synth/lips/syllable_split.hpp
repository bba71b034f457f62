// The lip layer's rule for timing a syllable's parts when the timing has syllables only.
#pragma once

#include <array>

namespace fapgen::synth::lips {

// How a syllable's time is shared between its initial and the parts of its final when the
// timing has syllables only (docs/phone-sets.md, "Splitting syllables").
struct SyllableSplitSettings {
    // Nominal initial durations at the reference syllable, by class (ms): espeak-ng's measured
    // initials (18-46 ms unaspirated and aspirated stops, 60-120 ms nasals, fricatives,
    // affricates, glides) and Cantonese VOT (Ng & Wong 2009: aspirated far longer).
    double unaspirated_stop_ms = 40;      // b d g
    double aspirated_stop_ms = 70;        // p t k
    double nasal_ms = 70;                 // m n ng
    double lateral_ms = 60;               // l
    double fricative_ms = 90;             // f s h, Pinyin sh x
    double retroflex_r_ms = 70;           // Pinyin r
    double unaspirated_affricate_ms = 70; // z, Pinyin zh j
    double aspirated_affricate_ms = 100;  // c, Pinyin ch q
    double glide_ms = 50;                 // Jyutping j w
    double labialisation_ms = 40;         // the w of gw kw, after the stop
    // Initials do not trade duration with finals (Mandarin and Cantonese corpora: no
    // initial-final compensation), so the nominal durations scale with the syllable only
    // within a clamp.
    double reference_syllable_ms = 220;
    double min_scale = 0.6;
    double max_scale = 1.2;
    // Never a half split: an initial takes at most this share of its syllable.
    double max_initial_share = 0.4;
    // p b m close the lips for at least this many frames (when the cap allows): a closure
    // shorter than a frame can fall between samples.
    double bilabial_min_frames = 1;
    // Inside the final. Nucleus and coda 65/35: the short [a] of Cantonese [an] [ai] (Lee,
    // Speech Prosody 2012: the rime is timed as one unit).
    double coda_share = 0.35;
    // Stop codas -p -t -k are short (Zhang 2022: stop syllables are shorter; espeak-ng gives
    // them 0 ms).
    double stop_coda_share = 0.30;
    // A Mandarin medial glide takes the start of its final (also where Pinyin spells it y or w:
    // at 220 ms that is 55 ms, near the glide's nominal 50 ms).
    double medial_share = 0.25;
    // Diphthongs (a vowel and a glide coda): first part 60 %, as Rhubarb splits them.
    double diphthong_first_share = 0.60;
    // Triphthongs: medial, nucleus, offglide.
    std::array<double, 3> triphthong_shares{0.25, 0.45, 0.30};

    bool operator==(const SyllableSplitSettings&) const = default;
};

} // namespace fapgen::synth::lips
