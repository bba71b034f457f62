// The preview generator on hand-made streams: the data it embeds, what it escapes, the audio it
// accepts and embeds, the plot it inlines, and the same bytes for the same input.
#include "fapgen/synth/preview.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::synth {
namespace {

std::string mask(std::initializer_list<int> on) {
    std::string m(fap::kFapCount, '0');
    for (int f : on)
        m[static_cast<std::size_t>(f - 1)] = '1';
    std::string out;
    for (char c : m)
        out += out.empty() ? std::string(1, c) : std::string(" ") + c;
    return out + "\n";
}

StreamTracks read(const std::string& text) {
    std::istringstream in(text);
    fap::Reader reader(in, "test.fap");
    return read_tracks(reader, preview_faps());
}

// Three frames: jaw and head, head alone, then FAP 1 (viseme 10 over 8, blend 40).
const std::string kStream = "2.1 three 25 3\n" + mask({3, 48}) + "0 120 -400\n" + mask({48}) +
                            "1 -50\n" + mask({1}) + "2 10 8 40 0\n";

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

TEST(PreviewJson, CarriesTheAnimatedFapsPerFrameAndTheVisemes) {
    const std::string json = preview_json(read(kStream), nullptr, PreviewInput{});
    EXPECT_NE(json.find(R"("fps":25)"), std::string::npos) << json;
    EXPECT_NE(json.find(R"("frames":3)"), std::string::npos);
    EXPECT_NE(json.find(R"("title":"three")"), std::string::npos); // the stream's name
    // FAP 3 in frame 0 only; FAP 48 in frames 0 and 1; never-animated FAPs are left out.
    EXPECT_NE(json.find(R"({"fap":3,"name":"open_jaw","unit":"MNS","values":[120,null,null]})"),
              std::string::npos);
    EXPECT_NE(json.find(R"({"fap":48,"name":"head_pitch","unit":"AU","values":[-400,-50,null]})"),
              std::string::npos);
    EXPECT_EQ(json.find(R"("fap":4,)"), std::string::npos);
    EXPECT_NE(json.find(R"("visemes":[null,null,[10,8,40]])"), std::string::npos);
    EXPECT_NE(json.find(R"("marks":null)"), std::string::npos);
}

TEST(PreviewJson, FractionalValuesAreRoundedToWholeUnits) {
    const std::string stream = "2.1 f 25 1\n" + mask({48}) + "0 12.6\n";
    const std::string json = preview_json(read(stream), nullptr, PreviewInput{});
    EXPECT_NE(json.find(R"("values":[13])"), std::string::npos) << json;
}

TEST(VisemeShapes, AreTheLipLayersTargetsWithTheDerivedFaps) {
    const auto shapes = viseme_shapes(lips::LipSettings{});
    const auto& aa = shapes[static_cast<std::size_t>(lips::Viseme::aa)];
    auto fap = [&](const lips::LipFrame& f, int n) { return f[*lips::lip_fap_index(n)]; };
    // docs/lips.md: A: opens the jaw 260, upper lip -39, lower lip -312, width 40; 8-9 and 51,
    // 55, 56 follow FAP 4; 10-11 follow FAP 5; 52, 57, 58 are half of FAP 5.
    EXPECT_DOUBLE_EQ(fap(aa, 3), 260);
    EXPECT_DOUBLE_EQ(fap(aa, 4), -39);
    EXPECT_DOUBLE_EQ(fap(aa, 5), -312);
    EXPECT_DOUBLE_EQ(fap(aa, 6), 40);
    EXPECT_DOUBLE_EQ(fap(aa, 7), 40);
    EXPECT_DOUBLE_EQ(fap(aa, 9), -39);
    EXPECT_DOUBLE_EQ(fap(aa, 11), -312);
    EXPECT_DOUBLE_EQ(fap(aa, 56), -39);
    EXPECT_DOUBLE_EQ(fap(aa, 57), -156);
    const auto& sil = shapes[static_cast<std::size_t>(lips::Viseme::sil)];
    for (double v : sil)
        EXPECT_DOUBLE_EQ(v, 0);
    const auto& u = shapes[static_cast<std::size_t>(lips::Viseme::u)];
    EXPECT_DOUBLE_EQ(fap(u, 16), 70); // rounded: pushed out
    EXPECT_DOUBLE_EQ(fap(u, 17), 100);

    lips::LipSettings custom;
    custom.targets[static_cast<std::size_t>(lips::Viseme::aa)].open_jaw = 200;
    EXPECT_DOUBLE_EQ(fap(viseme_shapes(custom)[static_cast<std::size_t>(lips::Viseme::aa)], 3),
                     200);
}

TEST(PreviewHtml, EscapesTitlesAndTextsThatCouldCloseTheScript) {
    PreviewInput input;
    input.title = "</script><script>alert('x')</script> & <b>";
    UtteranceMarks marks;
    WordMark word;
    word.text = "</script><!--";
    word.span = {0, kTicksPerSecond};
    word.syllables.push_back({"</SCRIPT>", {0, kTicksPerSecond}, true, false});
    marks.words.push_back(word);
    const std::string page = preview_html(read(kStream), &marks, input);
    // The page's own two scripts (the data and the code) close once each; nothing else does.
    EXPECT_EQ(count(page, "</script"), 2u);
    EXPECT_EQ(count(page, "</SCRIPT"), 0u);
    EXPECT_EQ(count(page, "<script"), 2u);
    EXPECT_NE(page.find("<title>&lt;/script&gt;&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt; "
                        "&amp; &lt;b&gt;</title>"),
              std::string::npos);
    // In the data, '<' is \u003c, which JSON reads back as '<'.
    EXPECT_NE(page.find(R"("text":"\u003c/script>\u003c!--")"), std::string::npos);
    EXPECT_NE(page.find(R"("text":"\u003c/SCRIPT>")"), std::string::npos);
}

TEST(PreviewHtml, SameInputSameBytes) {
    PreviewInput input;
    input.title = "t";
    input.wav = std::string("RIFF\x04\0\0\0WAVE", 12);
    const StreamTracks tracks = read(kStream);
    EXPECT_EQ(preview_html(tracks, nullptr, input), preview_html(tracks, nullptr, input));
}

TEST(PreviewHtml, EmbedsTheAudioAsABase64DataUrl) {
    PreviewInput input;
    input.wav = std::string("RIFF\x04\0\0\0WAVE", 12);
    const std::string page = preview_html(read(kStream), nullptr, input);
    EXPECT_NE(page.find(R"(<audio id="audio" preload="auto" src="data:audio/wav;base64,)"
                        R"(UklGRgQAAABXQVZF"></audio>)"),
              std::string::npos);
    EXPECT_NE(page.find(R"("audio":true)"), std::string::npos);
    EXPECT_EQ(preview_html(read(kStream), nullptr, PreviewInput{}).find("<audio"),
              std::string::npos);
}

TEST(PreviewHtml, InlinesThePlotWithoutItsNamespaces) {
    PreviewInput input;
    input.plot_svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                     "<svg xmlns=\"http://www.w3.org/2000/svg\" "
                     "xmlns:xlink='http://www.w3.org/1999/xlink' viewBox=\"0 0 100 50\" "
                     "data-time-start=\"0\" data-time-end=\"2\" data-plot-left=\"10\" "
                     "data-plot-right=\"90\"><g class=\"panel\" data-top=\"5\" "
                     "data-bottom=\"45\"><text>xmlns is a word</text></g></svg>\n";
    const std::string page = preview_html(read(kStream), nullptr, input);
    EXPECT_EQ(page.find("http"), std::string::npos);
    EXPECT_EQ(page.find("<?xml"), std::string::npos);
    EXPECT_NE(page.find("<svg viewBox=\"0 0 100 50\" data-time-start=\"0\" data-time-end=\"2\" "
                        "data-plot-left=\"10\" data-plot-right=\"90\"><g class=\"panel\""),
              std::string::npos);
    EXPECT_NE(page.find("<text>xmlns is a word</text>"), std::string::npos);
}

TEST(PreviewHtml, RefusesAStreamTooLongToPreview) {
    StreamTracks tracks;
    tracks.header.frame_rate = 25;
    tracks.frames = kPreviewMaxFrames + 1;
    PreviewInput input;
    input.stream_name = "long.fap";
    try {
        preview_html(tracks, nullptr, input);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().where.file, "long.fap");
        EXPECT_EQ(e.diagnostic().code, "preview-too-long");
    }
    tracks.frames = kPreviewMaxFrames;
    EXPECT_NO_THROW(preview_html(tracks, nullptr, input));
}

TEST(CheckWav, AcceptsRiffWaveAndLocatesWhatElseItFinds) {
    EXPECT_NO_THROW(check_wav(std::string("RIFF\x04\0\0\0WAVE", 12), "a.wav"));
    auto where = [](const std::string& bytes) {
        try {
            check_wav(bytes, "x.wav");
        } catch (const Error& e) {
            return fmt::format("{}:{}:{} {}", e.diagnostic().where.file, e.diagnostic().where.line,
                               e.diagnostic().where.column, e.diagnostic().message);
        }
        return std::string("accepted");
    };
    EXPECT_EQ(where("ID3\x03 mp3"), "x.wav:1:1 expected a WAV file (RIFF), found \"ID3\\x03\"");
    EXPECT_EQ(where(""), "x.wav:1:1 expected a WAV file (RIFF), found an empty file");
    EXPECT_EQ(where(std::string("RIFF\x04\0\0\0AVI LIST", 16)),
              "x.wav:1:9 expected a RIFF file of form WAVE, found \"AVI \"");
    EXPECT_EQ(where("RIFF\x04"), "x.wav:1:9 expected a RIFF file of form WAVE, found the end of "
                                 "the file");
}

} // namespace
} // namespace fapgen::synth
