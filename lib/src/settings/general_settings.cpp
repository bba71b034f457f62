// The sections every layer shares: [timing], [annotation], [rng].
#include "setting_rows.hpp"

#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace fapgen::synth::settings {

void timing_settings(SettingRows& rows) {
    SettingInfo row;
    row.table = "timing";
    row.name = "nominal_syllable";
    row.source = "fapgen decision: seconds per syllable without --timing (5 syllables/s)";
    row.kind = SettingKind::number;
    row.range =
        open_low(0, 10, "s", "a syllable takes some time, and one of more than 10 s is not speech");
    row.get = [](const ModelSettings& s) {
        return SettingValue(static_cast<double>(s.nominal_syllable) / kTicksPerSecond);
    };
    row.set = [](ModelSettings& s, const SettingValue& v) -> std::optional<std::string> {
        double seconds = std::get<double>(v);
        Ticks ticks = std::llround(seconds * kTicksPerSecond); // to the nearest 100 ns
        if (ticks <= 0)
            return fmt::format("expected at least 0.0000001 s (the 100 ns time step), found {}",
                               seconds);
        s.nominal_syllable = ticks;
        return std::nullopt;
    };
    rows.push_back(std::move(row));
}

void annotation_settings(SettingRows& rows) {
    SettingInfo row;
    row.table = "annotation";
    row.name = "stress_lexicon";
    row.source = "paper, Section 3: superlatives whose characters are stressed";
    row.kind = SettingKind::text_list;
    row.get = [](const ModelSettings& s) { return SettingValue(s.stress_lexicon); };
    row.set = [](ModelSettings& s, const SettingValue& v) -> std::optional<std::string> {
        const auto& words = std::get<std::vector<std::string>>(v);
        for (const std::string& word : words)
            if (word.empty())
                return "expected a word of one or more characters, found an empty string";
        s.stress_lexicon = words;
        return std::nullopt;
    };
    rows.push_back(std::move(row));
}

void rng_settings(SettingRows& rows) {
    SettingInfo row;
    row.table = "rng";
    row.name = "seed";
    row.source = "fapgen decision: fixed default seed (std::mt19937_64); --seed overrides";
    row.kind = SettingKind::whole_number;
    // [0, 2^63): TOML's integers are signed 64-bit; --seed alone reaches up to 2^64 - 1.
    row.range = SettingRange{
        0, 0x1p63, true, false, "", "TOML integers are signed 64-bit; --seed takes up to 2^64 - 1"};
    row.get = [](const ModelSettings& s) {
        return SettingValue(static_cast<std::int64_t>(s.seed)); // check_settings bounds it
    };
    row.set = [](ModelSettings& s, const SettingValue& v) -> std::optional<std::string> {
        s.seed = static_cast<std::uint64_t>(std::get<std::int64_t>(v));
        return std::nullopt;
    };
    rows.push_back(std::move(row));
}

} // namespace fapgen::synth::settings
