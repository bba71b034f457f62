// The blink layer's settings ([blink] of the model file): when the eyes blink while speaking and
// the shape of one blink, from published measures (docs/face.md, "Blinks").
#pragma once

namespace fapgen::synth::blink {

struct BlinkSettings {
    // Blinks per minute at arousal 0 and 1, linear between: 26/min at A = 0.5 (Bentivoglio et
    // al. 1997, in conversation), both ends within Doughty's (2001) 10.5-32.5/min.
    double rate_low_arousal = 20;
    double rate_high_arousal = 32;
    // Each interval to the next blink is drawn uniformly in mean x [1 - spread, 1 + spread].
    double interval_spread = 0.5;
    // A blink due may come this early (ms) to fall at a PW boundary, a pause or a stressed
    // syllable, and waits at most max_wait_ms for one before falling on the next syllable.
    double early_ms = 400;
    double max_wait_ms = 1500;
    // Share of the stressed syllables reached while a blink is due that take it (accent blinks).
    double stressed_probability = 0.5;
    // A silence between two syllables this long (ms) is a pause.
    double pause_min_ms = 150;
    // No two blinks' closures are closer than this (ms).
    double min_gap_ms = 600;
    // The shape: closing, the closed plateau (lengthened until a frame falls in it), and the
    // opening, opening_slowdown slower than the closing.
    double closing_ms = 100;
    double closed_ms = 66;
    double opening_slowdown = 0.43;
    // Closure in IRISD: the top lids (FAPs 19, 20) and bottom lids (21, 22) move this far
    // together; 1 IRISD closes the eye, whose neutral lids touch the iris above and below.
    double closure = 1.0;
    double bottom_share = 0.1;

    bool operator==(const BlinkSettings&) const = default;
};

} // namespace fapgen::synth::blink
