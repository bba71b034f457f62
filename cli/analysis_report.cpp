#include "analysis_report.hpp"

#include <fmt/format.h>

namespace fapgen::cli {

using namespace fapgen::synth;

std::string pa_text(double p, double a) {
    return fmt::format("({},{})", p, a);
}

void print_groups_text(const std::vector<ExpressivityGroup>& groups) {
    fmt::print("\nBy (P,A), as Table 3 of the paper:\n");
    fmt::print("  {:<9} {:>4}  {:>14} {:>7}  {:>12} {:>7}\n", "(P,A)", "PWs", "amplitude mean",
               "std", "average mean", "std");
    for (const ExpressivityGroup& g : groups)
        fmt::print("  {:<9} {:>4}  {:>14.4f} {:>7.4f}  {:>12.4f} {:>7.4f}\n",
                   pa_text(g.pleasure, g.arousal), g.count, g.amplitude_mean, g.amplitude_std,
                   g.average_mean, g.average_std);
}

void print_peaks_text(const StreamAnalysis& a) {
    std::size_t total = 0;
    for (std::size_t c : a.peak_counts)
        total += c;
    fmt::print("\nWhere the peaks fell, as Table 4 of the paper:\n");
    for (const PeakRuleInfo& r : peak_rule_table()) {
        std::size_t c = a.peak_counts[static_cast<std::size_t>(r.rule)];
        fmt::print("  {:<28} {:>5}  {:>5.1f} %\n", r.display, c,
                   total ? 100.0 * static_cast<double>(c) / static_cast<double>(total) : 0.0);
    }
    fmt::print("\nPeaks on the syllable the rules choose: {} of {}\n", a.peaks_on_rule_syllable,
               total);
}

void groups_json(fap::JsonWriter& j, const std::vector<ExpressivityGroup>& groups) {
    j.key("by_pa").begin_array();
    for (const ExpressivityGroup& g : groups) {
        j.begin_object();
        j.key("pleasure").value(g.pleasure);
        j.key("arousal").value(g.arousal);
        j.key("count").value(g.count);
        j.key("amplitude_mean").value(g.amplitude_mean);
        j.key("amplitude_std").value(g.amplitude_std);
        j.key("average_mean").value(g.average_mean);
        j.key("average_std").value(g.average_std);
        j.end_object();
    }
    j.end_array();
}

void peaks_json(fap::JsonWriter& j, const StreamAnalysis& a) {
    j.key("peaks").begin_object();
    for (const PeakRuleInfo& r : peak_rule_table())
        j.key(r.key).value(a.peak_counts[static_cast<std::size_t>(r.rule)]);
    j.end_object();
    j.key("peaks_on_rule_syllable").value(a.peaks_on_rule_syllable);
}

} // namespace fapgen::cli
