// The paper's Section 4 as a measurement: per PW, the amplitude, average position and peak
// point of head_pitch, and Table 3- and Table 4-like summaries (`fapgen analyze`).
#pragma once

#include "fapgen/synth/head/head.hpp"
#include "fapgen/synth/model.hpp"

#include <array>
#include <cstdint>
#include <optional>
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

} // namespace fapgen::synth
