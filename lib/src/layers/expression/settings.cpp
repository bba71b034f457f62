// The expression layer's sections: [expression.point1] ... [expression.point4],
// [expression.smile], [expression.eyes], [expression.brows], [expression.ramp],
// [expression.select] and [expression.select.<expression>].
#include "settings/setting_rows.hpp"

#include <fmt/format.h>

namespace fapgen::synth::settings {
namespace {

SettingRange share_range(std::string reason) {
    return closed(0, 1, "", std::move(reason));
}

SettingRange size_range(std::string unit) {
    return closed(-1000, 1000, std::move(unit),
                  "1000 units (a whole mouth-nose separation, eye-nose separation or iris "
                  "diameter) moves a feature off any face");
}

void expression_point_settings(SettingRows& rows, std::size_t point) {
    constexpr std::array<const char*, 4> kCorner{
        "(0,0): neither pleased nor aroused", "(1,0): pleased, calm", "(0,1): aroused, displeased",
        "(1,1): pleased and aroused"};
    const std::string table = fmt::format("expression.point{}", point + 1);
    const std::string corner = fmt::format("fapgen decision: corner {}", kCorner.at(point));
    SettingRange pa = closed(0, 1, "", "P and A of an annotation are in [0, 1]");
    rows.push_back(number_setting(
        table, "pleasure", corner + ", its P",
        pa, [point](auto& s) -> auto& { return s.expression.points[point].pleasure; }));
    rows.push_back(number_setting(
        table, "arousal", corner + ", its A",
        pa, [point](auto& s) -> auto& { return s.expression.points[point].arousal; }));
    rows.push_back(number_setting(
        table, "smile",
        corner + ": smile intensity, 1 where P is 1 (pleasure shows as a smile: Russell and "
                 "Mehrabian 1977, Mehrabian 1996)",
        share_range("a share of the smile's full size ([expression.smile])"),
        [point](auto& s) -> auto& { return s.expression.points[point].intensity.smile; }));
    rows.push_back(number_setting(
        table, "eyes", corner + ": eye widening, 1 where A is 1 (arousal widens the eyes)",
        share_range("a share of the widening's full size ([expression.eyes])"),
        [point](auto& s) -> auto& { return s.expression.points[point].intensity.eyes; }));
    rows.push_back(number_setting(
        table, "brows", corner + ": brow lift, 1 where A is 1 (arousal lifts the brows)",
        share_range("a share of the lift's full size ([expression.brows])"),
        [point](auto& s) -> auto& { return s.expression.points[point].intensity.brows; }));
}

void expression_size_settings(SettingRows& rows) {
    rows.push_back(number_setting(
        "expression.smile", "corner_lift",
        "Xface's joy stream (its authoring tools) lifts the lip corners by 150 (FAPs 12, 13, "
        "59, 60)",
        size_range("MNS"), [](auto& s) -> auto& { return s.expression.corner_lift; }));
    rows.push_back(number_setting(
        "expression.smile", "corner_stretch",
        "Xface's joy stream stretches the lip corners by 110 (FAPs 6, 7, 53, 54)", size_range("MW"),
        [](auto& s) -> auto& { return s.expression.corner_stretch; }));
    rows.push_back(number_setting(
        "expression.smile", "cheek_lift",
        "Xface's joy stream lifts the cheeks by 150 (FAPs 41, 42)", size_range("ENS"),
        [](auto& s) -> auto& { return s.expression.cheek_lift; }));
    rows.push_back(number_setting(
        "expression.smile", "cheek_puff",
        "fapgen decision: a smile lifts the cheeks, it does not puff them (FAPs 39, 40; 0 "
        "leaves them out)",
        size_range("ES"), [](auto& s) -> auto& { return s.expression.cheek_puff; }));
    rows.push_back(number_setting(
        "expression.eyes", "lid_raise",
        "fapgen decision: upper lids raised by a tenth of the iris at full arousal (FAPs 19, "
        "20, written negative)",
        size_range("IRISD"), [](auto& s) -> auto& { return s.expression.lid_raise; }));
    rows.push_back(number_setting(
        "expression.brows", "inner",
        "fapgen decision: inner brows at full arousal (FAPs 31, 32); VREng's surprise stream "
        "lifts the brows by 285-445",
        size_range("ENS"), [](auto& s) -> auto& { return s.expression.brow_inner; }));
    rows.push_back(number_setting(
        "expression.brows", "middle", "fapgen decision: middle brows at full arousal (FAPs 33, 34)",
        size_range("ENS"), [](auto& s) -> auto& { return s.expression.brow_middle; }));
    rows.push_back(number_setting(
        "expression.brows", "outer", "fapgen decision: outer brows at full arousal (FAPs 35, 36)",
        size_range("ENS"), [](auto& s) -> auto& { return s.expression.brow_outer; }));
    rows.push_back(number_setting(
        "expression.ramp", "duration",
        "fapgen decision: the expression eases from one PW's to the next over this time, "
        "centred between them",
        open_low(0, 5000, "ms", "an ease of no time is a jump; beyond 5 s it outlasts any PW"),
        [](auto& s) -> auto& { return s.expression.ramp; }));
}

void expression_select_settings(SettingRows& rows) {
    SettingRange pa = closed(0, 1, "", "P and A of an annotation are in [0, 1]");
    rows.push_back(number_setting(
        "expression.select", "neutral_pleasure",
        "fapgen decision: P of the neutral face, the middle of the annotation's scale", pa,
        [](auto& s) -> auto& { return s.expression.neutral_pleasure; }));
    rows.push_back(number_setting(
        "expression.select", "neutral_arousal",
        "fapgen decision: A of the neutral face, the middle of the annotation's scale", pa,
        [](auto& s) -> auto& { return s.expression.neutral_arousal; }));
    rows.push_back(number_setting(
        "expression.select", "neutral_radius",
        "fapgen decision: (P,A) this near the neutral point show no expression (FAP 2 select 0)",
        closed(0, 1.5, "", "the whole [0, 1] square lies within 1.5 of any of its points"),
        [](auto& s) -> auto& { return s.expression.neutral_radius; }));
    rows.push_back(number_setting(
        "expression.select", "full_distance",
        "fapgen decision: (P,A) this far from the neutral point show the expression at "
        "intensity 63 (the square's corners lie 0.71 from its middle)",
        open_low(0, 1.5, "", "the whole [0, 1] square lies within 1.5 of any of its points"),
        [](auto& s) -> auto& { return s.expression.full_distance; }));
    constexpr std::array<const char*, 6> kWhere{
        "P high, A above the middle (Russell and Mehrabian 1977: joy is pleasant and aroused)",
        "P low, A low (sadness is unpleasant and calm)",
        "P low, A high (anger is unpleasant and aroused; Mehrabian 1996 tells it from fear by "
        "dominance, which the annotation lacks)",
        "P low, A high, less unpleasant than anger here (fapgen decision)",
        "P low, A middle (disgust is unpleasant, moderately aroused)",
        "A high, P in the middle (surprise is highly aroused, neither pleasant nor unpleasant)"};
    for (std::size_t i = 0; i < 6; ++i) {
        const FacialExpressionInfo& info =
            facial_expression_info(static_cast<FacialExpression>(i + 1));
        const std::string table = fmt::format("expression.select.{}", info.key);
        rows.push_back(number_setting(
            table, "pleasure",
            fmt::format("P of FAP 2's {} (select {}): {}", info.key, i + 1, kWhere[i]),
            pa, [i](auto& s) -> auto& { return s.expression.prototypes[i].pleasure; }));
        rows.push_back(number_setting(
            table, "arousal", fmt::format("A of FAP 2's {} (select {})", info.key, i + 1),
            pa, [i](auto& s) -> auto& { return s.expression.prototypes[i].arousal; }));
    }
}

} // namespace

void expression_layer_settings(SettingRows& rows) {
    for (std::size_t point = 0; point < ExpressionSettings{}.points.size(); ++point)
        expression_point_settings(rows, point);
    expression_size_settings(rows);
    expression_select_settings(rows);
}

} // namespace fapgen::synth::settings
