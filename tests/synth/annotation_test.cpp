#include "synth_test_support.hpp"

#include <gtest/gtest.h>

namespace fapgen::synth {
namespace {

using testing::parse_pw;

// Where an annotation error points, and its code.
struct Located {
    std::size_t line, column;
    std::string code;
};

Located error_of(const std::string& text, Language language = Language::yue) {
    try {
        parse_pw(text, language);
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().where.file, "test.pw");
        EXPECT_NE(std::string(e.what()).find("error: expected"), std::string::npos) << e.what();
        return {e.diagnostic().where.line, e.diagnostic().where.column, e.diagnostic().code};
    }
    ADD_FAILURE() << "no error for: " << text;
    return {};
}

TEST(Annotation, ReadsWordsSyllablesTonesAndStress) {
    auto words = parse_pw("# comment\n\n太平山頂 0 0.5 taai3 ping4 saan1 ding2  # trailing\n"
                          "是香港\t0\t0\tsi6 hoeng1* gong2\r\n");
    ASSERT_EQ(words.size(), 2u);
    EXPECT_EQ(words[0].text, "太平山頂");
    EXPECT_EQ(words[0].pleasure, 0.0);
    EXPECT_EQ(words[0].arousal, 0.5);
    EXPECT_EQ(words[0].where.line, 3u);
    ASSERT_EQ(words[0].syllables.size(), 4u);
    EXPECT_EQ(words[0].syllables[1].text, "ping4");
    EXPECT_EQ(words[0].syllables[1].base, "ping");
    EXPECT_EQ(words[0].syllables[1].tone, 4);
    EXPECT_EQ(words[0].syllables[1].column, 26u); // 太平山頂 is 12 bytes
    EXPECT_FALSE(words[0].syllables[0].stressed);
    EXPECT_TRUE(words[1].syllables[1].stressed);
    EXPECT_EQ(words[1].syllables[1].text, "hoeng1");
    EXPECT_EQ(words[1].index, 1u);
}

TEST(Annotation, StressLexiconMarksItsCharactersOneToOne) {
    auto words = parse_pw("最受歡迎 1 1 zeoi3 sau6 fun1 jing4\n"
                          "非常好 1 1 fei1 soeng4 hou2\n"
                          "最好 1 1 zeoi3\n"); // characters and syllables do not pair: no lexicon
    EXPECT_TRUE(words[0].syllables[0].stressed);
    EXPECT_TRUE(words[0].syllables[0].stress_from_lexicon);
    EXPECT_FALSE(words[0].syllables[1].stressed);
    EXPECT_TRUE(words[1].syllables[0].stressed);
    EXPECT_TRUE(words[1].syllables[1].stressed);
    EXPECT_FALSE(words[1].syllables[2].stressed);
    EXPECT_FALSE(words[2].syllables[0].stressed);
}

TEST(Annotation, ByteOrderMarkIsNotPartOfTheFirstWord) {
    auto words = parse_pw("\xEF\xBB\xBF好最 0 0.5 hou2 zeoi3\n");
    ASSERT_EQ(words.size(), 1u);
    EXPECT_EQ(words[0].text, "好最");
    EXPECT_FALSE(words[0].syllables[0].stressed);
    EXPECT_TRUE(words[0].syllables[1].stressed);      // 最 is still found in the lexicon
    EXPECT_EQ(words[0].syllables[1].column, 19u);     // columns as an editor shows them
    auto read = parse_pw("\xEF\xBB\xBF最好 0 0.5\n"); // readings from the characters
    ASSERT_EQ(read[0].syllables.size(), 2u);
    EXPECT_EQ(read[0].syllables[0].text, "zeoi3");
}

TEST(Annotation, LexiconIsASetting) {
    ModelSettings settings;
    settings.stress_lexicon = {"好"};
    auto words = parse_pw("最好 1 1 zeoi3 hou2\n", Language::yue, settings);
    EXPECT_FALSE(words[0].syllables[0].stressed);
    EXPECT_TRUE(words[0].syllables[1].stressed);
}

TEST(Annotation, ErrorsPointAtTheOffendingToken) {
    // 太平 is 6 bytes, so P starts at column 8 and A at column 12.
    auto e = error_of("太平 1.5 0 taai3 ping4\n");
    EXPECT_EQ(e.line, 1u);
    EXPECT_EQ(e.column, 8u);
    EXPECT_EQ(e.code, "pa-range");
    e = error_of("\n太平 0 -0.5 taai3 ping4\n");
    EXPECT_EQ(e.line, 2u);
    EXPECT_EQ(e.column, 10u);
    EXPECT_EQ(e.code, "pa-range");
    e = error_of("太平 0 x taai3\n");
    EXPECT_EQ(e.code, "bad-number");
    e = error_of("太平 0\n");
    EXPECT_EQ(e.code, "missing-pa");
    e = error_of("太平 0 0 taai3 ping7\n");
    EXPECT_EQ(e.column, 22u); // the tone digit
    EXPECT_EQ(e.code, "unknown-tone");
    e = error_of("太平 0 0 tai4 ping6\n", Language::cmn);
    EXPECT_EQ(e.code, "unknown-tone");
    e = error_of("太平 0 0 taai ping4\n");
    EXPECT_EQ(e.column, 12u);
    EXPECT_EQ(e.code, "missing-tone");
    e = error_of("太平 0 0 ta-ai3\n");
    EXPECT_EQ(e.code, "bad-syllable");
    e = error_of("# nothing\n\n");
    EXPECT_EQ(e.code, "no-words");
}

// Found by tests/timing/property_test.cpp.
TEST(Annotation, EmptyAnnotationErrorIsAtTheEndOfTheFile) {
    auto e = error_of(""); // was line 0, column 0
    EXPECT_EQ(e.line, 1u);
    EXPECT_EQ(e.column, 1u);
    EXPECT_EQ(e.code, "no-words");
    e = error_of("# nothing\n# at all"); // was column 0
    EXPECT_EQ(e.line, 2u);
    EXPECT_EQ(e.column, 9u);
}

TEST(Annotation, WordOfPunctuationAloneIsAnError) {
    // No syllable to time or nod on: the pipeline indexed an empty vector (a crash).
    auto e = error_of("太平 0 0 taai3 ping4\n\xE3\x80\x81 0 0\n");
    EXPECT_EQ(e.line, 2u);
    EXPECT_EQ(e.column, 1u);
    EXPECT_EQ(e.code, "missing-syllables");
    e = error_of("!! 0 0\n");
    EXPECT_EQ(e.code, "missing-syllables");
}

TEST(Annotation, MandarinAcceptsNeutralToneAndUmlaut) {
    auto words = parse_pw("女的 0 0 nü3 de5\n", Language::cmn);
    EXPECT_EQ(words[0].syllables[0].base, "nü");
    EXPECT_EQ(words[0].syllables[1].tone, 5);
}

} // namespace
} // namespace fapgen::synth
