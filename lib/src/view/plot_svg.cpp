// Numbers, escaping and text widths for the plot's SVG.
#include "view/plot_svg.hpp"

#include "fapgen/fap/utf8.hpp"

#include <cmath>
#include <fmt/format.h>

namespace fapgen::synth::svg {
namespace {

std::string trimmed(std::string s) {
    if (s.find('.') != std::string::npos) {
        while (!s.empty() && s.back() == '0')
            s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

} // namespace

std::string num(double value) {
    return trimmed(fmt::format("{:.2f}", value));
}

std::string precise(double value) {
    return trimmed(fmt::format("{:.6f}", value));
}

std::string escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&apos;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string tick_label(double value, double step) {
    const int decimals = step < 1 ? static_cast<int>(-std::floor(std::log10(step) + 1e-9)) : 0;
    std::string s = fmt::format("{:.{}f}", value, decimals);
    if (std::stod(s) == 0) return "0";
    if (s.front() == '-') s = "\u2212" + s.substr(1);
    return s;
}

double text_width(std::string_view text, double font_size) {
    double ems = 0;
    while (!text.empty()) {
        const fap::utf8::Sequence seq = fap::utf8::decode_first(text);
        const std::size_t length = seq.length == 0 ? 1 : std::min(seq.length, text.size());
        const char32_t c = seq.code_point;
        // East Asian wide ranges: CJK radicals to Yi, Hangul, compatibility ideographs and forms,
        // full-width forms, and the supplementary ideographic planes.
        const bool wide = (c >= 0x2E80 && c <= 0xA4CF) || (c >= 0xAC00 && c <= 0xD7A3) ||
                          (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFE30 && c <= 0xFE4F) ||
                          (c >= 0xFF00 && c <= 0xFF60) || (c >= 0x20000 && c <= 0x3FFFD);
        ems += wide ? 1.0 : 0.6;
        text.remove_prefix(length);
    }
    return ems * font_size;
}

} // namespace fapgen::synth::svg
