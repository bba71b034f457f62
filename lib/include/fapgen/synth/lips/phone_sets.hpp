// The phone notations fapgen reads, each with a table from its phones to MPEG-4 visemes
// (docs/phone-sets.md): which set an utterance's labels are in, the mouth shapes its phones
// make, and the split of a romanised syllable into initial and final parts when only syllable
// timing is known.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/lips/syllable_split.hpp"
#include "fapgen/synth/lips/visemes.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/time.hpp"
#include "fapgen/synth/utterance.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth::lips {

enum class PhoneSet : std::uint8_t {
    jyutping,   // Jyutping initials, nuclei, codas and finals (tone digits ignored)
    pinyin,     // Pinyin initials and finals, parts of finals (tone digits ignored)
    espeak_yue, // espeak-ng yue-Latn-jyutping phoneme mnemonics
    espeak_cmn, // espeak-ng cmn-latn-pinyin phoneme mnemonics
    xsampa,     // X-SAMPA as MBROLA voices write it
    arpabet,    // ARPAbet's 39 phones, any case, stress digits ignored
    polly,      // Amazon Polly viseme codes
    azure,      // Azure / SAPI viseme IDs 0-21
};
inline constexpr std::size_t kPhoneSetCount = 8;

struct PhoneSetInfo {
    PhoneSet set;
    std::string_view key; // reports and settings
    std::string_view description;
};

inline constexpr std::array<PhoneSetInfo, kPhoneSetCount> kPhoneSets{{
    {PhoneSet::jyutping, "jyutping", "Jyutping initials and final parts"},
    {PhoneSet::pinyin, "pinyin", "Pinyin initials and final parts"},
    {PhoneSet::espeak_yue, "espeak-yue", "espeak-ng yue-Latn-jyutping phonemes"},
    {PhoneSet::espeak_cmn, "espeak-cmn", "espeak-ng cmn-latn-pinyin phonemes"},
    {PhoneSet::xsampa, "xsampa", "X-SAMPA (MBROLA)"},
    {PhoneSet::arpabet, "arpabet", "ARPAbet (Festival, flite, MaryTTS, CMUdict)"},
    {PhoneSet::polly, "polly", "Amazon Polly visemes"},
    {PhoneSet::azure, "azure", "Azure viseme IDs 0-21"},
}};

constexpr std::span<const PhoneSetInfo> phone_set_table() {
    return kPhoneSets;
}
constexpr const PhoneSetInfo& phone_set_info(PhoneSet s) {
    return kPhoneSets[static_cast<std::size_t>(s)];
}
constexpr std::optional<PhoneSet> find_phone_set(std::string_view key) {
    for (const PhoneSetInfo& s : kPhoneSets)
        if (s.key == key) return s.set;
    return std::nullopt;
}

// One viseme of a phone, over a share of the phone's duration.
struct VisemeStep {
    Viseme viseme;
    double share;           // of the phone's duration; a phone's shares sum to 1
    double amplitude = 1.0; // share of the viseme's targets to reach
    bool operator==(const VisemeStep&) const = default;
};

// What a phone does with the mouth: one viseme, or a sequence (diphthongs, finals with codas).
struct PhoneMouth {
    std::vector<VisemeStep> steps;
    PhoneClass phone_class = PhoneClass::vowel; // of the phone; later steps of a sequence take
                                                // their viseme's own class (viseme_class)
    bool transparent = false;                   // h: takes the next shape's viseme
    bool unreleased = false;                    // Cantonese -p -t -k: closed, not released
    bool operator==(const PhoneMouth&) const = default;
};

// The class a viseme's own phones have: pbm bilabial, fv labiodental, o and u rounded, ...
PhoneClass viseme_class(Viseme viseme);

// The mouth of a phone label of `set`, or nullopt when the set has no such phone. Silence
// labels (sil sp pau _ _: _| and the empty label, Polly "sil", Azure "0") are class pause.
std::optional<PhoneMouth> phone_mouth(PhoneSet set, std::string_view phone);

// Every phone label the set's table maps (silences included), for docs and help.
std::vector<std::string> phone_inventory(PhoneSet set);

// The set an utterance's phone labels are in: Polly timing -> polly, Azure -> azure, phones
// split from syllables ("romanisation") -> the language's romanisation. Otherwise the set that
// maps the most non-silent labels among espeak-ng of the language, the romanisation, X-SAMPA and
// ARPAbet, ties going to the earlier in that order; MBROLA .pho puts X-SAMPA first and Festival,
// flite and MaryTTS put ARPAbet first.
PhoneSet choose_phone_set(const PhoneOrigin& origin, Language language,
                          std::span<const Phone> phones);
// The same for timed phones, and for an utterance's origin, language and phones.
PhoneSet choose_phone_set(const PhoneOrigin& origin, Language language,
                          std::span<const Timed<Phone>> phones);
PhoneSet choose_phone_set(const Utterance& u);
// The set the origin alone decides (polly, azure, romanisation), or nullopt when the labels
// decide (then every phone of the utterance counts).
std::optional<PhoneSet> phone_set_of_origin(const PhoneOrigin& origin, Language language);

// The utterance's phones as mouth shapes tiling [0, u.end]: each phone's steps over their
// shares of its interval, Viseme::sil pause shapes in the gaps, a transparent phone (h) with the
// viseme of the next shape that is not transparent. An unknown phone warns ("unknown-phone", at
// the phone) and becomes the neutral shape (Viseme::sil, class tongue, so that its neighbours
// show through); with `strict` it throws fapgen::Error there instead.
Timeline<MouthShape> mouth_shapes(const Utterance& u, PhoneSet set, const DiagnosticSink& warnings,
                                  bool strict);

// mouth_shapes() as the phones arrive: the same shapes, in the same order, with the same
// warnings. A shape is final once a shape that is not transparent follows it (an h takes the
// viseme of the next shape); finish() adds the closing pause and ends the transparent ones.
class MouthShaper {
public:
    MouthShaper(PhoneSet set, DiagnosticSink warnings, bool strict);
    // The next phone of the utterance, in time order; its shapes point at phone `index`.
    void add(const Timed<Phone>& phone, std::size_t index);
    // The speech ends at `end`.
    void finish(Ticks end);
    // The shapes made so far, of which the first final_count() are final; after drop_front(n)
    // the first n are gone and shape i of the utterance is shapes()[i - dropped()].
    const std::vector<Timed<MouthShape>>& shapes() const { return shapes_; }
    std::size_t final_count() const { return shapes_.size() - pending_; }
    std::size_t dropped() const { return dropped_; }
    void drop_front(std::size_t n);
    std::vector<Timed<MouthShape>> take() { return std::move(shapes_); }

private:
    void pause(Ticks start, Ticks end);
    void push(Timed<MouthShape> shape, bool transparent);
    PhoneSet set_;
    DiagnosticSink warnings_;
    bool strict_ = false;
    Ticks t_ = 0;
    std::vector<Timed<MouthShape>> shapes_;
    std::size_t pending_ = 0; // transparent shapes at the end, waiting for the next viseme
    std::size_t dropped_ = 0;
};

// A syllable's parts with their times, tiling `time` exactly in integer ticks: the initial (if
// any; gw kw as a stop and "w") and the parts of the final, labelled in the jyutping (yue) or
// pinyin (cmn) phone set. Codas are written as in Jyutping ("i" "u" "m" "n" "ng"); the stop
// codas "-p" "-t" "-k" (unreleased); the [y] glide of Jyutping eoi "yu"; Pinyin finals spelled
// out by sound ("ao" -> "a" "u", "ong" -> "u" "ng", "ie" -> "i" "ê"), the apical vowel "-i".
// A syllable that is not of the romanisation is one part, its text.
std::vector<Timed<std::string>> split_syllable_phones(std::string_view syllable, Language language,
                                                      Interval time, FrameClock clock,
                                                      const SyllableSplitSettings& settings = {});

} // namespace fapgen::synth::lips
