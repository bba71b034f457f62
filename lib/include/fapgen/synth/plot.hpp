// `fapgen plot`: a stream drawn as an SVG picture in the manner of the paper's Figures 2 and 3
// (docs/plot.md): head_pitch with the PWs, their (P,A), the stressed and falling-tone syllables
// and the peak points, and panels below with other tracks and the visemes.
#pragma once

#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/view.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth {

// What a panel of the plot shows.
enum class PanelKind : std::uint8_t {
    head_pitch, // FAP 48 in face heights (left axis) and degrees (right axis), downward positive
    visemes,    // FAP 1's dominant visemes as labelled bands, else the phones' visemes
    closure,    // the inner-lip closure FAP 4 + FAP 5 - FAP 3 with the closure margin
    fap,        // one low-level FAP (3..68, not 48) in its unit
};

struct PlotPanel {
    PanelKind kind = PanelKind::fap;
    int fap = 0; // for PanelKind::fap: the FAP
    // The panel's key, as --faps and the SVG's data-fap write it: "48", "1", "closure", "3".
    std::string key() const;
    bool operator==(const PlotPanel&) const = default;
};

// One row of the table of panel keys --faps accepts besides FAP numbers and names.
struct PanelKeyInfo {
    std::string_view key; // "48", "head_pitch", "1", "visemes", "closure"
    PanelKind kind;
    std::string_view description;
};
std::span<const PanelKeyInfo> panel_key_table();

// Parses a --faps list, comma-separated: 48 (or head_pitch), 1 (or visemes), closure, or any
// other low-level FAP by number (3..68) or name. Throws fapgen::Error at `where`'s line, with
// the column of the offending item counted from `where.column` (the list's first byte).
std::vector<PlotPanel> parse_plot_panels(std::string_view list, const SourceLocation& where);

// The FAPs read_tracks must keep for `panels`.
std::vector<int> plot_faps(std::span<const PlotPanel> panels);

// The panels drawn without --faps: head pitch when the stream animates FAP 48; jaw (FAP 3) and
// closure when it animates the lips (FAP 3, 4 or 5); visemes when it has FAP 1 or `marks` is
// given. Head pitch alone when none of these applies. `tracks` holds the FAPs of
// plot_faps(default_panel_candidates()).
std::vector<PlotPanel> default_plot_panels(const StreamTracks& tracks, bool have_marks);
std::vector<PlotPanel> default_panel_candidates();

struct PlotOptions {
    std::vector<PlotPanel> panels;
    std::string title;                      // printed at the top; none when empty
    double gain_au_per_face_height = 50000; // head_pitch AU per face height
    double closure_margin = 20;             // MNS units, lips.closure.margin
    double width = 1000;                    // of the picture for streams up to about 8.6 s
    // Beyond that the plot area grows at this many px per second, up to max_width.
    double min_px_per_second = 100;
    double max_width = 20000;
};

// The options whose numbers come from the model: the head's gain and the lips' closure margin.
PlotOptions plot_options(const ModelSettings& settings);

// A nice tick step: 1, 2 or 5 times a power of ten, giving about `count` intervals over
// `span` (span > 0, count >= 1).
double nice_step(double span, int count);

// The axis of a panel: [low, high] a whole number of steps wide, holding [lo, hi] and 0.
struct AxisRange {
    double low = 0, high = 1, step = 1;
};
AxisRange axis_range(double lo, double hi, int intervals);

// The x of time t (seconds) in the picture, and the picture's width: the geometry the
// preview relies on through the root's data-plot-left/right.
struct TimeAxis {
    double start = 0, end = 1; // seconds
    double left = 0, right = 1;
    double width = 0; // the whole picture's
    double x(double t) const { return left + (right - left) * (t - start) / (end - start); }
};
TimeAxis time_axis(double duration_seconds, const PlotOptions& options);

// The picture. `marks` may be null (tracks alone). Same input, same bytes.
std::string plot_svg(const StreamTracks& tracks, const UtteranceMarks* marks,
                     const PlotOptions& options);

} // namespace fapgen::synth
