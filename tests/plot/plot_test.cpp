// The plot's --faps list, tick steps, axis ranges and width, and the picture of small hand-made
// streams, whose coordinates follow from the numbers they were made of.
#include "fapgen/synth/plot.hpp"

#include <gtest/gtest.h>
#include <regex>
#include <sstream>

namespace fapgen::synth {
namespace {

std::vector<PlotPanel> parse(std::string_view list) {
    return parse_plot_panels(list, {"--faps", 1, 1});
}

// The error's column and message for a bad list.
std::pair<std::size_t, std::string> error_of(std::string_view list, std::size_t column = 1) {
    try {
        parse_plot_panels(list, {"--faps", 1, column});
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().where.file, "--faps");
        EXPECT_EQ(e.diagnostic().code, "plot-panel");
        return {e.diagnostic().where.column, e.diagnostic().message};
    }
    ADD_FAILURE() << "'" << list << "' was accepted";
    return {0, ""};
}

std::string mask_line(std::initializer_list<int> on) {
    std::string m;
    for (int f = 1; f <= 68; ++f)
        m += (f == 1 ? "" : " ") +
             std::string(std::find(on.begin(), on.end(), f) != on.end() ? "1" : "0");
    return m + "\n";
}

TEST(PlotPanels, NumbersNamesAndKeysInTheOrderGiven) {
    const std::vector<PlotPanel> want{{PanelKind::head_pitch, 48},
                                      {PanelKind::fap, 3},
                                      {PanelKind::closure, 0},
                                      {PanelKind::visemes, 0}};
    EXPECT_EQ(parse("48,3,closure,1"), want);
    EXPECT_EQ(parse("head_pitch, open_jaw ,lip_closure,visemes"), want);
    const std::vector<PlotPanel> one{{PanelKind::fap, 6}};
    EXPECT_EQ(parse("stretch_l_cornerlip"), one);
    std::vector<std::string> keys;
    for (const PlotPanel& p : want)
        keys.push_back(p.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"48", "3", "closure", "1"}));
}

TEST(PlotPanels, BadItemsAreLocated) {
    EXPECT_EQ(error_of("48,jaw").first, 4u);
    EXPECT_NE(error_of("48,jaw").second.find("found 'jaw'"), std::string::npos);
    EXPECT_EQ(error_of("48,jaw", 10).first, 13u); // the list starts at column 10
    EXPECT_EQ(error_of("3,open_jaw").first, 3u);
    EXPECT_NE(error_of("3,open_jaw").second.find("once"), std::string::npos);
    EXPECT_EQ(error_of("69").first, 1u);
    EXPECT_EQ(error_of("1,2").first, 3u);
    EXPECT_EQ(error_of("").first, 1u);
    EXPECT_EQ(error_of("48,,3").first, 4u);
    EXPECT_NE(error_of("48,").second.find("the end of the list"), std::string::npos);
}

TEST(PlotPanels, FapsToReadAndDefaults) {
    const std::vector<PlotPanel> panels = parse("3,closure,1,48");
    EXPECT_EQ(plot_faps(panels), (std::vector<int>{3, 4, 5, 1, 48}));

    // A stream with head_pitch only: the head panel, and the visemes when marks are given.
    std::istringstream stream("2.1 t 25 1\n" + mask_line({48}) + "0 5\n");
    fap::Reader reader(stream, "t.fap");
    const std::vector<int> faps = plot_faps(default_panel_candidates());
    const StreamTracks tracks = read_tracks(reader, faps);
    EXPECT_EQ(default_plot_panels(tracks, false),
              (std::vector<PlotPanel>{{PanelKind::head_pitch, 48}}));
    EXPECT_EQ(default_plot_panels(tracks, true),
              (std::vector<PlotPanel>{{PanelKind::head_pitch, 48}, {PanelKind::visemes, 0}}));
}

TEST(PlotGeometry, NiceStepsAndRanges) {
    EXPECT_DOUBLE_EQ(nice_step(7.44, 10), 1);          // 0.744 -> 1
    EXPECT_DOUBLE_EQ(nice_step(7.44, 12), 1);          // 0.62 -> 1
    EXPECT_DOUBLE_EQ(nice_step(7.44, 20), 0.5);        // 0.372 -> 0.5
    EXPECT_DOUBLE_EQ(nice_step(0.1, 4), 0.05);         // 0.025 -> 0.05
    EXPECT_DOUBLE_EQ(nice_step(100, 5), 20);           // 20 exactly
    EXPECT_DOUBLE_EQ(nice_step(0.15, 4), 0.05);        // 0.0375 -> 0.05
    const AxisRange a = axis_range(-0.0948, 0.067, 4); // 0.1618 / 4 = 0.04 -> 0.05
    EXPECT_DOUBLE_EQ(a.step, 0.05);
    EXPECT_DOUBLE_EQ(a.low, -0.1);
    EXPECT_DOUBLE_EQ(a.high, 0.1);
    const AxisRange b = axis_range(3, 260, 4); // 0 is always shown: 260 / 4 = 65 -> 100
    EXPECT_DOUBLE_EQ(b.low, 0);
    EXPECT_DOUBLE_EQ(b.high, 300);
    const AxisRange flat = axis_range(0, 0, 4); // nothing moves: one unit
    EXPECT_DOUBLE_EQ(flat.low, 0);
    EXPECT_GT(flat.high, 0);
}

TEST(PlotGeometry, WidthGrowsWithTheDurationUpToTheLimit) {
    const PlotOptions o; // 1000 px, 100 px/s beyond, 20000 px at most
    const TimeAxis shortest = time_axis(7.44, o);
    EXPECT_DOUBLE_EQ(shortest.width, 1000);
    EXPECT_DOUBLE_EQ(shortest.left, 78);
    EXPECT_DOUBLE_EQ(shortest.right, 922);
    EXPECT_DOUBLE_EQ(shortest.x(7.44), 922);
    EXPECT_DOUBLE_EQ(time_axis(20, o).right - time_axis(20, o).left, 2000);
    EXPECT_DOUBLE_EQ(time_axis(3600, o).width, 20000);
}

TEST(PlotSvg, HeadPitchPointsAtTheirFramesAndValues) {
    // head_pitch 0, 5000 and -2500 AU at 25 fps: 0, 0.1 and -0.05 face heights (gain 50000),
    // on an axis from -0.05 to 0.1 (step 0.05); frames at 0, 0.04 and 0.08 s of 0.12 s.
    std::istringstream in("2.1 t 25 3\n" + mask_line({48}) + "0 0\n" + mask_line({48}) +
                          "1 5000\n" + mask_line({48}) + "2 -2500\n");
    fap::Reader reader(in, "t.fap");
    const std::vector<int> faps{48};
    const StreamTracks tracks = read_tracks(reader, faps);
    PlotOptions o;
    o.panels = {{PanelKind::head_pitch, 48}};
    o.title = "a<b & \"c\"";
    const std::string svg = plot_svg(tracks, nullptr, o);
    EXPECT_EQ(svg, plot_svg(tracks, nullptr, o));
    EXPECT_NE(svg.find("data-time-start=\"0\" data-time-end=\"0.12\" data-plot-left=\"78\" "
                       "data-plot-right=\"922\""),
              std::string::npos);
    EXPECT_NE(svg.find("a&lt;b &amp; &quot;c&quot;"), std::string::npos);
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(svg, m,
                          std::regex("class=\"panel\" data-fap=\"48\" data-top=\"([0-9.]+)\" "
                                     "data-bottom=\"([0-9.]+)\"")));
    const double top = std::stod(m[1]), bottom = std::stod(m[2]);
    ASSERT_TRUE(std::regex_search(
        svg, m, std::regex("<polyline class=\"track\"[^>]* points=\"([^\"]*)\"")));
    std::istringstream points(m[1].str());
    std::vector<std::pair<double, double>> xy;
    double px = 0, py = 0;
    char comma = 0;
    while (points >> px >> comma >> py)
        xy.emplace_back(px, py);
    ASSERT_EQ(xy.size(), 3u);
    const double width = 922 - 78, height = bottom - top;
    const double want_x[] = {78, 78 + width / 3, 78 + width * 2 / 3};
    const double want_y[] = {top + height * 2 / 3, top, bottom};
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(xy[k].first, want_x[k], 0.006) << k;
        EXPECT_NEAR(xy[k].second, want_y[k], 0.006) << k;
    }
    // Without marks: no PW or peak marks.
    EXPECT_EQ(svg.find("class=\"pw\""), std::string::npos);
    EXPECT_EQ(svg.find("class=\"peak\""), std::string::npos);
}

TEST(PlotSvg, AFapTheStreamDoesNotAnimateSaysSo) {
    std::istringstream in("2.1 t 25 1\n" + mask_line({48}) + "0 7\n");
    fap::Reader reader(in, "t.fap");
    const std::vector<int> faps{6, 48};
    const StreamTracks tracks = read_tracks(reader, faps);
    PlotOptions o;
    o.panels = {{PanelKind::fap, 6}};
    const std::string svg = plot_svg(tracks, nullptr, o);
    EXPECT_NE(svg.find("FAP 6 is not animated in this stream"), std::string::npos);
    EXPECT_NE(svg.find("FAP 6 stretch_l_cornerlip"), std::string::npos);
    EXPECT_EQ(svg.find("<polyline"), std::string::npos);
}

} // namespace
} // namespace fapgen::synth
