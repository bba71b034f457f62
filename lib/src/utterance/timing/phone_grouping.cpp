// Grouping phones into syllables: each syllable expands to the phone sequences it may be
// written as in each notation, and the phones are matched against them in order, syllable by
// syllable, with backtracking where one notation's sequence is a prefix of another's.
#include "fapgen/synth/phone_grouping.hpp"

#include "common/text.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <fmt/format.h>
#include <map>
#include <set>

namespace fapgen::synth {
namespace {

using text::lower;
using text::upper;

using Sequence = std::vector<std::string>;

// One notation's expected phones; ARPAbet labels are matched without regard to case.
struct Candidate {
    Sequence phones;
    bool any_case = false;
    int tone = 0; // romanised labels: a single tone digit written on a phone must be this one
};

// "a n|A n" -> {{"a","n"},{"A","n"}}; "-" is the empty sequence.
std::vector<Sequence> alternatives(std::string_view spec) {
    std::vector<Sequence> out;
    std::size_t pos = 0;
    while (pos <= spec.size()) {
        std::size_t bar = spec.find('|', pos);
        std::string_view alt = spec.substr(pos, bar == spec.npos ? spec.npos : bar - pos);
        Sequence seq;
        std::size_t i = 0;
        while (i < alt.size()) {
            while (i < alt.size() && alt[i] == ' ')
                ++i;
            std::size_t start = i;
            while (i < alt.size() && alt[i] != ' ')
                ++i;
            if (i > start && alt.substr(start, i - start) != "-")
                seq.emplace_back(alt.substr(start, i - start));
        }
        out.push_back(std::move(seq));
        if (bar == spec.npos) break;
        pos = bar + 1;
    }
    return out;
}

Sequence concat(const Sequence& a, const Sequence& b) {
    Sequence out = a;
    out.insert(out.end(), b.begin(), b.end());
    return out;
}

void add_products(std::vector<Candidate>& out, const std::vector<Sequence>& initials,
                  const std::vector<Sequence>& finals, bool any_case) {
    for (const Sequence& i : initials)
        for (const Sequence& f : finals)
            if (!f.empty()) out.push_back({concat(i, f), any_case});
}

// ---- Jyutping ------------------------------------------------------------------------------

// Initials, longest first; each with its X-SAMPA and ARPAbet spellings.
struct JyutpingInitial {
    std::string_view letters, espeak, xsampa, arpabet;
};
constexpr std::array<JyutpingInitial, 19> kJyutpingInitials{{
    {"ng", "N", "N", "NG"},
    {"gw", "g w", "k_w|kw|k w", "G W"},
    {"kw", "k w", "k_w_h|kw_h|k_h w", "K W"},
    {"b", "b", "p|b", "B"},
    {"p", "p", "p_h|p", "P"},
    {"m", "m", "m", "M"},
    {"f", "f", "f", "F"},
    {"d", "d", "t|d", "D"},
    {"t", "t", "t_h|t", "T"},
    {"n", "n", "n", "N"},
    {"l", "l", "l", "L"},
    {"g", "g", "k|g", "G"},
    {"k", "k", "k_h|k", "K"},
    {"h", "h", "h", "HH"},
    {"w", "w", "w", "W"},
    {"z", "z", "ts|dz", "JH|Z"},
    {"c", "c", "ts_h|tS_h", "CH|TS"},
    {"s", "s", "s", "S"},
    {"j", "j", "j", "Y"},
}};

struct JyutpingNucleus {
    std::string_view letters, xsampa, arpabet;
};
constexpr std::array<JyutpingNucleus, 9> kJyutpingNuclei{{
    {"aa", "a:|a|A:", "AA"},
    {"oe", "9|9:", "ER"},
    {"eo", "8|9", "ER|AH"},
    {"yu", "y|y:", "UW|IY"},
    {"a", "6|5|a", "AH"},
    {"e", "E|e", "EH"},
    {"i", "i|I|e|i:", "IY|IH"},
    {"o", "O|o|O:", "AO|OW"},
    {"u", "u|U|o|u:", "UW|UH"},
}};

struct Coda {
    std::string_view letters, xsampa, arpabet;
    bool glide;
};
constexpr std::array<Coda, 8> kJyutpingCodas{{
    {"ng", "N", "NG", false},
    {"i", "i|I|j|y", "IY|Y", true},
    {"u", "u|U|w", "UW|W", true},
    {"m", "m", "M", false},
    {"n", "n", "N", false},
    {"p", "p|p_}", "P", false},
    {"t", "t|t_}", "T", false},
    {"k", "k|k_}", "K", false},
}};

// ARPAbet's diphthongs, for Jyutping nucleus+glide written as one phone.
const std::map<std::string, std::string, std::less<>> kArpabetDiphthongs{
    {"aai", "AY"}, {"ai", "AY"}, {"aau", "AW"},   {"au", "AW"},    {"ei", "EY"},
    {"oi", "OY"},  {"ou", "OW"}, {"ui", "UW IY"}, {"iu", "IY UW"}, {"eoi", "ER IY"}};

const JyutpingInitial* jyutping_initial(std::string_view letters) {
    for (const JyutpingInitial& i : kJyutpingInitials)
        if (i.letters == letters) return &i;
    return nullptr;
}

std::optional<std::pair<std::string, std::string>> split_jyutping(std::string_view base) {
    if (base == "m" || base == "ng")
        return std::pair<std::string, std::string>{"", std::string(base)};
    for (const JyutpingInitial& i : kJyutpingInitials)
        if (base.starts_with(i.letters) && base.size() > i.letters.size())
            return std::pair<std::string, std::string>{std::string(i.letters),
                                                       std::string(base.substr(i.letters.size()))};
    return std::pair<std::string, std::string>{"", std::string(base)};
}

struct FinalParts {
    const JyutpingNucleus* nucleus = nullptr;
    const Coda* coda = nullptr; // nullptr for an open syllable
};

std::optional<FinalParts> parse_jyutping_final(std::string_view final) {
    for (const JyutpingNucleus& n : kJyutpingNuclei) {
        if (!final.starts_with(n.letters)) continue;
        std::string_view rest = final.substr(n.letters.size());
        if (rest.empty()) return FinalParts{&n, nullptr};
        for (const Coda& c : kJyutpingCodas)
            if (rest == c.letters) return FinalParts{&n, &c};
    }
    return std::nullopt;
}

std::vector<Candidate> jyutping_candidates(const SyllableParts& parts, std::string_view whole) {
    std::vector<Candidate> out;
    out.push_back({{std::string(whole)}, false});
    const JyutpingInitial* initial = jyutping_initial(parts.initial);
    auto initial_alts = [&](std::string_view JyutpingInitial::*field) {
        return initial ? alternatives(initial->*field) : std::vector<Sequence>{{}};
    };
    std::vector<Sequence> romanised_initial = {parts.initial.empty() ? Sequence{}
                                                                     : Sequence{parts.initial}};
    if (parts.final == "m" || parts.final == "ng") { // syllabic nasals
        add_products(out, {{}}, alternatives("m|ng|N|m="), false);
        add_products(out, {{}}, alternatives("M|NG|AH M|AH NG"), true);
        return out;
    }
    std::optional<FinalParts> f = parse_jyutping_final(parts.final);
    if (!f) return out;
    const std::string nucleus(f->nucleus->letters);
    const std::string coda = f->coda ? std::string(f->coda->letters) : "";
    const bool glide = f->coda && f->coda->glide;
    // Jyutping letters, whole or split; espeak-ng's yue voice writes nucleus+glide and
    // nucleus+ng as one phone and the other codas apart ("s aa n", "h oeng", "t aai").
    std::vector<Sequence> finals = {{parts.final}, {nucleus}};
    if (f->coda) {
        finals = {{parts.final}, {nucleus, coda}};
        if (coda != "ng" && !glide) finals.push_back({nucleus, coda});
    }
    add_products(out, romanised_initial, finals, false);
    add_products(out, initial_alts(&JyutpingInitial::espeak), finals, false);
    // X-SAMPA and ARPAbet: nucleus and coda, or a diphthong written as one phone.
    for (auto [nucleus_field, coda_field, initial_field, any_case] :
         {std::tuple{&JyutpingNucleus::xsampa, &Coda::xsampa, &JyutpingInitial::xsampa, false},
          std::tuple{&JyutpingNucleus::arpabet, &Coda::arpabet, &JyutpingInitial::arpabet, true}}) {
        std::vector<Sequence> notation_finals;
        for (const Sequence& n : alternatives(f->nucleus->*nucleus_field)) {
            if (!f->coda) {
                notation_finals.push_back(n);
                continue;
            }
            for (const Sequence& c : alternatives(f->coda->*coda_field)) {
                notation_finals.push_back(concat(n, c));
                if (glide && !any_case) notation_finals.push_back({n.front() + c.front()});
            }
        }
        if (any_case && glide)
            if (auto d = kArpabetDiphthongs.find(parts.final); d != kArpabetDiphthongs.end())
                for (const Sequence& s : alternatives(d->second))
                    notation_finals.push_back(s);
        add_products(out, initial_alts(initial_field), notation_finals, any_case);
    }
    return out;
}

// ---- Pinyin --------------------------------------------------------------------------------

struct PinyinInitial {
    std::string_view letters, espeak, xsampa, arpabet;
};
constexpr std::array<PinyinInitial, 21> kPinyinInitials{{
    {"zh", "ts.", "ts`|tS", "JH"}, {"ch", "ts.h", "ts`_h|tS_h", "CH"},
    {"sh", "s.", "s`|S", "SH"},    {"b", "p", "p|b", "B"},
    {"p", "ph", "p_h|p", "P"},     {"m", "m", "m", "M"},
    {"f", "f", "f", "F"},          {"d", "t", "t|d", "D"},
    {"t", "th", "t_h|t", "T"},     {"n", "n", "n", "N"},
    {"l", "l", "l", "L"},          {"g", "k", "k|g", "G"},
    {"k", "kh", "k_h|k", "K"},     {"h", "X", "x|X|h", "HH"},
    {"j", "tS;", "ts\\|tC", "JH"}, {"q", "tS;h", "ts\\_h|tC_h", "CH"},
    {"x", "S;", "s\\|C", "SH"},    {"r", "z.", "z`|r\\`|Z", "R|ZH"},
    {"z", "ts", "ts|dz", "Z|DZ"},  {"c", "tsh", "ts_h", "TS|CH"},
    {"s", "s", "s", "S"},
}};

// Full finals (medial spelled out), with espeak-ng cmn-latn-pinyin, X-SAMPA and ARPAbet.
struct PinyinFinal {
    std::string_view final, espeak, xsampa, arpabet;
};
constexpr std::array<PinyinFinal, 37> kPinyinFinals{{
    {"a", "A|a", "a|A", "AA"},
    {"o", "o|w o", "o|O|wO|u O", "AO|OW"},
    {"e", "@|o-|7", "7|@|G", "ER|AH"},
    {"ê", "E", "E", "EH"},
    {"ai", "ai", "aI|a I|ai", "AY"},
    {"ei", "ei", "eI|e I|ei", "EY"},
    {"ao", "Au|au", "AU|aU|A U|au", "AW"},
    {"ou", "ou", "oU|@U|o U|ou", "OW"},
    {"an", "a n", "a n", "AE N|AA N|AH N"},
    {"en", "@ n", "@ n", "AH N|EH N"},
    {"ang", "A N|a N", "A N", "AA NG|AH NG"},
    {"eng", "@ N", "@ N|7 N", "AH NG|EH NG"},
    {"ong", "ong|o N|u N", "U N|u N|o N", "UH NG|OW NG|AO NG"},
    {"er", "@r", "@`|a`|@ r\\`|Ar\\`", "ER|AA R"},
    {"i", "i", "i", "IY"},
    {"-i", "i.|i[|i", "1|i`|i\\|M|z=|i", "IH|IY|ER"},
    {"ia", "iA|j A|ia", "ja|i a|ia|jA", "Y AA|IY AA"},
    {"ie", "iE|j E", "jE|i E|ie", "Y EH|IY EH"},
    {"iao", "iAu|j Au", "jAU|jaU|i aU|iau", "Y AW|IY AW"},
    {"iou", "iou|j ou", "joU|jou|i oU|iou", "Y OW|IY OW"},
    {"ian", "iE n|j E n|ia n", "jE n|i E n|j a n|ia n", "Y EH N|IY EH N|Y AE N"},
    {"in", "i n", "i n", "IY N|IH N"},
    {"iang", "iA N|j A N|ia N|j a N", "jA N|j a N|i A N", "Y AA NG|IY AA NG"},
    {"ing", "i N", "i N", "IY NG|IH NG"},
    {"iong", "y N|yu N|u N|j ong|iong|j u N", "jU N|j u N|y N", "Y UH NG|Y OW NG"},
    {"u", "u", "u", "UW"},
    {"ua", "uA|w A", "wa|u a|ua", "W AA|UW AA"},
    {"uo", "uo|w o", "wO|wo|u O|uo", "W AO|UW AO|W OW"},
    {"uai", "uai|w ai", "waI|u aI|uai", "W AY|UW AY"},
    {"uei", "uei|w ei|ei", "weI|u eI|wei", "W EY|UW EY"},
    {"uan", "uA n|w A n|ua n|w a n", "wa n|u a n", "W AA N|UW AA N|W AE N"},
    {"uen", "u@ n|w @ n|u n|w u@ n|w o- n", "w@ n|u@ n|u n", "W AH N|UW AH N|UW N"},
    {"uang", "uA N|w A N|w a N", "wA N|u A N", "W AA NG|UW AA NG"},
    {"ueng", "u@ N|w @ N", "w@ N|u@ N", "W AH NG"},
    {"ü", "y", "y", "IY|UW|Y UW"},
    {"üe", "yE|y E", "HE|yE|y E", "Y EH|IY EH|Y UW EH"},
    {"üan", "y& n|yE n", "HE n|yE n|y E n|y{ n", "Y AE N|Y UW AE N|Y EH N"},
}};
constexpr PinyinFinal kPinyinUn{"ün", "y n|y@ n|yi n", "y n|yn", "Y UW N|IY N"};

const PinyinFinal* pinyin_final(std::string_view final) {
    if (final == kPinyinUn.final) return &kPinyinUn;
    for (const PinyinFinal& f : kPinyinFinals)
        if (f.final == final) return &f;
    return nullptr;
}

const PinyinInitial* pinyin_initial(std::string_view letters) {
    for (const PinyinInitial& i : kPinyinInitials)
        if (i.letters == letters) return &i;
    return nullptr;
}

// Pinyin's spelling rules undone: y/w for zero initials, iu ui un, ü written u or v.
std::optional<std::pair<std::string, std::string>> split_pinyin(std::string base) {
    for (std::size_t p; (p = base.find('v')) != std::string::npos;)
        base.replace(p, 1, "ü");
    for (std::size_t p; (p = base.find("u:")) != std::string::npos;)
        base.replace(p, 2, "ü");
    static const std::map<std::string, std::string, std::less<>> kZeroInitial{
        {"yi", "i"},     {"ya", "ia"},   {"yan", "ian"},   {"yang", "iang"}, {"yao", "iao"},
        {"ye", "ie"},    {"yo", "io"},   {"you", "iou"},   {"yong", "iong"}, {"yin", "in"},
        {"ying", "ing"}, {"yu", "ü"},    {"yue", "üe"},    {"yuan", "üan"},  {"yun", "ün"},
        {"wu", "u"},     {"wa", "ua"},   {"wo", "uo"},     {"wai", "uai"},   {"wei", "uei"},
        {"wan", "uan"},  {"wen", "uen"}, {"wang", "uang"}, {"weng", "ueng"}};
    if (auto z = kZeroInitial.find(base); z != kZeroInitial.end())
        return std::pair<std::string, std::string>{"", z->second};
    std::string initial;
    for (const PinyinInitial& i : kPinyinInitials)
        if (base.starts_with(i.letters) && base.size() > i.letters.size()) {
            initial = i.letters;
            break;
        }
    std::string final = base.substr(initial.size());
    if (initial == "j" || initial == "q" || initial == "x") {
        if (final.starts_with("u")) final.replace(0, 1, "ü");
    }
    if (!initial.empty()) {
        if (final == "iu")
            final = "iou";
        else if (final == "ui")
            final = "uei";
        else if (final == "un")
            final = "uen";
        else if (final == "ün" || final == "üe" || final == "üan") {
        }
    }
    if (final == "i" && (initial == "zh" || initial == "ch" || initial == "sh" || initial == "r" ||
                         initial == "z" || initial == "c" || initial == "s"))
        final = "-i";
    return std::pair<std::string, std::string>{initial, final};
}

std::vector<Candidate> pinyin_candidates(const SyllableParts& parts, std::string_view whole,
                                         std::string_view spelled_final) {
    std::vector<Candidate> out;
    out.push_back({{std::string(whole)}, false});
    const PinyinFinal* f = pinyin_final(parts.final);
    const PinyinInitial* initial = pinyin_initial(parts.initial);
    std::vector<Sequence> romanised_initial = {parts.initial.empty() ? Sequence{}
                                                                     : Sequence{parts.initial}};
    // Pinyin letters: the final as spelled and in full, with a nasal coda written apart, and a
    // zero initial's y/w written as its own phone.
    std::vector<Sequence> finals;
    std::string apical = parts.final == "-i" ? "i" : parts.final;
    for (std::string spelling : {std::string(spelled_final), apical}) {
        finals.push_back({spelling});
        for (std::string_view nasal : {"ng", "n"})
            if (spelling.size() > nasal.size() && spelling.ends_with(nasal)) {
                finals.push_back(
                    {spelling.substr(0, spelling.size() - nasal.size()), std::string(nasal)});
                break;
            }
    }
    add_products(out, romanised_initial, finals, false);
    if (parts.initial.empty() && (whole.starts_with("y") || whole.starts_with("w")))
        add_products(out, {{std::string(whole.substr(0, 1))}},
                     {{std::string(spelled_final)}, {std::string(whole.substr(1))}}, false);
    if (!f) return out;
    auto notation = [&](std::string_view PinyinInitial::*initial_field,
                        std::string_view PinyinFinal::*final_field, bool any_case) {
        std::vector<Sequence> initials =
            initial ? alternatives(initial->*initial_field) : std::vector<Sequence>{{}};
        std::vector<Sequence> notation_finals = alternatives(f->*final_field);
        // espeak-ng and X-SAMPA transcriptions may write a zero initial's glide as a phone.
        if (!initial && !any_case) {
            std::vector<Sequence> glided;
            for (std::string_view g : {"j", "w", ";", "H"})
                for (const Sequence& s : notation_finals)
                    glided.push_back(concat({std::string(g)}, s));
            notation_finals.insert(notation_finals.end(), glided.begin(), glided.end());
        }
        add_products(out, initials, notation_finals, any_case);
    };
    notation(&PinyinInitial::espeak, &PinyinFinal::espeak, false);
    notation(&PinyinInitial::xsampa, &PinyinFinal::xsampa, false);
    notation(&PinyinInitial::arpabet, &PinyinFinal::arpabet, true);
    return out;
}

// ---- matching ------------------------------------------------------------------------------

// A label without espeak-ng's stress marks.
std::string_view without_stress(std::string_view label) {
    while (!label.empty() && (label.front() == '\'' || label.front() == ','))
        label.remove_prefix(1);
    return label;
}

// A label without trailing tone digits ("aai3", "a55", "AY1"), unless digits are all it has
// (X-SAMPA writes vowels as digits: 6, 8, 9).
std::string_view without_tone(std::string_view label) {
    std::size_t end = label.size();
    while (end > 0 && label[end - 1] >= '0' && label[end - 1] <= '9')
        --end;
    return end == 0 ? label : label.substr(0, end);
}

// A single trailing digit after letters ("aai3"), as Jyutping and Pinyin write tones; espeak-ng's
// Mandarin contours ("a51") and ARPAbet stress are other things.
std::optional<int> tone_digit(std::string_view label) {
    if (label.size() < 2 || label.back() < '0' || label.back() > '9') return std::nullopt;
    char before = label[label.size() - 2];
    if (before >= '0' && before <= '9') return std::nullopt;
    return label.back() - '0';
}

bool phone_matches(std::string_view label, std::string_view expected, bool any_case, int tone) {
    label = without_stress(label);
    if (std::optional<int> written = tone_digit(label);
        tone != 0 && written && *written != tone && label != expected)
        return false;
    if (label == expected || without_tone(label) == expected) return true;
    return any_case && (upper(label) == expected || upper(without_tone(label)) == expected);
}

struct Matcher {
    const std::vector<TimedSegment>& phones;
    const std::vector<std::vector<Candidate>>& candidates;
    std::set<std::pair<std::size_t, std::size_t>> failed;
    std::vector<std::size_t> lengths; // phones per syllable, once matched
    std::size_t furthest_syllable = 0, furthest_phone = 0;

    std::size_t skip_silence(std::size_t p) const {
        while (p < phones.size() && is_silence_label(phones[p].label))
            ++p;
        return p;
    }

    // Whether the phones from `phone` on can be the syllables from `syllable` on, trying each
    // syllable's candidates longest first and remembering the positions that failed. A
    // depth-first search on a stack of its own: the utterance's length, 100,000 syllables and
    // more, never reaches the call stack.
    bool match(std::size_t syllable, std::size_t phone) {
        struct Step {
            std::size_t syllable, phone;
            std::vector<const Candidate*> order; // longest first
            std::size_t next = 0;                // the next candidate to try
            std::set<std::size_t> tried;         // the lengths tried
        };
        std::vector<Step> stack;
        // Enters a position: 1 when it ends the match, 0 when it fails at once, -1 when its
        // candidates are to be tried (pushed).
        auto enter = [&](std::size_t s, std::size_t p) {
            p = skip_silence(p);
            if (s > furthest_syllable || (s == furthest_syllable && p > furthest_phone)) {
                furthest_syllable = s;
                furthest_phone = p;
            }
            if (s == candidates.size()) return p == phones.size() ? 1 : 0;
            if (failed.contains({s, p})) return 0;
            Step step{s, p, {}, 0, {}};
            // Longer sequences first: a phone left over is never a syllable on its own.
            for (const Candidate& c : candidates[s])
                step.order.push_back(&c);
            std::stable_sort(step.order.begin(), step.order.end(),
                             [](const Candidate* x, const Candidate* y) {
                                 return x->phones.size() > y->phones.size();
                             });
            stack.push_back(std::move(step));
            return -1;
        };
        if (const int entered = enter(syllable, phone); entered >= 0) return entered == 1;
        while (!stack.empty()) {
            bool descended = false;
            while (!descended && stack.back().next < stack.back().order.size()) {
                Step& step = stack.back();
                const Candidate* c = step.order[step.next++];
                const std::size_t n = c->phones.size();
                if (step.tried.contains(n) || step.phone + n > phones.size()) continue;
                bool ok = true;
                for (std::size_t k = 0; k < n && ok; ++k)
                    ok = !is_silence_label(phones[step.phone + k].label) &&
                         phone_matches(phones[step.phone + k].label, c->phones[k], c->any_case,
                                       c->tone);
                if (!ok) continue;
                step.tried.insert(n);
                lengths.resize(step.syllable + 1);
                lengths[step.syllable] = n;
                const int entered = enter(step.syllable + 1, step.phone + n); // may push
                if (entered == 1) return true;
                descended = entered == -1;
            }
            if (descended) continue;
            failed.insert({stack.back().syllable, stack.back().phone});
            stack.pop_back();
        }
        return false;
    }
};

std::string example_sequences(const std::vector<Candidate>& candidates) {
    std::vector<std::string> shown;
    for (const Candidate& c : candidates) {
        std::string s;
        for (const std::string& p : c.phones)
            s += (s.empty() ? "" : " ") + p;
        if (std::find(shown.begin(), shown.end(), s) == shown.end()) shown.push_back(s);
        if (shown.size() == 4) break;
    }
    std::string out;
    for (const std::string& s : shown)
        out += fmt::format("{}'{}'", out.empty() ? "" : ", ", s);
    return out;
}

std::string_view tone_digits(Language language) {
    return language_info(language).tones;
}

std::string base_of(std::string_view syllable) {
    std::string s = lower(syllable);
    while (!s.empty() && s.back() >= '0' && s.back() <= '9')
        s.pop_back();
    return s;
}

} // namespace

std::optional<SyllableParts> split_syllable(std::string_view syllable, Language language) {
    SyllableParts parts;
    std::string base = base_of(syllable);
    if (base.size() < syllable.size()) {
        char digit = syllable.back();
        if (tone_digits(language).find(digit) == std::string_view::npos) return std::nullopt;
        parts.tone = digit - '0';
    }
    if (base.empty()) return std::nullopt;
    std::optional<std::pair<std::string, std::string>> split =
        language == Language::yue ? split_jyutping(base) : split_pinyin(base);
    if (!split) return std::nullopt;
    parts.initial = split->first;
    parts.final = split->second;
    if (language == Language::yue && parts.final != "m" && parts.final != "ng" &&
        !parse_jyutping_final(parts.final))
        return std::nullopt;
    if (language == Language::cmn && !pinyin_final(parts.final)) return std::nullopt;
    return parts;
}

Timing group_phones(const Timing& phones, const std::vector<ExpectedSyllable>& syllables,
                    Language language) {
    std::vector<std::vector<Candidate>> candidates;
    for (const ExpectedSyllable& s : syllables) {
        std::string whole = base_of(s.text);
        std::optional<SyllableParts> parts = split_syllable(s.text, language);
        if (!parts) { // not a syllable of the romanisation: only its letters can match
            candidates.push_back({{{whole}, false}});
            continue;
        }
        std::vector<Candidate> expanded;
        if (language == Language::yue) {
            expanded = jyutping_candidates(*parts, whole);
        } else {
            std::string spelled = whole.substr(std::min(whole.size(), parts->initial.size()));
            expanded = pinyin_candidates(*parts, whole, spelled);
        }
        // Only X-SAMPA and ARPAbet write no tone digits; a tone digit elsewhere must agree.
        for (Candidate& c : expanded)
            if (!c.any_case) c.tone = parts->tone;
        candidates.push_back(std::move(expanded));
    }
    Matcher m{phones.segments, candidates, {}, {}, 0, 0};
    if (!m.match(0, 0)) {
        const std::vector<TimedSegment>& seg = phones.segments;
        std::size_t at = std::min(m.furthest_phone, seg.empty() ? 0 : seg.size() - 1);
        if (m.furthest_syllable == syllables.size()) {
            std::size_t extra = m.skip_silence(m.furthest_phone);
            const TimedSegment& s = seg[std::min(extra, seg.size() - 1)];
            std::string after = "no syllables";
            if (!syllables.empty())
                after = fmt::format("the last syllable '{}'{}", syllables.back().text,
                                    syllables.back().position.empty()
                                        ? ""
                                        : " (" + syllables.back().position + ")");
            throw error_at(s.where, s.source_line, std::max<std::size_t>(1, s.label.size()),
                           "grouping-mismatch",
                           fmt::format("expected no phones after {}, found '{}'", after, s.label));
        }
        const ExpectedSyllable& syllable = syllables[m.furthest_syllable];
        std::string found;
        std::size_t shown = 0;
        for (std::size_t p = m.furthest_phone; p < seg.size() && shown < 6; ++p, ++shown)
            found += (found.empty() ? "" : " ") + (seg[p].label.empty() ? "\"\"" : seg[p].label);
        SourceLocation where = seg.empty() ? SourceLocation{} : seg[at].where;
        std::string line = seg.empty() ? "" : seg[at].source_line;
        throw error_at(where, line,
                       seg.empty() ? 1 : std::max<std::size_t>(1, seg[at].label.size()),
                       "grouping-mismatch",
                       fmt::format("expected the phones of the syllable '{}'{} (e.g. {}), found "
                                   "{}",
                                   syllable.text,
                                   syllable.position.empty() ? "" : " (" + syllable.position + ")",
                                   example_sequences(candidates[m.furthest_syllable]),
                                   found.empty() ? "the end of the timing" : "'" + found + "'"));
    }
    Timing out;
    out.format = phones.format;
    out.level = SegmentLevel::syllable;
    std::size_t p = 0;
    for (std::size_t s = 0; s <= syllables.size(); ++s) {
        for (; p < phones.segments.size() && is_silence_label(phones.segments[p].label); ++p)
            out.segments.push_back(phones.segments[p]);
        if (s == syllables.size()) break;
        const TimedSegment& first = phones.segments[p];
        TimedSegment syllable = first;
        syllable.label = syllables[s].text;
        syllable.phones.clear();
        for (std::size_t k = 0; k < m.lengths[s]; ++k, ++p) {
            const TimedSegment& phone = phones.segments[p];
            syllable.time.end = phone.time.end;
            syllable.phones.push_back({phone.time, phone.label, phone.where});
        }
        out.segments.push_back(std::move(syllable));
    }
    return out;
}

Timing syllable_timing(Timing timing, const std::vector<ExpectedSyllable>& syllables,
                       Language language) {
    std::size_t k = 0;
    bool same = true;
    for (const TimedSegment& s : timing.segments) {
        if (is_silence_label(s.label)) continue;
        if (k == syllables.size()) {
            same = false;
            break;
        }
        const std::string& want = syllables[k++].text;
        std::string label = lower(s.label);
        if (!label.empty() && label.back() == '*') label.pop_back();
        bool tone_ok =
            label.empty() || label.back() < '0' || label.back() > '9' || lower(want) == label;
        if (base_of(label) != base_of(want) || !tone_ok) {
            same = false;
            break;
        }
    }
    if (same && k == syllables.size()) {
        timing.level = SegmentLevel::syllable;
        return timing;
    }
    // Same count but other labels: a syllable-level timing that disagrees with the annotation;
    // the pairing's message says so better than a grouping one would.
    try {
        return group_phones(timing, syllables, language);
    } catch (const Error&) {
        std::size_t spoken = 0;
        for (const TimedSegment& s : timing.segments)
            spoken += is_silence_label(s.label) ? 0 : 1;
        if (spoken == syllables.size() && timing.level != SegmentLevel::phone) return timing;
        throw;
    }
}

} // namespace fapgen::synth
