// The idle layer's sections: [idle], [idle.yaw1] ... [idle.yaw3], [idle.roll1] ... [idle.roll3].
#include "settings/setting_rows.hpp"

#include <fmt/format.h>

namespace fapgen::synth::settings {
namespace {

void idle_component_settings(SettingRows& rows, bool yaw, std::size_t i) {
    const std::string table = fmt::format("idle.{}{}", yaw ? "yaw" : "roll", i + 1);
    const char* axis = yaw ? "head_yaw (FAP 49)" : "head_roll (FAP 50)";
    rows.push_back(number_setting(
        table, "amplitude",
        fmt::format("fapgen decision: amplitude of {}'s component {}; the components add to "
                    "under two degrees, a small sway",
                    axis, i + 1),
        closed(0, 10, "degrees", "beyond 10 degrees idle motion becomes a turn of the head"),
        [ yaw, i ](auto& s) -> auto& { return (yaw ? s.idle.yaw : s.idle.roll)[i].amplitude; }));
    rows.push_back(number_setting(
        table, "period",
        fmt::format("fapgen decision: period of {}'s component {}, seconds apart from the "
                    "others and from the nods (one per PW)",
                    axis, i + 1),
        closed(0.5, 60, "s", "faster than 0.5 s a sway becomes a shake; slower than 60 s, a drift"),
        [ yaw, i ](auto& s) -> auto& { return (yaw ? s.idle.yaw : s.idle.roll)[i].period; }));
}

} // namespace

void idle_layer_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "idle", "period_jitter",
        "fapgen decision: each period is drawn within this share of its setting, so that seeds "
        "differ in more than phase",
        closed(0, 0.5, "", "half a period either way keeps every period positive and apart"),
        [](auto& s) -> auto& { return s.idle.period_jitter; }));
    rows.push_back(number_setting(
        "idle", "fade_in",
        "fapgen decision: the sway grows from the still head of the first frame over this time",
        closed(0, 10000, "ms", "more than 10 s of a still head is no idle motion"),
        [](auto& s) -> auto& { return s.idle.fade_in; }));
    for (bool yaw : {true, false})
        for (std::size_t i = 0; i < IdleSettings{}.yaw.size(); ++i)
            idle_component_settings(rows, yaw, i);
}

} // namespace fapgen::synth::settings
