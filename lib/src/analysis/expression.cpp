// `fapgen analyze`, the expression: per PW the smile, the eyes' widening and the brows' lift
// the stream shows, or its FAP 2 (docs/analyze.md, "Expression").
#include "fapgen/synth/analysis.hpp"

#include <algorithm>
#include <array>
#include <tuple>
#include <utility>

namespace fapgen::synth {
namespace {

template <std::size_t N>
double mean_of(const fap::Frame& frame, const std::array<int, N>& faps, bool& any) {
    double sum = 0;
    for (int fap : faps)
        if (frame.mask.test(fap)) {
            sum += frame.value(fap);
            any = true;
        }
    return sum / static_cast<double>(N);
}

} // namespace

ExpressionFrame expression_frame(const fap::Frame& frame) {
    ExpressionFrame out;
    bool lips = false, lids_brows = false, cheeks = false;
    out.corner_lift = mean_of(frame, std::array{12, 13, 59, 60}, lips);
    out.lid_raise = -mean_of(frame, std::array{19, 20}, lids_brows);
    out.brow_lift = mean_of(frame, std::array{31, 32, 33, 34, 35, 36}, lids_brows);
    mean_of(frame, std::array{39, 40, 41, 42}, cheeks);
    // The lips move the corners too, and the blinks and brow raises the lids and brows: only
    // the cheeks, which the expression alone moves, tell of an expression.
    out.low_level = cheeks;
    if (frame.mask.test(fap::kExpressionFap)) out.expression = frame.expression;
    return out;
}

ExpressionAnalysis analyze_expression(const std::vector<TimedWord>& words,
                                      const std::vector<ExpressionFrame>& frames,
                                      FrameClock clock) {
    ExpressionAnalysis out;
    for (const ExpressionFrame& f : frames) {
        if (f.low_level) ++out.low_level_frames;
        if (f.expression) ++out.expression_frames;
    }
    for (std::size_t i = 0; i < words.size(); ++i) {
        const TimedWord& w = words[i];
        WordExpression m;
        m.word_index = i;
        m.pleasure = w.word.pleasure;
        m.arousal = w.word.arousal;
        m.span = w.span();
        std::tie(m.first_frame, m.last_frame) = clock.frames_within(m.span);
        std::array<double, kFacialExpressionCount> intensity{};
        std::array<int, kFacialExpressionCount> largest{};
        const auto end =
            std::min<std::int64_t>(m.last_frame + 1, static_cast<std::int64_t>(frames.size()));
        for (std::int64_t k = std::max<std::int64_t>(0, m.first_frame); k < end; ++k) {
            const ExpressionFrame& f = frames[static_cast<std::size_t>(k)];
            ++m.frames;
            m.corner_lift += f.corner_lift;
            m.lid_raise += f.lid_raise;
            m.brow_lift += f.brow_lift;
            if (!f.expression) continue;
            ++m.expression_frames;
            for (auto [select, level] :
                 {std::pair{f.expression->select1, f.expression->intensity1},
                  std::pair{f.expression->select2, f.expression->intensity2}})
                if (select >= 1 && select < static_cast<int>(kFacialExpressionCount)) {
                    const auto e = static_cast<std::size_t>(select);
                    intensity[e] += level;
                    largest[e] = std::max(largest[e], level);
                }
        }
        if (m.frames > 0) {
            const auto n = static_cast<double>(m.frames);
            m.corner_lift /= n;
            m.lid_raise /= n;
            m.brow_lift /= n;
            // The strongest expression; ties to the lower number.
            std::size_t best = 0;
            for (std::size_t e = 1; e < intensity.size(); ++e)
                if (intensity[e] > intensity[best]) best = e;
            if (intensity[best] > 0) {
                m.expression = static_cast<FacialExpression>(best);
                m.intensity_mean = intensity[best] / n;
                m.intensity_max = largest[best];
            }
        }
        out.words.push_back(m);
    }
    return out;
}

} // namespace fapgen::synth
