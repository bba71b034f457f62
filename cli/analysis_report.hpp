// The summaries of a head analysis as `fapgen analyze` prints them, shared with
// `fapgen calibrate`: by (P,A) as the paper's Table 3, where the peaks fell as Table 4.
#pragma once

#include "fapgen/fap/json.hpp"
#include "fapgen/synth/analysis.hpp"

#include <string>
#include <vector>

namespace fapgen::cli {

std::string pa_text(double p, double a);

// "By (P,A), as Table 3 of the paper:" and its rows.
void print_groups_text(const std::vector<synth::ExpressivityGroup>& groups);
// "Where the peaks fell, as Table 4 of the paper:", its rows, and the peaks on the rules'
// syllable.
void print_peaks_text(const synth::StreamAnalysis& a);

// `"by_pa": [...]` and `"peaks": {...}, "peaks_on_rule_syllable": N`.
void groups_json(fap::JsonWriter& j, const std::vector<synth::ExpressivityGroup>& groups);
void peaks_json(fap::JsonWriter& j, const synth::StreamAnalysis& a);

} // namespace fapgen::cli
