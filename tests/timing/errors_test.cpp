// Each reader's errors: wrong unit, overlap, non-monotonic, truncated, each at FILE:LINE:COL.
#include "timing_test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace fapgen::synth::testing {
namespace {

struct BadFile {
    const char* name;   // names the test
    const char* format; // forced, so that the reader under test sees the file
    const char* content;
    const char* located; // "FILE:LINE:COL: error: "
    const char* says;    // part of the message
};

// Test names and failure messages show the case, not its bytes.
void PrintTo(const BadFile& bad, std::ostream* out) {
    *out << bad.name;
}

class ReaderError : public ::testing::TestWithParam<BadFile> {};

TEST_P(ReaderError, IsLocatedAndSaysWhatWasSeen) {
    const BadFile& bad = GetParam();
    std::string file = std::string(bad.name) + ".in";
    std::string rendered =
        error_of([&] { read_text(bad.content, file, std::string_view(bad.format)); });
    ASSERT_FALSE(rendered.empty()) << "no error";
    EXPECT_EQ(rendered.rfind(file + ":" + bad.located, 0), 0u) << rendered;
    EXPECT_NE(rendered.find(bad.says), std::string::npos) << rendered;
}

const char* const kTg =
    "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n1\n<exists>\n1\n"
    "\"IntervalTier\"\n\"syl\"\n0\n1\n";

std::string tg(const char* intervals) {
    return std::string(kTg) + intervals;
}
const std::string kTgSeconds = tg("2\n0\n0.4\n\"taai3\"\n0.4\n1\n\"ping4\"\n");
const std::string kTgMs = tg("2\n0\n400\n\"taai3\"\n400\n1000\n\"ping4\"\n");
const std::string kTgOverlap = tg("2\n0\n0.5\n\"taai3\"\n0.4\n1\n\"ping4\"\n");
const std::string kTgBackward = tg("2\n0\n0.5\n\"taai3\"\n0.5\n0.3\n\"ping4\"\n");
const std::string kTgTruncated = tg("3\n0\n0.4\n\"taai3\"\n0.4\n1\n\"ping4\"\n");

INSTANTIATE_TEST_SUITE_P(
    Timing, ReaderError,
    ::testing::Values(
        // HTK: integer 100 ns
        BadFile{"htk_seconds", "htk", "0 3000000 sil\n0.3 0.51 taai3\n",
                "2:1: error: ", "seconds? HTK times are integers of 100 ns"},
        BadFile{"htk_ms", "htk", "0 300 sil\n300 510 taai3\n",
                "2:9: error: ", "as milliseconds it would last 0.21 s"},
        BadFile{"htk_overlap", "htk", "0 3000000 a\n2000000 5100000 taai3\n",
                "2:17: error: ", "overlapping"},
        BadFile{"htk_backward", "htk", "0 3000000 a\n3000000 2000000 taai3\n",
                "2:17: error: ", "backward"},
        BadFile{"htk_order", "htk", "3000000 5000000 a\n0 2000000 taai3\n",
                "2:11: error: ", "time order"},
        BadFile{"htk_truncated", "htk", "0 3000000 sil\n3000000 51",
                "2:11: error: ", "expected a label after the end time, found the end of the line"},
        BadFile{"htk_too_long", "htk", "0 300000000 taai3\n",
                "1:13: error: ", "expected 'taai3' to last at most 5 s, found 30 s"},
        // TextGrid: seconds
        BadFile{"tg_ms", "textgrid", kTgMs.c_str(),
                "15:1: error: ", "times read as seconds; as milliseconds it would last 0.4 s"},
        BadFile{"tg_overlap", "textgrid", kTgOverlap.c_str(), "18:1: error: ", "overlapping"},
        BadFile{"tg_backward", "textgrid", kTgBackward.c_str(), "18:1: error: ", "backward"},
        BadFile{"tg_truncated", "textgrid", kTgTruncated.c_str(), "18:8: error: ",
                "expected the xmin of interval 3 of 3 in tier \"syl\", found the end of the file"},
        // MBROLA: milliseconds
        BadFile{"pho_seconds", "pho", "_ 0.3\nt 0.08\n",
                "2:1: error: ", "as seconds it would last 0.08 s"},
        BadFile{"pho_truncated", "pho", "_ 300\nt 80 50\n",
                "2:8: error: ", "expected the pitch in Hz after the position 50%"},
        BadFile{"pho_too_long", "pho", "aa 300000\n", "1:1: error: ", "at most 5 s, found 300 s"},
        // Festival xlabel: seconds, end times
        BadFile{"festival_ms", "festival", "#\n300 100 pau\n510 100 t\n",
                "3:9: error: ", "as milliseconds it would last 0.21 s"},
        BadFile{"festival_order", "festival", "#\n0.3 100 pau\n0.2 100 t\n",
                "3:1: error: ", "expected end times in order"},
        BadFile{"festival_no_header", "festival", "separator ;\nnfields 1\n", "2:10: error: ",
                "expected the line '#' that ends the xlabel header, found the end of the file"},
        BadFile{"festival_truncated", "festival", "#\n0.3 100 pau\n0.5 10",
                "3:7: error: ", "expected a label after the colour field"},
        // MaryTTS: seconds, end times
        BadFile{"marytts_order", "marytts", "#\n0.3 125 _\n0.25 125 t\n",
                "3:1: error: ", "expected end times in order"},
        BadFile{"marytts_truncated", "marytts", "#\n0.3 125 _\n0.5",
                "3:4: error: ", "expected the colour field"},
        BadFile{"marytts_ms", "marytts", "#\n300 125 _\n510 125 t\n",
                "3:9: error: ", "as milliseconds"},
        // flite: seconds, end times
        BadFile{"flite_order", "flite", "pau:0.3 t:0.2\n",
                "1:11: error: ", "expected end times in order"},
        BadFile{"flite_truncated", "flite", "pau:0.3 t:", "1:11: error: ",
                "expected the end time of 't' in seconds after ':', found nothing"},
        BadFile{"flite_ms", "flite", "pau:300 t:510\n", "1:9: error: ", "as milliseconds"},
        // Polly: milliseconds
        BadFile{"polly_seconds", "polly",
                "{\"time\":0.3,\"type\":\"word\",\"start\":0,\"end\":1,\"value\":\"a\"}\n",
                "1:9: error: ", "seconds? Polly writes milliseconds"},
        BadFile{"polly_order", "polly",
                "{\"time\":300,\"type\":\"word\",\"value\":\"a\"}\n"
                "{\"time\":200,\"type\":\"word\",\"value\":\"b\"}\n",
                "2:1: error: ", "expected speech marks in time order, found 200 ms after 300 ms"},
        BadFile{
            "polly_truncated", "polly",
            "{\"time\":300,\"type\":\"word\",\"value\":\"a\"}\n{\"time\":400,\"ty",
            "2:16: error: ", "expected the closing '\"' of the string, found the end of the line"},
        BadFile{"polly_overlong", "polly",
                "{\"time\":0,\"type\":\"word\",\"value\":\"a\"}\n"
                "{\"time\":9000,\"type\":\"word\",\"value\":\"b\"}\n"
                "{\"time\":9100,\"type\":\"viseme\",\"value\":\"sil\"}\n",
                "1:34: error: ", "expected 'a' to last at most 5 s, found 9 s"},
        // Azure events: 100 ns ticks
        BadFile{"azure_bad_json", "azure", "{\"AudioOffset\": 3000000, \"VisemeId\": }\n",
                "1:38: error: ", "expected a value, found '}'"},
        BadFile{"azure_missing_offset", "azure", "{\"VisemeId\": 21}\n",
                "1:16: error: ", "expected an \"AudioOffset\" member in this event, found none"},
        BadFile{"azure_neither", "azure", "{\"AudioOffset\": 0}\n", "1:18: error: ",
                "expected a \"VisemeId\" (a viseme event) or a \"Text\" (a word boundary)"},
        BadFile{"azure_id_range", "azure", "{\"AudioOffset\": 0, \"VisemeId\": 22}\n",
                "1:32: error: ", "expected \"VisemeId\" as a viseme ID from 0 to 21, found 22"},
        BadFile{"azure_id_negative", "azure", "{\"AudioOffset\": 0, \"viseme_id\": -1}\n",
                "1:33: error: ", "expected \"viseme_id\" as a viseme ID from 0 to 21, found -1"},
        BadFile{"azure_seconds", "azure",
                "{\"AudioOffset\": 0.3, \"Duration\": 2000000, \"Text\": \"a\"}\n",
                "1:17: error: ", "seconds or milliseconds? Azure writes 100 ns ticks"},
        BadFile{"azure_ms", "azure",
                "{\"AudioOffset\": 300, \"Duration\": 210, \"Text\": \"taai3\"}\n",
                "1:48: error: ", "as milliseconds it would last 0.21 s"},
        BadFile{"azure_missing_duration", "azure", "{\"AudioOffset\": 0, \"Text\": \"a\"}\n",
                "1:31: error: ", "expected a \"Duration\" member in the word boundary of 'a'"},
        BadFile{"azure_both_spellings", "azure",
                "{\"AudioOffset\": 0, \"audio_offset\": 0, \"VisemeId\": 1}\n", "1:20: error: ",
                "expected either \"AudioOffset\" or \"audio_offset\" in an event, found both"},
        BadFile{
            "azure_viseme_order", "azure",
            "{\"AudioOffset\": 500, \"VisemeId\": 1}\n{\"AudioOffset\": 400, \"VisemeId\": 2}\n",
            "2:1: error: ",
            "expected viseme events in time order, found an AudioOffset of 400 after 500 (line "
            "1)"},
        BadFile{"azure_word_overlap", "azure",
                "{\"AudioOffset\": 0, \"Duration\": 3000000, \"Text\": \"taai3\"}\n"
                "{\"AudioOffset\": 2000000, \"Duration\": 3000000, \"Text\": \"ping4\"}\n",
                "2:56: error: ", "overlapping"},
        BadFile{"azure_last_viseme", "azure",
                "{\"AudioOffset\": 0, \"VisemeId\": 0}\n{\"AudioOffset\": 500, \"VisemeId\": 21}\n",
                "2:34: error: ", "expected a later viseme event to tell where viseme 21 ends"},
        BadFile{"azure_empty", "azure", "\n",
                "1:1: error: ", "expected viseme or word boundary events, found none"},
        // the original system's list: milliseconds
        BadFile{"list_frames", "syllable-list", "taai 0 5 1 3 0 0 0.5 0\n",
                "1:8: error: ", "if these are frames at 25 fps it would be 200 ms"},
        BadFile{"list_truncated", "syllable-list", "taai 0 210 1 3 0 0 0.5 0\nping 0 230 0 4 0",
                "2:17: error: ", "found the end of the line after 6 (missing P)"},
        BadFile{"list_pa_range", "syllable-list", "taai 0 210 1 3 0 0 1.5 0\n",
                "1:20: error: ", "expected A as a number in [0, 1], found '1.5'"},
        BadFile{"list_pw_mismatch", "syllable-list",
                "taai 0 210 1 3 0 0 0.5 0\nping 0 230 0 4 0 1 0.5 0\n", "2:18: error: ",
                "expected P 0 as on the first syllable of this prosodic word (line 1)"},
        BadFile{"list_first_boundary", "syllable-list", "taai 0 210 0 3 0 0 0.5 0\n",
                "1:12: error: ", "expected pw_boundary 1 on the first syllable"},
        BadFile{"list_too_long", "syllable-list", "taai 0 21000 1 3 0 0 0.5 0\n",
                "1:1: error: ", "expected 'taai3' to last at most 5 s, found 21 s"},
        // Audacity (synth's reader) gets the shared plausibility checks too
        BadFile{"audacity_ms", "audacity", "0\t300\tsil\n300\t510\ttaai3\n",
                "2:9: error: ", "as milliseconds it would last 0.21 s"},
        // Found by tests/timing/property_test.cpp: an empty Audacity file read as empty timing
        BadFile{"audacity_empty", "audacity", "", "1:1: error: ",
                "expected 'start<TAB>end<TAB>label' lines (Audacity label, seconds), found none"},
        BadFile{"audacity_spectral_only", "audacity", "\\\t100\t200\n",
                "1:10: error: ", "found none"},
        // ... a lone 'sil' viseme gave a timing without segments
        BadFile{"polly_lone_sil", "polly", "{\"time\":0,\"type\":\"viseme\",\"value\":\"sil\"}\n",
                "1:41: error: ", "found only 'sil' visemes at 0 ms"},
        // ... 17-digit milliseconds overflowed 64 bits when converted to 100 ns
        BadFile{"polly_huge_time", "polly",
                "{\"time\":99999999999999999,\"type\":\"word\",\"value\":\"a\"}\n",
                "1:9: error: ", "expected \"time\" as whole milliseconds >= 0"},
        // ... times of thousands of years overflowed the frame arithmetic; durations added up
        // past 64 bits
        BadFile{"audacity_past_latest", "audacity", "0\t99999999999\tsil\n", "1:15: error: ",
                "expected times up to 86400 s, found 'sil' ending at 99999999999 s"},
        BadFile{"htk_past_latest", "htk", "0 99999999999999999 sil\n",
                "1:21: error: ", "expected times up to 86400 s"},
        BadFile{"pho_past_latest", "pho", "_ 50000000\n_ 50000000\n",
                "2:3: error: ", "expected times up to 86400 s, found '_' ending at 100000 s"},
        BadFile{"list_past_latest", "syllable-list", "taai 99999999999 210 1 3 0 0 0.5 0\n",
                "1:6: error: ", "expected times up to 86400 s"}),
    [](const auto& test) { return std::string(test.param.name); });

// A speech mark with 100,000 extra keys, hexadecimal numbers (a 1 MB line, within the 1 MiB
// a line may take): each key is checked against the others by hash. Comparing each with every
// earlier one took 20 s of CPU (the line in a Polly file, read by fapgen synth); now 0.1 s.
std::string polly_mark_with_keys(std::size_t extra, bool repeat_last) {
    std::string line = "{\"time\":0,\"type\":\"word\",\"value\":\"taai3\"";
    for (std::size_t k = 0; k < extra; ++k)
        line += fmt::format(",\"{:x}\":1", repeat_last && k + 1 == extra ? 0 : k);
    line += "}\n";
    return line;
}

TEST(PollyKeys, AHundredThousandKeysOnOneLineRead) {
    const std::string marks = polly_mark_with_keys(100'000, false) +
                              "{\"time\":400,\"type\":\"word\",\"value\":\"ping4\"}\n"
                              "{\"time\":800,\"type\":\"viseme\",\"value\":\"sil\"}\n";
    const Timing t = read_text(marks, "keys.marks", std::string_view("polly"));
    EXPECT_EQ(spans(t, false),
              (std::vector<Span>{{0, 4'000'000, "taai3"}, {4'000'000, 8'000'000, "ping4"}}));
}

TEST(PollyKeys, ARepeatedKeyAmongAHundredThousandIsFoundWhereItRepeats) {
    const std::string line = polly_mark_with_keys(100'000, true);
    // The repeated key "0" is the last one.
    const std::size_t column = line.rfind("\"0\"") + 1;
    const std::string rendered =
        error_of([&] { read_text(line, "keys.marks", std::string_view("polly")); });
    EXPECT_EQ(rendered.rfind("keys.marks:1:" + std::to_string(column) + ": error: ", 0), 0u)
        << rendered.substr(0, 200);
    EXPECT_NE(rendered.find("expected each key once, found \"0\" again"), std::string::npos)
        << rendered.substr(0, 200);
}

} // namespace
} // namespace fapgen::synth::testing
