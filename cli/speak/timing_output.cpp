#include "timing_output.hpp"

#include <fmt/format.h>

namespace fapgen::speak {

std::string seconds(std::int64_t samples, int sample_rate) {
    // Rounded to the nearest 100 ns tick, in integers, so that no two writers disagree.
    std::int64_t ticks = (samples * 10'000'000 + sample_rate / 2) / sample_rate;
    return fmt::format("{}.{:07}", ticks / 10'000'000, ticks % 10'000'000);
}

namespace {

struct Interval {
    std::int64_t start = 0, end = 0;
    std::string label;
};

// Syllables with `sil` in every gap, tiling [0, total]: what both formats list.
std::vector<Interval> tiled_syllables(const std::vector<SpokenSyllable>& syllables,
                                      std::int64_t total) {
    std::vector<Interval> tiles;
    std::int64_t t = 0;
    for (const SpokenSyllable& s : syllables) {
        if (s.samples.start > t) tiles.push_back({t, s.samples.start, "sil"});
        tiles.push_back({s.samples.start, s.samples.end, s.label});
        t = s.samples.end;
    }
    if (total > t) tiles.push_back({t, total, "sil"});
    return tiles;
}

std::vector<Interval> tiled_phones(const std::vector<SpokenSyllable>& syllables,
                                   std::int64_t total) {
    std::vector<Interval> tiles;
    std::int64_t t = 0;
    for (const SpokenSyllable& s : syllables)
        for (const SpokenPhone& p : s.phones) {
            if (p.samples.start > t) tiles.push_back({t, p.samples.start, "sil"});
            tiles.push_back({p.samples.start, p.samples.end, p.label});
            t = p.samples.end;
        }
    if (total > t) tiles.push_back({t, total, "sil"});
    return tiles;
}

void write_audacity(std::ostream& out, const std::vector<SpokenSyllable>& syllables,
                    std::int64_t total, int rate) {
    for (const Interval& i : tiled_syllables(syllables, total))
        out << seconds(i.start, rate) << '\t' << seconds(i.end, rate) << '\t' << i.label << '\n';
}

void write_tier(std::ostream& out, int number, std::string_view name,
                const std::vector<Interval>& tiles, std::int64_t total, int rate) {
    out << fmt::format("    item [{}]:\n        class = \"IntervalTier\"\n        name = \"{}\"\n"
                       "        xmin = 0\n        xmax = {}\n        intervals: size = {}\n",
                       number, name, seconds(total, rate), tiles.size());
    for (std::size_t k = 0; k < tiles.size(); ++k)
        out << fmt::format("        intervals [{}]:\n            xmin = {}\n            xmax = "
                           "{}\n            text = \"{}\"\n",
                           k + 1, seconds(tiles[k].start, rate), seconds(tiles[k].end, rate),
                           tiles[k].label);
}

void write_textgrid(std::ostream& out, const std::vector<SpokenSyllable>& syllables,
                    std::int64_t total, int rate) {
    out << fmt::format("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\n"
                       "xmax = {}\ntiers? <exists>\nsize = 2\nitem []:\n",
                       seconds(total, rate));
    write_tier(out, 1, "syllables", tiled_syllables(syllables, total), total, rate);
    write_tier(out, 2, "phones", tiled_phones(syllables, total), total, rate);
}

} // namespace

const std::vector<TimingOutputFormat>& timing_output_formats() {
    static const std::vector<TimingOutputFormat> formats{
        {"audacity", "Audacity label track: a label per syllable, in seconds", write_audacity},
        {"textgrid", "Praat TextGrid: \"syllables\" and \"phones\" tiers, in seconds",
         write_textgrid},
    };
    return formats;
}

const TimingOutputFormat* find_timing_output_format(std::string_view key) {
    for (const TimingOutputFormat& f : timing_output_formats())
        if (f.key == key) return &f;
    return nullptr;
}

} // namespace fapgen::speak
