// One synthesis, as `fapgen synth` runs it once its options are read, and as `fapgen batch`
// runs it for each line of a manifest: the same bytes either way.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/fap/players.hpp"
#include "fapgen/synth/layer.hpp"
#include "fapgen/synth/model.hpp"
#include "utterance_options.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace fapgen::cli {

// What one synthesis is asked for, already checked (check_utterance_options, --lang, the
// layers' modes, --seed, --fps).
struct SynthJob {
    UtteranceOptions input; // --pw, --timing, --timing-format, --tier, --model, --verbose
    synth::Language language = synth::Language::yue;
    std::string output = "-";          // -o; "-" is standard output
    std::string stream_name;           // --name; empty: the output file's name, or fapgen.fap
    int fps = 25;                      // 1 to 1000
    std::optional<std::uint64_t> seed; // empty: the model's rng.seed
    std::vector<synth::LayerChoice> layers = synth::default_layers();
    bool strict = false;
    bool quiet = false; // no progress line
    bool live = false;  // --live: frames written as they are made, under an open frame count
    // --target: the form that player reads (FAPs 1 and 2 in its layout, within its limits);
    // empty: the form every player reads.
    std::optional<fap::Player> target;
};

// Reads the job's input one PW at a time, renders its face as it comes and writes the stream
// (docs/streaming.md): through fap::OutputFile, so that the output is complete or not written
// at all, or with `live` straight out, flushed PW by PW. Warnings and notes go to `warnings`, the
// progress line (on a terminal, unless `quiet`) cleared first. Throws fapgen::Error on bad input
// and std::runtime_error when a file cannot be opened or written. Jobs may run on several
// threads at once as long as they write different outputs.
void synthesize(const SynthJob& job, const DiagnosticSink& warnings);

} // namespace fapgen::cli
