// What load_utterance and UtteranceStream share.
#pragma once

#include "fapgen/synth/utterance.hpp"

#include <optional>
#include <vector>

namespace fapgen::synth::detail {

void note_word(const ProsodicWord& w, const UtteranceInput& input, const DiagnosticSink& note);
Utterance utterance_from(std::optional<Timing> timing, std::vector<ProsodicWord> words,
                         const UtteranceInput& input, const ModelSettings& settings);
// Throws at `where` when the speech is longer than kMaxSpeech.
void check_speech_length(Ticks end, const SourceLocation& where);

} // namespace fapgen::synth::detail
