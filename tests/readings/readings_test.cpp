// The compiled Unihan table: the example's readings, the pinyin conversion, several readings.
#include "fapgen/synth/readings.hpp"

#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace fapgen::synth {
namespace {

std::vector<std::string> all(char32_t c, Language language) {
    std::vector<std::string> out;
    for (std::string_view r : readings(c, language).to_vector())
        out.emplace_back(r);
    return out;
}

using Readings = std::vector<std::string>;

TEST(Readings, CantoneseOfTheExampleMatchSpec) {
    EXPECT_EQ(all(U'太', Language::yue), Readings{"taai3"});
    EXPECT_EQ(all(U'平', Language::yue), Readings{"ping4"});
    EXPECT_EQ(all(U'山', Language::yue), Readings{"saan1"});
    EXPECT_EQ(all(U'頂', Language::yue), Readings{"ding2"});
    EXPECT_EQ(all(U'最', Language::yue), Readings{"zeoi3"});
}

TEST(Readings, EveryCharacterOfTheExampleReadsAsSpecSays) {
    const std::u32string text = U"太平山頂是香港最受歡迎名勝景點登臨其間可俯瞰山下鱗次櫛比";
    const std::vector<std::string> expected = {
        "taai3", "ping4", "saan1", "ding2", "si6",   "hoeng1", "gong2", "zeoi3", "sau6",  "fun1",
        "jing4", "ming4", "sing3", "ging2", "dim2",  "dang1",  "lam4",  "kei4",  "gaan1", "ho2",
        "fu2",   "ham3",  "saan1", "haa6",  "leon4", "ci3",    "zit3",  "bei2"};
    ASSERT_EQ(text.size(), expected.size());
    for (std::size_t i = 0; i < text.size(); ++i)
        EXPECT_EQ(readings(text[i], Language::yue).front(), expected[i]) << "character " << i;
}

TEST(Readings, MandarinGetsToneDigits) {
    EXPECT_EQ(all(U'太', Language::cmn), Readings{"tai4"});
    EXPECT_EQ(all(U'平', Language::cmn), Readings{"ping2"});
    EXPECT_EQ(all(U'山', Language::cmn), Readings{"shan1"});
    EXPECT_EQ(all(U'頂', Language::cmn), Readings{"ding3"});
    EXPECT_EQ(all(U'最', Language::cmn), Readings{"zui4"});
}

TEST(Readings, MandarinNeutralToneIsFive) {
    EXPECT_EQ(all(U'了', Language::cmn), Readings{"le5"});
    EXPECT_EQ(all(U'麼', Language::cmn), Readings{"me5"});
}

TEST(Readings, MandarinUmlautIsWrittenV) {
    EXPECT_EQ(all(U'女', Language::cmn), Readings{"nv3"});
    EXPECT_EQ(all(U'略', Language::cmn), Readings{"lve4"});
    // After j, q, x and y pinyin already writes ü as u.
    EXPECT_EQ(all(U'居', Language::cmn), Readings{"ju1"});
}

TEST(Readings, SeveralReadingsKeepUnihansOrder) {
    // U+4E7E 乾: kMandarin "qián gān" — the first (zh-Hans) is the default.
    ReadingList list = readings(U'乾', Language::cmn);
    ASSERT_EQ(list.size(), 2u);
    EXPECT_EQ(list.front(), "qian2");
    EXPECT_EQ(list[1], "gan1");
}

TEST(Readings, UnknownCharactersHaveNone) {
    EXPECT_TRUE(readings(U'a', Language::yue).empty());
    EXPECT_TRUE(readings(U'。', Language::cmn).empty());
    EXPECT_TRUE(readings(0x10FFFF, Language::yue).empty());
}

TEST(Readings, TableCoversBothLanguages) {
    // Unihan 15: about 29,700 kCantonese and 41,400 kMandarin entries.
    EXPECT_GT(reading_table_characters(), 41000u);
}

TEST(SyllablesFromText, FirstReadingPerSoundedCharacter) {
    std::vector<TextSyllable> s =
        syllables_from_text("太平山頂，", Language::yue, {"x.pw", 3, 1}, "太平山頂， 0 0.5");
    ASSERT_EQ(s.size(), 4u);
    EXPECT_EQ(s[0].syllable, "taai3");
    EXPECT_EQ(s[3].syllable, "ding2");
    EXPECT_EQ(s[3].character.column, 10u);
    EXPECT_TRUE(s[0].alternatives.empty());
}

TEST(SyllablesFromText, AlternativesAreReported) {
    std::vector<TextSyllable> s = syllables_from_text("乾", Language::cmn, {"x.pw", 1, 1});
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].syllable, "qian2");
    EXPECT_EQ(s[0].alternatives, std::vector<std::string>{"gan1"});
}

TEST(SyllablesFromText, CharacterWithoutReadingIsAnErrorAtItsColumn) {
    try {
        syllables_from_text("山x", Language::yue, {"x.pw", 2, 5}, "    山x 0 0");
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "no-reading");
        EXPECT_EQ(e.diagnostic().where.line, 2u);
        EXPECT_EQ(e.diagnostic().where.column, 8u);
        EXPECT_NE(e.diagnostic().message.find("U+0078"), std::string::npos);
    }
}

ProsodicWord word_with(std::string text, std::vector<std::string> syllables) {
    ProsodicWord w;
    w.text = std::move(text);
    w.where = {"x.pw", 1, 1};
    w.source_line = w.text + " 0 0";
    for (std::string& s : syllables) {
        Syllable syllable;
        syllable.text = s;
        syllable.column = w.source_line.size() + 2; // after the separating space
        w.source_line += " " + s;
        w.syllables.push_back(std::move(syllable));
    }
    return w;
}

TEST(CheckWrittenSyllables, AgreementIsSilent) {
    EXPECT_TRUE(
        check_written_syllables(word_with("太平", {"taai3", "ping4"}), Language::yue).empty());
    EXPECT_TRUE(check_written_syllables(word_with("女", {"nü3"}), Language::cmn).empty());
    EXPECT_TRUE(check_written_syllables(word_with("女", {"nu:3"}), Language::cmn).empty());
    EXPECT_TRUE(check_written_syllables(word_with("乾", {"gan1"}), Language::cmn).empty());
}

TEST(CheckWrittenSyllables, DisagreementWarnsAtTheSyllable) {
    std::vector<Diagnostic> w =
        check_written_syllables(word_with("山頂", {"saan1", "deng2"}), Language::yue);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].severity, Severity::warning);
    EXPECT_EQ(w[0].code, "reading-mismatch");
    EXPECT_EQ(w[0].where.column, 18u); // "山頂 0 0 saan1 deng2"
    EXPECT_NE(w[0].message.find("'ding2'"), std::string::npos);
}

TEST(CheckWrittenSyllables, UnpairedSyllablesAreNotJudged) {
    EXPECT_TRUE(check_written_syllables(word_with("山頂", {"saan1"}), Language::yue).empty());
}

TEST(CheckWrittenSyllables, AWordOfMismatchesGetsFiveWarningsAndACount) {
    // 3,000 characters whose every syllable is wrong: five warnings at the first five
    // syllables, then one note counting the rest, not 3,000 copies of a 24 kB line.
    std::string text;
    std::vector<std::string> syllables;
    for (int i = 0; i < 3000; ++i) {
        text += "最";
        syllables.push_back("baa1");
    }
    const ProsodicWord word = word_with(text, syllables);
    const std::vector<Diagnostic> w = check_written_syllables(word, Language::yue);
    ASSERT_EQ(w.size(), 6u);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(w[i].severity, Severity::warning);
        EXPECT_EQ(w[i].where.column, word.syllables[i].column);
    }
    EXPECT_EQ(w[5].severity, Severity::note);
    EXPECT_EQ(w[5].code, "reading-mismatch");
    EXPECT_TRUE(w[5].source_line.empty());
    EXPECT_NE(w[5].message.find("2995 more syllables"), std::string::npos) << w[5].message;
}

} // namespace
} // namespace fapgen::synth
