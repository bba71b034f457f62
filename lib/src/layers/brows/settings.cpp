// The brow layer's section: [brows].
#include "settings/setting_rows.hpp"

namespace fapgen::synth::settings {

void brows_layer_settings(SettingRows& rows) {
    const std::string t = "brows";
    auto probability = [] { return closed(0, 1, "", "a probability"); };
    auto amplitude = [] {
        return closed(0, 500, "ENS",
                      "500 ENS is past the largest raise of the players' own streams (VREng's "
                      "surprise: 374)");
    };
    auto share = [] {
        return closed(0, 1.5, "", "a point of the brow raised 1.5 times the raise");
    };
    rows.push_back(number_setting(
        t, "stressed_probability",
        "fapgen decision: a PW's first stressed syllable takes a raise with this probability; "
        "raises aligned with pitch accents raise prominence (Krahmer, Ruttkay, Swerts & "
        "Wesselink 2002), not every accent has one",
        probability(), [](auto& s) -> auto& { return s.brows.stressed_probability; }));
    rows.push_back(number_setting(
        t, "aroused_arousal",
        "fapgen decision: a PW of at least this arousal without a stressed syllable may raise "
        "on its first syllable",
        closed(0, 1, "", "arousal is in [0, 1]"),
        [](auto& s) -> auto& { return s.brows.aroused_arousal; }));
    rows.push_back(number_setting(
        t, "aroused_probability", "fapgen decision: the probability of that raise", probability(),
        [](auto& s) -> auto& { return s.brows.aroused_probability; }));
    rows.push_back(number_setting(
        t, "lead_ms",
        "Kim, Cvejic & Davis (2014): raises begin before the focused word and peak on it; the "
        "rise starts this long before the syllable and peaks at its middle",
        closed(0, 500, "ms", "a rise starting more than 500 ms early belongs to the word before"),
        [](auto& s) -> auto& { return s.brows.lead_ms; }));
    rows.push_back(number_setting(
        t, "fall_ms",
        "fapgen decision: the fall after the peak; Cave et al. (1996) describe rapid rise-fall "
        "movements of a few hundred ms",
        closed(40, 1000, "ms", "a raise lasting over a second is an expression, not a beat"),
        [](auto& s) -> auto& { return s.brows.fall_ms; }));
    rows.push_back(number_setting(
        t, "amplitude_low_arousal",
        "fapgen decision: the raise at its peak at arousal 0 (Xface's streams raise 50)",
        amplitude(), [](auto& s) -> auto& { return s.brows.amplitude_low_arousal; }));
    rows.push_back(number_setting(
        t, "amplitude_high_arousal",
        "fapgen decision: the raise at arousal 1, linear between; it grows with arousal",
        amplitude(), [](auto& s) -> auto& { return s.brows.amplitude_high_arousal; }));
    rows.push_back(number_setting(
        t, "inner_share", "fapgen decision: share of the raise at the inner brows (FAPs 31, 32)",
        share(), [](auto& s) -> auto& { return s.brows.inner_share; }));
    rows.push_back(number_setting(
        t, "middle_share", "fapgen decision: share at the middle of the brows (FAPs 33, 34)",
        share(), [](auto& s) -> auto& { return s.brows.middle_share; }));
    rows.push_back(number_setting(
        t, "outer_share", "fapgen decision: share at the outer brows (FAPs 35, 36)", share(),
        [](auto& s) -> auto& { return s.brows.outer_share; }));
}

} // namespace fapgen::synth::settings
