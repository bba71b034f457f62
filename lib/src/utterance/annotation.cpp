#include "fapgen/synth/annotation.hpp"

#include "common/text.hpp"
#include "fapgen/fap/utf8.hpp"
#include "fapgen/synth/readings.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <utility>

namespace fapgen::synth {

Error ProsodicWord::error(std::size_t column, std::size_t span, std::string code,
                          std::string message) const {
    return error_at({where.file, where.line, column}, source_line, span, std::move(code),
                    std::move(message));
}

std::string ProsodicWord::syllable_position(std::size_t syllable) const {
    return fmt::format("{}:{}:{}", where.file, where.line, syllables.at(syllable).column);
}

namespace {

bool is_romanisation_letter(std::string_view s, std::size_t& i) {
    char c = s[i];
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == ':') return ++i, true;
    if (s.substr(i, 2) == "\xC3\xBC" || s.substr(i, 2) == "\xC3\x9C") return i += 2, true; // ü Ü
    return false;
}

// Marks the syllables whose characters belong to a word of the stress lexicon; applies only
// where characters and syllables pair one to one.
void apply_stress_lexicon(ProsodicWord& word, const std::vector<std::string>& lexicon) {
    std::vector<std::string_view> characters = fap::utf8::split(word.text);
    if (characters.size() != word.syllables.size()) return;
    for (const std::string& entry : lexicon) {
        std::vector<std::string_view> needle = fap::utf8::split(entry);
        if (needle.empty() || needle.size() > characters.size()) continue;
        for (std::size_t i = 0; i + needle.size() <= characters.size(); ++i) {
            bool match = true;
            for (std::size_t k = 0; k < needle.size() && match; ++k)
                match = characters[i + k] == needle[k];
            if (!match) continue;
            for (std::size_t k = 0; k < needle.size(); ++k) {
                Syllable& s = word.syllables[i + k];
                if (!s.stressed) s.stress_from_lexicon = true;
                s.stressed = true;
            }
        }
    }
}

} // namespace

struct AnnotationReader::Impl {
    std::istream& in;
    std::string file;
    Language language;
    const ModelSettings& settings;
    std::size_t line_number = 0;
    std::size_t last_line_size = 0; // for "the annotation ended here"
    std::size_t words = 0;

    Error error(const std::string& line, std::size_t column, std::size_t span, std::string code,
                std::string message) const {
        return error_at({file, line_number, column}, line, span, std::move(code),
                        std::move(message));
    }

    double read_share(const std::string& line, const std::vector<text::Token>& tokens,
                      std::size_t i, std::string_view name) const {
        if (i >= tokens.size()) {
            std::size_t column = tokens.back().column + tokens.back().text.size();
            throw error(line, column, 1, "missing-pa",
                        fmt::format("expected {} (a decimal in [0, 1]) after the PW text and its "
                                    "expressivity, found end of line",
                                    name));
        }
        const text::Token& t = tokens[i];
        std::optional<double> value = text::parse_decimal(t.text);
        if (!value) {
            bool negative =
                t.text.size() > 1 && t.text[0] == '-' && text::parse_decimal(t.text.substr(1));
            throw error(line, t.column, t.text.size(), negative ? "pa-range" : "bad-number",
                        fmt::format("expected {}{} in [0, 1], found '{}'",
                                    negative ? "" : "a decimal ", name, t.text));
        }
        if (*value > 1.0)
            throw error(line, t.column, t.text.size(), "pa-range",
                        fmt::format("expected {} in [0, 1], found {}", name, t.text));
        return *value;
    }

    Syllable read_syllable(const std::string& line, const text::Token& t) const {
        const LanguageInfo& lang = language_info(language);
        Syllable s;
        s.column = t.column;
        std::string_view body = t.text;
        if (!body.empty() && body.back() == '*') {
            s.stressed = true;
            body.remove_suffix(1);
        }
        if (body.empty() || body.back() < '0' || body.back() > '9')
            throw error(line, t.column, t.text.size(), "missing-tone",
                        fmt::format("expected a {} syllable ending in its tone digit (e.g. {}), "
                                    "found '{}'",
                                    lang.romanisation, language == Language::yue ? "taai3" : "tai4",
                                    t.text));
        char tone = body.back();
        if (lang.tones.find(tone) == std::string_view::npos)
            throw error(line, t.column + body.size() - 1, 1, "unknown-tone",
                        fmt::format("expected a {} tone {}-{} (--lang {}), found tone {} in '{}'",
                                    lang.romanisation, lang.tones.front(), lang.tones.back(),
                                    lang.key, tone, t.text));
        std::string_view base = body.substr(0, body.size() - 1);
        std::size_t i = 0;
        while (i < base.size())
            if (!is_romanisation_letter(base, i))
                throw error(line, t.column + i, 1, "bad-syllable",
                            fmt::format("expected a romanised syllable (letters, then a tone "
                                        "digit), found '{}'",
                                        t.text));
        if (base.empty())
            throw error(line, t.column, t.text.size(), "bad-syllable",
                        fmt::format("expected letters before the tone digit, found '{}'", t.text));
        s.text = std::string(body);
        s.base = std::string(base);
        s.tone = tone - '0';
        return s;
    }

    std::optional<ProsodicWord> next() {
        std::string line;
        while (text::read_line(in, line)) {
            ++line_number;
            // A byte-order mark (as Windows editors save UTF-8) is not part of the first PW.
            if (line_number == 1 && line.starts_with(fap::utf8::kByteOrderMark))
                line.erase(0, fap::utf8::kByteOrderMark.size());
            // The text goes into messages, plots and pages: it must be UTF-8 as it is read.
            if (auto bad = fap::utf8::first_invalid(line))
                throw error(line, bad->offset + 1, 1, "bad-utf8", bad->message);
            last_line_size = line.size();
            std::string_view content = line;
            if (auto hash = content.find('#'); hash != std::string_view::npos)
                content = content.substr(0, hash);
            std::vector<text::Token> tokens = text::split_blank(content);
            if (tokens.empty()) continue;

            ProsodicWord word;
            word.text = std::string(tokens[0].text);
            word.where = {file, line_number, 1};
            word.source_line = line;
            word.index = words++;
            word.pleasure = read_share(line, tokens, 1, "P");
            word.arousal = read_share(line, tokens, 2, "A");
            if (tokens.size() < 4) { // no syllables written: the characters' Unihan readings
                word.syllables = syllables_from_characters(word, language);
                if (word.syllables.empty()) // punctuation only: nothing to time or nod on
                    throw error(line, tokens[0].column, tokens[0].text.size(), "missing-syllables",
                                fmt::format("expected a PW with at least one syllable (characters "
                                            "with readings, or syllables after P and A), found "
                                            "'{}' without a sounded character",
                                            tokens[0].text));
            }
            for (std::size_t i = 3; i < tokens.size(); ++i)
                word.syllables.push_back(read_syllable(line, tokens[i]));
            apply_stress_lexicon(word, settings.stress_lexicon);
            return word;
        }
        if (in.bad())
            throw error_at({file, line_number, 0}, "", 1, "read-error",
                           "expected readable text, found an I/O error");
        return std::nullopt;
    }
};

AnnotationReader::AnnotationReader(std::istream& in, std::string file_name, Language language,
                                   const ModelSettings& settings)
    : impl_(std::make_unique<Impl>(Impl{in, std::move(file_name), language, settings})) {}
AnnotationReader::~AnnotationReader() = default;

std::optional<ProsodicWord> AnnotationReader::next() {
    return impl_->next();
}
const std::string& AnnotationReader::file_name() const {
    return impl_->file;
}
SourceLocation AnnotationReader::end_location() const {
    // An empty stream ends at line 1, column 1; otherwise just after the last line's text.
    return {impl_->file, std::max<std::size_t>(impl_->line_number, 1), impl_->last_line_size + 1};
}

std::vector<ProsodicWord> read_annotation(std::istream& in, const std::string& file_name,
                                          Language language, const ModelSettings& settings) {
    AnnotationReader reader(in, file_name, language, settings);
    std::vector<ProsodicWord> words;
    while (auto word = reader.next())
        words.push_back(std::move(*word));
    if (words.empty())
        throw error_at(reader.end_location(), "", 1, "no-words",
                       "expected at least one prosodic word ('TEXT P A SYLLABLE...'), found none");
    return words;
}

} // namespace fapgen::synth
