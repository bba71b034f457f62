// The brow layer's settings ([brows] of the model file): raises aligned with stressed syllables
// and with the first syllable of high-arousal PWs (docs/face.md, "Brows").
#pragma once

namespace fapgen::synth::brows {

struct BrowSettings {
    // A PW's first stressed syllable takes a raise with this probability; a PW without one, of
    // arousal at least aroused_arousal, raises on its first syllable with aroused_probability.
    double stressed_probability = 0.6;
    double aroused_arousal = 0.7;
    double aroused_probability = 0.5;
    // The rise starts lead_ms before the syllable and peaks at its middle; the fall takes
    // fall_ms (Kim, Cvejic & Davis 2014: raises begin before the focused word, peak on it).
    double lead_ms = 100;
    double fall_ms = 250;
    // The raise at its peak, ENS, at arousal 0 and 1 (linear between), and the share of it
    // the inner (FAPs 31, 32), middle (33, 34) and outer (35, 36) points take.
    double amplitude_low_arousal = 60;
    double amplitude_high_arousal = 180;
    double inner_share = 1.0;
    double middle_share = 0.9;
    double outer_share = 0.7;

    bool operator==(const BrowSettings&) const = default;
};

} // namespace fapgen::synth::brows
