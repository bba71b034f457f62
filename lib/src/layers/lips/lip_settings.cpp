// Range checks of the lip layer's coarticulation settings.
#include "fapgen/synth/lips/coarticulation.hpp"

#include <cmath>
#include <fmt/format.h>

namespace fapgen::synth::lips {

namespace {

// Targets beyond this many FAP units leave every player's face.
constexpr double kTargetLimit = 1000.0;
// Dominance strengths and rates beyond these are typing errors, not models.
constexpr double kAlphaLimit = 1000.0;
constexpr double kThetaLimit = 10000.0; // 1/s
constexpr int kFrameCountLimit = 100;

std::string ms(Ticks t) {
    return fmt::format("{} ms", static_cast<double>(t) / kTicksPerMillisecond);
}

} // namespace

std::optional<std::string> check_lip_settings(const LipSettings& s) {
    auto problem = [](std::string message) {
        return std::optional<std::string>(std::move(message));
    };
    for (const VisemeInfo& v : viseme_table()) {
        const LipTargets& t = s.targets[static_cast<std::size_t>(v.viseme)];
        for (const LipTargetInfo& p : kLipTargetParams) {
            double value = t.*p.member;
            if (!std::isfinite(value) || std::abs(value) > kTargetLimit)
                return problem(fmt::format("expected targets.{}.{} within +-{} {}, found {}", v.key,
                                           p.key, kTargetLimit, p.unit, value));
        }
    }
    for (const PhoneClassInfo& c : phone_class_table()) {
        const ClassDominance& d = s.dominance[static_cast<std::size_t>(c.phone_class)];
        for (const LipGroupInfo& g : lip_group_table()) {
            const Dominance& x = d[static_cast<std::size_t>(g.group)];
            std::string key = fmt::format("dominance.{}.{}", c.key, g.key);
            if (!(x.alpha > 0 && x.alpha <= kAlphaLimit))
                return problem(fmt::format("expected {}.alpha in (0, {}], found {}", key,
                                           kAlphaLimit, x.alpha));
            if (!(x.theta_before > 0 && x.theta_before <= kThetaLimit))
                return problem(fmt::format("expected {}.theta_before in (0, {}] per second, "
                                           "found {}",
                                           key, kThetaLimit, x.theta_before));
            if (!(x.theta_after > 0 && x.theta_after <= kThetaLimit))
                return problem(fmt::format("expected {}.theta_after in (0, {}] per second, "
                                           "found {}",
                                           key, kThetaLimit, x.theta_after));
        }
    }
    if (!(s.dominance_exponent >= 0.5 && s.dominance_exponent <= 4))
        return problem(
            fmt::format("expected dominance.exponent in [0.5, 4], found {}", s.dominance_exponent));
    if (s.window < 10 * kTicksPerMillisecond || s.window > 2 * kTicksPerSecond)
        return problem(
            fmt::format("expected dominance.window in [10 ms, 2000 ms], found {}", ms(s.window)));
    if (!(s.closure_margin >= 0 && s.closure_margin <= kTargetLimit))
        return problem(fmt::format("expected closure.margin in [0, {}] MNS, found {}", kTargetLimit,
                                   s.closure_margin));
    if (s.closure_frames < 1 || s.closure_frames > kFrameCountLimit)
        return problem(fmt::format("expected closure.frames in [1, {}], found {}", kFrameCountLimit,
                                   s.closure_frames));
    if (s.long_closure_frames < s.closure_frames || s.long_closure_frames > kFrameCountLimit)
        return problem(fmt::format("expected closure.long_frames in [closure.frames = {}, {}], "
                                   "found {}",
                                   s.closure_frames, kFrameCountLimit, s.long_closure_frames));
    if (s.long_closure_min < 0 || s.long_closure_min > 10 * kTicksPerSecond)
        return problem(fmt::format("expected closure.long_min in [0 ms, 10000 ms], found {}",
                                   ms(s.long_closure_min)));
    if (s.final_closure_hold_frames < 0 || s.final_closure_hold_frames > kFrameCountLimit)
        return problem(fmt::format("expected closure.final_hold_frames in [0, {}], found {}",
                                   kFrameCountLimit, s.final_closure_hold_frames));
    if (!(s.labiodental_push_b_max >= -kTargetLimit && s.labiodental_push_b_max <= 0))
        return problem(fmt::format("expected labiodental.push_b_max in [-{}, 0] MNS, found {}",
                                   kTargetLimit, s.labiodental_push_b_max));
    if (s.closed_pause_min_frames < 3 || s.closed_pause_min_frames > 10 * kFrameCountLimit)
        return problem(fmt::format("expected pause.closed_min_frames in [3, {}] (a closed pause "
                                   "keeps its first and last frames), found {}",
                                   10 * kFrameCountLimit, s.closed_pause_min_frames));
    if (!(s.lead_frames >= 0 && s.lead_frames <= 1))
        return problem(fmt::format("expected lead.frames in [0, 1] (the mouth may lead the "
                                   "sound by up to a frame, never lag it), found {}",
                                   s.lead_frames));
    if (!(s.vowel_apex_share >= 0 && s.vowel_apex_share <= 1))
        return problem(
            fmt::format("expected vowel.apex_share in [0, 1], found {}", s.vowel_apex_share));
    if (!(s.outer_lower_lip_share >= 0 && s.outer_lower_lip_share <= 2))
        return problem(fmt::format("expected outer_lower_lip.share in [0, 2], found {}",
                                   s.outer_lower_lip_share));
    return std::nullopt;
}

} // namespace fapgen::synth::lips
