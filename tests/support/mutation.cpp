#include "mutation.hpp"

#include <algorithm>
#include <cstddef>

namespace fapgen::test {

std::size_t pick(std::mt19937_64& rng, std::size_t n) {
    return n == 0 ? 0 : static_cast<std::size_t>(rng() % n);
}

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < s.size()) {
        std::size_t end = s.find('\n', start);
        if (end == std::string::npos) end = s.size() - 1;
        lines.push_back(s.substr(start, end - start + 1));
        start = end + 1;
    }
    return lines;
}

std::string join(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines)
        s += l;
    return s;
}

// Replaces a run of digits (a number as most formats write it) with an extreme value.
void replace_number(std::string& s, std::mt19937_64& rng,
                    const std::vector<std::string>& extremes) {
    std::vector<std::size_t> starts;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i] >= '0' && s[i] <= '9' && (i == 0 || !(s[i - 1] >= '0' && s[i - 1] <= '9')))
            starts.push_back(i);
    if (starts.empty()) return;
    std::size_t at = starts[pick(rng, starts.size())], end = at;
    while (end < s.size() && ((s[end] >= '0' && s[end] <= '9') || s[end] == '.'))
        ++end;
    s.replace(at, end - at, extremes[pick(rng, extremes.size())]);
}

std::string mutate(std::string s, std::mt19937_64& rng, const MutationTokens& tokens) {
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
        switch (rng() % 14) {
        case 0: // flip a byte
            if (!s.empty()) s[pick(rng, s.size())] = static_cast<char>(rng() % 256);
            break;
        case 1: // flip a bit
            if (!s.empty()) s[pick(rng, s.size())] ^= static_cast<char>(1u << (rng() % 8));
            break;
        case 2: // insert something that matters to a grammar or to UTF-8
            s.insert(pick(rng, s.size() + 1),
                     tokens.interesting[pick(rng, tokens.interesting.size())]);
            break;
        case 3: // delete a range
            if (!s.empty()) {
                const std::size_t at = pick(rng, s.size());
                s.erase(at, 1 + pick(rng, std::min<std::size_t>(16, s.size() - at)));
            }
            break;
        case 4: // truncate
            s.resize(pick(rng, s.size() + 1));
            break;
        case 5: { // duplicate a line
            auto lines = split_lines(s);
            if (lines.empty()) break;
            const std::size_t i = pick(rng, lines.size());
            lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), lines[i]);
            s = join(lines);
            break;
        }
        case 6: { // delete a line
            auto lines = split_lines(s);
            if (lines.empty()) break;
            lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(pick(rng, lines.size())));
            s = join(lines);
            break;
        }
        case 7: { // swap two lines
            auto lines = split_lines(s);
            if (lines.size() < 2) break;
            std::swap(lines[pick(rng, lines.size())], lines[pick(rng, lines.size())]);
            s = join(lines);
            break;
        }
        case 8:
        case 9:
        case 10: // a number replaced by an extreme
            replace_number(s, rng, tokens.extremes);
            break;
        case 11: // a UTF-16 byte-order mark, with or without the text in UTF-16
            if (rng() % 2 == 0) {
                s.insert(0, rng() % 2 ? "\xFF\xFE" : "\xFE\xFF");
            } else {
                std::string wide = rng() % 2 ? "\xFF\xFE" : "\xFE\xFF";
                const bool little = wide[0] == '\xFF';
                for (char c : s) // bytes as code units: Latin-1 in UTF-16
                    wide += little ? std::string{c, '\0'} : std::string{'\0', c};
                if (rng() % 3 == 0 && !wide.empty()) wide.pop_back(); // an odd byte count
                s = wide;
            }
            break;
        case 12: // random bytes in place of a range
            if (!s.empty()) {
                const std::size_t at = pick(rng, s.size());
                const std::size_t n = 1 + pick(rng, 8);
                std::string junk(n, '\0');
                for (char& c : junk)
                    c = static_cast<char>(rng() % 256);
                s.replace(at, std::min(n, s.size() - at), junk);
            }
            break;
        default: // a long line: many copies of one
        {
            auto lines = split_lines(s);
            if (lines.empty()) break;
            const std::size_t i = pick(rng, lines.size());
            const std::string copy = lines[i];
            for (int k = 0; k < 50; ++k)
                lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(i), copy);
            s = join(lines);
            break;
        }
        }
    }
    return s;
}

} // namespace fapgen::test
