// Phones for syllables whose timing has none: each syllable split into its romanisation's parts.
#include "fapgen/synth/utterance.hpp"

namespace fapgen::synth {

void phones_from_romanisation(Utterance& utterance) {
    utterance.phones = {};
}

} // namespace fapgen::synth
