// Phone -> viseme tables, one per phone set, written as rows: a label, its viseme steps
// ("o:65 kg:35": o over 65 % of the phone, then kg; "aa*70": [a] reached at 70 %), its class
// and flags. The choices follow the MPEG-4 viseme classes and the published Chinese tables of
// Azure (zh-HK, zh-CN) and Polly (cmn-CN), as docs/phone-sets.md lists them.
#include "fapgen/synth/lips/phone_sets.hpp"

#include "common/text.hpp"
#include "fapgen/synth/phone_grouping.hpp"
#include "fapgen/synth/timing.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace fapgen::synth::lips {
namespace {

using text::lower;
using text::upper;

using PC = PhoneClass;

enum Flags : std::uint8_t { kNone = 0, kTransparent = 1, kUnreleased = 2 };

struct Row {
    std::string_view label;
    std::string_view steps;
    PhoneClass phone_class;
    std::uint8_t flags = kNone;
};

// ---- Jyutping: initials, nuclei, codas, syllabic nasals ---------------------------------------
// Whole finals and syllables ("ong", "gwong2") are split as split_syllable_phones splits them at
// the reference syllable and composed from these rows.
constexpr Row kJyutping[] = {
    // initials (and the codas m n ng, the syllabic m ng: the same lips)
    {"b", "pbm", PC::bilabial},
    {"p", "pbm", PC::bilabial},
    {"m", "pbm", PC::bilabial},
    {"f", "fv", PC::labiodental},
    {"d", "td", PC::tongue},
    {"t", "td", PC::tongue},
    {"n", "nl", PC::tongue},
    {"l", "nl", PC::tongue},
    {"g", "kg", PC::tongue},
    {"k", "kg", PC::tongue},
    {"ng", "kg", PC::tongue},
    {"h", "kg", PC::glottal, kTransparent},
    {"gw", "kg:50 u:50", PC::rounded}, // rounded from the velar's start
    {"kw", "kg:50 u:50", PC::rounded},
    {"w", "u", PC::rounded},
    {"z", "sz", PC::sibilant}, // Cantonese affricates are alveolar
    {"c", "sz", PC::sibilant},
    {"s", "sz", PC::sibilant},
    {"j", "i", PC::vowel},
    // nuclei (and the glide codas i u, and eoi's [y] glide "yu")
    {"aa", "aa", PC::vowel},
    {"a", "aa*70", PC::vowel}, // [ɐ], short and less open
    {"e", "e", PC::vowel},
    {"i", "i", PC::vowel},
    {"o", "o", PC::rounded},
    {"oe", "o", PC::rounded},
    {"eo", "o", PC::rounded},
    {"u", "u", PC::rounded},
    {"yu", "u", PC::rounded},
    // unreleased stop codas
    {"-p", "pbm", PC::bilabial, kUnreleased},
    {"-t", "td", PC::tongue, kUnreleased},
    {"-k", "kg", PC::tongue, kUnreleased},
};

// ---- Pinyin: initials, zero-initial glides, parts of finals -----------------------------------
constexpr Row kPinyin[] = {
    {"b", "pbm", PC::bilabial},     {"p", "pbm", PC::bilabial},
    {"m", "pbm", PC::bilabial},     {"f", "fv", PC::labiodental},
    {"d", "td", PC::tongue},        {"t", "td", PC::tongue},
    {"n", "nl", PC::tongue}, // also the coda -n
    {"l", "nl", PC::tongue},        {"g", "kg", PC::tongue},
    {"k", "kg", PC::tongue},        {"h", "kg", PC::tongue}, // [x], velar (Azure and Polly: k)
    {"ng", "kg", PC::tongue},                                // the coda -ng
    {"j", "ch", PC::postalveolar},  {"q", "ch", PC::postalveolar},
    {"x", "ch", PC::postalveolar},  {"zh", "ch", PC::postalveolar},
    {"ch", "ch", PC::postalveolar}, {"sh", "ch", PC::postalveolar},
    {"r", "ch", PC::postalveolar},  {"z", "sz", PC::sibilant},
    {"c", "sz", PC::sibilant},      {"s", "sz", PC::sibilant},
    {"y", "i", PC::vowel},          {"w", "u", PC::rounded},
    {"a", "aa", PC::vowel},         {"o", "o", PC::rounded},
    {"e", "e", PC::vowel}, // [ɤ], [ə]
    {"ê", "e", PC::vowel}, // [ɛ]
    {"i", "i", PC::vowel},          {"u", "u", PC::rounded},
    {"ü", "u", PC::rounded},        {"er", "r", PC::vowel},
    {"-i", "i*60", PC::vowel}, // apical, after z c s zh ch sh r
};

// ---- espeak-ng yue-Latn-jyutping phoneme mnemonics --------------------------------------------
constexpr Row kEspeakYue[] = {
    {"b", "pbm", PC::bilabial},
    {"p", "pbm", PC::bilabial},
    {"m", "pbm", PC::bilabial},
    {"f", "fv", PC::labiodental},
    {"d", "td", PC::tongue},
    {"t", "td", PC::tongue},
    {"n", "nl", PC::tongue},
    {"l", "nl", PC::tongue},
    {"g", "kg", PC::tongue},
    {"k", "kg", PC::tongue},
    {"N", "kg", PC::tongue},
    {"h", "kg", PC::glottal, kTransparent},
    {"w", "u", PC::rounded},
    {"j", "i", PC::vowel},
    {"z", "sz", PC::sibilant},
    {"c", "sz", PC::sibilant},
    {"s", "sz", PC::sibilant},
    {"aa", "aa", PC::vowel},
    {"aai", "aa:60 i:40", PC::vowel},
    {"aau", "aa:60 u:40", PC::vowel},
    {"a", "aa*70", PC::vowel},
    {"ai", "aa:60*70 i:40", PC::vowel},
    {"au", "aa:60*70 u:40", PC::vowel},
    {"e", "e", PC::vowel},
    {"ei", "e:60 i:40", PC::vowel},
    {"eu", "e:60 u:40", PC::vowel},
    {"i", "i", PC::vowel},
    {"iu", "i:60 u:40", PC::vowel},
    {"o", "o", PC::rounded},
    {"oi", "o:60 i:40", PC::rounded},
    {"ou", "o:60 u:40", PC::rounded},
    {"u", "u", PC::rounded},
    {"ui", "u:60 i:40", PC::rounded},
    {"oe", "o", PC::rounded},
    {"eo", "o", PC::rounded},
    {"eoi", "o:60 u:40", PC::rounded}, // ends in [y]
    {"yu", "u", PC::rounded},
    {"ang", "aa:65*70 kg:35", PC::vowel},
    {"aang", "aa:65 kg:35", PC::vowel},
    {"eng", "e:65 kg:35", PC::vowel},
    {"ing", "i:65 kg:35", PC::vowel},
    {"ong", "o:65 kg:35", PC::rounded},
    {"ung", "u:65 kg:35", PC::rounded},
    {"oeng", "o:65 kg:35", PC::rounded},
    {"ng", "kg", PC::tongue}, // syllabic
};

// ---- espeak-ng cmn-latn-pinyin phoneme mnemonics ----------------------------------------------
constexpr Row kEspeakCmn[] = {
    {"p", "pbm", PC::bilabial},
    {"ph", "pbm", PC::bilabial},
    {"m", "pbm", PC::bilabial},
    {"f", "fv", PC::labiodental},
    {"t", "td", PC::tongue},
    {"th", "td", PC::tongue},
    {"n", "nl", PC::tongue},
    {"l", "nl", PC::tongue},
    {"k", "kg", PC::tongue},
    {"kh", "kg", PC::tongue},
    {"N", "kg", PC::tongue},
    {"X", "kg", PC::tongue},
    {"ts", "sz", PC::sibilant},
    {"tsh", "sz", PC::sibilant},
    {"s", "sz", PC::sibilant},
    {"ts.", "ch", PC::postalveolar},
    {"ts.h", "ch", PC::postalveolar},
    {"s.", "ch", PC::postalveolar},
    {"z.", "ch", PC::postalveolar},
    {"tS;", "ch", PC::postalveolar},
    {"tS;h", "ch", PC::postalveolar},
    {"S;", "ch", PC::postalveolar},
    {"j", "i", PC::vowel},
    {"w", "u", PC::rounded},
    {";", "i", PC::vowel},
    {"A", "aa", PC::vowel},
    {"a", "aa", PC::vowel},
    {"@", "e*70", PC::vowel}, // reduced
    {"@r", "r", PC::vowel},
    {"E", "e", PC::vowel},
    {"o", "o", PC::rounded},
    {"o-", "e", PC::vowel},
    {"i", "i", PC::vowel},
    {"i.", "i*60", PC::vowel}, // apical
    {"i[", "i*60", PC::vowel},
    {"u", "u", PC::rounded},
    {"y", "u", PC::rounded},
    {"ai", "aa:60 i:40", PC::vowel},
    {"ei", "e:60 i:40", PC::vowel},
    {"Au", "aa:60 u:40", PC::vowel},
    {"ou", "o:60 u:40", PC::rounded},
    {"ong", "u:65 kg:35", PC::rounded},
    {"iA", "i:25 aa:75", PC::vowel},
    {"iE", "i:25 e:75", PC::vowel},
    {"io", "i:25 o:75", PC::vowel},
    {"iou", "i:25 o:45 u:30", PC::vowel},
    {"ua", "u:25 aa:75", PC::rounded},
    {"uai", "u:25 aa:45 i:30", PC::rounded},
    {"uei", "u:25 e:45 i:30", PC::rounded},
    {"uo", "u:25 o:75", PC::rounded},
    {"u@", "u:25 e:75*70", PC::rounded},
    {"y&", "u:25 aa:75", PC::rounded},
    {"y@", "u:25 e:75*70", PC::rounded},
    {"yE", "u:25 e:75", PC::rounded},
    {"yi", "u:25 i:75", PC::rounded},
    {"yu", "u", PC::rounded},
};

// ---- X-SAMPA symbols; a label is read as symbols and diacritics ("t_h", "a:i", "k_w") ---------
constexpr Row kXsampa[] = {
    {"p", "pbm", PC::bilabial},
    {"b", "pbm", PC::bilabial},
    {"m", "pbm", PC::bilabial},
    {"B", "pbm", PC::bilabial},
    {"f", "fv", PC::labiodental},
    {"v", "fv", PC::labiodental},
    {"F", "fv", PC::labiodental},
    {"P", "fv", PC::labiodental},
    {"T", "th", PC::tongue},
    {"D", "th", PC::tongue},
    {"t", "td", PC::tongue},
    {"d", "td", PC::tongue},
    {"4", "td", PC::tongue},
    {"n", "nl", PC::tongue},
    {"n`", "nl", PC::tongue},
    {"J", "nl", PC::tongue},
    {"l", "nl", PC::tongue},
    {"l`", "nl", PC::tongue},
    {"L", "nl", PC::tongue},
    {"5", "nl", PC::tongue},
    {"k", "kg", PC::tongue},
    {"g", "kg", PC::tongue},
    {"c", "kg", PC::tongue},
    {"J\\", "kg", PC::tongue},
    {"q", "kg", PC::tongue},
    {"N", "kg", PC::tongue},
    {"x", "kg", PC::tongue},
    {"G", "kg", PC::tongue},
    {"X", "kg", PC::tongue},
    {"R", "kg", PC::tongue},
    {"h", "kg", PC::glottal, kTransparent},
    {"h\\", "kg", PC::glottal, kTransparent},
    {"?", "kg", PC::glottal, kTransparent},
    {"ts", "sz", PC::sibilant},
    {"dz", "sz", PC::sibilant},
    {"s", "sz", PC::sibilant},
    {"z", "sz", PC::sibilant},
    {"tS", "ch", PC::postalveolar},
    {"dZ", "ch", PC::postalveolar},
    {"S", "ch", PC::postalveolar},
    {"Z", "ch", PC::postalveolar},
    {"ts`", "ch", PC::postalveolar},
    {"dz`", "ch", PC::postalveolar},
    {"s`", "ch", PC::postalveolar},
    {"z`", "ch", PC::postalveolar},
    {"ts\\", "ch", PC::postalveolar},
    {"dz\\", "ch", PC::postalveolar},
    {"tC", "ch", PC::postalveolar},
    {"dZ\\", "ch", PC::postalveolar},
    {"s\\", "ch", PC::postalveolar},
    {"z\\", "ch", PC::postalveolar},
    {"C", "ch", PC::postalveolar},
    {"r", "r", PC::tongue},
    {"r\\", "r", PC::tongue},
    {"r\\`", "r", PC::tongue},
    {"j", "i", PC::vowel},
    {"w", "u", PC::rounded},
    {"H", "u", PC::rounded},
    {"W", "u", PC::rounded},
    {"i", "i", PC::vowel},
    {"I", "i", PC::vowel},
    {"1", "i*60", PC::vowel},   // [ɨ]
    {"i\\", "i*60", PC::vowel}, // apical
    {"i`", "i*60", PC::vowel},
    {"M", "i*60", PC::vowel}, // [ɯ]
    {"y", "u", PC::rounded},
    {"Y", "u", PC::rounded},
    {"}", "u", PC::rounded},
    {"u", "u", PC::rounded},
    {"U", "u", PC::rounded},
    {"e", "e", PC::vowel},
    {"E", "e", PC::vowel},
    {"7", "e", PC::vowel},
    {"@", "e*70", PC::vowel},
    {"3", "e*70", PC::vowel},
    {"@`", "r", PC::vowel},
    {"3`", "r", PC::vowel},
    {"a`", "r", PC::vowel},
    {"2", "o", PC::rounded},
    {"8", "o", PC::rounded},
    {"9", "o", PC::rounded},
    {"o", "o", PC::rounded},
    {"O", "o", PC::rounded},
    {"Q", "o", PC::rounded},
    {"a", "aa", PC::vowel},
    {"A", "aa", PC::vowel},
    {"{", "aa", PC::vowel},
    {"&", "aa", PC::vowel},
    {"6", "aa*70", PC::vowel},
    {"V", "aa*70", PC::vowel},
};

// ---- ARPAbet: the 39 phones, and TS DZ AX as some lexicons add them ---------------------------
constexpr Row kArpabet[] = {
    {"AA", "aa", PC::vowel},
    {"AE", "aa", PC::vowel},
    {"AH", "aa*70", PC::vowel},
    {"AO", "o", PC::rounded},
    {"AW", "aa:60 u:40", PC::vowel},
    {"AY", "aa:60 i:40", PC::vowel},
    {"EH", "e", PC::vowel},
    {"ER", "r", PC::vowel},
    {"EY", "e:60 i:40", PC::vowel},
    {"IH", "i", PC::vowel},
    {"IY", "i", PC::vowel},
    {"OW", "o:60 u:40", PC::rounded},
    {"OY", "o:60 i:40", PC::rounded},
    {"UH", "u", PC::rounded},
    {"UW", "u", PC::rounded},
    {"B", "pbm", PC::bilabial},
    {"CH", "ch", PC::postalveolar},
    {"D", "td", PC::tongue},
    {"DH", "th", PC::tongue},
    {"F", "fv", PC::labiodental},
    {"G", "kg", PC::tongue},
    {"HH", "kg", PC::glottal, kTransparent},
    {"JH", "ch", PC::postalveolar},
    {"K", "kg", PC::tongue},
    {"L", "nl", PC::tongue},
    {"M", "pbm", PC::bilabial},
    {"N", "nl", PC::tongue},
    {"NG", "kg", PC::tongue},
    {"P", "pbm", PC::bilabial},
    {"R", "r", PC::tongue},
    {"S", "sz", PC::sibilant},
    {"SH", "ch", PC::postalveolar},
    {"T", "td", PC::tongue},
    {"TH", "th", PC::tongue},
    {"V", "fv", PC::labiodental},
    {"W", "u", PC::rounded},
    {"Y", "i", PC::vowel},
    {"Z", "sz", PC::sibilant},
    {"ZH", "ch", PC::postalveolar},
    {"TS", "sz", PC::sibilant},
    {"DZ", "sz", PC::sibilant},
    {"AX", "aa*70", PC::vowel},
};

// ---- Amazon Polly visemes ---------------------------------------------------------------------
constexpr Row kPolly[] = {
    {"p", "pbm", PC::bilabial},    {"t", "td", PC::tongue}, {"S", "ch", PC::postalveolar},
    {"J", "ch", PC::postalveolar}, {"T", "th", PC::tongue}, {"f", "fv", PC::labiodental},
    {"k", "kg", PC::tongue},       {"i", "i", PC::vowel},   {"r", "r", PC::tongue},
    {"s", "sz", PC::sibilant},     {"u", "u", PC::rounded}, {"@", "e*70", PC::vowel},
    {"a", "aa", PC::vowel},        {"e", "e", PC::vowel},   {"E", "e", PC::vowel},
    {"o", "o", PC::rounded},       {"O", "o", PC::rounded},
};

// ---- Azure / SAPI viseme IDs (0 is silence) ---------------------------------------------------
constexpr Row kAzure[] = {
    {"1", "aa", PC::vowel},                  // æ ə ʌ
    {"2", "aa", PC::vowel},                  // ɑ
    {"3", "o", PC::rounded},                 // ɔ
    {"4", "e", PC::vowel},                   // ɛ ʊ
    {"5", "r", PC::vowel},                   // ɝ
    {"6", "i", PC::vowel},                   // j i ɪ
    {"7", "u", PC::rounded},                 // w u
    {"8", "o", PC::rounded},                 // o
    {"9", "aa:60 u:40", PC::vowel},          // aʊ
    {"10", "o:60 i:40", PC::rounded},        // ɔɪ
    {"11", "aa:60 i:40", PC::vowel},         // aɪ
    {"12", "kg", PC::glottal, kTransparent}, // h
    {"13", "r", PC::tongue},                 // ɹ
    {"14", "nl", PC::tongue},                // l
    {"15", "sz", PC::sibilant},              // s z
    {"16", "ch", PC::postalveolar},          // ʃ tʃ dʒ ʒ
    {"17", "th", PC::tongue},                // ð
    {"18", "fv", PC::labiodental},           // f v
    {"19", "td", PC::tongue},                // d t n θ
    {"20", "kg", PC::tongue},                // k g ŋ
    {"21", "pbm", PC::bilabial},             // p b m
};

std::span<const Row> rows_of(PhoneSet set) {
    switch (set) {
    case PhoneSet::jyutping:
        return kJyutping;
    case PhoneSet::pinyin:
        return kPinyin;
    case PhoneSet::espeak_yue:
        return kEspeakYue;
    case PhoneSet::espeak_cmn:
        return kEspeakCmn;
    case PhoneSet::xsampa:
        return kXsampa;
    case PhoneSet::arpabet:
        return kArpabet;
    case PhoneSet::polly:
        return kPolly;
    case PhoneSet::azure:
        return kAzure;
    }
    return {};
}

// Silence labels every set accepts besides is_silence_label's: espeak-ng's pauses.
constexpr std::string_view kExtraSilences[] = {"_:", "_|"};

// A whole percentage of a table row.
int percent(std::string_view digits) {
    int value = 0;
    auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc{} || end != digits.data() + digits.size() || value <= 0 || value > 100)
        throw std::logic_error(fmt::format("phone table: bad percentage '{}'", digits));
    return value;
}

// "o:65 kg:35" -> steps (shares and amplitudes in whole percent); shares not written split what
// is left equally.
std::vector<VisemeStep> parse_steps(std::string_view spec) {
    std::vector<VisemeStep> steps;
    double written = 0;
    std::size_t unwritten = 0;
    std::size_t pos = 0;
    while (pos < spec.size()) {
        std::size_t end = spec.find(' ', pos);
        std::string_view item = spec.substr(pos, end == spec.npos ? spec.npos : end - pos);
        pos = end == spec.npos ? spec.size() : end + 1;
        if (item.empty()) continue;
        VisemeStep step{Viseme::sil, -1, 1.0};
        if (std::size_t star = item.find('*'); star != item.npos) {
            step.amplitude = percent(item.substr(star + 1)) / 100.0;
            item = item.substr(0, star);
        }
        if (std::size_t colon = item.find(':'); colon != item.npos) {
            step.share = percent(item.substr(colon + 1)) / 100.0;
            written += step.share;
            item = item.substr(0, colon);
        } else {
            ++unwritten;
        }
        std::optional<Viseme> v = find_viseme(item);
        if (!v) throw std::logic_error(fmt::format("phone table: unknown viseme '{}'", item));
        step.viseme = *v;
        steps.push_back(step);
    }
    for (VisemeStep& s : steps)
        if (s.share < 0) s.share = (1.0 - written) / static_cast<double>(unwritten);
    return steps;
}

PhoneMouth mouth_of(const Row& row) {
    return {parse_steps(row.steps), row.phone_class, (row.flags & kTransparent) != 0,
            (row.flags & kUnreleased) != 0};
}

using Table = std::map<std::string, PhoneMouth, std::less<>>;

const Table& table_of(PhoneSet set) {
    static const std::array<Table, kPhoneSetCount> tables = [] {
        std::array<Table, kPhoneSetCount> out;
        for (const PhoneSetInfo& info : kPhoneSets)
            for (const Row& row : rows_of(info.set))
                out[static_cast<std::size_t>(info.set)].emplace(row.label, mouth_of(row));
        return out;
    }();
    return tables[static_cast<std::size_t>(set)];
}

const PhoneMouth* lookup(PhoneSet set, std::string_view label) {
    const Table& t = table_of(set);
    auto it = t.find(label);
    return it == t.end() ? nullptr : &it->second;
}

PhoneMouth pause_mouth() {
    return {{{Viseme::sil, 1.0, 1.0}}, PhoneClass::pause, false, false};
}

bool is_silence(PhoneSet set, std::string_view label) {
    if (is_silence_label(label) || std::find(std::begin(kExtraSilences), std::end(kExtraSilences),
                                             label) != std::end(kExtraSilences))
        return true;
    if (set == PhoneSet::arpabet || set == PhoneSet::xsampa) {
        std::string l = lower(label);
        return l == "sil" || l == "pau" || l == "sp" || l == "h#";
    }
    return set == PhoneSet::azure && label == "0";
}

// Appends `mouth` scaled into `share` of a longer sequence.
void append_scaled(PhoneMouth& out, const PhoneMouth& part, double share) {
    for (const VisemeStep& s : part.steps)
        out.steps.push_back({s.viseme, s.share * share, s.amplitude});
}

// A sequence of table phones as one phone: the first part's class; a transparent part takes
// the viseme of the part after it.
PhoneMouth compose(const std::vector<std::pair<const PhoneMouth*, double>>& parts) {
    PhoneMouth out;
    out.phone_class = parts.front().first->phone_class;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        PhoneMouth part = *parts[k].first;
        if (part.transparent && k + 1 < parts.size())
            for (VisemeStep& s : part.steps)
                s.viseme = parts[k + 1].first->steps.front().viseme;
        append_scaled(out, part, parts[k].second);
    }
    out.transparent = parts.size() == 1 && parts.front().first->transparent;
    out.unreleased = parts.back().first->unreleased;
    return out;
}

// Jyutping and Pinyin labels: tone digits and a stress '*' dropped, ü spelled v or u: undone.
std::string romanised_label(std::string_view label, PhoneSet set) {
    std::string l = lower(label);
    if (!l.empty() && l.back() == '*') l.pop_back();
    while (l.size() > 1 && l.back() >= '0' && l.back() <= '9')
        l.pop_back();
    if (set == PhoneSet::pinyin) {
        for (std::size_t p; (p = l.find('v')) != std::string::npos;)
            l.replace(p, 1, "ü");
        for (std::size_t p; (p = l.find("u:")) != std::string::npos;)
            l.replace(p, 2, "ü");
    }
    return l;
}

// A whole final or syllable ("ong", "aai3", "gwong2", "zhuang"): its parts as
// split_syllable_phones splits them at the reference syllable, each from the table.
std::optional<PhoneMouth> romanised_sequence(PhoneSet set, const std::string& label) {
    Language language = set == PhoneSet::jyutping ? Language::yue : Language::cmn;
    std::string spelled = label;
    // A bare Pinyin final as written after an initial.
    if (set == PhoneSet::pinyin) {
        static const std::map<std::string, std::string, std::less<>> kBare{
            {"iu", "iou"}, {"ui", "uei"}, {"un", "uen"}, {"ue", "üe"}};
        if (auto b = kBare.find(label); b != kBare.end())
            spelled = "d" + b->second; // any initial
        else if (!split_syllable(label, language))
            return std::nullopt;
    } else if (!split_syllable(label, language)) {
        return std::nullopt;
    }
    SyllableSplitSettings settings;
    const Ticks reference =
        static_cast<Ticks>(std::llround(settings.reference_syllable_ms * kTicksPerMillisecond));
    std::vector<Timed<std::string>> parts =
        split_syllable_phones(spelled, language, {0, reference}, FrameClock{25}, settings);
    if (spelled != label) parts.erase(parts.begin()); // the stand-in initial
    Ticks total = 0;
    for (const Timed<std::string>& p : parts)
        total += p.time.duration();
    std::vector<std::pair<const PhoneMouth*, double>> mapped;
    for (const Timed<std::string>& p : parts) {
        const PhoneMouth* m = lookup(set, p.value);
        if (!m || total == 0) return std::nullopt;
        mapped.push_back({m, static_cast<double>(p.time.duration()) / static_cast<double>(total)});
    }
    if (mapped.empty()) return std::nullopt;
    return compose(mapped);
}

// espeak-ng labels without stress marks and tone digits ("'aa3" -> "aa", "u@35" -> "u@").
std::string espeak_label(std::string_view label) {
    std::string out;
    for (char c : label)
        if (c != '\'' && c != ',' && (c < '0' || c > '9')) out += c;
    return out;
}

// X-SAMPA: symbols, longest first, each followed by diacritics.
std::optional<PhoneMouth> xsampa_sequence(std::string_view label) {
    std::vector<std::pair<const PhoneMouth*, double>> parts;
    std::vector<PhoneMouth> extra; // labialisation steps
    extra.reserve(label.size());
    std::vector<std::string_view> symbols;
    bool unreleased = false;
    std::size_t i = 0;
    while (i < label.size()) {
        // stress and length marks, and diacritics that do not change the lips
        if (label[i] == '"' || label[i] == '%' || label[i] == '\'' || label[i] == ':' ||
            label[i] == '=' || label[i] == '~' || label[i] == '`') {
            ++i;
            continue;
        }
        if (label[i] == '_' && i + 1 < label.size()) {
            char d = label[i + 1];
            if (d == 'w') {
                extra.push_back(*lookup(PhoneSet::xsampa, "w"));
                extra.back().transparent = false;
                parts.push_back({&extra.back(), 0});
            }
            if (d == '}') unreleased = true;
            i += 2;
            continue;
        }
        const PhoneMouth* found = nullptr;
        std::size_t length = 0;
        for (std::size_t n = std::min<std::size_t>(3, label.size() - i); n > 0 && !found; --n)
            if ((found = lookup(PhoneSet::xsampa, label.substr(i, n)))) length = n;
        if (!found) return std::nullopt;
        parts.push_back({found, 0});
        symbols.push_back(label.substr(i, length));
        i += length;
    }
    // One symbol with its diacritics, a consonant and w ("kw"), or a diphthong or triphthong of
    // vowels and glides written together ("aI", "a:i", "jE"); other strings are not one phone.
    if (symbols.empty()) return std::nullopt;
    const bool labialised = symbols.size() == 2 && symbols[1] == "w"; // "kw" as "k_w"
    if (symbols.size() > 1 && !labialised) {
        if (symbols.size() > 3 || parts.size() != symbols.size()) return std::nullopt;
        for (std::size_t k = 0; k < parts.size(); ++k) {
            PhoneClass c = parts[k].first->phone_class;
            if ((c != PhoneClass::vowel && c != PhoneClass::rounded) ||
                (k > 0 && symbols[k] == symbols[k - 1]))
                return std::nullopt;
        }
    }
    // Shares: one part whole; two 60/40 (a diphthong, a labialised consonant); three 25/45/30;
    // more, equal.
    static const SyllableSplitSettings shares;
    for (std::size_t k = 0; k < parts.size(); ++k) {
        if (parts.size() == 1)
            parts[k].second = 1;
        else if (parts.size() == 2)
            parts[k].second =
                k == 0 ? shares.diphthong_first_share : 1 - shares.diphthong_first_share;
        else if (parts.size() == 3)
            parts[k].second = shares.triphthong_shares[k];
        else
            parts[k].second = 1.0 / static_cast<double>(parts.size());
    }
    PhoneMouth out = compose(parts);
    out.unreleased = out.unreleased || unreleased;
    return out;
}

} // namespace

PhoneClass viseme_class(Viseme viseme) {
    switch (viseme) {
    case Viseme::sil:
        return PhoneClass::pause;
    case Viseme::pbm:
        return PhoneClass::bilabial;
    case Viseme::fv:
        return PhoneClass::labiodental;
    case Viseme::ch:
        return PhoneClass::postalveolar;
    case Viseme::sz:
        return PhoneClass::sibilant;
    case Viseme::o:
    case Viseme::u:
        return PhoneClass::rounded;
    case Viseme::aa:
    case Viseme::e:
    case Viseme::i:
        return PhoneClass::vowel;
    case Viseme::th:
    case Viseme::td:
    case Viseme::kg:
    case Viseme::nl:
    case Viseme::r:
        return PhoneClass::tongue;
    }
    return PhoneClass::tongue;
}

std::optional<PhoneMouth> phone_mouth(PhoneSet set, std::string_view phone) {
    if (is_silence(set, phone)) return pause_mouth();
    switch (set) {
    case PhoneSet::jyutping:
    case PhoneSet::pinyin: {
        std::string l = romanised_label(phone, set);
        if (const PhoneMouth* m = lookup(set, l)) return *m;
        return romanised_sequence(set, l);
    }
    case PhoneSet::espeak_yue:
    case PhoneSet::espeak_cmn: {
        std::string l = espeak_label(phone);
        if (l.empty()) return std::nullopt;
        if (const PhoneMouth* m = lookup(set, l)) return *m;
        return std::nullopt;
    }
    case PhoneSet::xsampa:
        if (const PhoneMouth* m = lookup(set, phone)) return *m;
        return xsampa_sequence(phone);
    case PhoneSet::arpabet: {
        std::string l = upper(phone);
        if (l.size() > 1 && l.back() >= '0' && l.back() <= '2') l.pop_back();
        if (const PhoneMouth* m = lookup(set, l)) return *m;
        return std::nullopt;
    }
    case PhoneSet::polly:
    case PhoneSet::azure:
        if (const PhoneMouth* m = lookup(set, phone)) return *m;
        return std::nullopt;
    }
    return std::nullopt;
}

std::vector<std::string> phone_inventory(PhoneSet set) {
    std::vector<std::string> out;
    for (const Row& row : rows_of(set))
        out.emplace_back(row.label);
    switch (set) {
    case PhoneSet::polly:
        out.emplace_back("sil");
        break;
    case PhoneSet::azure:
        out.insert(out.begin(), "0");
        break;
    default:
        for (std::string_view s : {"sil", "sp", "pau", "_"})
            out.emplace_back(s);
        for (std::string_view s : kExtraSilences)
            out.emplace_back(s);
    }
    return out;
}

namespace {

// choose_phone_set over any range of phones, `label_of` giving each one's label: the origin
// decides first, the labels only where it does not.
template <class Phones, class LabelOf>
PhoneSet choose_for(const PhoneOrigin& origin, Language language, const Phones& phones,
                    LabelOf label_of) {
    const bool yue = language == Language::yue;
    const PhoneSet romanisation = yue ? PhoneSet::jyutping : PhoneSet::pinyin;
    if (origin.format == "polly") return PhoneSet::polly;
    if (origin.format == "azure") return PhoneSet::azure;
    if (!origin.from_timing()) return romanisation;
    std::vector<PhoneSet> order = {yue ? PhoneSet::espeak_yue : PhoneSet::espeak_cmn, romanisation,
                                   PhoneSet::xsampa, PhoneSet::arpabet};
    auto prefer = [&](PhoneSet first) {
        std::stable_partition(order.begin(), order.end(), [&](PhoneSet s) { return s == first; });
    };
    if (origin.format == "pho") prefer(PhoneSet::xsampa);
    if (origin.format == "festival" || origin.format == "flite" || origin.format == "marytts")
        prefer(PhoneSet::arpabet);
    PhoneSet best = order.front();
    std::size_t best_count = 0;
    for (PhoneSet set : order) {
        std::size_t count = 0;
        for (const auto& p : phones) {
            const std::string& label = label_of(p);
            if (!is_silence(set, label) && phone_mouth(set, label)) ++count;
        }
        if (count > best_count) {
            best = set;
            best_count = count;
        }
    }
    return best;
}

} // namespace

PhoneSet choose_phone_set(const PhoneOrigin& origin, Language language,
                          std::span<const Phone> phones) {
    return choose_for(origin, language, phones,
                      [](const Phone& p) -> const std::string& { return p.label; });
}

PhoneSet choose_phone_set(const PhoneOrigin& origin, Language language,
                          std::span<const Timed<Phone>> phones) {
    return choose_for(origin, language, phones,
                      [](const Timed<Phone>& p) -> const std::string& { return p.value.label; });
}

PhoneSet choose_phone_set(const Utterance& u) {
    return choose_phone_set(u.phone_origin, u.language,
                            std::span<const Timed<Phone>>(u.phones.items()));
}

std::optional<PhoneSet> phone_set_of_origin(const PhoneOrigin& origin, Language language) {
    if (origin.format == "polly" || origin.format == "azure" || !origin.from_timing())
        return choose_for(origin, language, std::span<const Phone>(),
                          [](const Phone& p) -> const std::string& { return p.label; });
    return std::nullopt;
}

MouthShaper::MouthShaper(PhoneSet set, DiagnosticSink warnings, bool strict)
    : set_(set), warnings_(std::move(warnings)), strict_(strict) {}

void MouthShaper::push(Timed<MouthShape> shape, bool transparent) {
    if (transparent) {
        shape.value.phone_class = PhoneClass::glottal;
        shapes_.push_back(shape);
        ++pending_;
        return;
    }
    // A transparent phone shows the next shape that is not transparent.
    for (std::size_t k = shapes_.size() - pending_; k < shapes_.size(); ++k) {
        shapes_[k].value.viseme = shape.value.viseme;
        shapes_[k].value.amplitude = shape.value.amplitude;
    }
    pending_ = 0;
    shapes_.push_back(shape);
}

void MouthShaper::pause(Ticks start, Ticks end) {
    if (end <= start) return;
    push({{start, end}, MouthShape{}}, false);
}

void MouthShaper::add(const Timed<Phone>& phone, std::size_t index) {
    pause(t_, phone.start());
    std::optional<PhoneMouth> mouth = phone_mouth(set_, phone.value.label);
    if (!mouth) {
        const PhoneSetInfo& info = phone_set_info(set_);
        std::string message = fmt::format("expected a phone of the {} phone set ({}), found '{}'{}",
                                          info.key, info.description, phone.value.label,
                                          strict_ ? "" : "; it is shown as the neutral mouth");
        std::size_t span = std::max<std::size_t>(1, phone.value.label.size());
        if (strict_) throw error_at(phone.value.where, "", span, "unknown-phone", message);
        if (warnings_)
            warnings_({Severity::warning, phone.value.where, message, "", span, "unknown-phone"});
        mouth = PhoneMouth{{{Viseme::sil, 1.0, 1.0}}, PhoneClass::tongue, false, false};
    }
    const Interval time{std::max(t_, phone.start()), phone.end()};
    double cumulative = 0;
    Ticks step_start = time.start;
    for (std::size_t k = 0; k < mouth->steps.size(); ++k) {
        const VisemeStep& step = mouth->steps[k];
        cumulative += step.share;
        Ticks step_end = k + 1 == mouth->steps.size()
                             ? time.end
                             : time.start + static_cast<Ticks>(std::llround(
                                                cumulative * static_cast<double>(time.duration())));
        step_end = std::clamp(step_end, step_start, time.end);
        // A phone of no duration (espeak-ng's unreleased final stops) keeps one shape of none,
        // so that its closure still shows.
        const bool instant = time.duration() == 0 && k + 1 == mouth->steps.size();
        if (step_end > step_start || instant) {
            MouthShape shape;
            shape.viseme = step.viseme;
            shape.amplitude = step.amplitude;
            shape.phone_class = k == 0 || mouth->phone_class == PhoneClass::pause
                                    ? mouth->phone_class
                                    : viseme_class(step.viseme);
            shape.phone = index;
            push({{step_start, step_end}, shape}, mouth->transparent);
        }
        step_start = step_end;
    }
    t_ = std::max(t_, time.end);
}

void MouthShaper::finish(Ticks end) {
    pause(t_, end);
    pending_ = 0; // a transparent phone with nothing after it keeps its own viseme
}

void MouthShaper::drop_front(std::size_t n) {
    n = std::min(n, final_count());
    shapes_.erase(shapes_.begin(), shapes_.begin() + static_cast<std::ptrdiff_t>(n));
    dropped_ += n;
}

Timeline<MouthShape> mouth_shapes(const Utterance& u, PhoneSet set, const DiagnosticSink& warnings,
                                  bool strict) {
    MouthShaper shaper(set, warnings, strict);
    for (std::size_t index = 0; index < u.phones.size(); ++index)
        shaper.add(u.phones[index], index);
    shaper.finish(u.end);
    return Timeline<MouthShape>(shaper.take());
}

} // namespace fapgen::synth::lips
