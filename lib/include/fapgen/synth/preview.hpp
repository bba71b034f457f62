// `fapgen preview` (docs/preview.md): one self-contained HTML page that plays a stream on a
// front-view face drawn in SVG, with its audio, the plot of its tracks and a cursor, and a small
// script API (window.fapgen) that browsers and tests drive. The page names no URL but data: ones.
#pragma once

#include "fapgen/synth/lips/coarticulation.hpp"
#include "fapgen/synth/view.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace fapgen::synth {

// The FAPs the page draws: 1 (visemes), 2 (expressions), the lips (3-13, 16, 17, 51-60), the
// eyelids (19-22), the eyeballs (23-26), the brows (31-36), the cheeks (39-42) and the head
// (48-50). read_tracks with these gives what preview_html needs.
std::span<const int> preview_faps();

// The longest stream a page holds: an hour at 25 fps. Every animated FAP is embedded as an
// array of whole FAP units, a few bytes per frame and FAP, so this keeps a page under about
// 20 MB.
inline constexpr std::int64_t kPreviewMaxFrames = 90000;

struct PreviewInput {
    std::string title;      // the page's title and heading; the stream's name when empty
    std::string wav;        // a RIFF/WAVE file's bytes (check_wav), embedded as a data: URL
    std::string plot_svg;   // `fapgen plot`'s SVG (data-time-*, data-plot-*, g.panel), or empty
    lips::LipSettings lips; // the lip layer's settings: FAP 1 is drawn with its viseme shapes
    // Where the stream was read from, for the error on a stream too long to preview.
    std::string stream_name;
};

// Throws fapgen::Error at `name`:1:1 (or :1:9 for the form type) unless `bytes` begin as a
// RIFF/WAVE file does.
void check_wav(std::string_view bytes, const std::string& name);

// The lip FAPs (kLipFaps' order) that the lip layer writes for each viseme held alone, in
// Viseme's order: the mouth shapes the page blends for FAP 1 (select1, select2, blend / 63).
std::array<lips::LipFrame, lips::kVisemeCount> viseme_shapes(const lips::LipSettings& settings);

// The data the page embeds, as JSON: the stream's header, every animated FAP of `tracks` per
// frame (whole units; null where a frame leaves it), FAP 1 per frame, the viseme shapes and,
// given `marks`, the PWs, syllables, pauses and visemes.
std::string preview_json(const StreamTracks& tracks, const UtteranceMarks* marks,
                         const PreviewInput& input);

// The page. Same input, same bytes. Throws fapgen::Error for a stream of more than
// kPreviewMaxFrames frames.
std::string preview_html(const StreamTracks& tracks, const UtteranceMarks* marks,
                         const PreviewInput& input);

} // namespace fapgen::synth
