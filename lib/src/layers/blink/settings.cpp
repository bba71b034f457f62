// The blink layer's section: [blink].
#include "settings/setting_rows.hpp"

namespace fapgen::synth::settings {

void blink_layer_settings(SettingRows& rows) {
    const std::string t = "blink";
    auto rate_range = [] {
        return closed(10.5, 32.5, "per minute",
                      "Doughty (2001): the range of blink rates in conversation");
    };
    rows.push_back(number_setting(
        t, "rate_low_arousal",
        "fapgen decision: blinks per minute at arousal 0, linear to rate_high_arousal at 1, so "
        "that A = 0.5 gives 26/min (Bentivoglio et al. 1997, in conversation)",
        rate_range(), [](auto& s) -> auto& { return s.blink.rate_low_arousal; }));
    rows.push_back(number_setting(
        t, "rate_high_arousal",
        "fapgen decision: blinks per minute at arousal 1; blinking rises with arousal, within "
        "Doughty's (2001) conversational 10.5-32.5/min",
        rate_range(), [](auto& s) -> auto& { return s.blink.rate_high_arousal; }));
    rows.push_back(number_setting(
        t, "interval_spread",
        "fapgen decision: each interval to the next blink is drawn uniformly in mean x [1 - "
        "spread, 1 + spread]",
        closed(0, 0.9, "", "a spread of 1 or more would allow intervals of zero"),
        [](auto& s) -> auto& { return s.blink.interval_spread; }));
    rows.push_back(number_setting(
        t, "early_ms",
        "fapgen decision: a blink due may come this early to fall at a PW boundary, pause or "
        "stressed syllable, where speakers blink (Cassell et al. 1994)",
        closed(0, 2000, "ms", "2 s is most of a blink interval at 26/min"),
        [](auto& s) -> auto& { return s.blink.early_ms; }));
    rows.push_back(number_setting(
        t, "max_wait_ms",
        "fapgen decision: a blink due waits this long for a boundary, pause or stressed "
        "syllable before it falls on the next syllable",
        closed(0, 10000, "ms", "beyond 10 s the rate would be lost to waiting"),
        [](auto& s) -> auto& { return s.blink.max_wait_ms; }));
    rows.push_back(number_setting(
        t, "stressed_probability",
        "fapgen decision: the share of stressed syllables met while a blink is due that take "
        "it (the accent blinks of Cassell et al. 1994)",
        closed(0, 1, "", "a probability"),
        [](auto& s) -> auto& { return s.blink.stressed_probability; }));
    rows.push_back(number_setting(
        t, "pause_min_ms",
        "fapgen decision: a silence between syllables this long is a pause (blinks cluster at "
        "pauses, Cassell et al. 1994)",
        closed(1, 2000, "ms", "a silence of more than 2 s is a pause by any measure"),
        [](auto& s) -> auto& { return s.blink.pause_min_ms; }));
    rows.push_back(number_setting(
        t, "min_gap_ms",
        "fapgen decision: no two blinks' closures closer than this, above the blink's own "
        "length of about 300 ms (Stern, Walrath & Goldstein 1984)",
        closed(250, 10000, "ms", "two blinks closer than 250 ms would overlap"),
        [](auto& s) -> auto& { return s.blink.min_gap_ms; }));
    rows.push_back(number_setting(
        t, "closing_ms", "Stern, Walrath & Goldstein (1984): closing takes about 100 ms",
        closed(20, 200, "ms", "a lid that closes in under 20 ms or over 200 ms does not blink"),
        [](auto& s) -> auto& { return s.blink.closing_ms; }));
    rows.push_back(number_setting(
        t, "closed_ms",
        "a spontaneous blink's down phase, about 66 ms (scleral search-coil measures); "
        "lengthened until a frame shows the eye closed",
        closed(0, 300, "ms",
               "Stern, Walrath & Goldstein (1984): the lid stays down up to about 300 ms"),
        [](auto& s) -> auto& { return s.blink.closed_ms; }));
    rows.push_back(number_setting(
        t, "opening_slowdown",
        "Sforza et al. (2008): closing is 40-47 % faster than opening; opening takes closing_ms "
        "x (1 + this)",
        closed(0, 3, "", "an opening more than four times the closing is a drowsy eye"),
        [](auto& s) -> auto& { return s.blink.opening_slowdown; }));
    rows.push_back(number_setting(
        t, "closure",
        "MPEG-4: the neutral lids touch the iris above and below, so lids that meet have "
        "moved one IRISD together (Xface's streams close with FAP 19 = 1024)",
        closed(0, 2, "IRISD", "beyond 2 IRISD a lid passes the other by a whole eye"),
        [](auto& s) -> auto& { return s.blink.closure; }));
    rows.push_back(number_setting(
        t, "bottom_share",
        "fapgen decision: the share of the closure the bottom lids (FAPs 21, 22) make; the top "
        "lid does most of a blink",
        closed(0, 1, "", "a share"), [](auto& s) -> auto& { return s.blink.bottom_share; }));
}

} // namespace fapgen::synth::settings
