// The model file: its TOML layout, round trips, ranges, and where each kind of problem is
// reported (code, line and byte column).
#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/synth/settings.hpp"
#include "mutation.hpp"

#include <gtest/gtest.h>
#include <set>
#include <sstream>

namespace fapgen::synth {
namespace {

// The problem reading `text` reports; fails the test when there is none.
Diagnostic problem_of(const std::string& text, const ModelSettings& base = {}) {
    try {
        read_model_text(text, "m.toml", base);
    } catch (const Error& e) {
        return e.diagnostic();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return {};
}

void expect_problem(const std::string& text, std::string_view code, std::size_t line,
                    std::size_t column, std::string_view part = {}) {
    Diagnostic d = problem_of(text);
    EXPECT_EQ(d.code, code) << render(d);
    EXPECT_EQ(d.where.file, "m.toml");
    EXPECT_EQ(d.where.line, line) << render(d);
    EXPECT_EQ(d.where.column, column) << render(d);
    EXPECT_NE(d.message.find(part), std::string::npos)
        << "expected '" << part << "' in " << render(d);
    EXPECT_TRUE(d.message.starts_with("expected ")) << render(d);
}

// The printed value of one row: the text after "name = " on its line in its table.
std::string printed_value(const std::string& file, const SettingInfo& row) {
    std::size_t table = file.find("\n[" + row.table + "]\n");
    EXPECT_NE(table, std::string::npos) << row.table;
    std::size_t line = file.find("\n" + row.name + " = ", table + 1);
    EXPECT_NE(line, std::string::npos) << row.key();
    std::size_t value = line + row.name.size() + 4;
    std::size_t comment = file.find(" # ", value);
    std::string text = file.substr(value, comment - value);
    return text.substr(0, text.find_last_not_of(' ') + 1);
}

// Settings that differ from the defaults in every row and still agree with each other.
ModelSettings changed_settings() {
    ModelSettings s;
    s.nominal_syllable = 1'234'567; // 0.1234567 s
    s.stress_lexicon = {"好", "太\"多\"", "非常非常"};
    s.seed = 9'000'000'000'000'000'000ULL;
    s.gain_au_per_face_height = 12'345.5;
    s.interpolation_power = 3.25;
    s.falling_tones_yue = "46";
    s.falling_tones_cmn = "34";
    s.points = {{
        {0.1, 0.2, 0.01, 0.02, -0.1},
        {0.3, 0.4, 0.03, 0.04, 0.2},
        {0.5, 0.6, 0.05, 0.06, -0.3},
        {0.7, 0.8, 0.07, 0.5, 0.5},
    }};
    s.random_amp_min = 0.002;
    s.random_amp_max = 0.3;
    s.random_avg = 0.01;
    s.blend_slope_limit = 0.75;
    s.blend_peak_margin = 0.05;
    // The lips: every number moved, the relations kept (long frames >= frames, the
    // triphthong's shares adding up to 1, min scale <= max scale).
    for (lips::LipTargets& t : s.lips.targets) {
        t.open_jaw += 3;
        t.lower_t_midlip -= 2;
        t.raise_b_midlip += 5;
        t.stretch_cornerlip += 1;
        t.raise_cornerlip += 4;
        t.push_b_lip -= 6;
        t.push_t_lip += 7;
    }
    for (lips::ClassDominance& c : s.lips.dominance)
        for (lips::Dominance& d : c) {
            d.alpha *= 1.5;
            d.theta_before += 1;
            d.theta_after += 2;
        }
    s.lips.dominance_exponent = 1.5;
    s.lips.window = 250 * kTicksPerMillisecond;
    s.lips.closure_margin = 25;
    s.lips.closure_frames = 2;
    s.lips.long_closure_frames = 3;
    s.lips.long_closure_min = 75 * kTicksPerMillisecond;
    s.lips.final_closure_hold_frames = 2;
    s.lips.labiodental_push_b_max = -90;
    s.lips.closed_pause_min_frames = 4;
    s.lips.lead_frames = 0.5;
    s.lips.outer_lower_lip_share = 0.6;
    s.lips.vowel_apex_share = 0.9;
    lips::SyllableSplitSettings& x = s.syllable_split;
    for (double* ms : {&x.unaspirated_stop_ms, &x.aspirated_stop_ms, &x.nasal_ms, &x.lateral_ms,
                       &x.fricative_ms, &x.retroflex_r_ms, &x.unaspirated_affricate_ms,
                       &x.aspirated_affricate_ms, &x.glide_ms, &x.labialisation_ms})
        *ms += 5;
    x.reference_syllable_ms = 200;
    x.min_scale = 0.5;
    x.max_scale = 1.5;
    x.max_initial_share = 0.35;
    x.bilabial_min_frames = 2;
    x.coda_share = 0.3;
    x.stop_coda_share = 0.25;
    x.medial_share = 0.2;
    x.diphthong_first_share = 0.55;
    x.triphthong_shares = {0.3, 0.5, 0.2};
    // The living face's: every one moved within its range.
    s.blink = {15, 30, 0.25, 300, 1200, 0.75, 120, 700, 90, 50, 0.45, 0.95, 0.2};
    s.brows = {0.5, 0.8, 0.4, 120, 300, 50, 150, 0.95, 0.85, 0.65};
    return s;
}

TEST(Settings, FileHasTheTomlLayout) {
    std::string file = format_model_file(ModelSettings{});
    std::vector<std::string> tables;
    for (std::size_t at = file.find("\n["); at != std::string::npos; at = file.find("\n[", at + 1))
        tables.push_back(file.substr(at + 1, file.find('\n', at + 1) - at - 1));
    std::vector<std::string> expected{
        "[timing]",      "[annotation]",  "[rng]",         "[head]",        "[head.point1]",
        "[head.point2]", "[head.point3]", "[head.point4]", "[head.random]", "[head.blend]"};
    for (std::string v :
         {"sil", "pbm", "fv", "th", "td", "kg", "ch", "sz", "nl", "r", "aa", "e", "i", "o", "u"})
        expected.push_back("[lips.targets." + v + "]");
    expected.push_back("[lips.dominance]");
    for (std::string c : {"pause", "vowel", "rounded", "bilabial", "labiodental", "postalveolar",
                          "sibilant", "tongue", "glottal"})
        for (std::string g : {"opening", "width", "protrusion", "corners"})
            expected.push_back("[lips.dominance." + c + "." + g + "]");
    for (std::string t :
         {"closure", "labiodental", "pause", "lead", "vowel", "outer_lower_lip", "split"})
        expected.push_back("[lips." + t + "]");
    expected.push_back("[blink]");
    expected.push_back("[brows]");
    EXPECT_EQ(tables, expected);
    for (std::string line :
         {"\nnominal_syllable = 0.2 ",
          "\nstress_lexicon = [\"最\", \"極\", \"极\", \"很\", \"非常\"] ", "\nseed = 1 ",
          "\ngain_au_per_face_height = 50000 ", "\ninterpolation_power = 2 ",
          "\nfalling_tones_yue = \"4\" ", "\nfalling_tones_cmn = \"4\" ", "\navg = -0.012 ",
          "\npeak_margin = 0.001 "})
        EXPECT_NE(file.find(line), std::string::npos) << line;
    // Comments line up within a table: every '#' of [head.point1] in one column.
    std::size_t start = file.find("[head.point1]\n") + 14;
    std::set<std::size_t> columns;
    for (std::size_t at = start; at < file.find("\n\n", start); at = file.find('\n', at) + 1)
        columns.insert(file.find(" # ", at) - at);
    EXPECT_EQ(columns.size(), 1u);
}

TEST(Settings, DefaultsRoundTrip) {
    EXPECT_EQ(read_model_text(format_model_file(ModelSettings{}), "m.toml"), ModelSettings{});
    EXPECT_EQ(read_model_text("", "m.toml"), ModelSettings{});
    EXPECT_EQ(read_model_text("# only a comment\n", "m.toml"), ModelSettings{});
}

TEST(Settings, ChangedSettingsRoundTrip) {
    ModelSettings changed = changed_settings();
    for (const SettingInfo& row : setting_table())
        EXPECT_NE(row.get(changed), row.get(ModelSettings{})) << row.key();
    std::string file = format_model_file(changed);
    EXPECT_EQ(read_model_text(file, "m.toml"), changed);
    std::istringstream in(file);
    EXPECT_EQ(read_model_file(in, "m.toml"), changed);
    EXPECT_NE(file.find("\nseed = 9000000000000000000 "), std::string::npos);
    EXPECT_NE(file.find("\nnominal_syllable = 0.1234567 "), std::string::npos);
    EXPECT_NE(file.find("\nstress_lexicon = [\"好\", \"太\\\"多\\\"\", \"非常非常\"] "),
              std::string::npos);
}

TEST(Settings, DottedKeysAndInlineTablesReadAsTables) {
    ModelSettings s = read_model_text("annotation = { stress_lexicon = [\"好\"] }\n"
                                      "[head]\n"
                                      "point3 = { avg = 0.25, pleasure = 0.75 }\n"
                                      "blend.peak_margin = 0.002\n"
                                      "point2.amp_max = 0.09\n",
                                      "m.toml");
    ModelSettings expected;
    expected.stress_lexicon = {"好"};
    expected.points[2].avg = 0.25;
    expected.points[2].pleasure = 0.75;
    expected.blend_peak_margin = 0.002;
    expected.points[1].amp_max = 0.09;
    EXPECT_EQ(s, expected);
    s = read_model_text("head.point2.amp_max = 0.09\n[rng]\nseed = 4\n", "m.toml");
    EXPECT_EQ(s.points[1].amp_max, 0.09);
    EXPECT_EQ(s.seed, 4u);
    // TOML: a table made by a dotted key cannot be given a [header] later.
    expect_problem("head.point2.amp_max = 0.09\n[head]\n", "duplicate-setting", 2, 2,
                   "found [head] again (first at line 1)");
}

TEST(Settings, EveryPrintedValueReadsBackAlone) {
    for (const ModelSettings& settings : {ModelSettings{}, changed_settings()}) {
        std::string file = format_model_file(settings);
        for (const SettingInfo& row : setting_table()) {
            std::string one =
                fmt::format("[{}]\n{} = {}\n", row.table, row.name, printed_value(file, row));
            // Alone, a changed Amp bound may disagree with the default other end: read it over
            // the settings it came from.
            ModelSettings read = read_model_text(one, "m.toml", settings);
            EXPECT_EQ(row.get(read), row.get(settings)) << one;
            EXPECT_EQ(read, settings) << one;
        }
    }
}

TEST(Settings, TableRowsAreComplete) {
    std::set<std::string> keys;
    std::vector<std::string> tables;
    for (const SettingInfo& row : setting_table()) {
        EXPECT_TRUE(keys.insert(row.key()).second) << "twice: " << row.key();
        EXPECT_FALSE(row.source.empty()) << row.key();
        // Bare TOML keys, so that the file needs no quoting.
        for (char c : row.table + row.name)
            EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')
                << row.key();
        // Each table's rows together: a table printed twice would be a TOML error.
        if (tables.empty() || tables.back() != row.table) {
            EXPECT_EQ(std::count(tables.begin(), tables.end(), row.table), 0) << row.table;
            tables.push_back(row.table);
        }
        bool numeric = row.kind == SettingKind::number || row.kind == SettingKind::whole_number;
        EXPECT_EQ(row.range.has_value(), numeric) << row.key();
        if (row.range) {
            EXPECT_FALSE(row.range->reason.empty()) << row.key();
        }
        EXPECT_EQ(check_setting_value(row, row.get(ModelSettings{})), std::nullopt) << row.key();
        EXPECT_EQ(find_setting(row.key()), &row);
    }
    // Every member of ModelSettings: the head's, then the lips' targets (15 visemes x 7),
    // dominance (exponent, window; 9 classes x 4 groups x 3), rules (10) and split (22), the
    // blinks' (13) and the brows' (10).
    EXPECT_EQ(keys.size(),
              1u + 1 + 1 + 4 + 4 * 5 + 3 + 2 + 15 * 7 + 2 + 9 * 4 * 3 + 10 + 22 + 13 + 10);
    EXPECT_TRUE(is_setting_table("head"));
    EXPECT_TRUE(is_setting_table("head.point4"));
    EXPECT_FALSE(is_setting_table("head.point5"));
    EXPECT_FALSE(is_setting_table("hea"));
    EXPECT_EQ(find_setting("point1.amp_min"), nullptr);
}

TEST(Settings, RangesAreTheDocumentedOnes) {
    auto range = [](std::string_view key) { return find_setting(key)->range->text(); };
    EXPECT_EQ(range("timing.nominal_syllable"), "(0, 10] s");
    EXPECT_EQ(range("rng.seed"), "[0, 9223372036854775808)");
    EXPECT_EQ(range("head.gain_au_per_face_height"), "(0, 1000000] AU per face height");
    EXPECT_EQ(range("head.interpolation_power"), "(0, 16]");
    EXPECT_EQ(range("head.point3.pleasure"), "[0, 1]");
    EXPECT_EQ(range("head.point3.arousal"), "[0, 1]");
    EXPECT_EQ(range("head.point2.amp_min"), "[0, 0.5] face heights");
    EXPECT_EQ(range("head.random.amp_max"), "[0, 0.5] face heights");
    EXPECT_EQ(range("head.point4.avg"), "[-0.5, 0.5] face heights");
    EXPECT_EQ(range("head.blend.slope_limit"), "(0, 1]");
    EXPECT_EQ(range("head.blend.peak_margin"), "[0, 0.05] face heights");
    const SettingRange& power = *find_setting("head.interpolation_power")->range;
    EXPECT_FALSE(power.contains(0));
    EXPECT_TRUE(power.contains(16));
    EXPECT_FALSE(power.contains(16.000001));
    EXPECT_FALSE(power.contains(std::nan("")));
    // The ranges alone keep head_pitch within the 32-bit integers players read.
    double amp = find_setting("head.point1.amp_max")->range->high;
    double avg = std::max(-find_setting("head.point1.avg")->range->low,
                          find_setting("head.point1.avg")->range->high);
    double gain = find_setting("head.gain_au_per_face_height")->range->high;
    EXPECT_LE((amp + avg) * gain, 2147483647.0);
}

TEST(Settings, CheckSettingsNamesTheKeysInvolved) {
    EXPECT_EQ(check_settings(ModelSettings{}), std::nullopt);
    ModelSettings swapped;
    swapped.points[1].amp_min = 0.2;
    auto problem = check_settings(swapped);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->keys,
              (std::vector<std::string>{"head.point2.amp_max", "head.point2.amp_min"}));
    ModelSettings power;
    power.interpolation_power = 2000;
    problem = check_settings(power);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->keys, std::vector<std::string>{"head.interpolation_power"});
    ModelSettings seed;
    seed.seed = ~0ULL;
    problem = check_settings(seed);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->keys, std::vector<std::string>{"rng.seed"});
    ModelSettings tones;
    tones.falling_tones_cmn = "6"; // Pinyin has tones 1-5
    problem = check_settings(tones);
    ASSERT_TRUE(problem);
    EXPECT_EQ(problem->keys, std::vector<std::string>{"head.falling_tones_cmn"});
}

TEST(Settings, SyntaxErrorsAtTheirPlace) {
    expect_problem("[timing]\nnominal_syllable = 0.2\n[head.point1\namp_min = 0.03\n",
                   "model-syntax", 3, 13, "expected ']'");
    expect_problem("[head]\ninterpolation_power = \n", "model-syntax", 2, 23);
    // Columns count bytes: the 最 before the error takes three.
    expect_problem("[annotation]\nstress_lexicon = [\"最\" \"極\"]\n", "model-syntax", 2, 25,
                   "in the array");
    expect_problem("[head]\r\nfalling_tones_yue = '4' x\r\n", "model-syntax", 2, 25);
}

TEST(Settings, EncodingErrorsAtTheBadByte) {
    expect_problem("[head]\nfalling_tones_yue = \"\xff\"\n", "model-encoding", 2, 22, "0xFF");
    expect_problem("# 最\xe6\x9c\n", "model-encoding", 1, 6, "0xE6");
    expect_problem("[head]\nfalling_tones_yue = \"\xed\xa0\x80\"\n", "model-encoding", 2, 22);
    // A byte-order mark is not part of the first line.
    EXPECT_EQ(read_model_text("\xEF\xBB\xBF[rng]\nseed = 5\n", "m.toml").seed, 5u);
    expect_problem("\xEF\xBB\xBF[rng]\nseed = x\n", "model-syntax", 2, 8);
}

TEST(Settings, DuplicateKeysAtTheSecond) {
    expect_problem("[head]\ninterpolation_power = 2\n\ninterpolation_power = 3\n",
                   "duplicate-setting", 4, 1,
                   "expected each key once, found 'interpolation_power' again (first at line 2)");
    expect_problem("head.point1.amp_min = 0.03\nhead.point1.amp_min = 0.04\n", "duplicate-setting",
                   2, 1, "(first at line 1)");
    expect_problem("[head]\npoint4 = { avg = 0.1, avg = 0.2 }\n", "duplicate-setting", 2, 23,
                   "found 'avg' again (first at line 2)");
}

TEST(Settings, RedefinedTablesAtTheSecond) {
    expect_problem("[head]\ngain_au_per_face_height = 1\n\n[rng]\nseed = 2\n[head]\n",
                   "duplicate-setting", 6, 2,
                   "expected each table once, found [head] again (first at line 1)");
    expect_problem("[head.point1]\namp_min = 0.03\n[head]\npoint1.amp_max = 0.04\n",
                   "duplicate-setting", 4, 1, "[head.point1] extended again");
    expect_problem("[head]\npoint2 = { avg = 0.1 }\n[head.point2]\n", "duplicate-setting", 3, 2,
                   "(first at line 2)");
}

TEST(Settings, UnknownTablesAndKeysAtTheKey) {
    expect_problem("[head.point5]\namp_min = 0.1\n", "unknown-setting", 1, 7,
                   "found [head.point5]; did you mean [head.point");
    expect_problem("[eyes]\n", "unknown-setting", 1, 2, "the tables are [timing], ");
    expect_problem("[lips.targets.ah]\nopen_jaw = 1\n", "unknown-setting", 1, 15,
                   "found [lips.targets.ah]; did you mean [lips.targets.");
    expect_problem("[head.blend]\nslope_limt = 0.5\n", "unknown-setting", 2, 1,
                   "found 'head.blend.slope_limt'; did you mean 'head.blend.slope_limit'?");
    expect_problem("[head]\ngain = 3\n", "unknown-setting", 2, 1,
                   "did you mean 'head.gain_au_per_face_height'?");
    expect_problem("[rng]\nseed = 1\n\n[timing]\n  \"最\" = 1\n", "unknown-setting", 5, 3);
    // No far-fetched suggestion.
    Diagnostic far = problem_of("[head.point1]\nk0 = 1\n");
    EXPECT_EQ(far.message.find("did you mean"), std::string::npos) << render(far);
}

TEST(Settings, WrongTypesAtTheValue) {
    expect_problem("[rng]\nseed = \"7\"\n", "setting-type", 2, 8,
                   "expected a whole number (a TOML integer such as 7) for rng.seed, found a "
                   "string \"7\"");
    // Whole numbers take TOML integers only; numbers take integers too.
    expect_problem("[rng]\nseed = 1.0\n", "setting-type", 2, 8, "found a float 1.0");
    EXPECT_EQ(
        read_model_text("[head]\ngain_au_per_face_height = 4\n", "m.toml").gain_au_per_face_height,
        4.0);
    expect_problem("[annotation]\nstress_lexicon = \"最\"\n", "setting-type", 2, 18,
                   "expected a list of strings");
    expect_problem("[annotation]\nstress_lexicon = [\"最\", 3]\n", "setting-type", 2, 26,
                   "expected a string for annotation.stress_lexicon, found an integer 3");
    expect_problem("[head]\nfalling_tones_yue = 4\n", "setting-type", 2, 21, "expected a string");
    expect_problem("[head]\npoint1 = true\n", "setting-type", 2, 10,
                   "expected the table [head.point1], found a boolean true");
    expect_problem("[[head.point1]]\n", "setting-type", 1, 1);
}

TEST(Settings, OutOfRangeAtTheValue) {
    expect_problem("[head]\ninterpolation_power = 2000\n", "setting-range", 2, 23,
                   "expected head.interpolation_power in (0, 16]");
    expect_problem("[head.blend]\npeak_margin = 99999999999\n", "setting-range", 2, 15,
                   "in [0, 0.05] face heights");
    expect_problem("[head]\ngain_au_per_face_height = 0\n", "setting-range", 2, 27,
                   "(0, 1000000] AU per face height");
    expect_problem("[head.point2]\npleasure = -0.1\n", "setting-range", 2, 12, "[0, 1]");
    expect_problem("[head.random]\navg = nan\n", "setting-range", 2, 7, "found nan");
    expect_problem("[timing]\nnominal_syllable = 10.5\n", "setting-range", 2, 20, "(0, 10] s");
    expect_problem("[rng]\nseed = -1\n", "setting-range", 2, 8);
    // Of several problems, the first in the file.
    expect_problem("[head.blend]\nslope_limit = 2\n[head]\ninterpolation_power = 0\n",
                   "setting-range", 2, 15, "head.blend.slope_limit");
}

TEST(Settings, BadContentAtTheValueOrItem) {
    expect_problem("[head]\nfalling_tones_cmn = \"46\"\n", "bad-setting", 2, 21,
                   "expected Pinyin tone digits (12345), found \"46\"");
    // The caret on the item: "最" takes three bytes.
    expect_problem("[annotation]\nstress_lexicon = [\"最\", \"\"]\n", "bad-setting", 2, 26,
                   "expected a word of one or more characters");
    expect_problem("[timing]\nnominal_syllable = 0.00000001\n", "bad-setting", 2, 20, "100 ns");
}

TEST(Settings, ConflictsAtAKeyTheFileSets) {
    // With a default: at the key the file sets, naming the default.
    expect_problem("[head.point1]\namp_min = 0.06\n", "setting-conflict", 2, 1,
                   "expected head.point1.amp_min <= head.point1.amp_max, found 0.06 > 0.053 "
                   "(head.point1.amp_max not set in this file)");
    expect_problem("[head.random]\n\namp_max = 0.01\n", "setting-conflict", 3, 1,
                   "head.random.amp_min");
    // (0,0.5) is point2's default: point1 may not take it.
    expect_problem("[head.point1]\npleasure = 0\narousal = 0.5\n", "setting-conflict", 3, 1,
                   "head.point1 does not already give");
    // Both in the file: at the high end.
    expect_problem("[head.point3]\namp_max = 0.08\namp_min = 0.09\n", "setting-conflict", 2, 1,
                   "found 0.09 > 0.08");
    Diagnostic both = problem_of("[head.point3]\namp_max = 0.08\namp_min = 0.09\n");
    EXPECT_EQ(both.message.find("not set in this file"), std::string::npos) << render(both);
    // With a dotted key: at that key.
    expect_problem("# mine\n\nhead.point2.arousal = 0\n[rng]\nseed = 2\n", "setting-conflict", 3,
                   1);
    // A key after [rng] is rng's.
    expect_problem("[rng]\nseed = 2\nhead.point2.arousal = 0\n", "unknown-setting", 3, 1,
                   "found [rng.head]");
}

TEST(Settings, LipSettingsAreReadAndCheckedAtTheirPlace) {
    ModelSettings s = read_model_text("[lips.targets.aa]\nopen_jaw = 200\n"
                                      "[lips.dominance.bilabial.opening]\nalpha = 4\n"
                                      "[lips.closure]\nmargin = 30\nlong_min = 80\n"
                                      "[lips.split]\nnasal_ms = 75\n",
                                      "m.toml");
    ModelSettings expected;
    expected.lips.targets[static_cast<std::size_t>(lips::Viseme::aa)].open_jaw = 200;
    expected.lips.dominance[static_cast<std::size_t>(lips::PhoneClass::bilabial)][0].alpha = 4;
    expected.lips.closure_margin = 30;
    expected.lips.long_closure_min = 80 * kTicksPerMillisecond;
    expected.syllable_split.nasal_ms = 75;
    EXPECT_EQ(s, expected);
    // A bad value, at the value; a whole number where one is needed.
    expect_problem("[lips.targets.aa]\nopen_jaw = 5000\n", "setting-range", 2, 12,
                   "expected lips.targets.aa.open_jaw in [-1000, 1000] MNS");
    expect_problem("[lips.dominance.vowel.width]\nalpha = 0\n", "setting-range", 2, 9,
                   "expected lips.dominance.vowel.width.alpha in (0, 1000]");
    expect_problem("[lips.closure]\nframes = 1.5\n", "setting-type", 2, 10,
                   "expected a whole number");
    expect_problem("[lips.lead]\nframes = 2\n", "setting-range", 2, 10,
                   "expected lips.lead.frames in [0, 1] frames");
    // Relations: at the key the file sets, against a default or within the file.
    expect_problem("[lips.closure]\nframes = 3\n", "setting-conflict", 2, 1,
                   "expected lips.closure.long_frames >= lips.closure.frames, found 2 < 3");
    expect_problem("[lips.closure]\nlong_frames = 1\nframes = 2\n", "setting-conflict", 2, 1,
                   "found 1 < 2");
    expect_problem("[lips.split]\n\ntriphthong_medial_share = 0.5\n", "setting-conflict", 3, 1,
                   "expected the triphthong shares to add up to 1, found 1.25");
    expect_problem("[lips.split]\nmin_scale = 2\n", "setting-conflict", 2, 1,
                   "expected lips.split.min_scale <= lips.split.max_scale, found 2 > 1.2");
}

TEST(Settings, ConflictsTheFileHasNoPartInAtItsFirstLine) {
    ModelSettings base;
    base.points[0].amp_min = 0.2; // above its amp_max
    Diagnostic d = problem_of("[rng]\nseed = 3\n", base);
    EXPECT_EQ(d.code, "setting-conflict");
    EXPECT_EQ(d.where.line, 1u);
    EXPECT_EQ(d.where.column, 1u);
    EXPECT_NE(d.message.find("this file sets none of head.point1.amp_max, head.point1.amp_min"),
              std::string::npos)
        << render(d);
    // Setting the one that fixes it is fine.
    EXPECT_EQ(read_model_text("[head.point1]\namp_min = 0.01\n", "m.toml", base).points[0].amp_min,
              0.01);
}

TEST(Settings, OldIniFileGetsOneMessage) {
    // As fapgen 0.1 wrote it: not TOML (unquoted strings).
    expect_problem("# model\n[timing]\nnominal_syllable = 0.2\n\n[stress]\nlexicon = 最 極\n",
                   "model-old-format", 5, 2,
                   "expected a TOML model file, found the INI section [stress] of fapgen 0.1");
    Diagnostic d = problem_of("[stress]\nlexicon = 最 極\n");
    EXPECT_NE(d.message.find("stress.lexicon is now annotation.stress_lexicon"), std::string::npos)
        << render(d);
    EXPECT_NE(d.message.find("`fapgen model`"), std::string::npos) << render(d);
    // Numbers only: it parses as TOML, and is still the old file.
    expect_problem("[point1]\namp_min = 0.03\n", "model-old-format", 1, 2,
                   "[point1] is now [head.point1]");
    expect_problem("[gain]\nau_per_face_height = 4\n", "model-old-format", 1, 2,
                   "gain.au_per_face_height is now head.gain_au_per_face_height");
    expect_problem("[rng]\nseed = 1\n[tones]\nyue_falling = 4 6\n", "model-old-format", 3, 2,
                   "tones.yue_falling is now head.falling_tones_yue");
    expect_problem("interpolation.power = 3\n", "model-old-format", 1, 1,
                   "interpolation.power is now head.interpolation_power");
    // A repeated old section is the old file too, not a redefined table.
    expect_problem("[blend]\nslope_limit = 1\n[blend]\n", "model-old-format", 1, 2,
                   "head.blend.slope_limit");
    // [timing] and [rng] kept their form: such a file reads as it did.
    EXPECT_EQ(read_model_text("[timing]\nnominal_syllable = 0.3\n[rng]\nseed = 8\n", "m.toml")
                  .nominal_syllable,
              3 * kTicksPerSecond / 10);
}

TEST(Settings, KeysNestedBeyondTheBoundRefused) {
    std::string parts = "a";
    for (int i = 0; i < 40; ++i)
        parts += ".a";
    // "[a" then ".a" pairs: the 33rd dot is at byte 2 + 2 * 32 + 1.
    expect_problem("[" + parts + "]\n", "model-too-deep", 1, 67, "at most 33 dotted parts");
    expect_problem("# x\n" + parts + " = 1\n", "model-too-deep", 2, 66);
    expect_problem("x = { " + parts + " = 1 }\n", "model-too-deep", 1, 72);
    // Dots in strings and numbers are not keys.
    std::string dots(200, '.');
    EXPECT_EQ(read_model_text("[annotation]\nstress_lexicon = [\"" + dots + "\", '" + dots +
                                  "']\n[head]\ninterpolation_power = 1.5 # " + dots + "\n",
                              "m.toml")
                  .stress_lexicon,
              (std::vector<std::string>{dots, dots}));
}

TEST(Settings, OversizedFileRefusedWithItsName) {
    std::string big(kMaxModelFileBytes + 1, '#');
    Diagnostic d = problem_of(big);
    EXPECT_EQ(d.code, "model-too-large");
    EXPECT_EQ(d.where.file, "m.toml");
    EXPECT_EQ(d.where.line, 0u);
    std::istringstream in(big + std::string(1000, '#'));
    try {
        read_model_file(in, "big.toml");
        ADD_FAILURE() << "no error for a large stream";
    } catch (const Error& e) {
        EXPECT_EQ(e.diagnostic().code, "model-too-large");
        EXPECT_EQ(fmt::format("{}", e.diagnostic()).rfind("big.toml: error: expected", 0), 0u);
    }
    // Exactly the limit is read: one long comment.
    std::istringstream limit(std::string(kMaxModelFileBytes, '#'));
    EXPECT_EQ(read_model_file(limit, "limit.toml"), ModelSettings{});
}

// Mutated model files: each either reads (and then round-trips) or is one located error.
TEST(Settings, MutatedFilesReadOrFailAtAPlaceInTheFile) {
    const std::set<std::string> codes{"model-syntax",    "model-encoding",    "model-old-format",
                                      "model-too-deep",  "duplicate-setting", "unknown-setting",
                                      "setting-type",    "setting-range",     "bad-setting",
                                      "setting-conflict"};
    test::MutationTokens tokens{{"[",
                                 "]",
                                 "[[",
                                 "=",
                                 "\"",
                                 "'",
                                 ".",
                                 "#",
                                 "\n",
                                 "\r\n",
                                 "{",
                                 "}",
                                 ",",
                                 "最",
                                 "\xff",
                                 "\xe6\x9c",
                                 "[head]",
                                 "[point1]",
                                 "[head.point1]",
                                 "amp_min = 0.2\n",
                                 "x.y = 1\n",
                                 "\"\"\"",
                                 "\t",
                                 " = 1\n"},
                                {"-1", "0", "-0", "1.0", "16", "2000", "1e308",
                                 "99999999999999999999", "nan", "inf", "0.5", "0x10"}};
    std::mt19937_64 rng(20261216);
    std::size_t read = 0, failed = 0;
    for (const ModelSettings& settings : {ModelSettings{}, changed_settings()}) {
        const std::string file = format_model_file(settings);
        for (int i = 0; i < 1500; ++i) {
            std::string text = test::mutate(file, rng, tokens);
            try {
                ModelSettings s = read_model_text(text, "m.toml");
                EXPECT_EQ(check_settings(s), std::nullopt) << text;
                EXPECT_EQ(read_model_text(format_model_file(s), "m.toml"), s) << text;
                ++read;
            } catch (const Error& e) {
                const Diagnostic& d = e.diagnostic();
                ++failed;
                EXPECT_TRUE(codes.contains(d.code)) << render(d);
                EXPECT_TRUE(d.message.starts_with("expected ")) << render(d);
                std::vector<std::string> lines = test::split_lines(text);
                ASSERT_GE(d.where.line, 1u) << render(d);
                ASSERT_LE(d.where.line, lines.size() + 1) << render(d);
                std::string line = d.where.line <= lines.size() ? lines[d.where.line - 1] : "";
                while (!line.empty() && (line.back() == '\n' || line.back() == '\r'))
                    line.pop_back();
                if (d.where.line == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);
                EXPECT_EQ(d.source_line, line) << render(d);
                EXPECT_GE(d.where.column, 1u) << render(d);
                EXPECT_LE(d.where.column, line.size() + 1) << render(d);
            }
        }
    }
    // Both outcomes are exercised.
    EXPECT_GT(read, 100u);
    EXPECT_GT(failed, 100u);
}

} // namespace
} // namespace fapgen::synth
