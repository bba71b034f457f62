// The expression layer: each PW's (P,A) as a smile, widened eyes and lifted brows in low-level
// FAPs, or as FAP 2's expression, held over the PW and eased at its boundaries
// (docs/face.md).
#include "fapgen/synth/layer.hpp"

#include "fapgen/synth/face_expression.hpp"
#include "fapgen/synth/model.hpp"
#include "settings/setting_rows.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace fapgen::synth {
namespace {

constexpr std::array<LayerMode, 3> kModes{{
    {"fap", "low-level FAPs: pleasure raises the lip corners and cheeks (6, 7, 12, 13, 39-42, "
            "53, 54, 59, 60), arousal widens the eyes (19, 20) and lifts the brows (31-36)"},
    {"select", "FAP 2 (expression_select, intensity 0-63) from (P,A), for players that show "
               "their own expressions (Xface, Greta, visage)"},
    {"none", "no expression (default)"},
}};

// The curves of the low-level mode.
enum Curve : std::size_t { smile, eyes, brows, kLowLevelCurves };

// The FAPs a curve drives at intensity 1: FAP, the size's member, and its sign.
struct Drive {
    int fap;
    Curve curve;
    double ExpressionSettings::*size;
    double sign;
};
constexpr std::array<Drive, 20> kDrives{{
    {6, smile, &ExpressionSettings::corner_stretch, 1},
    {7, smile, &ExpressionSettings::corner_stretch, 1},
    {12, smile, &ExpressionSettings::corner_lift, 1},
    {13, smile, &ExpressionSettings::corner_lift, 1},
    {19, eyes, &ExpressionSettings::lid_raise, -1},
    {20, eyes, &ExpressionSettings::lid_raise, -1},
    {31, brows, &ExpressionSettings::brow_inner, 1},
    {32, brows, &ExpressionSettings::brow_inner, 1},
    {33, brows, &ExpressionSettings::brow_middle, 1},
    {34, brows, &ExpressionSettings::brow_middle, 1},
    {35, brows, &ExpressionSettings::brow_outer, 1},
    {36, brows, &ExpressionSettings::brow_outer, 1},
    {39, smile, &ExpressionSettings::cheek_puff, 1},
    {40, smile, &ExpressionSettings::cheek_puff, 1},
    {41, smile, &ExpressionSettings::cheek_lift, 1},
    {42, smile, &ExpressionSettings::cheek_lift, 1},
    {53, smile, &ExpressionSettings::corner_stretch, 1},
    {54, smile, &ExpressionSettings::corner_stretch, 1},
    {59, smile, &ExpressionSettings::corner_lift, 1},
    {60, smile, &ExpressionSettings::corner_lift, 1},
}};

// The widening of an eye gives way as the layers composed before this one close it (a blink,
// order 30): the raise of top lid `top_lid` (19 or 20) is scaled by the share of that eye they
// leave open, top lid down plus bottom lid up (21 or 22) over the one IRISD (1024 units) that
// closes it, so that a blink still closes the eye fully under widened eyes.
double open_share(const FaceFrame& face, int top_lid) {
    const double closed = face.value(top_lid) + face.value(top_lid + 2);
    return std::clamp(1.0 - closed / 1024.0, 0.0, 1.0);
}

class ExpressionTrack final : public LayerTrack {
public:
    ExpressionTrack(const LayerContext& context, bool select)
        : settings_(context.settings.expression), power_(context.settings.interpolation_power),
          clock_(context.clock), select_(select),
          ramp_(std::llround(settings_.ramp * kTicksPerMillisecond)) {
        const std::size_t count = select_ ? settings_.prototypes.size() : kLowLevelCurves;
        for (std::size_t i = 0; i < count; ++i)
            curves_.emplace_back(clock_, std::vector<Knot>{});
        if (select_) {
            channels_.owned.set(fap::kExpressionFap);
        } else {
            for (const Drive& d : kDrives)
                if (settings_.*d.size != 0) {
                    drives_.push_back({d.fap, d.curve, d.sign * (settings_.*d.size)});
                    channels_.shared.set(static_cast<std::size_t>(d.fap));
                }
        }
    }

    const ChannelSet& channels() const override { return channels_; }

    void extend(const TimedWord& word, std::span<const Timed<Phone>>) override {
        const Interval span = word.span();
        const std::vector<double> target = targets(word.word.pleasure, word.word.arousal);
        Ticks from = 0, to = 0;
        if (!last_) {
            // From the neutral face, easing in over the first PW's start.
            from = span.start;
            to = span.start + ramp_;
            push(from, std::vector<double>(target.size(), 0.0));
        } else {
            // A ramp centred between the two PWs, starting no earlier than the last ramp's
            // end (later, after a PW shorter than the ramp), and always of the full length.
            const Ticks middle = last_end_ + (span.start - last_end_) / 2;
            from = std::max(middle - ramp_ / 2, last_time_);
            to = from + ramp_;
            push(from, *last_);
        }
        push(to, target);
        last_ = target;
        last_end_ = span.end;
    }

    void finish(Ticks) override { finished_ = true; }

    std::int64_t ready_frames() const override {
        if (finished_) return kAllFrames;
        if (!last_) return 0;
        // A knot still to come lies at or after the last one.
        return clock_.first_at_or_after(last_time_);
    }

    void contribute(std::int64_t frame, FaceFrame& face) override {
        if (!select_) {
            std::array<double, kLowLevelCurves> v{};
            for (std::size_t c = 0; c < kLowLevelCurves; ++c)
                v[c] = curves_[c].at_frame(frame);
            for (const Fap& d : drives_)
                face.add(d.fap,
                         v[d.curve] * d.size * (d.curve == eyes ? open_share(face, d.fap) : 1));
            return;
        }
        // Two selects as FAP 1's visemes: the strongest expression and the next (ties to the
        // lower number); at most two are above 0 at once, within a ramp between PWs.
        std::array<int, 6> level{};
        for (std::size_t e = 0; e < curves_.size(); ++e)
            level[e] =
                static_cast<int>(std::lround(std::clamp(curves_[e].at_frame(frame), 0.0, 63.0)));
        std::size_t first = 0;
        for (std::size_t e = 1; e < level.size(); ++e)
            if (level[e] > level[first]) first = e;
        std::size_t second = first == 0 ? 1 : 0;
        for (std::size_t e = 0; e < level.size(); ++e)
            if (e != first && level[e] > level[second]) second = e;
        fap::Expression x;
        if (level[first] > 0) {
            x.select1 = static_cast<int>(first) + 1;
            x.intensity1 = level[first];
        }
        if (level[second] > 0) {
            x.select2 = static_cast<int>(second) + 1;
            x.intensity2 = level[second];
        }
        face.set_expression(x);
    }

    void release(std::int64_t) override {
        for (KnotCurve& c : curves_)
            c.drop_behind();
    }

private:
    struct Fap {
        int fap;
        Curve curve;
        double size;
    };

    std::vector<double> targets(double pleasure, double arousal) const {
        if (select_) {
            std::vector<double> out(settings_.prototypes.size(), 0.0);
            const ExpressionChoice c = expression_choice_at(settings_, pleasure, arousal);
            if (c.expression != FacialExpression::neutral)
                out[static_cast<std::size_t>(c.expression) - 1] = c.intensity;
            return out;
        }
        const ExpressionIntensity i = expression_intensity_at(settings_, power_, pleasure, arousal);
        return {i.smile, i.eyes, i.brows};
    }

    void push(Ticks time, const std::vector<double>& values) {
        for (std::size_t c = 0; c < curves_.size(); ++c)
            curves_[c].push_back({time, values[c]});
        last_time_ = time;
    }

    const ExpressionSettings& settings_;
    double power_;
    FrameClock clock_;
    bool select_;
    Ticks ramp_;
    std::vector<KnotCurve> curves_;
    std::vector<Fap> drives_;
    ChannelSet channels_;
    std::optional<std::vector<double>> last_; // the last PW's targets
    Ticks last_end_ = 0;
    Ticks last_time_ = 0; // of the last knot
    bool finished_ = false;
};

std::unique_ptr<LayerTrack> build_expression(const LayerContext& context, std::string_view mode) {
    return std::make_unique<ExpressionTrack>(context, mode == "select");
}

} // namespace

extern const LayerInfo expression_layer{
    "expression",
    "facial expression from each PW's pleasure and arousal (docs/face.md)",
    kModes,
    "none",
    70,
    build_expression,
    settings::expression_layer_settings,
    "fap",
};

} // namespace fapgen::synth
