// Each reader on the example's timing written in its format (tests/timing/data/vp.*): the same
// segments as the Audacity labels of examples/victoria-peak.txt, and detection of each format.
#include "timing_test_support.hpp"

#include <gtest/gtest.h>

namespace fapgen::synth::testing {
namespace {

Timing reference() {
    std::ifstream in(std::string(FAPGEN_EXAMPLES) + "/victoria-peak.txt");
    return read_timing(in, "victoria-peak.txt", std::string_view("audacity"));
}

// Where formats that end with the last syllable stop: the example's timing without the silence
// that closes it.
std::vector<Span> reference_to_last_syllable() {
    std::vector<Span> s = spans(reference());
    EXPECT_EQ(s.back().label, "sil"); // the example ends in a silence, or this tells nothing
    while (!s.empty() && s.back().label == "sil")
        s.pop_back();
    return s;
}

struct Sample {
    const char* file;
    const char* format;
    bool has_trailing_silence; // Polly marks and the syllable list end with the last syllable
};

// Test names and failure messages show the sample, not its bytes.
void PrintTo(const Sample& sample, std::ostream* out) {
    *out << sample.file;
}

class EachFormat : public ::testing::TestWithParam<Sample> {};

TEST_P(EachFormat, DetectsItsFormatAndSaysSo) {
    std::string note;
    Timing t = read_file(GetParam().file, std::nullopt, {}, &note);
    EXPECT_EQ(t.format, GetParam().format);
    EXPECT_NE(note.find(std::string("'") + GetParam().format + "'"), std::string::npos) << note;
}

TEST_P(EachFormat, GivesTheSameSegmentsAsTheAudacityLabels) {
    Timing t = read_file(GetParam().file, std::string_view(GetParam().format));
    if (GetParam().has_trailing_silence) {
        EXPECT_EQ(spans(t), spans(reference()));
    } else {
        // Leading silence is implied by the first time; pauses are explicit.
        EXPECT_EQ(spans(t, false), spans(reference(), false));
        EXPECT_EQ(t.segments.back().time.end, reference_to_last_syllable().back().end);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Timing, EachFormat,
    ::testing::Values(Sample{"vp.lab", "htk", true}, Sample{"vp.TextGrid", "textgrid", true},
                      Sample{"vp-short.TextGrid", "textgrid", true}, Sample{"vp.pho", "pho", true},
                      Sample{"vp.segs", "festival", true}, Sample{"vp.marytts", "marytts", true},
                      Sample{"vp.psdur", "flite", true}, Sample{"vp.marks", "polly", false},
                      Sample{"vp.azure.jsonl", "azure", true},
                      Sample{"vp.list", "syllable-list", false},
                      Sample{"vp-speech.txt", "audacity", false}),
    [](const auto& test) {
        std::string name = test.param.file;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    });

TEST(Textgrid, DefaultTierIsSyllableLikeThenPhoneLikeThenFirst) {
    EXPECT_EQ(read_file("vp.TextGrid").level, SegmentLevel::syllable);       // "syllables"
    EXPECT_EQ(read_file("vp-short.TextGrid").level, SegmentLevel::syllable); // "syllable", 2nd
    Timing phones = read_file("vp-phones.TextGrid"); // "words" and "phones": phones
    EXPECT_EQ(phones.level, SegmentLevel::phone);
    EXPECT_EQ(phones.segments[1].label, "t");
}

TEST(Textgrid, TierOptionPicksATier) {
    TimingOptions options;
    options.tier = "phones";
    Timing t = read_file("vp.TextGrid", std::nullopt, options);
    EXPECT_EQ(spans(t), spans(read_file("vp-phones.lab")));
    options.tier = "nope";
    EXPECT_NE(error_of([&] { read_file("vp.TextGrid", std::nullopt, options); })
                  .find("vp.TextGrid:1:1: error: expected a tier named \"nope\" (--tier), found "
                        "\"syllables\", \"phones\""),
              std::string::npos);
}

TEST(Textgrid, ReadsUtf16AsPraatWritesIt) {
    // The compiler encodes the text as UTF-16; written little-endian after a byte-order mark.
    const std::u16string text =
        u"File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n0.5\n"
        u"<exists>\n1\n\"IntervalTier\"\n\"音節\"\n0\n0.5\n1\n0\n0.5\n\"太\"\n";
    std::string utf16 = "\xFF\xFE";
    for (char16_t unit : text) {
        utf16 += static_cast<char>(unit & 0xFF);
        utf16 += static_cast<char>(unit >> 8);
    }
    Timing t = read_text(utf16, "u16.TextGrid");
    ASSERT_EQ(t.segments.size(), 1u);
    EXPECT_EQ(t.segments[0].label, "太");
    EXPECT_EQ(t.segments[0].time.end, kTicksPerSecond / 2);
}

TEST(Textgrid, ReadsBigEndianUtf16WithSurrogatePairs) {
    // U+2A6A5 (CJK extension B) is two UTF-16 units; the label is its four UTF-8 bytes.
    const std::u16string text = u"File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n"
                                u"0.5\n<exists>\n1\n\"IntervalTier\"\n\"syl\"\n0\n0.5\n1\n0\n"
                                u"0.5\n\"\U0002A6A5\"\n";
    std::string utf16 = "\xFE\xFF";
    for (char16_t unit : text) {
        utf16 += static_cast<char>(unit >> 8);
        utf16 += static_cast<char>(unit & 0xFF);
    }
    Timing t = read_text(utf16, "u16be.TextGrid");
    ASSERT_EQ(t.segments.size(), 1u);
    EXPECT_EQ(t.segments[0].label, "\xF0\xAA\x9A\xA5");
}

TEST(Htk, FullContextLabelsStandForTheirPhone) {
    Timing t = read_text("0 3000000 x^x-sil+t=aai@1_1/A:0\n"
                         "3000000 4000000 x^sil-t+aai=p@1_2/A:0\n",
                         "hts.lab");
    EXPECT_EQ(t.format, "htk");
    EXPECT_EQ(t.level, SegmentLevel::phone);
    EXPECT_EQ(t.segments[1].label, "t");
    EXPECT_EQ(t.segments[1].where.column, 23u); // the phone inside the label
}

TEST(Pho, DurationsAccumulateAndCommentsAreSkipped) {
    Timing t =
        read_text("; a comment\n_ 50\nt 80 0 120 ; t\naai 120.5 50 130 100 110\n#\n", "a.pho");
    EXPECT_EQ(t.format, "pho");
    EXPECT_EQ(
        spans(t),
        (std::vector<Span>{{0, 500000, "sil"}, {500000, 1300000, "t"}, {1300000, 2505000, "aai"}}));
}

TEST(Polly, VisemesOnlyGivePhonesAndPausesEndWords) {
    Timing visemes = read_text("{\"time\":0,\"type\":\"viseme\",\"value\":\"p\"}\n"
                               "{\"time\":100,\"type\":\"viseme\",\"value\":\"a\"}\n"
                               "{\"time\":250,\"type\":\"viseme\",\"value\":\"sil\"}\n",
                               "v.marks");
    EXPECT_EQ(visemes.level, SegmentLevel::phone);
    EXPECT_EQ(spans(visemes), (std::vector<Span>{{0, 1000000, "p"}, {1000000, 2500000, "a"}}));
    Timing words = read_file("vp.marks");
    EXPECT_EQ(words.level, SegmentLevel::word);
    ASSERT_EQ(words.segments[0].phones.size(), 2u); // the visemes of the word, for the lips
    EXPECT_EQ(words.segments[0].phones[1].label, "a");
    EXPECT_EQ(words.segments[0].phones[1].time.end, words.segments[0].time.end);
}

TEST(Polly, LastMarkWithoutSilenceEndsAfterTheMedianGap) {
    Timing t = read_text("{\"time\":0,\"type\":\"word\",\"start\":0,\"end\":1,\"value\":\"a\"}\n"
                         "{\"time\":200,\"type\":\"word\",\"start\":2,\"end\":3,\"value\":\"b\"}\n"
                         "{\"time\":500,\"type\":\"word\",\"start\":4,\"end\":5,\"value\":\"c\"}\n",
                         "w.marks");
    EXPECT_EQ(t.segments.back().time.end, 500 * kTicksPerMillisecond + 300 * kTicksPerMillisecond);
}

TEST(Azure, WordsAreSegmentsAndTheirVisemesPhones) {
    Timing t = read_file("vp.azure.jsonl");
    EXPECT_EQ(t.level, SegmentLevel::word);
    const TimedSegment& taai = t.segments[1]; // after the silence from time 0
    EXPECT_EQ(t.segments[0].label, "sil");
    EXPECT_EQ(taai.label, "taai3");
    ASSERT_EQ(taai.phones.size(), 3u); // t, aa, i as Azure IDs 19, 2, 6
    EXPECT_EQ(taai.phones[0].label, "19");
    EXPECT_EQ(taai.phones[0].time.start, taai.time.start);
    EXPECT_EQ(taai.phones[1].label, "2");
    EXPECT_EQ(taai.phones[1].time.end, taai.phones[2].time.start);
    EXPECT_EQ(taai.phones[2].time.end, taai.time.end);
    EXPECT_EQ(taai.phones[0].where.line, 3u);
}

TEST(Azure, SnakeCaseReadsTheSameAndPunctuationIsSkipped) {
    std::string sdk = "{\"AudioOffset\": 1000000, \"Duration\": 2000000, \"Text\": \"taai3\"}\n"
                      "{\"AudioOffset\": 1000000, \"VisemeId\": 19}\n"
                      "{\"AudioOffset\": 3000000, \"Duration\": 0, \"Text\": \"，\", "
                      "\"BoundaryType\": \"PunctuationBoundary\"}\n"
                      "{\"AudioOffset\": 3500000, \"VisemeId\": 0}\n";
    std::string snake = "{\"audio_offset\": 1000000, \"duration\": 2000000, \"text\": \"taai3\"}\n"
                        "{\"audio_offset\": 1000000, \"viseme_id\": 19}\n"
                        "{\"audio_offset\": 3500000, \"viseme_id\": 0}\n";
    Timing a = read_text(sdk, "a.jsonl");
    Timing b = read_text(snake, "b.jsonl");
    EXPECT_EQ(a.format, "azure");
    EXPECT_EQ(b.format, "azure");
    EXPECT_EQ(spans(a), spans(b));
    EXPECT_EQ(spans(a),
              (std::vector<Span>{
                  {0, 1000000, "sil"}, {1000000, 3000000, "taai3"}, {3000000, 3500000, "sil"}}));
}

TEST(Azure, VisemesOnlyGivePhones) {
    Timing t = read_text("{\"AudioOffset\": 0, \"VisemeId\": 0}\n"
                         "{\"AudioOffset\": 1000000, \"VisemeId\": 21}\n"
                         "{\"AudioOffset\": 1500000, \"VisemeId\": 2}\n"
                         "{\"AudioOffset\": 3000000, \"VisemeId\": 0}\n",
                         "v.jsonl");
    EXPECT_EQ(t.level, SegmentLevel::phone);
    EXPECT_EQ(spans(t),
              (std::vector<Span>{
                  {0, 1000000, "sil"}, {1000000, 1500000, "21"}, {1500000, 3000000, "2"}}));
}

TEST(SyllableList, CarriesTheAnnotation) {
    Timing t = read_file("vp.list");
    EXPECT_EQ(t.format, "syllable-list");
    const TimedSegment& taai = t.segments[1]; // after the leading pause
    EXPECT_EQ(taai.label, "taai3");
    ASSERT_TRUE(taai.annotation);
    EXPECT_TRUE(taai.annotation->starts_word);
    EXPECT_EQ(taai.annotation->tone, 3);
    EXPECT_EQ(taai.annotation->arousal, 0.5);
    std::size_t words = 0, stressed = 0;
    for (const TimedSegment& s : t.segments)
        if (s.annotation) {
            words += s.annotation->starts_word;
            stressed += s.annotation->stressed;
        }
    EXPECT_EQ(words, 8u);
    EXPECT_EQ(stressed, 1u);
}

TEST(Detection, ForcedFormatOverridesAndUnknownNamesAreErrors) {
    EXPECT_EQ(read_file("vp.segs", std::string_view("marytts")).format, "marytts");
    EXPECT_NE(error_of([] {
                  read_file("vp.lab", std::string_view("wav"));
              }).find("vp.lab: error: expected a timing format among textgrid, polly"),
              std::string::npos);
    EXPECT_NE(error_of([] {
                  read_text("hello world\n", "x.txt");
              }).find("x.txt:1:1: error: expected a timing file in one of the formats"),
              std::string::npos);
}

} // namespace
} // namespace fapgen::synth::testing
