// Phone-level timing grouped into the annotation's syllables: exact syllable times, the phones
// kept, the notations recognised, and errors naming the syllable and the phones.
#include "fapgen/synth/phone_grouping.hpp"
#include "fapgen/synth/timing_input.hpp"
#include "timing_test_support.hpp"

#include <gtest/gtest.h>

namespace fapgen::synth::testing {
namespace {

// The syllables of examples/victoria-peak.pw, in order.
std::vector<ExpectedSyllable> example_syllables() {
    std::ifstream in(std::string(FAPGEN_EXAMPLES) + "/victoria-peak.pw");
    std::vector<ExpectedSyllable> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string token;
        for (int k = 0; words >> token; ++k)
            if (k >= 3) out.push_back({token, ""});
    }
    return out;
}

std::vector<ExpectedSyllable> syllables(std::initializer_list<const char*> texts) {
    std::vector<ExpectedSyllable> out;
    for (const char* t : texts)
        out.push_back({t, ""});
    return out;
}

Timing phones(std::initializer_list<std::pair<Ticks, const char*>> ends) {
    Timing t;
    t.level = SegmentLevel::phone;
    Ticks start = 0;
    std::size_t line = 0;
    for (auto [end, label] : ends) {
        TimedSegment s;
        s.time.start = start;
        s.time.end = end;
        s.label = label;
        s.where = {"p.lab", ++line, 1};
        t.segments.push_back(s);
        start = end;
    }
    return t;
}

std::vector<std::string> labels(const Timing& t) {
    std::vector<std::string> out;
    for (const TimedSegment& s : t.segments)
        out.push_back(s.label);
    return out;
}

TEST(Grouping, PhoneLevelHtkOfTheExampleGivesItsSyllableTimes) {
    Timing grouped = group_phones(read_file("vp-phones.lab"), example_syllables(), Language::yue);
    EXPECT_EQ(spans(grouped), spans(read_file("vp.lab")));
    const TimedSegment& saan = grouped.segments[3];
    ASSERT_EQ(saan.label, "saan1");
    ASSERT_EQ(saan.phones.size(), 3u); // s aa1 n, kept for the lips
    EXPECT_EQ(saan.phones[2].label, "n");
    EXPECT_EQ(saan.phones[0].time.start, saan.time.start);
    EXPECT_EQ(saan.phones[2].time.end, saan.time.end);
}

TEST(Grouping, PhoneLevelTextGridOfTheExampleGivesItsSyllableTimes) {
    Timing t = read_file("vp-phones.TextGrid");
    ASSERT_EQ(t.level, SegmentLevel::phone);
    EXPECT_EQ(spans(syllable_timing(t, example_syllables(), Language::yue)),
              spans(read_file("vp.TextGrid")));
}

TEST(Grouping, SyllableLevelTimingIsLeftAsItIs) {
    Timing t = read_file("vp.lab");
    Timing same = syllable_timing(t, example_syllables(), Language::yue);
    EXPECT_EQ(spans(same), spans(t));
    EXPECT_TRUE(same.segments[1].phones.empty());
}

TEST(Grouping, SplitsJyutpingAndPinyin) {
    auto parts = split_syllable("gwong2", Language::yue);
    ASSERT_TRUE(parts);
    EXPECT_EQ(parts->initial, "gw");
    EXPECT_EQ(parts->final, "ong");
    EXPECT_EQ(parts->tone, 2);
    parts = split_syllable("shui3", Language::cmn);
    ASSERT_TRUE(parts);
    EXPECT_EQ(parts->initial, "sh");
    EXPECT_EQ(parts->final, "uei");
    parts = split_syllable("yuan2", Language::cmn);
    ASSERT_TRUE(parts);
    EXPECT_EQ(parts->initial, "");
    EXPECT_EQ(parts->final, "üan");
    EXPECT_FALSE(split_syllable("taai7", Language::yue)); // no such tone
    EXPECT_FALSE(split_syllable("xyz1", Language::yue));
}

// As `espeak-ng -v yue -x --sep=' '` writes 太平山頂 (tones on the vowels) and as its phoneme
// events give them (no tones).
TEST(Grouping, RecognisesEspeakYue) {
    for (bool tones : {true, false}) {
        Timing t = phones({{100, "t"},
                           {200, tones ? "'aai3" : "aai"},
                           {300, "p"},
                           {400, tones ? "'ing4" : "ing"},
                           {500, "s"},
                           {600, tones ? "aa1" : "aa"},
                           {700, "n"},
                           {800, "d"},
                           {900, tones ? "'ing2" : "ing"},
                           {1000, "_"},
                           {1100, "g"},
                           {1200, "w"},
                           {1300, "ong2"}});
        Timing g = group_phones(t, syllables({"taai3", "ping4", "saan1", "ding2", "gwong2"}),
                                Language::yue);
        EXPECT_EQ(labels(g),
                  (std::vector<std::string>{"taai3", "ping4", "saan1", "ding2", "_", "gwong2"}));
        EXPECT_EQ(g.segments[2].time.start, 400);
        EXPECT_EQ(g.segments[2].time.end, 700);
    }
}

// As `espeak-ng -v cmn-latn-pinyin -x --sep=' '` writes them.
TEST(Grouping, RecognisesEspeakMandarin) {
    Timing t = phones({{1, "th"},
                       {2, "'ai51"},
                       {3, "ph"},
                       {4, "'i35"},
                       {5, "N"},
                       {6, "s."},
                       {7, "w"},
                       {8, "'ei21"},
                       {9, "w"},
                       {10, "'u@35"},
                       {11, "n"},
                       {12, ";"},
                       {13, "'y35"},
                       {14, "S;"},
                       {15, "j"},
                       {16, "'Au21"},
                       {17, "'y&35"},
                       {18, "n"}});
    Timing g = group_phones(
        t, syllables({"tai4", "ping2", "shui3", "wen2", "yu2", "xiao3", "yuan2"}), Language::cmn);
    EXPECT_EQ(labels(g), (std::vector<std::string>{"tai4", "ping2", "shui3", "wen2", "yu2", "xiao3",
                                                   "yuan2"}));
    EXPECT_EQ(g.segments[3].phones.size(), 3u);
}

TEST(Grouping, RecognisesPlainInitialsAndFinalsXsampaAndArpabet) {
    Timing pinyin = phones({{1, "t"}, {2, "ai4"}, {3, "p"}, {4, "ing2"}});
    EXPECT_EQ(labels(group_phones(pinyin, syllables({"tai4", "ping2"}), Language::cmn)),
              (std::vector<std::string>{"tai4", "ping2"}));
    Timing xsampa = phones({{1, "t_h"},
                            {2, "a:"},
                            {3, "i"},
                            {4, "p_h"},
                            {5, "I"},
                            {6, "N"},
                            {7, "s"},
                            {8, "a:"},
                            {9, "n"}});
    EXPECT_EQ(labels(group_phones(xsampa, syllables({"taai3", "ping4", "saan1"}), Language::yue)),
              (std::vector<std::string>{"taai3", "ping4", "saan1"}));
    Timing arpabet = phones({{1, "T"}, {2, "AY1"}, {3, "p"}, {4, "ih"}, {5, "ng"}});
    EXPECT_EQ(labels(group_phones(arpabet, syllables({"taai3", "ping4"}), Language::yue)),
              (std::vector<std::string>{"taai3", "ping4"}));
}

TEST(Grouping, ImpossibleGroupingNamesTheSyllableAndThePhones) {
    Timing t = phones({{1, "t"}, {2, "aai"}, {3, "k"}, {4, "o"}});
    std::vector<ExpectedSyllable> s = {{"taai3", "a.pw:3:5"}, {"ping4", "a.pw:3:11"}};
    std::string e = error_of([&] { group_phones(t, s, Language::yue); });
    EXPECT_EQ(e.rfind("p.lab:3:1: error: expected the phones of the syllable 'ping4' "
                      "(a.pw:3:11) (e.g. 'ping'",
                      0),
              0u)
        << e;
    EXPECT_NE(e.find("found 'k o'"), std::string::npos) << e;
    Timing extra = phones({{1, "t"}, {2, "aai"}, {3, "p"}, {4, "ing"}, {5, "x"}});
    EXPECT_NE(error_of([&] {
                  group_phones(extra, s, Language::yue);
              }).find("p.lab:5:1: error: expected no phones after the last syllable 'ping4'"),
              std::string::npos);
}

// Found by tests/timing/property_test.cpp: grouping against no syllables named the last one of
// an empty list (undefined behaviour, a std::bad_alloc in practice).
TEST(Grouping, PhonesWithoutSyllablesAreAnError) {
    std::string e = error_of([] { group_phones(phones({{1000000, "t"}}), {}, Language::yue); });
    EXPECT_NE(e.find("p.lab:1:1: error: expected no phones after no syllables, found 't'"),
              std::string::npos)
        << e;
}

// ... and a timing of silences alone, without --pw, gave an error at line 0 of no file.
TEST(Grouping, TimingOfSilencesAloneCarriesNoAnnotation) {
    std::string e = error_of(
        [] { annotation_from_timing(read_text("0\t1\tsil\n1\t2\tsp\n", "s.txt"), Language::yue); });
    EXPECT_EQ(e.rfind("s.txt:2:5: error: expected annotated syllables", 0), 0u) << e;
}

TEST(Grouping, HundredThousandSyllablesNeedNoDeepStack) {
    // 100,000 syllables of phone-level timing (about 9 hours of speech), the last phone extra:
    // the search for a grouping runs on a stack of its own, however long the utterance, and
    // backtracks over all of it to report the extra phone.
    constexpr std::size_t kSyllables = 100'000;
    Timing t;
    t.level = SegmentLevel::phone;
    std::vector<ExpectedSyllable> expected;
    Ticks at = 0;
    for (std::size_t i = 0; i < kSyllables; ++i) {
        for (const char* label : {"b", "aa1"}) {
            TimedSegment s;
            s.time = {at, at + 1000};
            s.label = label;
            s.where = {"long.lab", t.segments.size() + 1, 1};
            t.segments.push_back(s);
            at += 1000;
        }
        expected.push_back({"baa1", ""});
    }
    const Timing grouped = group_phones(t, expected, Language::yue);
    ASSERT_EQ(grouped.segments.size(), kSyllables);
    EXPECT_EQ(grouped.segments.back().time.end, at);
    EXPECT_EQ(grouped.segments.back().phones.size(), 2u);
    TimedSegment extra;
    extra.time = {at, at + 1000};
    extra.label = "k";
    extra.where = {"long.lab", t.segments.size() + 1, 1};
    t.segments.push_back(extra);
    try {
        group_phones(t, expected, Language::yue);
        FAIL() << "expected grouping-mismatch";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "grouping-mismatch");
        EXPECT_EQ(e.diagnostic().where.line, 2 * kSyllables + 1);
    }
}

} // namespace
} // namespace fapgen::synth::testing
