// The batch manifest: fields and quoting, what each line asks synth for, every error at its
// line and column, the clash checks between lines, and shards.
#include "fapgen/synth/batch.hpp"
#include "mutation.hpp"

#include <gtest/gtest.h>
#include <random>
#include <string>

namespace fapgen::synth {
namespace {

std::vector<std::string> texts(const std::string& line) {
    std::vector<std::string> out;
    for (const ManifestField& f : split_manifest_line(line, {"m.txt", 1, 0}))
        out.push_back(f.text);
    return out;
}

Manifest parse(const std::string& text, const std::string& folder = "") {
    return parse_manifest(text, "m.txt", folder);
}

// The one error of a one-error manifest.
Diagnostic error_of(const std::string& text) {
    Manifest m = parse(text);
    EXPECT_EQ(m.errors.size(), 1u) << text;
    if (m.errors.empty()) return {};
    EXPECT_EQ(m.errors[0].where.file, "m.txt");
    EXPECT_EQ(m.errors[0].severity, Severity::error);
    EXPECT_EQ(m.errors[0].message.rfind("expected", 0) == 0 ||
                  m.errors[0].message.find(": expected") != std::string::npos,
              true)
        << m.errors[0].message;
    return m.errors[0];
}

struct At {
    std::size_t line, column, span;
    std::string code;
};

void expect_at(const std::string& text, At at, const std::string& message_part = "") {
    Diagnostic d = error_of(text);
    EXPECT_EQ(d.where.line, at.line) << text;
    EXPECT_EQ(d.where.column, at.column) << text;
    EXPECT_EQ(d.span, at.span) << text;
    EXPECT_EQ(d.code, at.code) << text;
    if (!message_part.empty()) {
        EXPECT_NE(d.message.find(message_part), std::string::npos) << d.message;
    }
}

const LayerChoice& layer(const ManifestEntry& e, std::string_view key) {
    for (const LayerChoice& c : e.layers)
        if (c.layer->key == key) return c;
    throw std::runtime_error("no layer " + std::string(key));
}

// ------------------------------------------------------------------------------ the fields

TEST(ManifestFields, SpacesAndTabsSeparate) {
    EXPECT_EQ(texts("a.pw \t b.txt\tout.fap  "),
              (std::vector<std::string>{"a.pw", "b.txt", "out.fap"}));
}

TEST(ManifestFields, QuotesKeepSpacesAndJoinRuns) {
    EXPECT_EQ(texts(R"("my words.pw" b.txt "out dir/x.fap" name="a b" "tier=syl tier")"),
              (std::vector<std::string>{"my words.pw", "b.txt", "out dir/x.fap", "name=a b",
                                        "tier=syl tier"}));
    EXPECT_EQ(texts(R"(ab"c d"ef "" x)"), (std::vector<std::string>{"abc def", "", "x"}));
}

TEST(ManifestFields, EscapesInQuotesOnly) {
    EXPECT_EQ(texts(R"("say \"hi\"" "back\\slash" out\x.fap)"),
              (std::vector<std::string>{R"(say "hi")", R"(back\slash)", R"(out\x.fap)"}));
}

TEST(ManifestFields, ColumnsAndWidthsAsWritten) {
    auto fields = split_manifest_line(R"(a.pw  "b c.txt" o.fap)", {"m.txt", 1, 0});
    ASSERT_EQ(fields.size(), 3u);
    EXPECT_EQ(fields[0].column, 1u);
    EXPECT_EQ(fields[0].width, 4u);
    EXPECT_EQ(fields[1].column, 7u);
    EXPECT_EQ(fields[1].width, 9u); // the quotes count
    EXPECT_EQ(fields[2].column, 17u);
}

TEST(ManifestFields, HashOpeningAFieldIsAComment) {
    EXPECT_EQ(texts("a.pw b.txt o#1.fap # the first"),
              (std::vector<std::string>{"a.pw", "b.txt", "o#1.fap"}));
    EXPECT_EQ(texts(R"(a.pw "#b.txt" o.fap)"),
              (std::vector<std::string>{"a.pw", "#b.txt", "o.fap"}));
}

TEST(ManifestFields, QuoteLeftOpenIsAnErrorAtTheQuote) {
    expect_at("a.pw \"b.txt o.fap\n", {1, 6, 12, "manifest-quote"}, "closing '\"'");
    // An escaped quote does not close it, and a backslash ending the line leaves it open.
    expect_at(R"(a.pw "b\" o.fap)", {1, 6, 10, "manifest-quote"});
    expect_at(R"(a.pw b.txt "o.fap\)", {1, 12, 7, "manifest-quote"});
}

TEST(ManifestFields, OtherEscapesAreErrorsAtTheBackslash) {
    expect_at(R"(a.pw "b\n.txt" o.fap)", {1, 8, 2, "manifest-escape"}, "found '\\n'");
}

// ------------------------------------------------------------------------------- the lines

TEST(Manifest, ThreePathsAndDefaults) {
    Manifest m = parse("a.pw b.txt out.fap\n");
    ASSERT_TRUE(m.errors.empty());
    ASSERT_EQ(m.entries.size(), 1u);
    const ManifestEntry& e = m.entries[0];
    EXPECT_EQ(e.annotation, "a.pw");
    EXPECT_EQ(e.timing, "b.txt");
    EXPECT_EQ(e.output, "out.fap");
    EXPECT_EQ(e.where.line, 1u);
    EXPECT_EQ(e.source_line, "a.pw b.txt out.fap");
    EXPECT_EQ(e.language, Language::yue);
    EXPECT_EQ(e.fps, 25);
    EXPECT_FALSE(e.seed);
    EXPECT_FALSE(e.timing_format);
    EXPECT_TRUE(e.model.empty());
    EXPECT_TRUE(e.name.empty());
    EXPECT_FALSE(e.strict);
    EXPECT_EQ(layer(e, "head").mode, "prosodic");
    EXPECT_EQ(layer(e, "lips").mode, "fap");
}

TEST(Manifest, LivingTurnsOnTheLivingLayersButWhatTheLineGives) {
    Manifest m = parse("a.pw b.txt 1.fap living=true\n"
                       "a.pw b.txt 2.fap blink=none living=true\n"
                       "a.pw b.txt 3.fap living=false\n");
    ASSERT_TRUE(m.errors.empty());
    ASSERT_EQ(m.entries.size(), 3u);
    EXPECT_EQ(layer(m.entries[0], "blink").mode, "conversation");
    EXPECT_EQ(layer(m.entries[0], "brows").mode, "prosodic");
    EXPECT_EQ(layer(m.entries[0], "head").mode, "prosodic");
    EXPECT_EQ(layer(m.entries[0], "lips").mode, "fap");
    EXPECT_EQ(layer(m.entries[1], "blink").mode, "none"); // the line's own key wins
    EXPECT_EQ(layer(m.entries[1], "brows").mode, "prosodic");
    EXPECT_EQ(layer(m.entries[2], "blink").mode, "none");
    EXPECT_EQ(layer(m.entries[2], "brows").mode, "none");
}

TEST(Manifest, DashMeansNominalTimingOrNoAnnotation) {
    Manifest m = parse("a.pw - x.fap\n- list.txt y.fap\n");
    ASSERT_EQ(m.entries.size(), 2u);
    EXPECT_EQ(m.entries[0].timing, "");
    EXPECT_EQ(m.entries[1].annotation, "");
    EXPECT_EQ(m.entries[1].timing, "list.txt");
}

TEST(Manifest, RelativePathsBelowTheManifestsFolder) {
    Manifest m = parse("a.pw sub/b.txt /abs/out.fap model=m.toml\n- - x\n", "corpus");
    ASSERT_EQ(m.entries.size(), 1u);
    EXPECT_EQ(m.entries[0].annotation, "corpus/a.pw");
    EXPECT_EQ(m.entries[0].timing, "corpus/sub/b.txt");
    EXPECT_EQ(m.entries[0].output, "/abs/out.fap");
    EXPECT_EQ(m.entries[0].model, "corpus/m.toml");
}

TEST(Manifest, EveryKey) {
    Manifest m = parse("a.pw b.txt o.fap seed=18446744073709551615 lang=cmn model=m.toml fps=1000 "
                       "head=random lips=viseme timing-format=htk tier=syllables \"name=x y\" "
                       "strict=true verbose=true\n");
    ASSERT_TRUE(m.errors.empty()) << render(m.errors[0]);
    const ManifestEntry& e = m.entries[0];
    EXPECT_EQ(e.seed, 18446744073709551615u);
    EXPECT_EQ(e.language, Language::cmn);
    EXPECT_EQ(e.model, "m.toml");
    EXPECT_EQ(e.fps, 1000);
    EXPECT_EQ(layer(e, "head").mode, "random");
    EXPECT_EQ(layer(e, "lips").mode, "viseme");
    EXPECT_EQ(e.timing_format, "htk");
    EXPECT_EQ(e.tier, "syllables");
    EXPECT_EQ(e.name, "x y");
    EXPECT_TRUE(e.strict);
    EXPECT_TRUE(e.verbose);
    Manifest auto_format = parse("a.pw b.txt o.fap timing-format=auto seed=0 fps=1\n");
    ASSERT_TRUE(auto_format.errors.empty());
    EXPECT_FALSE(auto_format.entries[0].timing_format);
    EXPECT_EQ(auto_format.entries[0].seed, 0u);
}

TEST(Manifest, CommentsBlanksCrlfAndByteOrderMark) {
    Manifest m = parse("\xEF\xBB\xBF# a corpus\r\n\r\n   \t\n  # indented comment\na.pw - 1.fap\r\n"
                       "b.pw - 2.fap   # trailing\n\n# end");
    ASSERT_TRUE(m.errors.empty()) << render(m.errors[0]);
    ASSERT_EQ(m.entries.size(), 2u);
    EXPECT_EQ(m.utterance_lines, 2u);
    EXPECT_EQ(m.entries[0].where.line, 5u);
    EXPECT_EQ(m.entries[0].ordinal, 0u);
    EXPECT_EQ(m.entries[0].source_line, "a.pw - 1.fap");
    EXPECT_EQ(m.entries[1].where.line, 6u);
    EXPECT_EQ(m.entries[1].ordinal, 1u);
    EXPECT_EQ(m.entries[1].output, "2.fap");
    EXPECT_TRUE(parse("").entries.empty());
    EXPECT_TRUE(parse("").errors.empty());
}

TEST(Manifest, MissingFieldsAtTheEndOfTheLine) {
    expect_at("a.pw\n", {1, 5, 1, "manifest-fields"}, "a TIMING file");
    expect_at("a.pw b.txt   \n", {1, 14, 1, "manifest-fields"}, "an OUTPUT file");
    expect_at("# c\n\nx\n", {3, 2, 1, "manifest-fields"});
}

TEST(Manifest, EmptyPathsAndDashes) {
    expect_at("\"\" b.txt o.fap\n", {1, 1, 2, "manifest-fields"}, "an empty field");
    expect_at("a.pw b.txt \"\"\n", {1, 12, 2, "manifest-fields"}, "an empty field");
    expect_at("- - o.fap\n", {1, 1, 1, "manifest-fields"}, "'-' for both");
    expect_at("a.pw b.txt -\n", {1, 12, 1, "manifest-fields"}, "standard output");
}

TEST(Manifest, OptionsAreKeyEqualsValue) {
    expect_at("a.pw b.txt o.fap seed\n", {1, 18, 4, "manifest-key"}, "KEY=VALUE");
    expect_at("a.pw b.txt o.fap =3\n", {1, 18, 2, "manifest-key"}, "KEY=VALUE");
    expect_at("a.pw b.txt o.fap colour=red\n", {1, 18, 10, "manifest-key"}, "found 'colour'");
    expect_at("a.pw b.txt o.fap seed=1 fps=30 seed=2\n", {1, 32, 6, "manifest-key-twice"},
              "first at column 18");
    expect_at("a.pw b.txt o.fap tier=\n", {1, 18, 5, "manifest-value"}, "found nothing");
}

TEST(Manifest, ValuesAsSynthChecksThem) {
    const std::string line = "a.pw b.txt o.fap ";
    auto at_18 = [&](const std::string& field, const std::string& part) {
        expect_at(line + field + "\n", {1, 18, field.size(), "manifest-value"}, part);
    };
    at_18("seed=-1", "seed: expected a whole number from 0 to 18446744073709551615, found '-1'");
    at_18("seed=18446744073709551616", "found '18446744073709551616'");
    at_18("seed=1.5", "found '1.5'");
    at_18("seed=7x", "found '7x'");
    at_18("lang=fr", "lang: expected yue|cmn, found 'fr'");
    at_18("fps=0", "fps: expected a whole number from 1 to 1000, found '0'");
    at_18("fps=1001", "found '1001'");
    at_18("fps=25.5", "found '25.5'");
    at_18("head=up", "head: expected prosodic|random|none, found 'up'");
    at_18("lips=open", "lips: expected fap|viseme|both|none, found 'open'");
    at_18("timing-format=wav", "timing-format: expected auto or one of");
    at_18("strict=yes", "strict: expected true or false, found 'yes'");
    at_18("verbose=1", "verbose: expected true or false");
    // The caret covers the field as written, quotes included.
    expect_at(line + "\"lang=x y\"\n", {1, 18, 10, "manifest-value"}, "found 'x y'");
}

TEST(Manifest, OneErrorPerLineAllLinesChecked) {
    Manifest m = parse("a.pw - 1.fap seed=x\nb.pw - 2.fap\nc.pw\nd.pw - 4.fap fps=0 lang=x\n");
    ASSERT_EQ(m.errors.size(), 3u);
    EXPECT_EQ(m.errors[0].where.line, 1u);
    EXPECT_EQ(m.errors[1].where.line, 3u);
    EXPECT_EQ(m.errors[2].where.line, 4u);
    EXPECT_EQ(m.errors[2].message.rfind("fps:", 0), 0u); // the first problem of the line
    ASSERT_EQ(m.entries.size(), 1u);
    EXPECT_EQ(m.entries[0].annotation, "b.pw");
    EXPECT_EQ(m.utterance_lines, 4u);
}

TEST(Manifest, SameOutputTwiceIsAnErrorAtTheSecondNamingTheFirst) {
    Manifest m = parse("a.pw - out/x.fap\n# c\nb.pw - y.fap\nc.pw - out/./x.fap\n"
                       "d.pw - out/x.fap\n");
    ASSERT_EQ(m.errors.size(), 2u);
    EXPECT_EQ(m.errors[0].where.line, 4u);
    EXPECT_EQ(m.errors[0].where.column, 8u);
    EXPECT_EQ(m.errors[0].span, 11u);
    EXPECT_EQ(m.errors[0].code, "manifest-output-twice");
    EXPECT_NE(m.errors[0].message.find("'out/./x.fap', which line 1 writes too"), std::string::npos)
        << m.errors[0].message;
    EXPECT_EQ(m.errors[1].where.line, 5u);
    EXPECT_NE(m.errors[1].message.find("which line 1 writes too"), std::string::npos);
    EXPECT_EQ(m.entries.size(), 2u);
}

TEST(Manifest, SameOutputTwiceAcrossFolderSpellings) {
    Manifest m = parse("a.pw - x.fap\nb.pw - sub/../x.fap\n", "corpus");
    ASSERT_EQ(m.errors.size(), 1u);
    EXPECT_EQ(m.errors[0].code, "manifest-output-twice");
}

TEST(Manifest, NoLineWritesWhatALineReads) {
    expect_at("a.pw b.txt o.fap\nc.pw - b.txt\n", {2, 8, 5, "manifest-output-read"},
              "which line 1 reads as its timing");
    expect_at("c.pw - a.pw\na.pw b.txt o.fap\n", {1, 8, 4, "manifest-output-read"},
              "which line 2 reads as its annotation");
    expect_at("a.pw - o.fap model=m.toml\nc.pw - m.toml\n", {2, 8, 6, "manifest-output-read"},
              "reads as its model");
    expect_at("a.pw - a.pw\n", {1, 8, 4, "manifest-output-read"}, "which this line reads");
    expect_at("a.pw - m.txt\n", {1, 8, 5, "manifest-output-read"}, "the manifest itself");
}

TEST(Manifest, ErrorsRenderWithTheLineAndACaret) {
    Diagnostic d = error_of("a.pw b.txt o.fap lang=x\n");
    EXPECT_EQ(render(d), "m.txt:1:18: error: lang: expected yue|cmn, found 'x'\n"
                         "    a.pw b.txt o.fap lang=x\n"
                         "                     ^~~~~~");
}

// Edits of a valid manifest never throw, and every error points into the line it names.
TEST(Manifest, MutatedManifestsGiveLocatedErrorsOnly) {
    const std::string valid = "# corpus\n\"a b.pw\" t.txt out/1.fap seed=3 lang=cmn\n"
                              "- list.txt out/2.fap head=random lips=both fps=30\n"
                              "c.pw - \"out/3 \\\"x\\\".fap\" name=\"n m\" timing-format=htk\n";
    const test::MutationTokens tokens{{"\"", "\\", "\\\"", "=", " ", "\t", "#", "-",
                                       "seed=", "fps=", "\n", "\r\n", "\xEF\xBB\xBF", "out/1.fap",
                                       "a b.pw", "\xFF", std::string(1, '\0')},
                                      {"0", "-1", "18446744073709551616", "1001", "1e3", ""}};
    std::mt19937_64 rng(20260101);
    for (int round = 0; round < 2000; ++round) {
        const std::string text = test::mutate(valid, rng, tokens);
        Manifest m;
        ASSERT_NO_THROW(m = parse(text)) << text;
        const std::vector<std::string> lines = test::split_lines(text);
        for (const Diagnostic& d : m.errors) {
            ASSERT_GE(d.where.line, 1u) << text;
            ASSERT_LE(d.where.line, lines.size()) << text;
            EXPECT_GE(d.where.column, 1u) << text;
            EXPECT_LE(d.where.column, d.source_line.size() + 1) << text;
            EXPECT_FALSE(render(d).empty());
        }
        // Each utterance line is an entry or has one error.
        EXPECT_EQ(m.entries.size() + m.errors.size(), m.utterance_lines) << text;
    }
}

// --------------------------------------------------------------------------------- shards

TEST(Shard, ParsesKOverN) {
    auto s = parse_shard("3/8");
    ASSERT_TRUE(s);
    EXPECT_EQ(s->index, 3u);
    EXPECT_EQ(s->count, 8u);
    EXPECT_TRUE(parse_shard("1/1"));
    EXPECT_TRUE(parse_shard("8/8"));
    for (const char* bad : {"0/2", "3/2", "1/0", "0/0", "a/b", "1/", "/2", "-1/2", "1/2/3", " 1/2",
                            "1 /2", "2", "", "+1/2", "1/99999999999999999999999"})
        EXPECT_FALSE(parse_shard(bad)) << bad;
}

TEST(Shard, EveryNthUtteranceFromTheKth) {
    const Shard second{2, 3};
    std::vector<std::size_t> taken;
    for (std::size_t i = 0; i < 10; ++i)
        if (second.contains(i)) taken.push_back(i);
    EXPECT_EQ(taken, (std::vector<std::size_t>{1, 4, 7}));
    // The shards of a manifest take every line once.
    for (std::size_t i = 0; i < 50; ++i) {
        int owners = 0;
        for (std::size_t k = 1; k <= 4; ++k)
            owners += Shard{k, 4}.contains(i) ? 1 : 0;
        EXPECT_EQ(owners, 1) << i;
    }
}

} // namespace
} // namespace fapgen::synth
