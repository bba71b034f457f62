#include "fapgen/synth/readings.hpp"

#include "common/text.hpp"
#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <fmt/format.h>

// The table generated at build time from Unihan_Readings.txt (lib/readings/).
namespace fapgen::synth::unihan {
extern const std::uint32_t kCharacterCount;
extern const std::uint32_t kSyllableCount;
extern const char kSyllablePool[];
extern const std::uint32_t kSyllableOffsets[];
extern const char32_t kCodePoints[];
extern const std::uint32_t kListStarts[];     // kCharacterCount + 1 entries
extern const std::uint8_t kCantoneseCounts[]; // readings listed before the Mandarin ones
extern const std::uint16_t kSyllableIds[];
} // namespace fapgen::synth::unihan

namespace fapgen::synth {

std::string_view ReadingList::operator[](std::size_t i) const {
    std::uint16_t id = ids_[i];
    std::uint32_t begin = unihan::kSyllableOffsets[id];
    return {unihan::kSyllablePool + begin, unihan::kSyllableOffsets[id + 1] - begin};
}

std::vector<std::string_view> ReadingList::to_vector() const {
    std::vector<std::string_view> all;
    for (std::size_t i = 0; i < size(); ++i)
        all.push_back((*this)[i]);
    return all;
}

ReadingList readings(char32_t code_point, Language language) {
    const char32_t* first = unihan::kCodePoints;
    const char32_t* last = first + unihan::kCharacterCount;
    const char32_t* found = std::lower_bound(first, last, code_point);
    if (found == last || *found != code_point) return {};
    auto i = static_cast<std::size_t>(found - first);
    std::size_t begin = unihan::kListStarts[i];
    std::size_t end = unihan::kListStarts[i + 1];
    std::size_t split = begin + unihan::kCantoneseCounts[i];
    std::span<const std::uint16_t> ids(unihan::kSyllableIds,
                                       unihan::kListStarts[unihan::kCharacterCount]);
    return language == Language::yue ? ReadingList(ids.subspan(begin, split - begin))
                                     : ReadingList(ids.subspan(split, end - split));
}

std::size_t reading_table_characters() {
    return unihan::kCharacterCount;
}

std::string code_point_name(char32_t code_point) {
    return fmt::format("U+{:04X}", static_cast<std::uint32_t>(code_point));
}

std::vector<DecodedCharacter> decode_utf8(std::string_view text, const SourceLocation& where,
                                          const std::string& source_line) {
    std::vector<DecodedCharacter> characters;
    auto fail = [&](std::size_t offset, std::string message) {
        return error_at({where.file, where.line, where.column + offset}, source_line, 1, "bad-utf8",
                        std::move(message));
    };
    if (auto bad = fap::utf8::first_invalid(text)) throw fail(bad->offset, bad->message);
    std::size_t i = 0;
    while (i < text.size()) {
        const fap::utf8::Sequence s = fap::utf8::decode_first(text.substr(i));
        characters.push_back({s.code_point, where.column + i, s.length});
        i += s.length;
    }
    return characters;
}

bool is_unsounded(char32_t c) {
    bool ascii_punctuation_or_space =
        c < 0x80 && !((c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'));
    bool general_punctuation = c >= 0x2000 && c <= 0x206F;
    bool cjk_punctuation = c >= 0x3000 && c <= 0x303F; // 、。「」 and the ideographic space
    bool fullwidth_punctuation = (c >= 0xFF01 && c <= 0xFF0F) || (c >= 0xFF1A && c <= 0xFF20) ||
                                 (c >= 0xFF3B && c <= 0xFF40) || (c >= 0xFF5B && c <= 0xFF65);
    return ascii_punctuation_or_space || general_punctuation || cjk_punctuation ||
           fullwidth_punctuation || c == 0x00B7 || c == 0x30FB;
}

std::vector<TextSyllable> syllables_from_text(std::string_view text, Language language,
                                              const SourceLocation& where,
                                              const std::string& source_line) {
    std::vector<TextSyllable> syllables;
    for (const DecodedCharacter& c : decode_utf8(text, where, source_line)) {
        if (is_unsounded(c.code_point)) continue;
        ReadingList list = readings(c.code_point, language);
        if (list.empty()) {
            const LanguageInfo& lang = language_info(language);
            throw error_at({where.file, where.line, c.column}, source_line, c.length, "no-reading",
                           fmt::format("expected a character with a {} reading in Unihan's {}, "
                                       "found '{}' ({}) without one; write the PW's syllables "
                                       "after P and A",
                                       lang.romanisation,
                                       language == Language::yue ? "kCantonese" : "kMandarin",
                                       text.substr(c.column - where.column, c.length),
                                       code_point_name(c.code_point)));
        }
        TextSyllable s;
        s.syllable = std::string(list.front());
        for (std::size_t i = 1; i < list.size(); ++i)
            s.alternatives.emplace_back(list[i]);
        s.character = c;
        syllables.push_back(std::move(s));
    }
    return syllables;
}

namespace {

// Where the PW's text starts: it is the line's first token, not necessarily in column 1.
SourceLocation text_start(const ProsodicWord& word) {
    std::size_t offset = word.source_line.find(word.text);
    return {word.where.file, word.where.line, offset == std::string::npos ? 1 : offset + 1};
}

bool read_from_text(const ProsodicWord& word, const Syllable& s) {
    std::size_t first = text_start(word).column;
    return s.column >= first && s.column < first + word.text.size();
}

} // namespace

std::vector<Syllable> syllables_from_characters(const ProsodicWord& word, Language language) {
    std::vector<Syllable> syllables;
    for (const TextSyllable& t :
         syllables_from_text(word.text, language, text_start(word), word.source_line)) {
        Syllable s;
        s.text = t.syllable;
        s.base = t.syllable.substr(0, t.syllable.size() - 1);
        s.tone = t.syllable.back() - '0';
        s.column = t.character.column;
        syllables.push_back(std::move(s));
    }
    return syllables;
}

std::vector<Diagnostic> reading_choice_notes(const ProsodicWord& word, Language language) {
    std::vector<Diagnostic> notes;
    SourceLocation start = text_start(word);
    std::vector<DecodedCharacter> characters;
    try {
        characters = decode_utf8(word.text, start, word.source_line);
    } catch (const Error&) {
        return notes;
    }
    for (const Syllable& s : word.syllables) {
        if (!read_from_text(word, s)) continue;
        auto c = std::find_if(characters.begin(), characters.end(),
                              [&](const DecodedCharacter& d) { return d.column == s.column; });
        if (c == characters.end()) continue;
        ReadingList list = readings(c->code_point, language);
        if (list.size() < 2) continue;
        std::string others;
        for (std::size_t k = 1; k < list.size(); ++k)
            others += fmt::format("{}'{}'", k == 1 ? "" : ", ", list[k]);
        Diagnostic d;
        d.severity = Severity::note;
        d.where = {word.where.file, word.where.line, c->column};
        d.source_line = word.source_line;
        d.span = c->length;
        d.code = "several-readings";
        d.message = fmt::format("'{}' ({}) has several readings; used the first, '{}', not {} "
                                "(write the PW's syllables to choose)",
                                word.text.substr(c->column - start.column, c->length),
                                code_point_name(c->code_point), s.text, others);
        notes.push_back(std::move(d));
    }
    return notes;
}

std::string normalized_syllable(std::string_view syllable) {
    std::string out;
    for (std::size_t i = 0; i < syllable.size(); ++i) {
        char c = syllable[i];
        if (syllable.substr(i, 2) == "\xC3\xBC" || syllable.substr(i, 2) == "\xC3\x9C") { // ü Ü
            out += 'v';
            ++i;
        } else if (c == ':' && !out.empty() && out.back() == 'u') {
            out.back() = 'v';
        } else {
            out += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
        }
    }
    return out;
}

std::vector<Diagnostic> check_written_syllables(const ProsodicWord& word, Language language) {
    std::vector<Diagnostic> warnings;
    SourceLocation start = text_start(word);
    std::vector<DecodedCharacter> sounded;
    try {
        for (const DecodedCharacter& c : decode_utf8(word.text, start, word.source_line))
            if (!is_unsounded(c.code_point)) sounded.push_back(c);
    } catch (const Error&) {
        return warnings; // the text is not ours to judge here; its reader reports bad bytes
    }
    if (sounded.size() != word.syllables.size()) return warnings;
    // A PW whose every syllable mismatches (a shifted or pasted line) gets a few warnings and
    // one count, not one warning (each holding the whole line) per syllable.
    constexpr std::size_t kMaxWarnings = 5;
    std::size_t more = 0;
    for (std::size_t i = 0; i < sounded.size(); ++i) {
        if (read_from_text(word, word.syllables[i])) continue; // nothing written to check
        ReadingList list = readings(sounded[i].code_point, language);
        if (list.empty()) continue;
        const Syllable& written = word.syllables[i];
        std::string mine = normalized_syllable(written.text);
        bool allowed = false;
        for (std::size_t k = 0; k < list.size() && !allowed; ++k)
            allowed = normalized_syllable(list[k]) == mine;
        if (allowed) continue;
        if (warnings.size() == kMaxWarnings) {
            ++more;
            continue;
        }
        std::string listed;
        for (std::size_t k = 0; k < list.size(); ++k)
            listed += fmt::format("{}'{}'", k == 0 ? "" : " or ", list[k]);
        Diagnostic d;
        d.severity = Severity::warning;
        d.where = {word.where.file, word.where.line, written.column};
        d.source_line = word.source_line;
        d.span = written.text.size() + (written.stressed && !written.stress_from_lexicon ? 1 : 0);
        d.code = "reading-mismatch";
        d.message = fmt::format(
            "syllable '{}' is not a Unihan reading of '{}' ({}), which reads "
            "{}",
            written.text, word.text.substr(sounded[i].column - start.column, sounded[i].length),
            code_point_name(sounded[i].code_point), listed);
        warnings.push_back(std::move(d));
    }
    if (more > 0) {
        Diagnostic d;
        d.severity = Severity::note;
        d.where = {word.where.file, word.where.line, 0};
        d.code = "reading-mismatch";
        d.message = fmt::format("{} more {} of this PW {} not a Unihan reading of {} character",
                                more, more == 1 ? "syllable" : "syllables",
                                more == 1 ? "is" : "are", more == 1 ? "its" : "their");
        warnings.push_back(std::move(d));
    }
    return warnings;
}

} // namespace fapgen::synth
