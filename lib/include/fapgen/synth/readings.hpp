// Character readings from Unihan (kCantonese, kMandarin), compiled into the library at build
// time from Debian's unicode-data (lib/readings/), and the UTF-8 decoding that looks them up.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/model.hpp"

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

// The readings of one character in one language, the default first: Jyutping with tone digits
// for yue; Pinyin with tone digits (neutral tone 5, ü written v) for cmn. A small view into
// the compiled table, valid for the program's lifetime.
class ReadingList {
public:
    ReadingList() = default;
    ReadingList(std::span<const std::uint16_t> ids) : ids_(ids) {}

    std::size_t size() const { return ids_.size(); }
    bool empty() const { return ids_.empty(); }
    std::string_view operator[](std::size_t i) const;
    std::string_view front() const { return (*this)[0]; }
    std::vector<std::string_view> to_vector() const;

private:
    std::span<const std::uint16_t> ids_; // into the table's syllable pool
};

ReadingList readings(char32_t code_point, Language language);

// Number of characters with at least one reading in either language, for tests and reports.
std::size_t reading_table_characters();

// One decoded character of a line, with where its bytes are.
struct DecodedCharacter {
    char32_t code_point = 0;
    std::size_t column = 0; // 1-based byte column of its first byte in the line
    std::size_t length = 0; // bytes
};

// Decodes UTF-8 `text`, which starts at `where` (its line and column) of `source_line`.
// Throws fapgen::Error ("bad-utf8") at the column of the first byte that is not well-formed
// UTF-8: a stray continuation byte, a truncated sequence, an overlong form, a surrogate or a
// value above U+10FFFF.
std::vector<DecodedCharacter> decode_utf8(std::string_view text, const SourceLocation& where,
                                          const std::string& source_line = {});

// Characters that carry no syllable when a PW's syllables are read from its text: ASCII and
// CJK punctuation and spaces.
bool is_unsounded(char32_t code_point);

// A PW's syllables read from its characters, one per sounded character.
struct TextSyllable {
    std::string syllable;                  // the first reading, with its tone digit
    std::vector<std::string> alternatives; // the character's other readings, if any
    DecodedCharacter character;
};

// Throws fapgen::Error ("no-reading") naming the character and its column when one has no
// reading in `language`.
std::vector<TextSyllable> syllables_from_text(std::string_view text, Language language,
                                              const SourceLocation& where,
                                              const std::string& source_line = {});

// The syllables of a PW written as `TEXT P A` only, for the .pw reader: each sounded
// character's first reading, its column the character's (so that later messages point at the
// character). A syllable whose column lies inside the PW's text was read this way.
std::vector<Syllable> syllables_from_characters(const ProsodicWord& word, Language language);

// Notes for --verbose: each syllable read from a character with several readings, naming the
// one used and the others.
std::vector<Diagnostic> reading_choice_notes(const ProsodicWord& word, Language language);

// Warnings for written syllables that none of their character's readings allow, when the
// PW's sounded characters and its syllables pair one to one (otherwise nothing is said: a
// dictionary word may differ). Compares without case, and takes ü, u: and v as one letter.
std::vector<Diagnostic> check_written_syllables(const ProsodicWord& word, Language language);

// Spelling used to compare syllables: lower case, with ü and u: written v.
std::string normalized_syllable(std::string_view syllable);

// "U+592A".
std::string code_point_name(char32_t code_point);

} // namespace fapgen::synth
