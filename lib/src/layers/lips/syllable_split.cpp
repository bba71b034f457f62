// A romanised syllable's time shared between its initial and the parts of its final, when the
// timing has syllables only: class-based nominal initials, scaled within a clamp and capped,
// then the final's parts by fixed shares (docs/phone-sets.md, "Splitting syllables").
#include "fapgen/synth/lips/phone_sets.hpp"
#include "fapgen/synth/phone_grouping.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fapgen::synth::lips {
namespace {

enum class InitialClass {
    unaspirated_stop,
    aspirated_stop,
    nasal,
    lateral,
    fricative,
    retroflex_r,
    unaspirated_affricate,
    aspirated_affricate,
    glide,
};

struct InitialRow {
    std::string_view letters;
    InitialClass initial_class;
    bool labialised = false; // gw kw: the stop, then w
};

constexpr std::array<InitialRow, 19> kJyutpingInitials{{
    {"b", InitialClass::unaspirated_stop},
    {"d", InitialClass::unaspirated_stop},
    {"g", InitialClass::unaspirated_stop},
    {"p", InitialClass::aspirated_stop},
    {"t", InitialClass::aspirated_stop},
    {"k", InitialClass::aspirated_stop},
    {"gw", InitialClass::unaspirated_stop, true},
    {"kw", InitialClass::aspirated_stop, true},
    {"m", InitialClass::nasal},
    {"n", InitialClass::nasal},
    {"ng", InitialClass::nasal},
    {"l", InitialClass::lateral},
    {"f", InitialClass::fricative},
    {"s", InitialClass::fricative},
    {"h", InitialClass::fricative},
    {"z", InitialClass::unaspirated_affricate},
    {"c", InitialClass::aspirated_affricate},
    {"j", InitialClass::glide},
    {"w", InitialClass::glide},
}};

constexpr std::array<InitialRow, 21> kPinyinInitials{{
    {"b", InitialClass::unaspirated_stop},
    {"d", InitialClass::unaspirated_stop},
    {"g", InitialClass::unaspirated_stop},
    {"p", InitialClass::aspirated_stop},
    {"t", InitialClass::aspirated_stop},
    {"k", InitialClass::aspirated_stop},
    {"m", InitialClass::nasal},
    {"n", InitialClass::nasal},
    {"l", InitialClass::lateral},
    {"f", InitialClass::fricative},
    {"s", InitialClass::fricative},
    {"sh", InitialClass::fricative},
    {"x", InitialClass::fricative},
    {"h", InitialClass::fricative},
    {"r", InitialClass::retroflex_r},
    {"z", InitialClass::unaspirated_affricate},
    {"zh", InitialClass::unaspirated_affricate},
    {"j", InitialClass::unaspirated_affricate},
    {"c", InitialClass::aspirated_affricate},
    {"ch", InitialClass::aspirated_affricate},
    {"q", InitialClass::aspirated_affricate},
}};

double nominal_ms(InitialClass c, const SyllableSplitSettings& s) {
    switch (c) {
    case InitialClass::unaspirated_stop:
        return s.unaspirated_stop_ms;
    case InitialClass::aspirated_stop:
        return s.aspirated_stop_ms;
    case InitialClass::nasal:
        return s.nasal_ms;
    case InitialClass::lateral:
        return s.lateral_ms;
    case InitialClass::fricative:
        return s.fricative_ms;
    case InitialClass::retroflex_r:
        return s.retroflex_r_ms;
    case InitialClass::unaspirated_affricate:
        return s.unaspirated_affricate_ms;
    case InitialClass::aspirated_affricate:
        return s.aspirated_affricate_ms;
    case InitialClass::glide:
        return s.glide_ms;
    }
    return 0;
}

// The role of a part of a final, which sets its share.
enum class Role { nucleus, medial, nasal_coda, stop_coda, offglide };

struct Part {
    std::string label;
    Role role;
};

// Jyutping nuclei, longest first, and codas.
constexpr std::array<std::string_view, 9> kJyutpingNuclei{"aa", "oe", "eo", "yu", "a",
                                                          "e",  "i",  "o",  "u"};

std::optional<std::vector<Part>> jyutping_final(std::string_view final) {
    if (final == "m" || final == "ng")
        return std::vector<Part>{{std::string(final), Role::nucleus}};
    for (std::string_view n : kJyutpingNuclei) {
        if (!final.starts_with(n)) continue;
        std::string_view coda = final.substr(n.size());
        std::vector<Part> parts{{std::string(n), Role::nucleus}};
        if (coda.empty()) return parts;
        if (coda == "i" || coda == "u")
            parts.push_back({n == "eo" && coda == "i" ? "yu" : std::string(coda), Role::offglide});
        else if (coda == "m" || coda == "n" || coda == "ng")
            parts.push_back({std::string(coda), Role::nasal_coda});
        else if (coda == "p" || coda == "t" || coda == "k")
            parts.push_back({"-" + std::string(coda), Role::stop_coda});
        else
            continue;
        return parts;
    }
    return std::nullopt;
}

// Pinyin finals in full, by sound: m medial, n nucleus, c nasal coda, g offglide.
struct PinyinFinalRow {
    std::string_view final;
    std::string_view parts;
};
constexpr std::array<PinyinFinalRow, 38> kPinyinFinals{{
    {"a", "n:a"},
    {"o", "n:o"},
    {"e", "n:e"},
    {"ê", "n:ê"},
    {"ai", "n:a g:i"},
    {"ei", "n:e g:i"},
    {"ao", "n:a g:u"},
    {"ou", "n:o g:u"},
    {"an", "n:a c:n"},
    {"en", "n:e c:n"},
    {"ang", "n:a c:ng"},
    {"eng", "n:e c:ng"},
    {"ong", "n:u c:ng"},
    {"er", "n:er"},
    {"i", "n:i"},
    {"-i", "n:-i"},
    {"ia", "m:i n:a"},
    {"ie", "m:i n:ê"},
    {"iao", "m:i n:a g:u"},
    {"iou", "m:i n:o g:u"},
    {"ian", "m:i n:a c:n"},
    {"in", "n:i c:n"},
    {"iang", "m:i n:a c:ng"},
    {"ing", "n:i c:ng"},
    {"iong", "m:i n:u c:ng"},
    {"u", "n:u"},
    {"ua", "m:u n:a"},
    {"uo", "m:u n:o"},
    {"uai", "m:u n:a g:i"},
    {"uei", "m:u n:e g:i"},
    {"uan", "m:u n:a c:n"},
    {"uen", "m:u n:e c:n"},
    {"uang", "m:u n:a c:ng"},
    {"ueng", "m:u n:e c:ng"},
    {"ü", "n:ü"},
    {"üe", "m:ü n:ê"},
    {"üan", "m:ü n:a c:n"},
    {"ün", "n:ü c:n"},
}};

std::optional<std::vector<Part>> pinyin_final(std::string_view final) {
    for (const PinyinFinalRow& row : kPinyinFinals) {
        if (row.final != final) continue;
        std::vector<Part> parts;
        std::string_view spec = row.parts;
        while (!spec.empty()) {
            std::size_t space = spec.find(' ');
            std::string_view item = spec.substr(0, space);
            spec = space == spec.npos ? std::string_view{} : spec.substr(space + 1);
            Role role = item[0] == 'm'   ? Role::medial
                        : item[0] == 'c' ? Role::nasal_coda
                        : item[0] == 'g' ? Role::offglide
                                         : Role::nucleus;
            parts.push_back({std::string(item.substr(2)), role});
        }
        return parts;
    }
    return std::nullopt;
}

// Shares of the final's parts.
std::vector<double> final_shares(const std::vector<Part>& parts, const SyllableSplitSettings& s) {
    std::vector<double> out(parts.size(), 0.0);
    std::size_t k = 0;
    double rest = 1.0;
    const bool medial = parts.front().role == Role::medial;
    if (medial && parts.size() == 3 && parts[2].role == Role::offglide) {
        for (std::size_t i = 0; i < 3; ++i)
            out[i] = s.triphthong_shares[i];
        return out;
    }
    if (medial) {
        out[0] = s.medial_share;
        rest = 1.0 - s.medial_share;
        k = 1;
    }
    const std::size_t left = parts.size() - k;
    if (left == 1) {
        out[k] = rest;
    } else if (left == 2) {
        double second = parts[k + 1].role == Role::stop_coda  ? s.stop_coda_share
                        : parts[k + 1].role == Role::offglide ? 1.0 - s.diphthong_first_share
                                                              : s.coda_share;
        out[k] = rest * (1.0 - second);
        out[k + 1] = rest * second;
    }
    return out;
}

Ticks ticks_of_ms(double ms) {
    return static_cast<Ticks>(std::llround(ms * static_cast<double>(kTicksPerMillisecond)));
}

} // namespace

std::vector<Timed<std::string>> split_syllable_phones(std::string_view syllable, Language language,
                                                      Interval time, FrameClock clock,
                                                      const SyllableSplitSettings& settings) {
    std::vector<Timed<std::string>> out;
    std::optional<SyllableParts> parts = split_syllable(syllable, language);
    std::optional<std::vector<Part>> final;
    if (parts)
        final =
            language == Language::yue ? jyutping_final(parts->final) : pinyin_final(parts->final);
    if (!parts || !final || time.empty()) {
        out.push_back({time, std::string(syllable)});
        return out;
    }
    const Ticks duration = time.duration();
    // The initial: nominal by class, scaled within the clamp, capped, floored for p b m.
    const InitialRow* initial = nullptr;
    if (language == Language::yue) {
        for (const InitialRow& r : kJyutpingInitials)
            if (r.letters == parts->initial) initial = &r;
    } else {
        for (const InitialRow& r : kPinyinInitials)
            if (r.letters == parts->initial) initial = &r;
    }
    Ticks initial_ticks = 0, stop_ticks = 0;
    if (initial) {
        double scale =
            std::clamp(static_cast<double>(duration) /
                           static_cast<double>(ticks_of_ms(settings.reference_syllable_ms)),
                       settings.min_scale, settings.max_scale);
        const double stop_ms = nominal_ms(initial->initial_class, settings);
        const double total_ms = stop_ms + (initial->labialised ? settings.labialisation_ms : 0);
        initial_ticks = ticks_of_ms(total_ms * scale);
        const auto cap = static_cast<Ticks>(
            std::floor(settings.max_initial_share * static_cast<double>(duration)));
        if (parts->initial == "b" || parts->initial == "p" || parts->initial == "m") {
            const Ticks frame = static_cast<Ticks>(std::llround(
                settings.bilabial_min_frames * static_cast<double>(kTicksPerSecond) / clock.fps));
            initial_ticks = std::max(initial_ticks, frame);
        }
        initial_ticks = std::min(initial_ticks, cap);
        stop_ticks = initial->labialised
                         ? static_cast<Ticks>(std::llround(static_cast<double>(initial_ticks) *
                                                           stop_ms / total_ms))
                         : initial_ticks;
    }
    Ticks t = time.start;
    auto add = [&](Ticks length, std::string label) {
        if (length <= 0) return;
        out.push_back({{t, t + length}, std::move(label)});
        t += length;
    };
    if (initial) {
        if (initial->labialised) {
            add(stop_ticks, std::string(parts->initial.substr(0, 1)));
            add(initial_ticks - stop_ticks, "w");
        } else {
            add(initial_ticks, parts->initial);
        }
    }
    // The final's parts, boundaries rounded from the cumulative shares; the last ends exactly
    // at the syllable's end.
    const Ticks final_start = t, final_ticks = time.end - t;
    std::vector<double> shares = final_shares(*final, settings);
    double cumulative = 0;
    for (std::size_t k = 0; k < final->size(); ++k) {
        cumulative += shares[k];
        Ticks end = k + 1 == final->size()
                        ? time.end
                        : final_start + static_cast<Ticks>(std::llround(
                                            cumulative * static_cast<double>(final_ticks)));
        add(end - t, (*final)[k].label);
    }
    return out;
}

} // namespace fapgen::synth::lips
