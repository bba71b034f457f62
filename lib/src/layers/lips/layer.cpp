// The lip layer: the utterance's phones as mouth shapes, blended by coarticulation, written as
// low-level lip FAPs, as FAP 1 visemes, or both (docs/lips.md).
#include "fapgen/synth/lips/layer.hpp"

#include "fapgen/synth/lips/coarticulation.hpp"
#include "fapgen/synth/lips/phone_sets.hpp"
#include "settings/setting_rows.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fapgen::synth {
namespace lips {
namespace {

constexpr std::array<LayerMode, 4> kModes{{
    {"fap", "low-level lip FAPs 3-13, 16, 17, 51-60, which every known player moves (default)"},
    {"viseme", "FAP 1 visemes, for players that show their own viseme shapes (Xface, Greta, "
               "visage)"},
    {"both", "FAP 1 and the lip FAPs in alternate frames, never in one frame (docs/lips.md)"},
    {"none", "no lip movement"},
}};

// The FAPs whose values the closure rule constrains: FAP 4 + FAP 5 >= FAP 3 + margin, and the
// lip FAPs derived from 4 and 5. No other layer may add to them.
constexpr std::array<int, 13> kClosureFaps{3, 4, 5, 8, 9, 10, 11, 51, 52, 55, 56, 57, 58};

Mode mode_of(std::string_view key) {
    if (key == "viseme") return Mode::viseme;
    if (key == "both") return Mode::both;
    return Mode::fap;
}

std::unique_ptr<LayerTrack> build_lips(const LayerContext& context, std::string_view mode) {
    return std::make_unique<LipsTrack>(context, mode_of(mode));
}

} // namespace

LipsTrack::LipsTrack(const LayerContext& context, Mode mode)
    : mode_(mode), settings_(context.settings.lips), clock_(context.clock),
      language_(context.utterance.language), origin_(context.utterance.phone_origin),
      warnings_(context.warnings), strict_(context.strict) {
    if (mode_ != Mode::viseme) {
        for (int fap : kLipFaps)
            channels_.shared.set(static_cast<std::size_t>(fap));
        for (int fap : kClosureFaps) {
            channels_.shared.reset(static_cast<std::size_t>(fap));
            channels_.owned.set(static_cast<std::size_t>(fap));
        }
    }
    if (mode_ != Mode::fap) channels_.owned.set(fap::kVisemeFap);
    // A frame hears the shapes within the dominance window of its time; a bilabial's closure
    // reaches a frame and its growth before the phone and its hold after it; a pause's rules
    // look at the shapes on either side. Frames this far from the edges of a window of shapes
    // sample as over the whole utterance.
    const std::int64_t frames = settings_.long_closure_frames + settings_.closure_frames +
                                settings_.final_closure_hold_frames +
                                settings_.closed_pause_min_frames + 4;
    reach_ = settings_.window + (frames * kTicksPerSecond + clock_.fps - 1) / clock_.fps;
    if (auto set = phone_set_of_origin(origin_, language_)) start_shaping(*set);
}

void LipsTrack::start_shaping(PhoneSet set) {
    phone_set_ = set;
    shaper_.emplace(set, warnings_, strict_);
    for (const Timed<Phone>& p : waiting_)
        add(p);
    waiting_ = {};
}

void LipsTrack::add(const Timed<Phone>& phone) {
    shaper_->add(phone, phones_added_++);
}

void LipsTrack::extend(const TimedWord&, std::span<const Timed<Phone>> phones) {
    for (const Timed<Phone>& p : phones) {
        if (shaper_)
            add(p);
        else
            waiting_.push_back(p);
    }
}

void LipsTrack::finish(Ticks end) {
    if (!shaper_) start_shaping(choose_phone_set(origin_, language_, waiting_));
    shaper_->finish(end);
    finished_ = true;
}

std::int64_t LipsTrack::final_frames() const {
    if (finished_) return kAllFrames;
    if (!shaper_ || shaper_->final_count() == 0) return 0;
    const Timed<MouthShape>& last = shaper_->shapes()[shaper_->final_count() - 1];
    // Frames whose led time lies before the last final shape's start by the reach: a later
    // shape, and this one's being last for now, change nothing there.
    const Ticks bound = last.start() - reach_;
    if (bound <= 0) return 0;
    const double x =
        static_cast<double>(bound) * clock_.fps / kTicksPerSecond - settings_.lead_frames;
    return std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(x)) - 1);
}

std::int64_t LipsTrack::ready_frames() const {
    return final_frames();
}

void LipsTrack::build_window(std::int64_t frame) {
    const std::vector<Timed<MouthShape>>& shapes = shaper_->shapes();
    const std::size_t count = shaper_->final_count();
    // The first shape that can matter at this frame or later, and two before it, so that the
    // window's first shapes (which lack their neighbours) lie behind the frame by the reach.
    const Ticks led = clock_.time_of(frame) +
                      static_cast<Ticks>(settings_.lead_frames * kTicksPerSecond / clock_.fps);
    std::size_t first = 0;
    while (first < count && shapes[first].end() + reach_ + kTicksPerSecond / clock_.fps <= led)
        ++first;
    first = first >= 2 ? first - 2 : 0;
    // (Shapes dropped before lie behind an earlier window's start, so two shapes before the
    // first that matters are still here.)
    std::vector<Timed<MouthShape>> window(shapes.begin() + static_cast<std::ptrdiff_t>(first),
                                          shapes.begin() + static_cast<std::ptrdiff_t>(count));
    track_.emplace(Timeline<MouthShape>(std::move(window)), settings_, clock_);
    track_end_ = final_frames();
    if (released_ && first > 0) shaper_->drop_front(first);
}

void LipsTrack::release(std::int64_t) {
    released_ = true;
}

Timeline<MouthShape> LipsTrack::shapes() const {
    if (!shaper_) return {};
    return Timeline<MouthShape>(shaper_->shapes());
}

bool LipsTrack::viseme_frame(std::int64_t frame) const {
    return mode_ == Mode::viseme || (mode_ == Mode::both && frame % 2 == 0);
}

void LipsTrack::contribute(std::int64_t frame, FaceFrame& face) {
    if (!track_ || frame >= track_end_) build_window(frame);
    if (viseme_frame(frame)) {
        VisemeValue v = track_->viseme(frame);
        face.set_viseme({viseme_number(v.select1), viseme_number(v.select2), v.blend, 0});
        return;
    }
    track_->sample(frame, pose_);
    for (std::size_t i = 0; i < kLipFaps.size(); ++i)
        face.add(kLipFaps[i], pose_[i]);
}

} // namespace lips

extern const LayerInfo lips_layer{
    "lips",
    "lip movement from the phones (docs/lips.md)",
    lips::kModes,
    "fap",
    20,
    lips::build_lips,
    settings::lips_layer_settings,
};

} // namespace fapgen::synth
