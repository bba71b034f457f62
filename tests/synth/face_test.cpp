// The face's composition rule (face.hpp), with in-memory layers: low-level FAPs add, a FAP a
// layer owns is its alone, a frame's mask is exactly what some layer animates there.
#include "fapgen/synth/pipeline.hpp"

#include <gtest/gtest.h>
#include <stdexcept>

namespace fapgen::synth {
namespace {

// A layer that adds `value` to each of its FAPs on the frames in [first, last].
class ConstantTrack final : public LayerTrack {
public:
    ConstantTrack(std::vector<int> shared, std::vector<int> owned, double value, std::int64_t first,
                  std::int64_t last, bool viseme = false)
        : value_(value), first_(first), last_(last), viseme_(viseme) {
        for (int f : shared)
            channels_.shared.set(static_cast<std::size_t>(f));
        for (int f : owned)
            channels_.owned.set(static_cast<std::size_t>(f));
        if (viseme) channels_.owned.set(fap::kVisemeFap);
    }
    const ChannelSet& channels() const override { return channels_; }
    void contribute(std::int64_t frame, FaceFrame& face) override {
        if (frame < first_ || frame > last_) return;
        if (viseme_) face.set_viseme({10, 0, 63, 0});
        for (int f = 3; f <= fap::kFapCount; ++f)
            if (channels_.writes(f)) face.add(f, value_);
    }

private:
    ChannelSet channels_;
    double value_;
    std::int64_t first_, last_;
    bool viseme_;
};

// Test layers: each LayerInfo builds one ConstantTrack.
std::unique_ptr<LayerTrack> (*make_smile)(const LayerContext&, std::string_view) =
    [](const LayerContext&, std::string_view) -> std::unique_ptr<LayerTrack> {
    return std::make_unique<ConstantTrack>(std::vector<int>{12, 13}, std::vector<int>{}, 10.4, 0,
                                           9);
};
std::unique_ptr<LayerTrack> (*make_mouth)(const LayerContext&, std::string_view) =
    [](const LayerContext&, std::string_view) -> std::unique_ptr<LayerTrack> {
    return std::make_unique<ConstantTrack>(std::vector<int>{12}, std::vector<int>{3, 5}, 5.3, 2, 4);
};
std::unique_ptr<LayerTrack> (*make_jaw)(const LayerContext&, std::string_view) =
    [](const LayerContext&, std::string_view) -> std::unique_ptr<LayerTrack> {
    return std::make_unique<ConstantTrack>(std::vector<int>{3}, std::vector<int>{}, 1, 0, 9);
};
std::unique_ptr<LayerTrack> (*make_viseme)(const LayerContext&, std::string_view) =
    [](const LayerContext&, std::string_view) -> std::unique_ptr<LayerTrack> {
    return std::make_unique<ConstantTrack>(std::vector<int>{}, std::vector<int>{}, 0, 0, 9, true);
};

constexpr std::array<LayerMode, 2> kOn{{{"on", "on"}, {"none", "off"}}};
const LayerInfo kSmile{"smile", "test", kOn, "on", 1, make_smile};
const LayerInfo kMouth{"mouth", "test", kOn, "on", 2, make_mouth};
const LayerInfo kJaw{"jaw", "test", kOn, "on", 3, make_jaw};
const LayerInfo kViseme{"viseme", "test", kOn, "on", 4, make_viseme};
const LayerInfo kViseme2{"viseme2", "test", kOn, "on", 5, make_viseme};

Utterance ten_frames() {
    Utterance u;
    u.end = 9 * kTicksPerSecond / 25; // frames 0..9 at 25 fps
    return u;
}

std::vector<fap::Frame> render(std::vector<LayerChoice> layers) {
    SynthesisOptions options;
    options.layers = std::move(layers);
    Face face(ten_frames(), ModelSettings{}, options);
    std::vector<fap::Frame> frames;
    face.render([&](const fap::Frame& f) { frames.push_back(f); });
    return frames;
}

TEST(Face, SharedFapsAddAndTheMaskIsWhatSomeLayerAnimates) {
    auto frames = render({{&kSmile, "on"}, {&kMouth, "on"}});
    ASSERT_EQ(frames.size(), 10u);
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const fap::Frame& f = frames[k];
        EXPECT_EQ(f.index, static_cast<std::int64_t>(k));
        const bool mouth = k >= 2 && k <= 4;
        EXPECT_EQ(f.mask.count(), mouth ? 4u : 2u) << k; // 12, 13 (+ 3, 5)
        EXPECT_TRUE(f.mask.test(12));
        EXPECT_TRUE(f.mask.test(13));
        EXPECT_EQ(f.mask.test(3), mouth) << k;
        EXPECT_EQ(f.mask.test(5), mouth) << k;
        // 10.4 + 5.3 = 15.7 -> 16; 10.4 alone -> 10: the sum is rounded, not each part.
        EXPECT_EQ(f.value(12), mouth ? 16 : 10) << k;
        EXPECT_EQ(f.value(13), 10) << k;
        if (mouth) {
            EXPECT_EQ(f.value(3), 5);
        }
    }
}

TEST(Face, NoLayerMeansEmptyMasks) {
    auto frames = render({{&kSmile, "none"}});
    ASSERT_EQ(frames.size(), 10u);
    for (const fap::Frame& f : frames)
        EXPECT_TRUE(f.mask.none());
}

TEST(Face, AnOwnedFapIsOneLayersAlone) {
    try {
        render({{&kMouth, "on"}, {&kJaw, "on"}});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "layer-conflict");
        EXPECT_NE(e.diagnostic().message.find("FAP 3 to be written by the mouth layer alone"),
                  std::string::npos)
            << e.diagnostic().message;
    }
    // Two writers of the viseme channel are refused too.
    EXPECT_THROW(render({{&kViseme, "on"}, {&kViseme2, "on"}}), Error);
}

TEST(Face, AVisemeChannelBecomesFapOne) {
    auto frames = render({{&kViseme, "on"}, {&kSmile, "on"}});
    for (const fap::Frame& f : frames) {
        EXPECT_TRUE(f.mask.test(fap::kVisemeFap));
        EXPECT_EQ(f.viseme, (fap::Viseme{10, 0, 63, 0}));
        EXPECT_TRUE(f.mask.test(12));
    }
}

} // namespace
} // namespace fapgen::synth
