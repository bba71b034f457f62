// The gaze layer's section: [gaze].
#include "settings/setting_rows.hpp"

namespace fapgen::synth::settings {

void gaze_layer_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "gaze", "probability",
        "fapgen decision: share of PW starts where the eyes look away (Kendon 1967: speakers "
        "look away as they begin an utterance, and back as they end it)",
        closed(0, 1, "", "a probability"), [](auto& s) -> auto& { return s.gaze.probability; }));
    SettingRange degrees = closed(0, 30, "degrees",
                                  "most natural saccades are under 15 degrees (Bahill, Adler "
                                  "and Stark 1975); beyond 30 the head would turn instead");
    rows.push_back(number_setting(
        "gaze", "amplitude_min",
        "fapgen decision: smallest sideways saccade, a few degrees as in conversation", degrees,
        [](auto& s) -> auto& { return s.gaze.amplitude_min; }));
    rows.push_back(number_setting(
        "gaze", "amplitude_max",
        "fapgen decision: largest sideways saccade (natural saccades are mostly under 15 "
        "degrees: Bahill, Adler and Stark 1975)",
        degrees, [](auto& s) -> auto& { return s.gaze.amplitude_max; }));
    rows.push_back(number_setting(
        "gaze", "pitch_max", "fapgen decision: up or down component of a saccade, at most", degrees,
        [](auto& s) -> auto& { return s.gaze.pitch_max; }));
    rows.push_back(number_setting(
        "gaze", "duration_base",
        "the main sequence: a saccade lasts about 21 ms + 2.2 ms per degree (Carpenter 1988), "
        "25-43 ms for 2-10 degrees",
        closed(0, 200, "ms", "no saccade of a few degrees takes more than 100 ms"),
        [](auto& s) -> auto& { return s.gaze.duration_base; }));
    rows.push_back(number_setting(
        "gaze", "duration_per_degree", "the main sequence: 2.2 ms per degree (Carpenter 1988)",
        closed(0, 10, "ms per degree", "the main sequence's slope is 2-3 ms per degree"),
        [](auto& s) -> auto& { return s.gaze.duration_per_degree; }));
    SettingRange hold = closed(0, 10000, "ms", "a look away longer than 10 s is not a glance");
    rows.push_back(number_setting(
        "gaze", "hold_min",
        "fapgen decision: shortest look away; the eyes come back before the PW ends", hold,
        [](auto& s) -> auto& { return s.gaze.hold_min; }));
    rows.push_back(number_setting(
        "gaze", "hold_max", "fapgen decision: longest look away", hold,
        [](auto& s) -> auto& { return s.gaze.hold_max; }));
}

} // namespace fapgen::synth::settings
