#include "common/text.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <istream>

namespace fapgen::synth::text {

std::vector<Token> split_blank(std::string_view line) {
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t')
            ++i;
        if (i > start) tokens.push_back({line.substr(start, i - start), start + 1});
    }
    return tokens;
}

bool is_plain_decimal(std::string_view s) {
    std::size_t digits = 0, dots = 0;
    for (char c : s) {
        if (c >= '0' && c <= '9')
            ++digits;
        else if (c == '.')
            ++dots;
        else
            return false;
    }
    return digits > 0 && dots <= 1;
}

std::optional<double> parse_decimal(std::string_view s) {
    if (!is_plain_decimal(s)) return std::nullopt;
    double value = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc{} || end != s.data() + s.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<Ticks> parse_seconds(std::string_view s) {
    if (!is_plain_decimal(s)) return std::nullopt;
    std::size_t dot = s.find('.');
    std::string_view whole = s.substr(0, dot);
    std::string_view fraction = dot == std::string_view::npos ? "" : s.substr(dot + 1);
    if (whole.size() > 11) return std::nullopt; // beyond 3000 years: not a timing
    Ticks seconds = 0;
    for (char c : whole)
        seconds = seconds * 10 + (c - '0');
    Ticks sub = 0;
    constexpr std::size_t kDigits = 7; // 100 ns
    for (std::size_t i = 0; i < kDigits; ++i)
        sub = sub * 10 + (i < fraction.size() ? fraction[i] - '0' : 0);
    if (fraction.size() > kDigits && fraction[kDigits] >= '5') ++sub;
    return seconds * kTicksPerSecond + sub;
}

std::string format_seconds(Ticks ticks) {
    std::string sign = ticks < 0 ? "-" : "";
    if (ticks < 0) ticks = -ticks;
    std::string out = sign + std::to_string(ticks / kTicksPerSecond);
    Ticks sub = ticks % kTicksPerSecond;
    if (sub == 0) return out;
    std::string digits = std::to_string(sub);
    digits.insert(0, 7 - digits.size(), '0');
    while (digits.back() == '0')
        digits.pop_back();
    return out + "." + digits;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}

} // namespace fapgen::synth::text
