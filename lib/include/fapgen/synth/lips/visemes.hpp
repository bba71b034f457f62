// The 15 MPEG-4 visemes (FAP 1's viseme_select values) and the classes of phones that the lip
// layer's coarticulation treats alike. A table drives the enum, its keys and its help text.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace fapgen::synth::lips {

// MPEG-4 viseme_select, in the standard's order 0-14.
enum class Viseme : std::uint8_t {
    sil = 0, // silence, the neutral mouth
    pbm,     // p b m
    fv,      // f v
    th,      // T D (th)
    td,      // t d
    kg,      // k g
    ch,      // tS dZ S (ch, j, sh)
    sz,      // s z
    nl,      // n l
    r,       // r
    aa,      // A: (a)
    e,       // e
    i,       // I (i)
    o,       // Q (o)
    u,       // U (u)
};
inline constexpr std::size_t kVisemeCount = 15;

struct VisemeInfo {
    Viseme viseme;
    std::string_view key;    // settings and reports: "sil", "pbm", ..., "u"
    std::string_view phones; // the standard's example phones, for help and docs
};

inline constexpr std::array<VisemeInfo, kVisemeCount> kVisemes{{
    {Viseme::sil, "sil", "silence"},
    {Viseme::pbm, "pbm", "p b m"},
    {Viseme::fv, "fv", "f v"},
    {Viseme::th, "th", "T D"},
    {Viseme::td, "td", "t d"},
    {Viseme::kg, "kg", "k g"},
    {Viseme::ch, "ch", "tS dZ S"},
    {Viseme::sz, "sz", "s z"},
    {Viseme::nl, "nl", "n l"},
    {Viseme::r, "r", "r"},
    {Viseme::aa, "aa", "A:"},
    {Viseme::e, "e", "e"},
    {Viseme::i, "i", "I"},
    {Viseme::o, "o", "Q"},
    {Viseme::u, "u", "U"},
}};

constexpr std::span<const VisemeInfo> viseme_table() {
    return kVisemes;
}
constexpr const VisemeInfo& viseme_info(Viseme v) {
    return kVisemes[static_cast<std::size_t>(v)];
}
constexpr int viseme_number(Viseme v) {
    return static_cast<int>(v);
}
constexpr std::optional<Viseme> find_viseme(std::string_view key) {
    for (const VisemeInfo& v : kVisemes)
        if (v.key == key) return v.viseme;
    return std::nullopt;
}

// How a phone behaves in coarticulation: its dominance over its neighbours, per articulatory
// group, is set per class (the lip settings' dominance table).
enum class PhoneClass : std::uint8_t {
    pause,        // silence: the mouth relaxes towards closed
    vowel,        // moderate dominance on every group
    rounded,      // rounded vowels and w: strong, early-reaching protrusion
    bilabial,     // p b m: must close, dominant on opening
    labiodental,  // f v: lower lip to the upper teeth
    postalveolar, // tS dZ S, Mandarin retroflex and alveolo-palatal: protruded
    sibilant,     // s z and alveolar affricates: narrow jaw
    tongue,       // t d n l k g T D r: weak on the lips, borrow the vowel's shape
    glottal,      // h: nearly transparent
};
inline constexpr std::size_t kPhoneClassCount = 9;

struct PhoneClassInfo {
    PhoneClass phone_class;
    std::string_view key; // settings and reports
    std::string_view description;
};

inline constexpr std::array<PhoneClassInfo, kPhoneClassCount> kPhoneClasses{{
    {PhoneClass::pause, "pause", "silence"},
    {PhoneClass::vowel, "vowel", "unrounded vowels"},
    {PhoneClass::rounded, "rounded", "rounded vowels and w"},
    {PhoneClass::bilabial, "bilabial", "p b m"},
    {PhoneClass::labiodental, "labiodental", "f v"},
    {PhoneClass::postalveolar, "postalveolar", "tS dZ S, retroflex and alveolo-palatal"},
    {PhoneClass::sibilant, "sibilant", "s z ts dz"},
    {PhoneClass::tongue, "tongue", "t d n l k g T D r"},
    {PhoneClass::glottal, "glottal", "h"},
}};

constexpr std::span<const PhoneClassInfo> phone_class_table() {
    return kPhoneClasses;
}
constexpr const PhoneClassInfo& phone_class_info(PhoneClass c) {
    return kPhoneClasses[static_cast<std::size_t>(c)];
}
constexpr std::optional<PhoneClass> find_phone_class(std::string_view key) {
    for (const PhoneClassInfo& c : kPhoneClasses)
        if (c.key == key) return c.phone_class;
    return std::nullopt;
}

// A mouth shape to reach over an interval: what the lip layer's coarticulation blends. The
// phones of an utterance become a timeline of these, tiling it from 0 to its end, with pause
// shapes in the gaps.
struct MouthShape {
    Viseme viseme = Viseme::sil;
    double amplitude = 1.0; // share of the viseme's targets to reach (0.7 for a reduced [a])
    PhoneClass phone_class = PhoneClass::pause;
    // The phone it comes from (index into Utterance::phones), or kNoPhone for a pause.
    std::size_t phone = kNoPhone;
    static constexpr std::size_t kNoPhone = static_cast<std::size_t>(-1);
    bool operator==(const MouthShape&) const = default;
};

} // namespace fapgen::synth::lips
