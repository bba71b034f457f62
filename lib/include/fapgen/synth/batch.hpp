// A batch manifest: one utterance per line, `ANNOTATION TIMING OUTPUT [KEY=VALUE ...]`, each
// line what one `fapgen synth` would be given (docs/batch.md). The whole manifest is checked at
// once, every error located at MANIFEST:LINE:COL, before anything is synthesised.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/layer.hpp"
#include "fapgen/synth/model.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

// One field of a manifest line: its text with quotes and escapes resolved, and where it was
// written (the bytes it takes on the line, quotes included).
struct ManifestField {
    std::string text;
    std::size_t column = 0; // 1-based
    std::size_t width = 0;
};

// Splits a line into fields at spaces and tabs. A double quote starts a quoted run, in which
// spaces and tabs are kept and `\"` and `\\` stand for `"` and `\`; a field may join quoted and
// unquoted runs (`name="a b"`), and outside quotes a backslash is an ordinary character. Throws
// fapgen::Error at `where` (file and line; the column is set) for a quote left open or another
// escape.
std::vector<ManifestField> split_manifest_line(std::string_view line, const SourceLocation& where);

// The options a line may set after its three paths, each as `fapgen synth` has it; the layers'
// keys (`head`, `lips`) come from the layer table.
enum class ManifestKey {
    seed,
    lang,
    model,
    fps,
    timing_format,
    tier,
    name,
    strict,
    verbose,
    living
};

struct ManifestKeyInfo {
    ManifestKey key;
    std::string_view name;  // as written before '=', the same as synth's option
    std::string_view value; // what it takes, for messages and docs
};

std::span<const ManifestKeyInfo> manifest_key_table();

// One utterance line, validated: what `fapgen synth` would be run with. Paths are resolved
// against the manifest's folder.
struct ManifestEntry {
    SourceLocation where; // the manifest, the line, column 1
    std::string source_line;
    std::size_t ordinal = 0; // among the utterance lines (comments and blanks not counted), from 0
    std::string annotation;  // --pw; empty for '-': the timing carries its own (syllable list)
    std::string timing;      // --timing; empty for '-': nominal durations
    std::string output;      // -o
    Language language = Language::yue;
    std::string model;                        // --model; empty: the defaults
    int fps = 25;                             // 1 to 1000
    std::optional<std::uint64_t> seed;        // empty: the model's rng.seed
    std::vector<LayerChoice> layers;          // every layer, in table order
    std::optional<std::string> timing_format; // empty: detected
    std::string tier;
    std::string name; // the header's stream name; empty: the output file's name
    bool strict = false;
    bool verbose = false;
};

struct Manifest {
    std::vector<ManifestEntry> entries; // the lines without errors, in order
    // One error per bad line (the first found on it), then the outputs that clash with another
    // line's, sorted by line; when there are any the manifest must not be run.
    std::vector<Diagnostic> errors;
    std::size_t utterance_lines = 0; // lines that are neither blank nor comments
};

// Parses a manifest's text. `name` names it in messages; relative paths in it are taken
// relative to `folder` (kept as written when `folder` is empty). Never throws for bad content.
Manifest parse_manifest(std::string_view text, const std::string& name, const std::string& folder);

// `--shard K/N`: the K-th of N shards, which takes utterance lines K, K + N, K + 2N, ...
struct Shard {
    std::size_t index = 1; // K, from 1
    std::size_t count = 1; // N
    bool contains(std::size_t ordinal) const { return ordinal % count == index - 1; }
};

// "K/N" with whole numbers 1 <= K <= N; nullopt otherwise.
std::optional<Shard> parse_shard(std::string_view text);

} // namespace fapgen::synth
