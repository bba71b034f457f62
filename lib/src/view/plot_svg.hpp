// The little SVG vocabulary the plot writes: numbers in a stable short form, text escaped once,
// and the width a label takes, for laying out legends and labels without a font at hand.
#pragma once

#include <string>
#include <string_view>

namespace fapgen::synth::svg {

// A coordinate with at most two decimals, without trailing zeros; never "-0".
std::string num(double value);
// A time or position for the data- attributes: up to six decimals, the same form.
std::string precise(double value);
// Text and attribute values with & < > " ' escaped.
std::string escape(std::string_view text);
// A tick label for `value` on an axis of `step`: as many decimals as the step needs, with the
// minus sign U+2212.
std::string tick_label(double value, double step);
// The width of `text` at `font_size` px, estimated: CJK and other wide characters one em,
// everything else 0.6 em.
double text_width(std::string_view text, double font_size);

} // namespace fapgen::synth::svg
