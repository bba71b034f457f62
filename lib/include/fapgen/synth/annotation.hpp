// Prosodic-word annotations (`.pw`): one PW per line, `TEXT P A SYLLABLE...` (docs/pw-format.md).
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/model.hpp"

#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fapgen::synth {

struct Syllable {
    std::string text; // as written, without the stress mark: "zeoi3"
    std::string base; // without the tone digit: "zeoi"
    int tone = 0;
    bool stressed = false; // marked with '*' or through the stress lexicon
    bool stress_from_lexicon = false;
    std::size_t column = 0; // 1-based byte column in the PW's line
};

struct ProsodicWord {
    std::string text; // the characters, e.g. "最受歡迎"
    double pleasure = 0;
    double arousal = 0;
    std::vector<Syllable> syllables;
    SourceLocation where;    // the line, column 1
    std::string source_line; // for carets in later messages
    std::size_t index = 0;   // 0-based position in the utterance

    // Error at a column of this PW's line, spanning `span` bytes.
    Error error(std::size_t column, std::size_t span, std::string code, std::string message) const;
    // "FILE:LINE:COL" of a syllable, for messages that name the annotation from elsewhere.
    std::string syllable_position(std::size_t syllable) const;
};

// Reads PWs one at a time, so that an utterance can be processed as it arrives.
class AnnotationReader {
public:
    AnnotationReader(std::istream& in, std::string file_name, Language language,
                     const ModelSettings& settings);
    ~AnnotationReader();
    AnnotationReader(const AnnotationReader&) = delete;
    AnnotationReader& operator=(const AnnotationReader&) = delete;

    // The next PW, or nullopt at the end. Throws fapgen::Error on malformed lines.
    std::optional<ProsodicWord> next();
    const std::string& file_name() const;
    // Location just after the last line read, for "the annotation ended here" messages.
    SourceLocation end_location() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// All PWs of a stream; throws fapgen::Error, including for an annotation without any PW.
std::vector<ProsodicWord> read_annotation(std::istream& in, const std::string& file_name,
                                          Language language, const ModelSettings& settings);

} // namespace fapgen::synth
