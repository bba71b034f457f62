// The plot: a stream's tracks against time, with the utterance's marks as the paper's Figures 2
// and 3 draw them (docs/plot.md describes every element).
#include "fapgen/synth/plot.hpp"

#include "fapgen/fap/table.hpp"
#include "view/plot_svg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <iterator>
#include <optional>

namespace fapgen::synth {
namespace {

using svg::escape;
using svg::num;

constexpr std::array<PanelKeyInfo, 6> kPanelKeys{{
    {"48", PanelKind::head_pitch, "head pitch in face heights and degrees, with the PWs' marks"},
    {"head_pitch", PanelKind::head_pitch, "the same"},
    {"1", PanelKind::visemes, "the visemes as labelled bands"},
    {"visemes", PanelKind::visemes, "the same"},
    {"closure", PanelKind::closure, "the inner-lip closure FAP 4 + FAP 5 - FAP 3"},
    {"lip_closure", PanelKind::closure, "the same"},
}};

constexpr std::string_view kCjkFonts = "'Noto Sans CJK SC', 'Noto Sans CJK TC', 'Source Han Sans', "
                                       "'WenQuanYi Micro Hei', 'Microsoft YaHei', 'PingFang SC', "
                                       "sans-serif";

// Colours and strokes, one place for the picture's look (that of docs/images/lips-*.svg).
constexpr std::string_view kPitchColour = "#1f5fa8";
constexpr std::string_view kClosureColour = "#b03020";
constexpr std::string_view kPeakColour = "#b03020";
constexpr std::string_view kRuleColour = "#e59a80";
constexpr std::string_view kPauseFill = "#d8d8d8";
constexpr std::array<std::string_view, 6> kFapColours{"#1f5fa8", "#2f8a3a", "#7a3fa0",
                                                      "#c07a10", "#20808a", "#8a5a2f"};
// One light colour per viseme (sil is left blank).
constexpr std::array<std::string_view, lips::kVisemeCount> kVisemeFill{
    "none",    "#f4a6a6", "#f6c28b", "#f3e08a", "#c9e58f", "#9ed9a6", "#8fd6cf", "#93c7ec",
    "#a9b4f0", "#c7a6ee", "#ee9fd0", "#f0c3a0", "#d9cf9a", "#b9d6b0", "#a7c4d6"};

constexpr double kLeft = 78, kRight = 78;
constexpr double kHeadHeight = 220, kTrackHeight = 150, kVisemeHeight = 64;
constexpr double kPanelTitle = 22, kPanelGap = 30;

std::string_view trim(std::string_view s, std::size_t& offset) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
        ++offset;
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

double seconds(Ticks t) {
    return static_cast<double>(t) / kTicksPerSecond;
}

constexpr double kPi = 3.14159265358979323846;

// One vertical value scale of a panel.
struct Scale {
    double top = 0, bottom = 1;
    AxisRange range;
    double y(double v) const {
        return top + (bottom - top) * (range.high - v) / (range.high - range.low);
    }
};

// A curve of a panel: the frames that carry its value, in the panel's unit.
struct Curve {
    std::vector<std::optional<double>> points;
    std::string_view colour;
    std::string cls;
};

struct LegendEntry {
    std::string key; // what draws the swatch
    std::string label;
    std::string colour;
    std::string dash;
};

class Plot {
public:
    Plot(const StreamTracks& tracks, const UtteranceMarks* marks, const PlotOptions& options)
        : tracks_(tracks), marks_(marks), options_(options) {
        const double fps = tracks.header.frame_rate;
        double duration = static_cast<double>(tracks.frames) / fps;
        if (marks) duration = std::max(duration, seconds(marks->end));
        if (!(duration > 0)) duration = 1 / fps;
        axis_ = time_axis(duration, options);
    }

    std::string draw();

private:
    double x(double t) const { return axis_.x(t); }
    double frame_x(std::int64_t k) const { return x(tracks_.seconds(k)); }
    void add_legend(LegendEntry entry);
    void collect_legend();
    double draw_legend(double y);
    double draw_header(double y);
    void draw_guides(double top, double bottom);
    void draw_grid(const Scale& scale, std::string_view unit_label);
    void draw_curves(const Scale& scale, const std::vector<Curve>& curves);
    void draw_missing(double top, double bottom, std::string_view what);
    void draw_head(double top, double bottom);
    void draw_track(int fap, double top, double bottom, std::size_t colour);
    void draw_closure(double top, double bottom);
    void draw_visemes(double top, double bottom);
    void draw_time_axis(double bottom);
    Scale scale_for(const std::vector<Curve>& curves, double top, double bottom,
                    std::initializer_list<double> also) const;

    template <class... Args>
    void w(fmt::format_string<Args...> f, Args&&... args) {
        fmt::format_to(std::back_inserter(out_), f, std::forward<Args>(args)...);
        out_ += '\n';
    }

    const StreamTracks& tracks_;
    const UtteranceMarks* marks_;
    const PlotOptions& options_;
    TimeAxis axis_;
    std::vector<LegendEntry> legend_;
    std::string out_;
};

void Plot::add_legend(LegendEntry entry) {
    for (const LegendEntry& e : legend_)
        if (e.label == entry.label) return;
    legend_.push_back(std::move(entry));
}

void Plot::collect_legend() {
    for (const PlotPanel& p : options_.panels) {
        switch (p.kind) {
        case PanelKind::head_pitch:
            add_legend(
                {"line", "FAP 48 head_pitch (downward positive)", std::string(kPitchColour), ""});
            if (marks_) {
                add_legend({"peak", "peak point measured (lowest head in the PW)",
                            std::string(kPeakColour), ""});
                add_legend({"rule", "where the paper's rules put it (rule syllable)",
                            std::string(kRuleColour), ""});
                add_legend({"line-bold", "S stressed syllable", "#222222", ""});
                add_legend({"line-bold", "F falling-tone syllable", "#222222", "6 3"});
            }
            break;
        case PanelKind::closure:
            add_legend({"line", "FAP 4 + FAP 5 \u2212 FAP 3 (lips meet at or above the margin)",
                        std::string(kClosureColour), ""});
            add_legend({"line", fmt::format("closure margin {}", num(options_.closure_margin)),
                        std::string(kClosureColour), "8 4"});
            break;
        case PanelKind::visemes:
            add_legend({"band", "viseme band (dominant viseme)", "#93c7ec", ""});
            break;
        case PanelKind::fap:
            break; // named in its panel's title
        }
    }
    if (marks_) {
        add_legend({"line", "PW boundary", "#555555", "6 3 1.5 3"});
        add_legend({"line", "syllable boundary", "#9a9a9a", "1.5 2.5"});
        add_legend({"band", "pause", std::string(kPauseFill), ""});
    }
}

double Plot::draw_legend(double y) {
    if (legend_.empty()) return y;
    constexpr double kFont = 11, kSwatch = 26, kRow = 18;
    double lx = kLeft;
    double row = y + 12;
    w("<g class=\"legend\" font-size=\"{}\">", num(kFont));
    for (const LegendEntry& e : legend_) {
        const double width = kSwatch + 6 + svg::text_width(e.label, kFont) + 22;
        if (lx > kLeft && lx + width > axis_.width - 10) {
            lx = kLeft;
            row += kRow;
        }
        const std::string sy = num(row - 4);
        if (e.key == "band") {
            w("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"11\" fill=\"{}\"/>", num(lx),
              num(row - 10), num(kSwatch), e.colour);
        } else if (e.key == "peak") {
            w("<circle cx=\"{}\" cy=\"{}\" r=\"4.5\" fill=\"{}\" stroke=\"#ffffff\"/>",
              num(lx + kSwatch / 2), sy, e.colour);
        } else if (e.key == "rule") {
            w("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"5\" fill=\"{}\"/>", num(lx),
              num(row - 2), num(kSwatch), e.colour);
            w("<circle cx=\"{}\" cy=\"{}\" r=\"7\" fill=\"none\" stroke=\"{}\" "
              "stroke-width=\"2\"/>",
              num(lx + kSwatch / 2), num(row - 6), e.colour);
        } else {
            const bool bold = e.key == "line-bold";
            w("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"{}/>",
              num(lx), sy, num(lx + kSwatch), sy, e.colour, bold ? "2.2" : "1.6",
              e.dash.empty() ? std::string() : fmt::format(" stroke-dasharray=\"{}\"", e.dash));
        }
        w("<text x=\"{}\" y=\"{}\">{}</text>", num(lx + kSwatch + 6), num(row), escape(e.label));
        lx += width;
    }
    w("</g>");
    return row + 10;
}

// Above the first panel: each PW's text and (P,A), then its syllables' romanisations in two
// staggered rows.
double Plot::draw_header(double y) {
    if (!marks_ || marks_->words.empty()) return y;
    w("<g class=\"words\">");
    for (const WordMark& word : marks_->words) {
        const double mid = (x(seconds(word.span.start)) + x(seconds(word.span.end))) / 2;
        w("<text class=\"pw\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"15\" "
          "font-family=\"{}\">{}</text>",
          num(mid), num(y + 16), kCjkFonts, escape(word.text));
        w("<text class=\"pa\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\" "
          "fill=\"#444444\">({},{})</text>",
          num(mid), num(y + 31), word.pleasure, word.arousal);
    }
    w("</g>");
    w("<g class=\"syllables\" font-size=\"10\" fill=\"#333333\">");
    std::size_t i = 0;
    for (const WordMark& word : marks_->words) {
        for (const SyllableMark& s : word.syllables) {
            const double mid = (x(seconds(s.time.start)) + x(seconds(s.time.end))) / 2;
            w("<text class=\"syllable\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
              num(mid), num(y + (i++ % 2 == 0 ? 46 : 58)), escape(s.text));
        }
    }
    w("</g>");
    return y + 64;
}

// What every panel shares: pauses shaded, syllable boundaries dotted, PW boundaries dash-dot.
void Plot::draw_guides(double top, double bottom) {
    if (!marks_) return;
    const std::string y1 = num(top), y2 = num(bottom), h = num(bottom - top);
    for (const Interval& p : marks_->pauses)
        w("<rect class=\"pause\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" "
          "fill-opacity=\"0.6\"/>",
          num(x(seconds(p.start))), y1, num(x(seconds(p.end)) - x(seconds(p.start))), h,
          kPauseFill);
    std::vector<Ticks> syllable_edges, word_edges;
    for (const WordMark& word : marks_->words) {
        word_edges.push_back(word.span.start);
        word_edges.push_back(word.span.end);
        for (const SyllableMark& s : word.syllables) {
            syllable_edges.push_back(s.time.start);
            syllable_edges.push_back(s.time.end);
        }
    }
    auto unique_sorted = [](std::vector<Ticks>& v) {
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
    };
    unique_sorted(syllable_edges);
    unique_sorted(word_edges);
    for (Ticks t : syllable_edges) {
        if (std::binary_search(word_edges.begin(), word_edges.end(), t)) continue;
        const std::string sx = num(x(seconds(t)));
        w("<line class=\"syllable-boundary\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" "
          "stroke=\"#9a9a9a\" stroke-width=\"0.8\" stroke-dasharray=\"1.5 2.5\"/>",
          sx, y1, sx, y2);
    }
    for (Ticks t : word_edges) {
        const std::string sx = num(x(seconds(t)));
        w("<line class=\"pw-boundary\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#555555\" "
          "stroke-width=\"1\" stroke-dasharray=\"6 3 1.5 3\"/>",
          sx, y1, sx, y2);
    }
}

Scale Plot::scale_for(const std::vector<Curve>& curves, double top, double bottom,
                      std::initializer_list<double> also) const {
    double lo = 0, hi = 0;
    for (const Curve& c : curves)
        for (const auto& p : c.points)
            if (p) {
                lo = std::min(lo, *p);
                hi = std::max(hi, *p);
            }
    for (double v : also) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    return Scale{top, bottom, axis_range(lo, hi, 4)};
}

void Plot::draw_grid(const Scale& scale, std::string_view unit_label) {
    const AxisRange& r = scale.range;
    const auto steps = static_cast<int>(std::lround((r.high - r.low) / r.step));
    for (int i = 0; i <= steps; ++i) {
        const double v = r.low + i * r.step;
        const bool zero = std::abs(v) < r.step / 2;
        const std::string y = num(scale.y(v));
        w("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"/>",
          num(axis_.left), y, num(axis_.right), y, zero ? "#555555" : "#e4e4e4",
          zero ? "0.8" : "0.6");
        w("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
          num(axis_.left - 6), num(scale.y(v) + 4), svg::tick_label(zero ? 0 : v, r.step));
    }
    const double mid = (scale.top + scale.bottom) / 2;
    w("<text class=\"axis-label\" x=\"18\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\" "
      "transform=\"rotate(-90 18 {})\">{}</text>",
      num(mid), num(mid), escape(unit_label));
}

void Plot::draw_curves(const Scale& scale, const std::vector<Curve>& curves) {
    for (const Curve& c : curves) {
        // One line through the frames that carry the value: a player holds a FAP over the
        // frames that do not animate it, so they are bridged, not gaps.
        std::string points;
        for (std::size_t k = 0; k < c.points.size(); ++k) {
            if (!c.points[k]) continue;
            if (!points.empty()) points += ' ';
            points += num(frame_x(static_cast<std::int64_t>(k)));
            points += ',';
            points += num(scale.y(*c.points[k]));
        }
        if (points.empty()) continue;
        w("<polyline class=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.6\" "
          "stroke-linejoin=\"round\" points=\"{}\"/>",
          c.cls, c.colour, points);
    }
}

void Plot::draw_missing(double top, double bottom, std::string_view what) {
    w("<text class=\"missing\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"#777777\">{}</text>",
      num((axis_.left + axis_.right) / 2), num((top + bottom) / 2 + 4), escape(what));
}

Curve track_curve(const FapTrack* track, double scale, std::string_view colour, std::string cls) {
    Curve c{{}, colour, std::move(cls)};
    if (!track) return c;
    c.points.resize(track->values.size());
    for (std::size_t k = 0; k < track->values.size(); ++k)
        if (track->animated[k]) c.points[k] = track->values[k] * scale;
    return c;
}

bool has_points(const Curve& c) {
    return std::any_of(c.points.begin(), c.points.end(), [](const auto& p) { return p; });
}

void Plot::draw_head(double top, double bottom) {
    const double gain = options_.gain_au_per_face_height;
    const FapTrack* pitch = tracks_.find(fap::kHeadPitchFap);
    const std::vector<Curve> curves{track_curve(pitch, 1 / gain, kPitchColour, "track")};
    const Scale scale = scale_for(curves, top, bottom, {});
    draw_guides(top, bottom);
    draw_grid(scale, "face heights (downward +)");

    // The right axis: the same values in degrees.
    const double degrees_per_face_height = gain * 1e-5 * 180 / kPi;
    const double dlo = scale.range.low * degrees_per_face_height;
    const double dhi = scale.range.high * degrees_per_face_height;
    const double dstep = nice_step(dhi - dlo, 4);
    for (double d = std::ceil(dlo / dstep - 1e-9) * dstep; d <= dhi + dstep * 1e-9; d += dstep) {
        const double y = scale.y(d / degrees_per_face_height);
        w("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#333333\"/>", num(axis_.right),
          num(y), num(axis_.right + 5), num(y));
        w("<text class=\"tick\" x=\"{}\" y=\"{}\">{}</text>", num(axis_.right + 8), num(y + 4),
          svg::tick_label(std::abs(d) < dstep / 2 ? 0 : d, dstep));
    }
    const double mid = (top + bottom) / 2;
    const double rx = axis_.right + 46;
    w("<text class=\"axis-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\" "
      "transform=\"rotate(90 {} {})\">degrees (downward +)</text>",
      num(rx), num(mid), num(rx), num(mid));

    if (marks_) {
        // Figure 3's marks: a bold solid line through each stressed syllable (S), a bold dashed
        // one through each falling-tone syllable (F), at the syllable's middle.
        for (const WordMark& word : marks_->words) {
            for (const SyllableMark& s : word.syllables) {
                const std::string sx = num(x(seconds(s.time.midpoint())));
                double label_y = top + 12;
                if (s.stressed) {
                    w("<g class=\"mark-s\" data-syllable=\"{}\"><line x1=\"{}\" y1=\"{}\" "
                      "x2=\"{}\" y2=\"{}\" stroke=\"#222222\" stroke-width=\"2.2\"/>"
                      "<text x=\"{}\" y=\"{}\" font-weight=\"bold\" font-size=\"11\">S</text></g>",
                      escape(s.text), sx, num(top), sx, num(bottom),
                      num(x(seconds(s.time.midpoint())) + 3), num(label_y));
                    label_y += 12;
                }
                if (s.falling) {
                    w("<g class=\"mark-f\" data-syllable=\"{}\"><line x1=\"{}\" y1=\"{}\" "
                      "x2=\"{}\" y2=\"{}\" stroke=\"#222222\" stroke-width=\"2\" "
                      "stroke-dasharray=\"6 3\"/>"
                      "<text x=\"{}\" y=\"{}\" font-weight=\"bold\" font-size=\"11\">F</text></g>",
                      escape(s.text), sx, num(top), sx, num(bottom),
                      num(x(seconds(s.time.midpoint())) + 3), num(label_y));
                }
            }
        }
    }
    draw_curves(scale, curves);
    if (!has_points(curves[0])) draw_missing(top, bottom, "FAP 48 is not animated in this stream");

    if (marks_) {
        // Where the rules put the peak: the rule syllable as a bar along the bottom, and a ring
        // at the frame nearest its middle among the frames inside it (as the synthesis places
        // it); the measured peak is a dot, inside the ring when the two agree.
        const FrameClock clock{static_cast<int>(std::lround(tracks_.header.frame_rate))};
        for (const WordMark& word : marks_->words) {
            if (word.rule_syllable >= word.syllables.size()) continue;
            const Interval rule = word.syllables[word.rule_syllable].time;
            w("<rect class=\"rule-syllable\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"5\" "
              "fill=\"{}\" fill-opacity=\"0.8\"/>",
              num(x(seconds(rule.start))), num(bottom - 5),
              num(x(seconds(rule.end)) - x(seconds(rule.start))), kRuleColour);
            auto [first, last] = clock.frames_within(rule);
            std::int64_t frame = clock.nearest(rule.midpoint());
            if (first <= last) frame = std::clamp(frame, first, last);
            if (pitch && frame >= 0 && static_cast<std::size_t>(frame) < pitch->values.size() &&
                pitch->animated[static_cast<std::size_t>(frame)])
                w("<circle class=\"rule-peak\" data-frame=\"{}\" cx=\"{}\" cy=\"{}\" r=\"7\" "
                  "fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>",
                  frame, num(frame_x(frame)),
                  num(scale.y(pitch->values[static_cast<std::size_t>(frame)] / gain)), kRuleColour);
        }
        for (const WordMark& word : marks_->words) {
            if (!word.peak_frame) continue;
            w("<circle class=\"peak\" data-frame=\"{}\" cx=\"{}\" cy=\"{}\" r=\"4.5\" "
              "fill=\"{}\" stroke=\"#ffffff\" stroke-width=\"1\"/>",
              *word.peak_frame, num(frame_x(*word.peak_frame)),
              num(scale.y(word.peak_face_heights)), kPeakColour);
        }
    }
}

void Plot::draw_track(int fap, double top, double bottom, std::size_t colour) {
    const fap::FapInfo& info = fap::fap_info(fap);
    const std::vector<Curve> curves{
        track_curve(tracks_.find(fap), 1, kFapColours[colour % kFapColours.size()], "track")};
    const Scale scale = scale_for(curves, top, bottom, {});
    draw_guides(top, bottom);
    draw_grid(scale, fap::unit_info(info.unit).key);
    draw_curves(scale, curves);
    if (!has_points(curves[0]))
        draw_missing(top, bottom, fmt::format("FAP {} is not animated in this stream", fap));
}

void Plot::draw_closure(double top, double bottom) {
    // FAP 4 + FAP 5 - FAP 3 on the frames that animate any of them (a lip FAP masked off
    // counts as 0, as `fapgen analyze` reads it).
    const FapTrack* jaw = tracks_.find(3);
    const FapTrack* top_lip = tracks_.find(4);
    const FapTrack* bottom_lip = tracks_.find(5);
    Curve c{{}, kClosureColour, "track"};
    c.points.resize(static_cast<std::size_t>(tracks_.frames));
    auto value = [](const FapTrack* t, std::size_t k, bool& any) {
        if (!t || k >= t->values.size() || !t->animated[k]) return 0.0;
        any = true;
        return t->values[k];
    };
    for (std::size_t k = 0; k < c.points.size(); ++k) {
        bool any = false;
        const double v = value(top_lip, k, any) + value(bottom_lip, k, any) - value(jaw, k, any);
        if (any) c.points[k] = v;
    }
    const std::vector<Curve> curves{std::move(c)};
    const double margin = options_.closure_margin;
    const Scale scale = scale_for(curves, top, bottom, {margin});
    draw_guides(top, bottom);
    draw_grid(scale, "MNS");
    const std::string y = num(scale.y(margin));
    w("<line class=\"margin\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" "
      "stroke-width=\"1\" stroke-dasharray=\"8 4\"/>",
      num(axis_.left), y, num(axis_.right), y, kClosureColour);
    draw_curves(scale, curves);
    if (!has_points(curves[0]))
        draw_missing(top, bottom, "FAPs 3, 4 and 5 are not animated in this stream");
}

std::optional<lips::Viseme> dominant(const fap::Viseme& v) {
    const int select = v.blend >= 32 ? v.select1 : v.select2;
    if (select < 0 || select >= static_cast<int>(lips::kVisemeCount)) return std::nullopt;
    return static_cast<lips::Viseme>(select);
}

bool stream_has_visemes(const StreamTracks& tracks) {
    return std::any_of(tracks.visemes.begin(), tracks.visemes.end(),
                       [](const auto& v) { return v.has_value(); });
}

void Plot::draw_visemes(double top, double bottom) {
    // Bands in seconds: from the stream's FAP 1 (each frame's dominant viseme, held over the
    // frames that do not carry FAP 1), else from the phones.
    struct Band {
        double start, end;
        lips::Viseme viseme;
    };
    std::vector<Band> bands;
    if (stream_has_visemes(tracks_)) {
        for (std::size_t k = 0; k < tracks_.visemes.size(); ++k) {
            if (!tracks_.visemes[k]) continue;
            const auto v = dominant(*tracks_.visemes[k]);
            const double t = tracks_.seconds(static_cast<std::int64_t>(k));
            if (!bands.empty()) bands.back().end = t;
            if (!v || (!bands.empty() && bands.back().viseme == *v)) continue;
            bands.push_back({t, t, *v});
        }
        if (!bands.empty()) bands.back().end = tracks_.seconds(tracks_.frames);
    } else if (marks_) {
        for (const auto& v : marks_->visemes)
            bands.push_back({seconds(v.start()), seconds(v.end()), v.value});
    }
    draw_guides(top, bottom);
    // Labels in three rows, each in the first row where it clears the label before it; a
    // label that fits none is left out (the band's colour still tells the viseme).
    constexpr std::array<double, 3> kRows{18, 36, 54};
    std::array<double, 3> row_end{};
    row_end.fill(-1e9);
    for (const Band& b : bands) {
        if (b.viseme == lips::Viseme::sil) continue;
        const double x0 = x(b.start), x1 = x(b.end);
        w("<rect class=\"viseme\" data-viseme=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" "
          "fill=\"{}\" stroke=\"#ffffff\" stroke-width=\"0.5\"/>",
          lips::viseme_info(b.viseme).key, num(x0), num(top), num(x1 - x0), num(bottom - top),
          kVisemeFill[static_cast<std::size_t>(b.viseme)]);
    }
    // The labels over every band, so that no band hides its neighbour's label.
    for (const Band& b : bands) {
        if (b.viseme == lips::Viseme::sil) continue;
        const std::string_view key = lips::viseme_info(b.viseme).key;
        const double half = svg::text_width(key, 10) / 2, mid = (x(b.start) + x(b.end)) / 2;
        for (std::size_t row = 0; row < kRows.size(); ++row) {
            if (mid - half < row_end[row] + 4) continue;
            w("<text class=\"viseme-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" "
              "font-size=\"10\">{}</text>",
              num(mid), num(top + kRows[row]), key);
            row_end[row] = mid + half;
            break;
        }
    }
    if (bands.empty()) draw_missing(top, bottom, "no FAP 1 in this stream and no utterance given");
}

void Plot::draw_time_axis(double bottom) {
    w("<g class=\"time-axis\">");
    const double span = axis_.end - axis_.start;
    const double step =
        nice_step(span, std::max(1, static_cast<int>((axis_.right - axis_.left) / 70)));
    for (int i = 0;; ++i) {
        const double t = axis_.start + i * step;
        if (t > axis_.end + step * 1e-9) break;
        const std::string sx = num(x(t));
        w("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#333333\"/>", sx, num(bottom), sx,
          num(bottom + 5));
        w("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>", sx,
          num(bottom + 18), svg::tick_label(t, step));
    }
    w("<text class=\"axis-label\" x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"12\">"
      "time (s); frame k at k / {} s</text>",
      num((axis_.left + axis_.right) / 2), num(bottom + 36), num(tracks_.header.frame_rate));
    w("</g>");
}

std::string panel_title(const PlotPanel& panel, const StreamTracks& tracks) {
    switch (panel.kind) {
    case PanelKind::head_pitch:
        return "Head pitch<tspan dx=\"6\" font-weight=\"normal\" fill=\"#444444\">(FAP 48: "
               "head position in face heights, left; degrees, right; downward positive)</tspan>";
    case PanelKind::closure:
        return "Inner-lip closure<tspan dx=\"6\" font-weight=\"normal\" fill=\"#444444\">(FAP 4 "
               "+ FAP 5 \u2212 FAP 3, MNS)</tspan>";
    case PanelKind::visemes:
        return fmt::format("Visemes<tspan dx=\"6\" font-weight=\"normal\" fill=\"#444444\">({})"
                           "</tspan>",
                           stream_has_visemes(tracks) ? "FAP 1 of the stream, dominant viseme"
                                                      : "what the phones ask for");
    case PanelKind::fap:
        break;
    }
    const fap::FapInfo& info = fap::fap_info(panel.fap);
    const fap::UnitInfo& unit = fap::unit_info(info.unit);
    return fmt::format("FAP {} {}<tspan dx=\"6\" font-weight=\"normal\" fill=\"#444444\">({}: "
                       "{}; positive {})</tspan>",
                       panel.fap, info.name, unit.key, escape(unit.description), info.positive);
}

std::string Plot::draw() {
    collect_legend();
    double y = 0;
    if (!options_.title.empty()) {
        w("<text class=\"title\" x=\"{}\" y=\"24\" font-size=\"16\" font-weight=\"bold\" "
          "font-family=\"{}\">{}</text>",
          num(kLeft), kCjkFonts, escape(options_.title));
        y = 30;
    }
    y = draw_legend(y + 4) + 6;
    y = draw_header(y);
    double bottom = y;
    std::size_t colour = 1;
    for (const PlotPanel& panel : options_.panels) {
        const double height = panel.kind == PanelKind::head_pitch ? kHeadHeight
                              : panel.kind == PanelKind::visemes  ? kVisemeHeight
                                                                  : kTrackHeight;
        const double top = y + kPanelTitle;
        bottom = top + height;
        w("<g class=\"panel\" data-fap=\"{}\" data-top=\"{}\" data-bottom=\"{}\">", panel.key(),
          num(top), num(bottom));
        w("<text class=\"panel-title\" x=\"{}\" y=\"{}\" font-size=\"13\" "
          "font-weight=\"bold\">{}</text>",
          num(kLeft), num(top - 8), panel_title(panel, tracks_));
        switch (panel.kind) {
        case PanelKind::head_pitch:
            draw_head(top, bottom);
            break;
        case PanelKind::closure:
            draw_closure(top, bottom);
            break;
        case PanelKind::visemes:
            draw_visemes(top, bottom);
            break;
        case PanelKind::fap:
            draw_track(panel.fap, top, bottom, colour++);
            break;
        }
        w("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333333\" "
          "stroke-width=\"1\"/>",
          num(axis_.left), num(top), num(axis_.right - axis_.left), num(height));
        w("</g>");
        y = bottom + kPanelGap;
    }
    draw_time_axis(bottom);
    const double height = std::ceil(bottom + 50);

    std::string head;
    fmt::format_to(std::back_inserter(head),
                   "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
                   "viewBox=\"0 0 {0} {1}\" font-family=\"'DejaVu Sans', Arial, sans-serif\" "
                   "font-size=\"12\" data-time-start=\"{2}\" data-time-end=\"{3}\" "
                   "data-plot-left=\"{4}\" data-plot-right=\"{5}\">\n",
                   num(axis_.width), num(height), svg::precise(axis_.start),
                   svg::precise(axis_.end), svg::precise(axis_.left), svg::precise(axis_.right));
    if (!options_.title.empty())
        fmt::format_to(std::back_inserter(head), "<title>{}</title>\n", escape(options_.title));
    fmt::format_to(std::back_inserter(head),
                   "<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n",
                   num(axis_.width), num(height));
    return head + out_ + "</svg>\n";
}

} // namespace

std::string PlotPanel::key() const {
    switch (kind) {
    case PanelKind::head_pitch:
        return "48";
    case PanelKind::visemes:
        return "1";
    case PanelKind::closure:
        return "closure";
    case PanelKind::fap:
        break;
    }
    return std::to_string(fap);
}

std::span<const PanelKeyInfo> panel_key_table() {
    return kPanelKeys;
}

std::vector<PlotPanel> parse_plot_panels(std::string_view list, const SourceLocation& where) {
    std::vector<PlotPanel> out;
    const std::string line(list);
    auto fail = [&](std::size_t offset, std::size_t span, std::string message) {
        SourceLocation at = where;
        at.column = where.column + offset;
        return error_at(at, line, std::max<std::size_t>(span, 1), "plot-panel", std::move(message));
    };
    constexpr std::string_view kExpected =
        "a panel: 48 (head_pitch), 1 (visemes), closure, or a FAP 3-68 by number or name";
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = list.find(',', start);
        const std::size_t end = comma == std::string_view::npos ? list.size() : comma;
        std::size_t offset = start;
        const std::string_view item = trim(list.substr(start, end - start), offset);
        if (item.empty())
            throw fail(offset, 1,
                       fmt::format("expected {}, found {}", kExpected,
                                   end == list.size() ? "the end of the list" : "','"));
        std::optional<PlotPanel> panel;
        for (const PanelKeyInfo& k : kPanelKeys)
            if (k.key == item) panel = PlotPanel{k.kind, k.kind == PanelKind::head_pitch ? 48 : 0};
        if (!panel) {
            if (auto fap = fap::find_fap(item)) {
                if (*fap == fap::kHeadPitchFap)
                    panel = PlotPanel{PanelKind::head_pitch, 48};
                else if (*fap == fap::kVisemeFap)
                    panel = PlotPanel{PanelKind::visemes, 0};
                else if (*fap == fap::kExpressionFap)
                    throw fail(offset, item.size(),
                               fmt::format("expected {}, found FAP 2 (expressions, which the "
                                           "plot does not draw)",
                                           kExpected));
                else
                    panel = PlotPanel{PanelKind::fap, *fap};
            }
        }
        if (!panel)
            throw fail(offset, item.size(),
                       fmt::format("expected {}, found '{}'", kExpected, item));
        if (std::find(out.begin(), out.end(), *panel) != out.end())
            throw fail(offset, item.size(),
                       fmt::format("expected each panel once, found '{}' again", item));
        out.push_back(*panel);
        if (comma == std::string_view::npos) break;
        start = comma + 1;
    }
    return out;
}

std::vector<int> plot_faps(std::span<const PlotPanel> panels) {
    std::vector<int> out;
    auto add = [&](int fap) {
        if (std::find(out.begin(), out.end(), fap) == out.end()) out.push_back(fap);
    };
    for (const PlotPanel& p : panels) {
        switch (p.kind) {
        case PanelKind::head_pitch:
            add(fap::kHeadPitchFap);
            break;
        case PanelKind::visemes:
            add(fap::kVisemeFap);
            break;
        case PanelKind::closure:
            add(3);
            add(4);
            add(5);
            break;
        case PanelKind::fap:
            add(p.fap);
            break;
        }
    }
    return out;
}

std::vector<PlotPanel> default_panel_candidates() {
    return {{PanelKind::head_pitch, 48},
            {PanelKind::fap, 3},
            {PanelKind::closure, 0},
            {PanelKind::visemes, 0}};
}

std::vector<PlotPanel> default_plot_panels(const StreamTracks& tracks, bool have_marks) {
    auto animated = [&](int fap) {
        const FapTrack* t = tracks.find(fap);
        return t && t->any();
    };
    std::vector<PlotPanel> out;
    if (animated(fap::kHeadPitchFap)) out.push_back({PanelKind::head_pitch, 48});
    if (animated(3) || animated(4) || animated(5)) {
        out.push_back({PanelKind::fap, 3});
        out.push_back({PanelKind::closure, 0});
    }
    if (stream_has_visemes(tracks) || have_marks) out.push_back({PanelKind::visemes, 0});
    if (out.empty()) out.push_back({PanelKind::head_pitch, 48});
    return out;
}

PlotOptions plot_options(const ModelSettings& settings) {
    PlotOptions options;
    options.gain_au_per_face_height = settings.gain_au_per_face_height;
    options.closure_margin = settings.lips.closure_margin;
    return options;
}

double nice_step(double span, int count) {
    const double raw = span / std::max(count, 1);
    if (!(raw > 0) || !std::isfinite(raw)) return 1;
    const double power = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * power >= raw * (1 - 1e-9)) return m * power;
    return 10 * power;
}

AxisRange axis_range(double lo, double hi, int intervals) {
    lo = std::min(lo, 0.0);
    hi = std::max(hi, 0.0);
    if (hi - lo <= 0) hi = lo + 1;
    AxisRange r;
    r.step = nice_step(hi - lo, intervals);
    r.low = std::floor(lo / r.step + 1e-9) * r.step;
    r.high = std::ceil(hi / r.step - 1e-9) * r.step;
    if (r.high <= r.low) r.high = r.low + r.step;
    return r;
}

TimeAxis time_axis(double duration_seconds, const PlotOptions& options) {
    TimeAxis a;
    a.start = 0;
    a.end = duration_seconds > 0 ? duration_seconds : 1;
    const double base = options.width - kLeft - kRight;
    const double cap = std::max(base, options.max_width - kLeft - kRight);
    const double plot_width = std::min(cap, std::max(base, a.end * options.min_px_per_second));
    a.left = kLeft;
    a.right = kLeft + plot_width;
    a.width = a.right + kRight;
    return a;
}

std::string plot_svg(const StreamTracks& tracks, const UtteranceMarks* marks,
                     const PlotOptions& options) {
    return Plot(tracks, marks, options).draw();
}

} // namespace fapgen::synth
