#include "timing_output.hpp"

#include <fmt/format.h>

namespace fapgen::speak {

std::string seconds(synth::Ticks time) {
    return fmt::format("{}.{:07}", time / synth::kTicksPerSecond, time % synth::kTicksPerSecond);
}

namespace {

using Tiles = synth::Timeline<std::string>;

// Appends `item` to tiles that reach `t`, with `sil` in the gap before it.
void append_tile(Tiles& tiles, synth::Ticks& t, const synth::Timed<std::string>& item) {
    if (item.start() > t) tiles.push_back({t, item.start()}, "sil");
    tiles.push_back(item);
    t = item.end();
}

// Syllables with `sil` in every gap, tiling [0, total]: what both formats list.
Tiles tiled_syllables(const std::vector<SpokenSyllable>& syllables, synth::Ticks total) {
    Tiles tiles;
    synth::Ticks t = 0;
    for (const SpokenSyllable& s : syllables)
        append_tile(tiles, t, s.syllable);
    if (total > t) tiles.push_back({t, total}, "sil");
    return tiles;
}

Tiles tiled_phones(const std::vector<SpokenSyllable>& syllables, synth::Ticks total) {
    Tiles tiles;
    synth::Ticks t = 0;
    for (const SpokenSyllable& s : syllables)
        for (const synth::Timed<std::string>& p : s.phones)
            append_tile(tiles, t, p);
    if (total > t) tiles.push_back({t, total}, "sil");
    return tiles;
}

void write_audacity(std::ostream& out, const std::vector<SpokenSyllable>& syllables,
                    synth::Ticks total) {
    for (const synth::Timed<std::string>& i : tiled_syllables(syllables, total))
        out << seconds(i.start()) << '\t' << seconds(i.end()) << '\t' << i.value << '\n';
}

void write_tier(std::ostream& out, int number, std::string_view name, const Tiles& tiles,
                synth::Ticks total) {
    out << fmt::format("    item [{}]:\n        class = \"IntervalTier\"\n        name = \"{}\"\n"
                       "        xmin = 0\n        xmax = {}\n        intervals: size = {}\n",
                       number, name, seconds(total), tiles.size());
    for (std::size_t k = 0; k < tiles.size(); ++k)
        out << fmt::format("        intervals [{}]:\n            xmin = {}\n            xmax = "
                           "{}\n            text = \"{}\"\n",
                           k + 1, seconds(tiles[k].start()), seconds(tiles[k].end()),
                           tiles[k].value);
}

void write_textgrid(std::ostream& out, const std::vector<SpokenSyllable>& syllables,
                    synth::Ticks total) {
    out << fmt::format("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\n"
                       "xmax = {}\ntiers? <exists>\nsize = 2\nitem []:\n",
                       seconds(total));
    write_tier(out, 1, "syllables", tiled_syllables(syllables, total), total);
    write_tier(out, 2, "phones", tiled_phones(syllables, total), total);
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
