// The coarticulation engine: Cohen & Massaro's dominance-weighted blend of mouth-shape targets
// per articulatory group, the hard rules after it, and the FAP 1 visemes (see
// docs/lips.md).
#include "fapgen/synth/lips/coarticulation.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fapgen::synth::lips {

namespace {

// How far time t lies outside a shape's interval (0 inside it), and on which side: 0 before
// it (anticipation), 1 after it (carry-over).
template <class Shape>
double distance_outside(const Shape& s, double t, std::size_t& side) {
    side = t >= s.end ? 1 : 0;
    if (t < s.start) return s.start - t;
    if (t >= s.end) return t - s.end;
    return 0;
}

// A closure frame keeps this much more than the margin so that the rule still holds after
// each of FAPs 3, 4 and 5 is rounded to a whole FAP unit (at most half a unit each).
constexpr double kRoundingAllowance = 1.5;

constexpr std::size_t kJaw = 0, kTopLip = 1, kBottomLip = 2, kWidth = 3, kCorner = 4,
                      kPushBottom = 5, kPushTop = 6;
constexpr std::size_t group_of(std::size_t parameter) {
    switch (parameter) {
    case kJaw:
    case kTopLip:
    case kBottomLip:
        return static_cast<std::size_t>(LipGroup::opening);
    case kWidth:
        return static_cast<std::size_t>(LipGroup::width);
    case kCorner:
        return static_cast<std::size_t>(LipGroup::corners);
    default:
        return static_cast<std::size_t>(LipGroup::protrusion);
    }
}

constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    std::int64_t q = a / b;
    return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

double seconds(Ticks t) {
    return static_cast<double>(t) / kTicksPerSecond;
}

std::int64_t count(std::int64_t first, std::int64_t last) {
    return last >= first ? last - first + 1 : 0;
}

} // namespace

LipTrack::LipTrack(const Timeline<MouthShape>& shapes, const LipSettings& settings,
                   FrameClock clock)
    : settings_(settings), clock_(clock) {
    if (auto problem = check_lip_settings(settings))
        throw std::invalid_argument(fmt::format("lip settings: {}", *problem));
    if (clock.fps <= 0)
        throw std::invalid_argument(
            fmt::format("LipTrack: frame rate {} is not positive", clock.fps));
    window_ = seconds(settings.window);
    exponential_ = settings.dominance_exponent == 1.0;
    double reach = std::pow(window_, settings.dominance_exponent);
    for (std::size_t c = 0; c < kPhoneClassCount; ++c)
        for (std::size_t g = 0; g < kLipGroupCount; ++g) {
            const Dominance& d = settings.dominance[c][g];
            for (std::size_t side = 0; side < 2; ++side) {
                double theta = side == 0 ? d.theta_before : d.theta_after;
                double floor = std::exp(-theta * reach);
                params_[c][g][side] = {d.alpha, theta, floor, d.alpha / (1.0 - floor)};
                Rates& rates = rates_[c][side];
                std::size_t slot = 0;
                while (slot < rates.count && rates.theta[slot] != theta)
                    ++slot;
                if (slot == rates.count) rates.theta[rates.count++] = theta;
                rates.slot[g] = static_cast<std::uint8_t>(slot);
            }
        }

    shapes_.reserve(shapes.size());
    Ticks previous_end = std::numeric_limits<Ticks>::min();
    for (const Timed<MouthShape>& s : shapes) {
        if (s.end() < s.start() || s.start() < previous_end)
            throw std::invalid_argument(
                fmt::format("LipTrack: mouth shape [{}, {}) overlaps or precedes the one before it",
                            s.start(), s.end()));
        previous_end = s.end();
        Shape shape;
        shape.start = seconds(s.start());
        shape.end = seconds(s.end());
        shape.centre = seconds(s.time.midpoint());
        shape.phone_class = s.value.phone_class;
        shape.viseme = s.value.viseme;
        const LipTargets& t = settings.targets[static_cast<std::size_t>(s.value.viseme)];
        for (std::size_t p = 0; p < kLipTargetParams.size(); ++p)
            shape.target[p] = s.value.amplitude * (t.*kLipTargetParams[p].member);
        shapes_.push_back(shape);
    }
    // The bilabial's own split of its lip travel decides how a closure's shortfall is shared.
    const LipTargets& pbm = settings.targets[static_cast<std::size_t>(Viseme::pbm)];
    if (pbm.lower_t_midlip >= 0 && pbm.raise_b_midlip >= 0 &&
        pbm.lower_t_midlip + pbm.raise_b_midlip > 0)
        closure_top_share_ = pbm.lower_t_midlip / (pbm.lower_t_midlip + pbm.raise_b_midlip);
    else
        closure_top_share_ = 0.5;
    find_rule_frames(shapes);
}

// Led time of frame k: frame k shows the shapes of audio time (k + lead) / fps.
double LipTrack::led_time(std::int64_t frame) const {
    return (static_cast<double>(frame) + settings_.lead_frames) / clock_.fps;
}

// Smallest k with (k + lead) / fps >= t, computed on the integer part exactly.
std::int64_t LipTrack::first_led_frame_at_or_after(Ticks t) const {
    std::int64_t scaled = t * clock_.fps;
    std::int64_t q = floor_div(scaled, kTicksPerSecond);
    double y =
        static_cast<double>(scaled - q * kTicksPerSecond) / kTicksPerSecond - settings_.lead_frames;
    return q + static_cast<std::int64_t>(std::ceil(y));
}

// The k whose led time is nearest to t, ties to the later frame.
std::int64_t LipTrack::nearest_led_frame(Ticks t) const {
    std::int64_t scaled = t * clock_.fps;
    std::int64_t q = floor_div(scaled, kTicksPerSecond);
    double y =
        static_cast<double>(scaled - q * kTicksPerSecond) / kTicksPerSecond - settings_.lead_frames;
    return q + static_cast<std::int64_t>(std::floor(y + 0.5));
}

double LipTrack::dominance(const Params& p, double distance) const {
    if (distance <= 0) return p.alpha;
    if (distance >= window_) return 0;
    double x = exponential_ ? distance : std::pow(distance, settings_.dominance_exponent);
    return std::max(0.0, p.scale * (std::exp(-p.theta * x) - p.floor));
}

void LipTrack::find_rule_frames(const Timeline<MouthShape>& shapes) {
    const std::size_t n = shapes.size();
    // The frames whose led time lies in an interval (only frames from 0 exist).
    auto frames_of = [&](Interval iv) {
        return FrameRange{std::max<std::int64_t>(0, first_led_frame_at_or_after(iv.start)),
                          first_led_frame_at_or_after(iv.end) - 1};
    };
    auto is_pause = [&](std::size_t i) { return shapes[i].value.phone_class == PhoneClass::pause; };
    // A pause's frames; a final pause goes on to the end of the stream (the lead shows frames
    // past the last shape's end).
    auto pause_frames = [&](std::size_t i) {
        FrameRange r = frames_of(shapes[i].time);
        if (i + 1 == n) r.last = std::numeric_limits<std::int64_t>::max() / 2;
        return r;
    };
    // A pause's closed span: its frames but the first and the last, when it has enough.
    auto closed_span = [&](std::size_t i) -> std::optional<FrameRange> {
        FrameRange r = pause_frames(i);
        if (count(r.first, r.last) < settings_.closed_pause_min_frames) return std::nullopt;
        return FrameRange{r.first + 1, r.last - 1};
    };
    auto add_sorted = [](std::vector<FrameRange>& ranges, FrameRange r) {
        ranges.push_back(r);
        // Neighbouring bilabials can start their ranges out of order by a frame or two.
        for (std::size_t k = ranges.size() - 1; k > 0 && ranges[k - 1].first > ranges[k].first; --k)
            std::swap(ranges[k - 1], ranges[k]);
    };

    std::vector<FrameRange> closure;
    for (std::size_t i = 0; i < n; ++i) {
        const Timed<MouthShape>& shape = shapes[i];
        const Interval audio = shape.time;
        if (shape.value.phone_class == PhoneClass::pause) {
            FrameRange r = pause_frames(i);
            if (count(r.first, r.last) >= settings_.closed_pause_min_frames)
                closed_.push_back({r.first, r.last, i});
            continue;
        }
        if ((shape.value.phone_class == PhoneClass::vowel ||
             shape.value.phone_class == PhoneClass::rounded) &&
            shape.value.viseme >= Viseme::aa) {
            // Midpoints come in order; a frame shared by two short vowels goes to the first.
            std::int64_t k = std::max<std::int64_t>(0, nearest_led_frame(audio.midpoint()));
            if (apex_.empty() || apex_.back().frame < k) apex_.push_back({k, i});
            continue;
        }
        if (shape.value.phone_class == PhoneClass::labiodental) {
            // Midpoints come in order, so these frames do too.
            std::int64_t k = std::max<std::int64_t>(0, nearest_led_frame(audio.midpoint()));
            if (labial_.empty() || labial_.back() != k) labial_.push_back(k);
            continue;
        }
        if (shape.value.phone_class != PhoneClass::bilabial) continue;

        // Allowed: frames at audio times within the phone or up to a frame before it.
        FrameRange allowed{std::max<std::int64_t>(0, clock_.first_at_or_after(audio.start) - 1),
                           clock_.first_at_or_after(audio.end) - 1};
        if (allowed.last < allowed.first) allowed = {0, 0}; // a 0 ms phone at time 0
        // The silence right before it: a pause shape, or a hole in the timeline.
        Ticks gap_start = audio.start;
        std::optional<FrameRange> previous_closed;
        if (i == 0)
            gap_start = 0;
        else if (is_pause(i - 1)) {
            gap_start = shapes[i - 1].start();
            previous_closed = closed_span(i - 1);
        } else
            gap_start = std::min(audio.start, shapes[i - 1].end());
        const int wanted = audio.end - gap_start >= settings_.long_closure_min
                               ? settings_.long_closure_frames
                               : settings_.closure_frames;
        // Candidates: the allowed frames and the frames of the silence before, but not those a
        // closed pause already shows neutral (MPEG-4's neutral mouth is closed).
        FrameRange candidates{
            std::min(allowed.first,
                     std::max<std::int64_t>(0, first_led_frame_at_or_after(gap_start))),
            allowed.last};
        if (previous_closed)
            candidates.first = std::max(candidates.first, previous_closed->last + 1);

        // How far a frame's led time is from the phone, in frames.
        const double a = static_cast<double>(audio.start) * clock_.fps / kTicksPerSecond;
        const double b = static_cast<double>(audio.end) * clock_.fps / kTicksPerSecond;
        auto distance = [&](std::int64_t k) {
            double x = static_cast<double>(k) + settings_.lead_frames;
            return x < a ? a - x : (x > b ? x - b : 0.0);
        };
        FrameRange block = frames_of(audio);
        block.first = std::max(block.first, allowed.first);
        block.last = std::min(block.last, allowed.last);
        if (block.last < block.first) {
            // Shorter than a frame: the allowed frame nearest to it (ties to the earlier).
            std::int64_t best = allowed.first;
            for (std::int64_t k = allowed.first + 1; k <= allowed.last; ++k)
                if (distance(k) < distance(best)) best = k;
            block = {best, best};
        }
        while (count(block.first, block.last) < wanted) {
            bool left = block.first - 1 >= candidates.first;
            bool right = block.last + 1 <= candidates.last;
            if (!left && !right) break;
            if (left && (!right || distance(block.first - 1) <= distance(block.last + 1)))
                --block.first;
            else
                ++block.last;
        }
        // A final bilabial keeps the lips shut into the pause after it.
        if (settings_.final_closure_hold_frames > 0 && i + 1 < n && is_pause(i + 1)) {
            FrameRange pause = pause_frames(i + 1);
            std::int64_t last =
                std::min(pause.last, pause.first + settings_.final_closure_hold_frames - 1);
            if (auto span = closed_span(i + 1)) last = std::min(last, span->first - 1);
            if (last >= pause.first) block.last = std::max(block.last, last);
        }
        add_sorted(closure, block);
    }
    // Merge overlapping and touching ranges.
    for (const FrameRange& r : closure) {
        if (!closure_.empty() && r.first <= closure_.back().last + 1)
            closure_.back().last = std::max(closure_.back().last, r.last);
        else
            closure_.push_back(r);
    }
}

void LipTrack::seek(std::int64_t frame, double time) const {
    Cursor& c = cursor_;
    if (frame < c.frame || time < c.time) {
        // Backwards: find the cursors again.
        c.shape = static_cast<std::size_t>(
            std::partition_point(shapes_.begin(), shapes_.end(),
                                 [&](const Shape& s) { return s.end + window_ <= time; }) -
            shapes_.begin());
        auto before = [&](const auto& r) { return r.last < frame; };
        c.closure = static_cast<std::size_t>(
            std::partition_point(closure_.begin(), closure_.end(), before) - closure_.begin());
        c.closed = static_cast<std::size_t>(
            std::partition_point(closed_.begin(), closed_.end(), before) - closed_.begin());
        c.labial = static_cast<std::size_t>(
            std::lower_bound(labial_.begin(), labial_.end(), frame) - labial_.begin());
        c.apex = static_cast<std::size_t>(
            std::partition_point(apex_.begin(), apex_.end(),
                                 [&](const Apex& a) { return a.frame < frame; }) -
            apex_.begin());
    } else {
        while (c.shape < shapes_.size() && shapes_[c.shape].end + window_ <= time)
            ++c.shape;
    }
    c.frame = frame;
    c.time = time;
}

bool LipTrack::in_ranges(const std::vector<FrameRange>& ranges, std::size_t& cursor,
                         std::int64_t frame) const {
    while (cursor < ranges.size() && ranges[cursor].last < frame)
        ++cursor;
    return cursor < ranges.size() && ranges[cursor].first <= frame;
}

// Which shapes speak at a frame. A closed pause's first frame hears only the pause and what
// came before it, its last frame only the pause and what follows, so that the mouth closes
// and opens across it without opening in between. The opening group does not hear across a
// bilabial: before one, the shapes after it have no say on the opening, and after it, those
// before it (the lips close towards a p and open from it, never through it).
LipTrack::Reach LipTrack::reach(std::int64_t frame, double t) const {
    Reach r;
    std::size_t lo = 0, hi = shapes_.size(); // every group hears shapes in [lo, hi)
    while (cursor_.closed < closed_.size() && closed_[cursor_.closed].last < frame)
        ++cursor_.closed;
    if (cursor_.closed < closed_.size() && closed_[cursor_.closed].first <= frame) {
        const ClosedPause& pause = closed_[cursor_.closed];
        if (frame == pause.first)
            hi = pause.shape + 1;
        else if (frame == pause.last)
            lo = pause.shape;
        else {
            r.closed = true;
            return r;
        }
    }
    r.begin = std::max(cursor_.shape, lo);
    r.end = r.begin;
    while (r.end < hi && shapes_[r.end].start - window_ < t)
        ++r.end;
    r.open_first = r.begin;
    r.open_last = r.end; // exclusive bound until a bilabial after the frame is found
    for (std::size_t j = r.begin; j < r.end; ++j) {
        const Shape& s = shapes_[j];
        if (s.phone_class != PhoneClass::bilabial) continue;
        if (t >= s.end)
            r.open_first = j;
        else if (t < s.start) {
            r.open_last = j + 1;
            break;
        }
    }
    return r;
}

void LipTrack::sample(std::int64_t frame, LipFrame& out) const {
    const double t = led_time(frame);
    seek(frame, t);
    const Reach r = reach(frame, t);
    if (r.closed) {
        out.fill(0.0);
        return;
    }
    constexpr auto opening = static_cast<std::size_t>(LipGroup::opening);
    std::array<double, 7> sum{};
    std::array<double, kLipGroupCount> weight{};
    for (std::size_t j = r.begin; j < r.end; ++j) {
        const Shape& s = shapes_[j];
        std::size_t side = 0;
        const double distance = distance_outside(s, t, side);
        if (distance >= window_) continue;
        const auto& params = params_[static_cast<std::size_t>(s.phone_class)];
        std::array<double, kLipGroupCount> d;
        if (distance <= 0) {
            for (std::size_t g = 0; g < kLipGroupCount; ++g)
                d[g] = params[g][side].alpha;
        } else {
            // dominance() for every group, each distinct exponential taken once.
            const Rates& rates = rates_[static_cast<std::size_t>(s.phone_class)][side];
            const double x =
                exponential_ ? distance : std::pow(distance, settings_.dominance_exponent);
            std::array<double, kLipGroupCount> e;
            for (std::size_t i = 0; i < rates.count; ++i)
                e[i] = std::exp(-rates.theta[i] * x);
            for (std::size_t g = 0; g < kLipGroupCount; ++g) {
                const Params& q = params[g][side];
                d[g] = std::max(0.0, q.scale * (e[rates.slot[g]] - q.floor));
            }
        }
        if (j < r.open_first || j >= r.open_last) d[opening] = 0;
        for (std::size_t g = 0; g < kLipGroupCount; ++g)
            weight[g] += d[g];
        for (std::size_t p = 0; p < sum.size(); ++p)
            sum[p] += d[group_of(p)] * s.target[p];
    }
    std::array<double, 7> v{};
    for (std::size_t p = 0; p < v.size(); ++p) {
        double w = weight[group_of(p)];
        v[p] = w > 0 ? sum[p] / w : 0.0;
    }
    while (cursor_.apex < apex_.size() && apex_[cursor_.apex].frame < frame)
        ++cursor_.apex;
    const bool closing = in_ranges(closure_, cursor_.closure, frame);
    if (!closing && settings_.vowel_apex_share > 0) {
        // A vowel opens to its own shape at its apex frame (the one nearest its centre), and
        // to a share of it that eases off as (1 - x^2)^2 over the frames around (x the distance
        // from the centre over half the vowel plus a frame), so that the apex is a smooth bump,
        // never a one-frame spike. The
        // jaw goes down, the lips apart (FAPs 4 and 5 open towards negative values).
        const bool at_apex = cursor_.apex < apex_.size() && apex_[cursor_.apex].frame == frame;
        const double period = 1.0 / clock_.fps;
        for (std::size_t j = r.begin; j < r.end; ++j) {
            const Shape& s = shapes_[j];
            if (s.phone_class != PhoneClass::vowel && s.phone_class != PhoneClass::rounded)
                continue;
            if (s.viseme < Viseme::aa) continue;
            double w = 0;
            if (at_apex && apex_[cursor_.apex].shape == j) {
                w = 1;
            } else {
                const double half = (s.end - s.start) / 2 + period;
                const double x = std::abs(t - s.centre) / half;
                if (x >= 1) continue;
                const double c = 1 - x * x;
                w = c * c;
            }
            const double share = settings_.vowel_apex_share * w;
            v[kJaw] = std::max(v[kJaw], share * s.target[kJaw]);
            v[kTopLip] = std::min(v[kTopLip], share * s.target[kTopLip]);
            v[kBottomLip] = std::min(v[kBottomLip], share * s.target[kBottomLip]);
        }
    }
    if (closing) {
        double missing =
            v[kJaw] + settings_.closure_margin + kRoundingAllowance - (v[kTopLip] + v[kBottomLip]);
        if (missing > 0) {
            v[kTopLip] += closure_top_share_ * missing;
            v[kBottomLip] += (1.0 - closure_top_share_) * missing;
        }
    }
    while (cursor_.labial < labial_.size() && labial_[cursor_.labial] < frame)
        ++cursor_.labial;
    if (cursor_.labial < labial_.size() && labial_[cursor_.labial] == frame)
        v[kPushBottom] = std::min(v[kPushBottom], settings_.labiodental_push_b_max);

    const double outer = settings_.outer_lower_lip_share * v[kBottomLip];
    out = {v[kJaw],     v[kTopLip],    v[kBottomLip], v[kWidth],  v[kWidth],  v[kTopLip],
           v[kTopLip],  v[kBottomLip], v[kBottomLip], v[kCorner], v[kCorner], v[kPushBottom],
           v[kPushTop], v[kTopLip],    outer,         v[kWidth],  v[kWidth],  v[kTopLip],
           v[kTopLip],  outer,         outer,         v[kCorner], v[kCorner]};
}

VisemeValue LipTrack::viseme(std::int64_t frame) const {
    const double t = led_time(frame);
    seek(frame, t);
    const Reach r = reach(frame, t);
    if (r.closed) return {Viseme::sil, Viseme::sil, 63};

    // The transition the frame is in: from the last shape whose centre it has reached to the
    // next one. Those two speak alone for their visemes, so that the share between them only
    // moves one way.
    std::size_t from = cursor_.shape; // index + 1 of the transition's first shape; 0 if none
    while (from < shapes_.size() && shapes_[from].centre <= t)
        ++from;
    const bool has_from = from > 0;
    const std::size_t to = from; // the transition's second shape, when < size
    const int from_viseme = has_from ? static_cast<int>(shapes_[from - 1].viseme) : -1;
    const int to_viseme = to < shapes_.size() ? static_cast<int>(shapes_[to].viseme) : -1;

    std::array<double, kVisemeCount> weight{};
    constexpr auto opening = static_cast<std::size_t>(LipGroup::opening);
    for (std::size_t j = r.open_first; j < r.open_last; ++j) { // the opening's dominance
        const Shape& s = shapes_[j];
        const int v = static_cast<int>(s.viseme);
        if ((v == from_viseme || v == to_viseme) && !(has_from && j == from - 1) && j != to)
            continue;
        std::size_t side = 0;
        const double distance = distance_outside(s, t, side);
        weight[static_cast<std::size_t>(v)] +=
            dominance(params_[static_cast<std::size_t>(s.phone_class)][opening][side], distance);
    }
    // The strongest viseme other than `except` (ties to the lower number); -1 when none pulls.
    auto strongest = [&](int except) {
        int best = -1;
        for (int v = 0; v < static_cast<int>(kVisemeCount); ++v)
            if (v != except && weight[static_cast<std::size_t>(v)] > 0 &&
                (best < 0 ||
                 weight[static_cast<std::size_t>(v)] > weight[static_cast<std::size_t>(best)]))
                best = v;
        return best;
    };
    auto value = [&](int one, int two) {
        if (one < 0) return VisemeValue{Viseme::sil, Viseme::sil, 63};
        if (two < 0) return VisemeValue{static_cast<Viseme>(one), static_cast<Viseme>(one), 63};
        double w1 = weight[static_cast<std::size_t>(one)];
        double w2 = weight[static_cast<std::size_t>(two)];
        int blend = static_cast<int>(std::lround(63.0 * (w1 / (w1 + w2))));
        return VisemeValue{static_cast<Viseme>(one), static_cast<Viseme>(two),
                           std::clamp(blend, 32, 63)};
    };

    if (in_ranges(closure_, cursor_.closure, frame)) {
        int other = strongest(static_cast<int>(Viseme::pbm));
        return {Viseme::pbm, other < 0 ? Viseme::pbm : static_cast<Viseme>(other), 63};
    }
    while (cursor_.labial < labial_.size() && labial_[cursor_.labial] < frame)
        ++cursor_.labial;
    if (cursor_.labial < labial_.size() && labial_[cursor_.labial] == frame) {
        const int fv = static_cast<int>(Viseme::fv);
        int other = strongest(fv);
        if (weight[static_cast<std::size_t>(fv)] <= 0)
            return {Viseme::fv, other < 0 ? Viseme::fv : static_cast<Viseme>(other), 63};
        return value(fv, other); // shown dominant (blend 32 at least), however weak its pull
    }
    int one = strongest(-1);
    return value(one, strongest(one));
}

} // namespace fapgen::synth::lips
