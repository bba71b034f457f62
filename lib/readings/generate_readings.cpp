// Build-time generator: turns Unihan_Readings.txt (kCantonese, kMandarin) into a compact C++
// table for lib/src/utterance/readings/. Host program, run once per build; never linked into
// fapgen.
//
//   generate_readings UNIHAN_READINGS_TXT OUTPUT_CPP
//
// Cantonese: Jyutping with tone digits, kept as written. Mandarin: tone-marked pinyin turned
// into tone digits (tone 5 for the unmarked neutral tone) and ü written as v (lüè -> lve4);
// ü after j, q, x and y is already written u in pinyin, so it stays u.
#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

struct Character {
    std::vector<std::string> cantonese;
    std::vector<std::string> mandarin;
};

struct ToneMarkedVowel {
    char32_t marked;
    char base; // 'v' stands for ü
    int tone;
};

// Every tone-marked letter kMandarin uses, plus the syllabic nasals (ḿ, ń, ň, ǹ).
constexpr ToneMarkedVowel kMarkedVowels[] = {
    {U'ā', 'a', 1}, {U'á', 'a', 2}, {U'ǎ', 'a', 3}, {U'à', 'a', 4}, {U'ē', 'e', 1}, {U'é', 'e', 2},
    {U'ě', 'e', 3}, {U'è', 'e', 4}, {U'ī', 'i', 1}, {U'í', 'i', 2}, {U'ǐ', 'i', 3}, {U'ì', 'i', 4},
    {U'ō', 'o', 1}, {U'ó', 'o', 2}, {U'ǒ', 'o', 3}, {U'ò', 'o', 4}, {U'ū', 'u', 1}, {U'ú', 'u', 2},
    {U'ǔ', 'u', 3}, {U'ù', 'u', 4}, {U'ǖ', 'v', 1}, {U'ǘ', 'v', 2}, {U'ǚ', 'v', 3}, {U'ǜ', 'v', 4},
    {U'ü', 'v', 5}, {U'ḿ', 'm', 2}, {U'ń', 'n', 2}, {U'ň', 'n', 3}, {U'ǹ', 'n', 4},
};

// "lüè" -> "lve4", "le" -> "le5"; nullopt for anything that is not one pinyin syllable,
// including text that is not UTF-8.
std::optional<std::string> pinyin_with_tone_digit(std::string_view marked) {
    std::string letters;
    int tone = 0;
    for (std::size_t i = 0; i < marked.size();) {
        const fapgen::fap::utf8::Sequence s = fapgen::fap::utf8::decode_first(marked.substr(i));
        if (s.fault != fapgen::fap::utf8::Fault::none) return std::nullopt;
        i += s.length;
        if (s.code_point >= U'a' && s.code_point <= U'z') {
            letters += static_cast<char>(s.code_point);
            continue;
        }
        const auto v =
            std::find_if(std::begin(kMarkedVowels), std::end(kMarkedVowels),
                         [&](const ToneMarkedVowel& m) { return m.marked == s.code_point; });
        if (v == std::end(kMarkedVowels)) return std::nullopt;
        if (v->tone != 5) {
            if (tone != 0) return std::nullopt; // two tone marks
            tone = v->tone;
        }
        letters += v->base;
    }
    if (letters.empty()) return std::nullopt;
    return letters + static_cast<char>('0' + (tone == 0 ? 5 : tone));
}

bool is_jyutping(std::string_view s) {
    if (s.size() < 2 || s.back() < '1' || s.back() > '6') return false;
    return std::all_of(s.begin(), s.end() - 1, [](char c) { return c >= 'a' && c <= 'z'; });
}

std::vector<std::string> split_spaces(std::string_view s) {
    std::vector<std::string> words;
    std::istringstream in{std::string(s)};
    for (std::string w; in >> w;)
        words.push_back(w);
    return words;
}

[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& message) {
    std::cerr << file << ":" << line << ": error: " << message << "\n";
    std::exit(1);
}

std::map<char32_t, Character> read_unihan(const std::string& file) {
    std::ifstream in(file);
    if (!in) fail(file, 0, "cannot open the Unihan readings file");
    std::map<char32_t, Character> characters;
    std::string line;
    std::size_t line_number = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.empty() || line[0] == '#') continue;
        std::size_t tab1 = line.find('\t');
        std::size_t tab2 = line.find('\t', tab1 + 1);
        if (line.rfind("U+", 0) != 0 || tab1 == std::string::npos || tab2 == std::string::npos)
            fail(file, line_number, "expected 'U+XXXX<TAB>kField<TAB>value'");
        std::string_view field(line.data() + tab1 + 1, tab2 - tab1 - 1);
        bool cantonese = field == "kCantonese";
        if (!cantonese && field != "kMandarin") continue;
        auto code_point = static_cast<char32_t>(std::stoul(line.substr(2, tab1 - 2), nullptr, 16));
        Character& c = characters[code_point];
        for (const std::string& value : split_spaces(std::string_view(line).substr(tab2 + 1))) {
            if (cantonese) {
                if (!is_jyutping(value))
                    fail(file, line_number, "kCantonese value is not Jyutping: " + value);
                c.cantonese.push_back(value);
            } else {
                std::optional<std::string> pinyin = pinyin_with_tone_digit(value);
                if (!pinyin) fail(file, line_number, "kMandarin value is not pinyin: " + value);
                c.mandarin.push_back(*pinyin);
            }
        }
    }
    if (characters.empty()) fail(file, line_number, "no kCantonese or kMandarin entries found");
    return characters;
}

// Writes `values` as a C++ array initialiser, several per line.
template <typename T>
void write_array(std::ostream& out, std::string_view type, std::string_view name,
                 const std::vector<T>& values, bool hex) {
    out << "extern const " << type << " " << name << "[" << values.size() << "] = {";
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i % 12 == 0) out << "\n   ";
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, hex ? " 0x%X," : " %u,",
                      static_cast<unsigned>(values[i]));
        out << buffer;
    }
    out << "\n};\n";
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: generate_readings UNIHAN_READINGS_TXT OUTPUT_CPP\n";
        return 2;
    }
    const std::map<char32_t, Character> characters = read_unihan(argv[1]);

    // One pool of distinct syllables; each character lists syllable ids, Cantonese first.
    std::map<std::string, std::uint16_t> syllable_ids;
    for (const auto& [cp, c] : characters) {
        for (const std::string& s : c.cantonese)
            syllable_ids.emplace(s, 0);
        for (const std::string& s : c.mandarin)
            syllable_ids.emplace(s, 0);
    }
    std::string pool;
    std::vector<std::uint32_t> syllable_offsets;
    std::uint16_t next_id = 0;
    for (auto& [syllable, id] : syllable_ids) {
        id = next_id++;
        syllable_offsets.push_back(static_cast<std::uint32_t>(pool.size()));
        pool += syllable;
    }
    syllable_offsets.push_back(static_cast<std::uint32_t>(pool.size()));

    std::vector<std::uint32_t> code_points, list_starts;
    std::vector<std::uint16_t> list_ids;
    std::vector<std::uint8_t> cantonese_counts;
    for (const auto& [cp, c] : characters) {
        code_points.push_back(static_cast<std::uint32_t>(cp));
        list_starts.push_back(static_cast<std::uint32_t>(list_ids.size()));
        cantonese_counts.push_back(static_cast<std::uint8_t>(c.cantonese.size()));
        for (const std::string& s : c.cantonese)
            list_ids.push_back(syllable_ids.at(s));
        for (const std::string& s : c.mandarin)
            list_ids.push_back(syllable_ids.at(s));
    }
    list_starts.push_back(static_cast<std::uint32_t>(list_ids.size()));

    std::ostringstream out;
    out << "// Generated by lib/readings/generate_readings.cpp from Unihan_Readings.txt "
           "(Debian unicode-data). Do not edit.\n"
        << "#include <cstdint>\n\nnamespace fapgen::synth::unihan {\n\n"
        << "extern const std::uint32_t kCharacterCount = " << code_points.size() << ";\n"
        << "extern const std::uint32_t kSyllableCount = " << syllable_ids.size() << ";\n"
        << "extern const char kSyllablePool[] = \"" << pool << "\";\n";
    write_array(out, "std::uint32_t", "kSyllableOffsets", syllable_offsets, false);
    write_array(out, "char32_t", "kCodePoints", code_points, true);
    write_array(out, "std::uint32_t", "kListStarts", list_starts, false);
    write_array(out, "std::uint8_t", "kCantoneseCounts", cantonese_counts, false);
    write_array(out, "std::uint16_t", "kSyllableIds", list_ids, false);
    out << "\n} // namespace fapgen::synth::unihan\n";

    const std::string text = out.str();
    std::ofstream file(argv[2], std::ios::binary);
    file << text;
    if (!file) fail(argv[2], 0, "cannot write the generated table");
    return 0;
}
