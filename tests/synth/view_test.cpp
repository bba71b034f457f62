// read_tracks and mark_utterance on hand-made streams and utterances, whose tracks, pauses,
// peaks and visemes are known from how they were made.
#include "fapgen/synth/view.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::synth {
namespace {

constexpr Ticks ms(std::int64_t v) {
    return v * kTicksPerMillisecond;
}

StreamTracks read(const std::string& text, std::vector<int> faps) {
    std::istringstream in(text);
    fap::Reader reader(in, "test.fap");
    return read_tracks(reader, faps);
}

// A mask line of 68 digits with the given FAPs on.
std::string mask(std::initializer_list<int> on) {
    std::string m(fap::kFapCount, '0');
    for (int f : on)
        m[static_cast<std::size_t>(f - 1)] = '1';
    std::string out;
    for (char c : m)
        out += out.empty() ? std::string(1, c) : std::string(" ") + c;
    return out + "\n";
}

TEST(ReadTracks, KeepsTheFapsAskedForWithWhereTheyAreAnimated) {
    const std::string stream = "2.1 t 25 3\n" + mask({3, 48}) + "0 120 -400\n" + mask({48}) +
                               "1 -50\n" + mask({1, 3}) + "2 8 0 63 0 77\n";
    StreamTracks t = read(stream, {48, 3, 1, 48});
    EXPECT_EQ(t.frames, 3);
    ASSERT_EQ(t.faps.size(), 2u); // 48 once, then 3
    const FapTrack* pitch = t.find(48);
    ASSERT_NE(pitch, nullptr);
    EXPECT_EQ(pitch->values, (std::vector<double>{-400, -50, 0}));
    EXPECT_EQ(pitch->animated, (std::vector<bool>{true, true, false}));
    const FapTrack* jaw = t.find(3);
    ASSERT_NE(jaw, nullptr);
    EXPECT_EQ(jaw->values, (std::vector<double>{120, 0, 77}));
    EXPECT_TRUE(jaw->any());
    ASSERT_EQ(t.visemes.size(), 3u);
    EXPECT_FALSE(t.visemes[0].has_value());
    ASSERT_TRUE(t.visemes[2].has_value());
    EXPECT_EQ(t.visemes[2]->select1, 8);
    EXPECT_EQ(t.visemes[2]->blend, 63);
    EXPECT_TRUE(t.expressions.empty()); // FAP 2 was not asked for
    EXPECT_EQ(t.find(5), nullptr);
    EXPECT_DOUBLE_EQ(t.seconds(2), 0.08);
}

TEST(ReadTracks, ThrowsOnMalformedFrames) {
    std::istringstream in("2.1 t 25 2\n" + mask({48}) + "0 1\n" + mask({48}) + "1 x\n");
    fap::Reader reader(in, "bad.fap");
    const std::vector<int> faps{48};
    EXPECT_THROW(read_tracks(reader, faps), Error);
}

TEST(ReadTracks, ReportsProgressEveryFewThousandFramesAndAtTheEnd) {
    std::string stream = "2.1 t 25 5000\n";
    for (int k = 0; k < 5000; ++k)
        stream += mask({48}) + std::to_string(k) + " 1\n";
    std::istringstream in(stream);
    fap::Reader reader(in, "long.fap");
    std::vector<std::int64_t> seen;
    const std::vector<int> faps{48};
    read_tracks(reader, faps, [&](std::int64_t n) { seen.push_back(n); });
    EXPECT_EQ(seen, (std::vector<std::int64_t>{4096, 5000}));
}

TEST(ReadTracks, AFrameFarBeyondTheLimitIsRefusedBeforeAnythingIsKept) {
    // Three lines announcing 10^9 frames and holding the last: refused at once, not grown to it.
    std::istringstream in("2.1 t 25 1000000000\n" + mask({48}) + "999999999 5\n");
    fap::Reader reader(in, "far.fap");
    const std::vector<int> faps{48};
    try {
        read_tracks(reader, faps);
        FAIL() << "expected too-many-frames";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "too-many-frames");
        EXPECT_EQ(e.diagnostic().where.file, "far.fap");
        EXPECT_NE(e.diagnostic().message.find("found frame 999999999"), std::string::npos);
    }
    // At the limit, kept; one past it, refused.
    std::string stream = "2.1 t 25 11\n";
    for (int k = 0; k < 11; ++k)
        stream += mask({48}) + std::to_string(k) + " 1\n";
    std::istringstream ten(stream), eleven(stream);
    fap::Reader r10(ten, "s.fap"), r11(eleven, "s.fap");
    EXPECT_THROW(read_tracks(r10, faps, {}, 10), Error);
    EXPECT_EQ(read_tracks(r11, faps, {}, 11).frames, 11);
}

// One PW "爸媽" of two syllables, baa1 (stressed) at 400-600 ms and maa4 at 800-1000 ms, the
// phones b aa m aa; speech ends at 1200 ms. Frames 0-30 at 25 fps.
Utterance two_syllables() {
    Utterance u;
    TimedWord w;
    w.word.text = "爸媽";
    w.word.pleasure = 0.5;
    w.word.arousal = 1;
    w.word.syllables = {{"baa1", "baa", 1, true}, {"maa4", "maa", 4}};
    w.syllables = {{ms(400), ms(600)}, {ms(800), ms(1000)}};
    u.words.push_back(w);
    u.phones.push_back({ms(400), ms(440)}, Phone{"b", {}, 0});
    u.phones.push_back({ms(440), ms(600)}, Phone{"aa", {}, 0});
    u.phones.push_back({ms(800), ms(840)}, Phone{"m", {}, 1});
    u.phones.push_back({ms(840), ms(1000)}, Phone{"aa", {}, 1});
    u.phone_origin.format = "textgrid";
    u.end = ms(1200);
    return u;
}

TEST(MarkUtterance, PausesSyllableFlagsAndVisemes) {
    const Utterance u = two_syllables();
    StreamTracks none = read("2.1 t 25 0\n", {48});
    UtteranceMarks m = mark_utterance(u, none, FrameClock{25}, ModelSettings{});
    ASSERT_EQ(m.words.size(), 1u);
    const WordMark& w = m.words[0];
    EXPECT_EQ(w.text, "爸媽");
    EXPECT_EQ(w.pleasure, 0.5);
    EXPECT_EQ(w.span, (Interval{ms(400), ms(1000)}));
    ASSERT_EQ(w.syllables.size(), 2u);
    EXPECT_TRUE(w.syllables[0].stressed);
    EXPECT_FALSE(w.syllables[0].falling);
    EXPECT_FALSE(w.syllables[1].stressed);
    EXPECT_TRUE(w.syllables[1].falling); // tone 4 falls in Cantonese (the model's default)
    EXPECT_EQ(w.rule_syllable, 0u);      // the stressed one
    EXPECT_EQ(w.rule, PeakRule::stressed);
    EXPECT_FALSE(w.peak_frame.has_value()); // the stream has no head_pitch
    EXPECT_EQ(m.pauses,
              (std::vector<Interval>{{0, ms(400)}, {ms(600), ms(800)}, {ms(1000), ms(1200)}}));
    // b and m are one viseme (p b m), then aa: pbm aa (pause) pbm aa, repeats not merged
    // across the pause, which has its own shape.
    std::vector<lips::Viseme> seq;
    for (const auto& v : m.visemes)
        seq.push_back(v.value);
    ASSERT_GE(seq.size(), 4u);
    EXPECT_EQ(std::count(seq.begin(), seq.end(), lips::Viseme::pbm), 2);
    for (std::size_t i = 1; i < m.visemes.size(); ++i) {
        EXPECT_EQ(m.visemes[i].start(), m.visemes[i - 1].end()); // touching
        EXPECT_NE(m.visemes[i].value, m.visemes[i - 1].value);   // repeats merged
    }
}

TEST(MarkUtterance, PeakIsTheHeadsLowestFrameInThePw) {
    // head_pitch over frames 0-30, highest (most downward) at frame 12 (480 ms, in baa1).
    std::string stream = "2.1 t 25 31\n";
    for (int k = 0; k <= 30; ++k)
        stream +=
            mask({48}) + std::to_string(k) + " " + std::to_string(k == 12 ? 900 : 100 + k) + "\n";
    StreamTracks t = read(stream, {48});
    ModelSettings settings;
    UtteranceMarks m = mark_utterance(two_syllables(), t, FrameClock{25}, settings);
    ASSERT_TRUE(m.words[0].peak_frame.has_value());
    EXPECT_EQ(*m.words[0].peak_frame, 12);
    EXPECT_DOUBLE_EQ(m.words[0].peak_face_heights, 900 / settings.gain_au_per_face_height);
    EXPECT_EQ(m.words[0].peak_syllable, std::optional<std::size_t>(0));
}

} // namespace
} // namespace fapgen::synth
