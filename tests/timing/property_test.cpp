// No byte sequence crashes the text readers of the synthesiser or makes them hang: the nine
// timing formats (detected and forced), the .pw annotation in both languages, phone grouping
// and the whole `fapgen synth` pipeline either succeed or throw fapgen::Error with a real
// location in the file they read. Seeds are the sample files and generated utterances;
// mutations are random bytes, edits, line shuffles, extreme numbers, UTF-8 junk and UTF-16
// byte-order marks. Fixed seeds; FAPGEN_PROPERTY_SEED and FAPGEN_PROPERTY_SCALE (a multiplier
// on the iteration counts) run it longer or elsewhere.
#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/phone_grouping.hpp"
#include "fapgen/synth/pipeline.hpp"
#include "fapgen/synth/readings.hpp"
#include "fapgen/synth/timing.hpp"
#include "fapgen/synth/timing_input.hpp"
#include "mutation.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

namespace fapgen::synth {
namespace {

using test::pick;

std::uint64_t seed() {
    const char* s = std::getenv("FAPGEN_PROPERTY_SEED");
    return s ? std::strtoull(s, nullptr, 10) : 20240611u;
}

int scaled(int iterations) {
    const char* s = std::getenv("FAPGEN_PROPERTY_SCALE");
    const int scale = s ? std::max(1, std::atoi(s)) : 1;
    return iterations * scale;
}

const std::string kTimingName = "fuzz.timing";
const std::string kPwName = "fuzz.pw";

// Records a failure unless `e` is a well-formed error in one of `files`.
void check_error(const Error& e, std::initializer_list<std::string_view> files,
                 const std::string& input) {
    const Diagnostic& d = e.diagnostic();
    const std::string shown = fmt::format("{}\non:\n{}", render(d), input.substr(0, 300));
    EXPECT_EQ(d.severity, Severity::error) << shown;
    EXPECT_GE(d.where.line, 1u) << shown;
    EXPECT_GE(d.where.column, 1u) << shown;
    EXPECT_FALSE(d.code.empty()) << shown;
    EXPECT_FALSE(d.message.empty()) << shown;
    EXPECT_NE(std::find(files.begin(), files.end(), d.where.file), files.end()) << shown;
    EXPECT_FALSE(render(d).empty());
}

// A timing that parsed keeps the invariants the pipeline relies on.
void check_timing(const Timing& t, const std::string& input) {
    EXPECT_FALSE(t.segments.empty()) << t.format << ":\n" << input.substr(0, 300);
    const TimedSegment* previous = nullptr;
    for (const TimedSegment& s : t.segments) {
        EXPECT_GE(s.time.start, 0) << input.substr(0, 300);
        EXPECT_LE(s.time.start, s.time.end) << input.substr(0, 300);
        if (previous) {
            EXPECT_GE(s.time.start, previous->time.end) << input.substr(0, 300);
        }
        EXPECT_GE(s.where.line, 1u);
        EXPECT_GE(s.where.column, 1u);
        previous = &s;
    }
}

// Reads `input` as timing, detected or forced. Returns the timing when it parsed; records a
// failure on anything but a well-formed fapgen::Error.
std::optional<Timing> try_timing(const std::string& input,
                                 std::optional<std::string_view> format = {}) {
    try {
        std::istringstream in(input);
        Timing t = read_timing(in, kTimingName, format);
        check_timing(t, input);
        return t;
    } catch (const Error& e) {
        check_error(e, {kTimingName}, input);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "unexpected exception " << e.what() << " reading timing as "
                      << format.value_or("auto") << ":\n"
                      << input.substr(0, 300);
    }
    return std::nullopt;
}

std::optional<std::vector<ProsodicWord>> try_annotation(const std::string& input,
                                                        Language language) {
    try {
        std::istringstream in(input);
        std::vector<ProsodicWord> words = read_annotation(in, kPwName, language, ModelSettings{});
        for (const ProsodicWord& w : words) {
            EXPECT_FALSE(w.syllables.empty()) << input.substr(0, 300);
            EXPECT_GE(w.pleasure, 0);
            EXPECT_LE(w.pleasure, 1);
            EXPECT_GE(w.arousal, 0);
            EXPECT_LE(w.arousal, 1);
            for (const Syllable& s : w.syllables)
                EXPECT_GE(s.column, 1u);
            // The later passes over the PW's text must not throw what the reader did not.
            check_written_syllables(w, language);
            reading_choice_notes(w, language);
        }
        return words;
    } catch (const Error& e) {
        check_error(e, {kPwName}, input);
    } catch (const std::exception& e) {
        ADD_FAILURE() << "unexpected exception " << e.what() << " reading .pw:\n"
                      << input.substr(0, 300);
    }
    return std::nullopt;
}

// ------------------------------------------------------------------------------ generation

const std::vector<std::string> kYue{"taai3", "ping4", "saan1", "ding2", "si6",   "hoeng1",
                                    "gong2", "zeoi3", "sau6",  "fun1",  "jing4", "ming4",
                                    "ging2", "dim2",  "ngo5",  "kwan4", "m4",    "ng5"};
const std::vector<std::string> kCmn{"tai4",   "ping2", "shan1", "ding3", "shi4",
                                    "xiang1", "gang3", "zui4",  "nü3",   "de5",
                                    "lv4",    "yu2",   "er2",   "shui3", "guang1"};
const std::vector<std::string> kChars{"太平", "山頂", "是", "香港", "最", "受歡迎", "女的", "水"};

struct GeneratedSyllable {
    std::string text; // with its tone digit
    int start_ms = 0, end_ms = 0;
};

struct Generated {
    Language language = Language::yue;
    std::string pw;
    std::vector<std::vector<GeneratedSyllable>> words;
    std::vector<std::pair<double, double>> pa;
};

Generated generate_utterance(std::mt19937_64& rng) {
    Generated g;
    g.language = rng() % 3 == 0 ? Language::cmn : Language::yue;
    const auto& pool = g.language == Language::yue ? kYue : kCmn;
    const std::size_t word_count = 1 + pick(rng, 4);
    int now = static_cast<int>(pick(rng, 400));
    static const std::vector<std::string> shares{"0", "0.5", "1", ".25", "0.75"};
    for (std::size_t w = 0; w < word_count; ++w) {
        std::vector<GeneratedSyllable> syllables;
        std::string line = kChars[pick(rng, kChars.size())];
        const std::string p = shares[pick(rng, shares.size())];
        const std::string a = shares[pick(rng, shares.size())];
        line += "\t" + p + " " + a;
        g.pa.emplace_back(std::stod(p), std::stod(a));
        const std::size_t count = 1 + pick(rng, 4);
        for (std::size_t k = 0; k < count; ++k) {
            GeneratedSyllable s;
            s.text = pool[pick(rng, pool.size())];
            s.start_ms = now;
            now += 80 + static_cast<int>(pick(rng, 300));
            s.end_ms = now;
            line += " " + s.text + (rng() % 7 == 0 ? "*" : "");
            syllables.push_back(s);
        }
        if (rng() % 3 == 0) now += static_cast<int>(pick(rng, 500)); // a pause
        g.pw += line + (rng() % 5 == 0 ? "  # comment\r\n" : "\n");
        g.words.push_back(std::move(syllables));
    }
    return g;
}

std::string seconds(int ms) {
    return fmt::format("{}.{:03}", ms / 1000, ms % 1000);
}

// An interval (label, start ms, end ms), silences included.
struct Span {
    std::string label;
    int start = 0, end = 0;
};

// The utterance's timing as spans: syllables, or phones (initial and final) where split_syllable
// splits them, with silences at the pauses.
std::vector<Span> spans_of(const Generated& g, bool phones) {
    std::vector<Span> out;
    int now = 0;
    for (const auto& word : g.words)
        for (const GeneratedSyllable& s : word) {
            if (s.start_ms > now) out.push_back({"sil", now, s.start_ms});
            std::optional<SyllableParts> parts =
                phones ? split_syllable(s.text, g.language) : std::nullopt;
            if (parts && !parts->initial.empty()) {
                const int mid = (s.start_ms + s.end_ms) / 2;
                // The final as written (Pinyin spells some out in full: "shui" is "sh" + "uei").
                const std::string written = s.text.substr(0, s.text.size() - 1);
                out.push_back({written.substr(0, parts->initial.size()), s.start_ms, mid});
                out.push_back({written.substr(parts->initial.size()) + std::to_string(parts->tone),
                               mid, s.end_ms});
            } else {
                out.push_back({s.text, s.start_ms, s.end_ms});
            }
            now = s.end_ms;
        }
    out.push_back({"sil", now, now + 200});
    return out;
}

std::string textgrid_of(const std::vector<Span>& spans, bool short_form, bool phones) {
    const std::string tier = phones ? "phones" : "syllables";
    std::string out;
    const std::string end = seconds(spans.back().end);
    if (short_form) {
        out = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n" + end +
              "\n<exists>\n1\n\"IntervalTier\"\n\"" + tier + "\"\n0\n" + end + "\n" +
              std::to_string(spans.size()) + "\n";
        for (const Span& s : spans)
            out += seconds(s.start) + "\n" + seconds(s.end) + "\n\"" +
                   (s.label == "sil" ? "" : s.label) + "\"\n";
        return out;
    }
    out = "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0 \nxmax = " + end +
          " \ntiers? <exists> \nsize = 1 \nitem []: \n    item [1]:\n        class = "
          "\"IntervalTier\" \n        name = \"" +
          tier + "\" \n        xmin = 0 \n        xmax = " + end +
          " \n        intervals: size = " + std::to_string(spans.size()) + " \n";
    for (std::size_t i = 0; i < spans.size(); ++i)
        out += fmt::format("        intervals [{}]:\n            xmin = {} \n            xmax = "
                           "{} \n            text = \"{}\" \n",
                           i + 1, seconds(spans[i].start), seconds(spans[i].end),
                           spans[i].label == "sil" ? "" : spans[i].label);
    return out;
}

std::string polly_of(const std::vector<Span>& spans) {
    std::string out;
    for (const Span& s : spans) {
        if (s.label == "sil")
            out += fmt::format("{{\"time\":{},\"type\":\"viseme\",\"value\":\"sil\"}}\n", s.start);
        else
            out += fmt::format("{{\"time\":{},\"type\":\"word\",\"start\":0,\"end\":3,"
                               "\"value\":\"{}\"}}\n{{\"time\":{},\"type\":\"viseme\",\"value\":"
                               "\"a\"}}\n",
                               s.start, s.label, s.start);
    }
    return out;
}

// Azure events in 100 ns ticks: a word boundary and a viseme per span, a silence viseme at each
// pause and at the end of the audio.
std::string azure_of(const std::vector<Span>& spans) {
    std::string out;
    for (const Span& s : spans) {
        if (s.label == "sil")
            out += fmt::format("{{\"AudioOffset\": {}, \"VisemeId\": 0}}\n", s.start * 10000LL);
        else
            out += fmt::format("{{\"AudioOffset\": {}, \"Duration\": {}, \"Text\": \"{}\"}}\n"
                               "{{\"AudioOffset\": {}, \"VisemeId\": 2}}\n",
                               s.start * 10000LL, (s.end - s.start) * 10000LL, s.label,
                               s.start * 10000LL);
    }
    if (!spans.empty())
        out +=
            fmt::format("{{\"AudioOffset\": {}, \"VisemeId\": 0}}\n", spans.back().end * 10000LL);
    return out;
}

std::string syllable_list_of(const Generated& g) {
    std::string out = "# syllable pause dur pw_boundary tone stressed P A D\n";
    int now = 0;
    for (std::size_t w = 0; w < g.words.size(); ++w)
        for (std::size_t k = 0; k < g.words[w].size(); ++k) {
            const GeneratedSyllable& s = g.words[w][k];
            out += fmt::format("{} {} {} {} {} 0 {} {} 0\n", s.text.substr(0, s.text.size() - 1),
                               s.start_ms - now, s.end_ms - s.start_ms, k == 0 ? 1 : 0,
                               s.text.back(), g.pa[w].first, g.pa[w].second);
            now = s.end_ms;
        }
    return out;
}

// The utterance's timing in `format`; phone level where the format allows it and `phones`.
std::string timing_of(const Generated& g, std::string_view format, bool phones) {
    if (format == "syllable-list") return syllable_list_of(g);
    const std::vector<Span> spans = spans_of(g, phones);
    std::string out;
    if (format == "audacity") {
        for (const Span& s : spans)
            out += seconds(s.start) + "\t" + seconds(s.end) + "\t" + s.label + "\n";
    } else if (format == "htk") {
        for (const Span& s : spans)
            out += fmt::format("{} {} {}\n", s.start * 10000LL, s.end * 10000LL, s.label);
    } else if (format == "textgrid") {
        out = textgrid_of(spans, phones, phones);
    } else if (format == "polly") {
        out = polly_of(spans);
    } else if (format == "azure") {
        out = azure_of(spans);
    } else if (format == "marytts" || format == "festival") {
        out = format == "marytts" ? "#\n" : "separator ;\nnfields 1\n#\n";
        for (const Span& s : spans)
            out += fmt::format(" {} {} {}\n", seconds(s.end), format == "marytts" ? 125 : 100,
                               s.label == "sil" ? "pau" : s.label);
    } else if (format == "flite") {
        for (const Span& s : spans)
            out += fmt::format("{}{}:{}", out.empty() ? "" : " ",
                               s.label == "sil" ? "pau" : s.label, seconds(s.end));
        out += "\n";
    } else if (format == "pho") {
        out = "; generated\n";
        for (const Span& s : spans)
            out += fmt::format("{} {}{}\n", s.label == "sil" ? "_" : s.label, s.end - s.start,
                               s.label == "sil" ? "" : " 50 180");
    }
    return out;
}

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> files_in(const std::string& directory, std::string_view only_ext = {}) {
    std::vector<std::string> out;
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(directory))
        if (entry.is_regular_file() &&
            (only_ext.empty() || entry.path().extension() == std::string(only_ext)))
            paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end()); // a fixed order, so that seeds reproduce
    for (const auto& p : paths)
        out.push_back(read_file(p));
    return out;
}

const std::string kSynthData = std::string(FAPGEN_TIMING_DATA) + "/../../synth/data";

// Timings to mutate: every sample file, and generated utterances in every format.
std::vector<std::string> timing_seeds(std::mt19937_64& rng) {
    std::vector<std::string> out = files_in(FAPGEN_TIMING_DATA);
    for (const std::string& s : files_in(kSynthData, ".txt"))
        out.push_back(s);
    for (const std::string& s : files_in(FAPGEN_EXAMPLES))
        out.push_back(s);
    for (int i = 0; i < 3; ++i) {
        const Generated g = generate_utterance(rng);
        for (const TimingFormat& f : timing_formats())
            for (bool phones : {false, true})
                out.push_back(timing_of(g, f.key, phones));
    }
    return out;
}

std::vector<std::string> pw_seeds(std::mt19937_64& rng) {
    std::vector<std::string> out = files_in(kSynthData, ".pw");
    for (const std::string& s : files_in(FAPGEN_EXAMPLES, ".pw"))
        out.push_back(s);
    out.push_back("太平山頂 0 0.5\n是香港 0 0\n"); // syllables from the characters
    out.push_back("女的 0 0\n水 1 1 shui3\n");
    for (int i = 0; i < 6; ++i)
        out.push_back(generate_utterance(rng).pw);
    return out;
}

// ------------------------------------------------------------------------------- mutation

const std::vector<std::string> kExtremes{"1e308",
                                         "-0",
                                         "nan",
                                         "inf",
                                         "-inf",
                                         "9223372036854775807",
                                         "-9223372036854775808",
                                         "-1",
                                         "0x10",
                                         "99999999999",
                                         "999999999999999999999999999999",
                                         std::string(400, '9'),
                                         "0." + std::string(300, '9'),
                                         "1e-400",
                                         "1e9",
                                         "2147483648",
                                         "4294967296",
                                         "00000000000001",
                                         "99999999999999999",
                                         "0.00000005",
                                         "1.5e3",
                                         "+1",
                                         ".",
                                         "-",
                                         "1..2",
                                         "18446744073709551616"};

const std::vector<std::string> kInteresting{"\n",
                                            "\r\n",
                                            "\r",
                                            "\t",
                                            " ",
                                            "#",
                                            ";",
                                            ":",
                                            "\"",
                                            "\"\"",
                                            "{",
                                            "}",
                                            ",",
                                            "\\",
                                            "\\u",
                                            "\\ud800",
                                            "<exists>",
                                            "[",
                                            "!",
                                            "*",
                                            "sil",
                                            "_",
                                            "0",
                                            "1",
                                            "9",
                                            "e",
                                            std::string(1, '\0'),
                                            "\xEF\xBB\xBF",
                                            "\xFF\xFE",
                                            "\xFE\xFF",
                                            "\xff",
                                            "\xC0\x80",
                                            "\xED\xA0\x80",
                                            "\xF4\x90\x80\x80",
                                            "\xE5\xA4",
                                            "\x80",
                                            "\xE2\x80\xA8",
                                            "\xE3\x80\x80",
                                            "太",
                                            "ü",
                                            "ooTextFile",
                                            "TextGrid",
                                            "IntervalTier"};

const test::MutationTokens kTokens{kInteresting, kExtremes};

std::string mutate(const std::string& s, std::mt19937_64& rng) {
    return test::mutate(s, rng, kTokens);
}

// ------------------------------------------------------------------------------- pipeline

// What `fapgen synth` does with an annotation and a timing, in-process: load_utterance, then
// every layer in its default mode (the head in `mode`). Returns true when frames were made.
bool synthesize(const std::string& pw, const std::string& timing_text, Language language,
                std::optional<std::string_view> format, std::uint64_t rng_seed, int fps,
                HeadMode mode, std::string* error = nullptr) {
    const std::string both = "pw:\n" + pw.substr(0, 200) + "\ntiming:\n" + timing_text;
    try {
        const ModelSettings settings;
        std::istringstream timing_in(timing_text), pw_in(pw);
        UtteranceInput input;
        input.timing = &timing_in;
        input.timing_name = kTimingName;
        if (format) input.timing_format = std::string(*format);
        if (!pw.empty()) {
            input.annotation = &pw_in;
            input.annotation_name = kPwName;
        }
        input.language = language;
        input.reading_notes = true;
        const Utterance utterance = load_utterance(input, settings);
        SynthesisOptions options;
        options.fps = fps;
        options.seed = rng_seed;
        for (LayerChoice& c : options.layers)
            if (c.layer->key == "head") c.mode = head_mode_info(mode).key;
        const std::int64_t frame_count = FrameClock{fps}.frames_to_show(utterance.end);
        EXPECT_GE(frame_count, 1) << both.substr(0, 400);
        // Long silences make long streams: the test samples them only up to a bound.
        if (frame_count > 200000) return false;
        Face face(utterance, settings, options,
                  [](const Diagnostic& d) { EXPECT_NE(d.severity, Severity::error); });
        EXPECT_EQ(face.frame_count(), frame_count);
        std::int64_t frames = 0, previous = -1;
        face.render([&](const fap::Frame& f) {
            ++frames;
            EXPECT_GT(f.index, previous);
            previous = f.index;
            for (int fap = 3; fap <= fap::kFapCount; ++fap)
                if (f.mask.test(fap)) {
                    const double v = f.value(fap);
                    EXPECT_TRUE(std::isfinite(v)) << both.substr(0, 400);
                    EXPECT_LE(std::abs(v), 2147483647.0) << both.substr(0, 400);
                }
        });
        EXPECT_EQ(frames, frame_count) << both.substr(0, 400);
        return true;
    } catch (const Error& e) {
        check_error(e, {kTimingName, kPwName}, both);
        if (error) *error = render(e.diagnostic());
    } catch (const std::exception& e) {
        ADD_FAILURE() << "unexpected exception " << e.what() << " in the pipeline on\n"
                      << both.substr(0, 400);
    }
    return false;
}

// ---------------------------------------------------------------------------------- tests

class Property : public ::testing::Test {
protected:
    void SetUp() override { start_ = std::chrono::steady_clock::now(); }
    void TearDown() override {
        const auto elapsed = std::chrono::steady_clock::now() - start_;
        // Generous bound (for sanitizer builds too): a hang or a quadratic path would blow far
        // past it.
        EXPECT_LT(std::chrono::duration_cast<std::chrono::seconds>(elapsed).count(), scaled(60));
    }

private:
    std::chrono::steady_clock::time_point start_;
};

TEST_F(Property, GeneratedSeedsAreValid) {
    std::mt19937_64 rng(seed());
    for (int i = 0; i < 20; ++i) {
        const Generated g = generate_utterance(rng);
        ASSERT_TRUE(try_annotation(g.pw, g.language)) << g.pw;
        for (const TimingFormat& f : timing_formats())
            for (bool phones : {false, true}) {
                const std::string t = timing_of(g, f.key, phones);
                EXPECT_TRUE(try_timing(t)) << f.key << ":\n" << t;
                EXPECT_TRUE(try_timing(t, f.key)) << f.key << ":\n" << t;
                std::string error;
                EXPECT_TRUE(
                    synthesize(g.pw, t, g.language, f.key, 1, 25, HeadMode::prosodic, &error))
                    << f.key << (phones ? " (phones)" : "") << ": " << error << "\n"
                    << g.pw << t;
            }
        EXPECT_TRUE(synthesize("", syllable_list_of(g), g.language, {}, 1, 25, HeadMode::prosodic))
            << syllable_list_of(g);
    }
}

TEST_F(Property, RandomBytesNeverCrashTheTimingReaders) {
    std::mt19937_64 rng(seed());
    const auto formats = timing_formats();
    static const std::vector<std::string> prefixes{
        "",
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n",
        "#\n",
        "{\"time\":0,\"type\":\"word\",",
        "0\t",
        "0 100 ",
        "a:",
        "_ 100 ",
        "a 0 100 1 1 0 0 0 0\n"};
    for (int i = 0; i < scaled(1500); ++i) {
        std::string s(pick(rng, 300), '\0');
        for (char& c : s)
            c = static_cast<char>(rng() % 256);
        s = prefixes[pick(rng, prefixes.size())] + s;
        try_timing(s);
        try_timing(s, formats[pick(rng, formats.size())].key);
        if (HasFailure()) break;
    }
}

TEST_F(Property, MutatedTimingsNeverCrash) {
    std::mt19937_64 rng(seed() + 1);
    const auto valid = timing_seeds(rng);
    const auto formats = timing_formats();
    int parsed = 0, failed = 0;
    for (int i = 0; i < scaled(1200); ++i) {
        const std::string s = mutate(valid[pick(rng, valid.size())], rng);
        (try_timing(s) ? parsed : failed) += 1;
        for (const TimingFormat& f : formats)
            (try_timing(s, f.key) ? parsed : failed) += 1;
        if (HasFailure()) break;
    }
    // Both outcomes occur: the mutations reach past the heads and into the intervals.
    EXPECT_GT(parsed, 200);
    EXPECT_GT(failed, 200);
}

TEST_F(Property, MutatedAnnotationsNeverCrash) {
    std::mt19937_64 rng(seed() + 2);
    const auto valid = pw_seeds(rng);
    int parsed = 0, failed = 0;
    for (int i = 0; i < scaled(4000); ++i) {
        std::string s;
        if (i % 10 == 0) { // random bytes
            s.resize(pick(rng, 200));
            for (char& c : s)
                c = static_cast<char>(rng() % 256);
        } else {
            s = mutate(valid[pick(rng, valid.size())], rng);
        }
        for (Language language : {Language::yue, Language::cmn})
            (try_annotation(s, language) ? parsed : failed) += 1;
        if (HasFailure()) break;
    }
    EXPECT_GT(parsed, 300);
    EXPECT_GT(failed, 300);
}

// Phone grouping and syllable pairing with annotation syllables, including mutated ones, over
// mutated phone-level (and syllable-level) timings.
TEST_F(Property, GroupingNeverCrashes) {
    std::mt19937_64 rng(seed() + 3);
    int grouped = 0, failed = 0;
    for (int i = 0; i < scaled(1500); ++i) {
        const Generated g = generate_utterance(rng);
        const auto& format = timing_formats()[pick(rng, timing_formats().size())];
        std::string t = timing_of(g, format.key, rng() % 4 != 0);
        if (rng() % 2) t = mutate(t, rng);
        std::optional<Timing> timing = try_timing(t, format.key);
        if (!timing) continue;
        std::vector<ExpectedSyllable> syllables;
        for (const auto& word : g.words)
            for (const GeneratedSyllable& s : word)
                syllables.push_back({s.text, "fuzz.pw:1:1"});
        if (rng() % 2 && !syllables.empty()) { // an annotation syllable edited
            std::string& text = syllables[pick(rng, syllables.size())].text;
            text = mutate(text, rng);
        }
        if (rng() % 8 == 0) syllables.push_back({kYue[pick(rng, kYue.size())], ""});
        if (rng() % 8 == 0 && !syllables.empty()) syllables.pop_back();
        for (const ExpectedSyllable& s : syllables) { // splitting any text is safe
            split_syllable(s.text, Language::yue);
            split_syllable(s.text, Language::cmn);
        }
        try {
            Timing out = syllable_timing(*timing, syllables, g.language);
            check_timing(out, t);
            ++grouped;
            if (!syllables.empty()) group_phones(*timing, syllables, g.language);
        } catch (const Error& e) {
            ++failed;
            check_error(e, {kTimingName}, t);
        } catch (const std::exception& e) {
            std::string texts;
            for (const ExpectedSyllable& s : syllables)
                texts += " '" + s.text + "'";
            ADD_FAILURE() << "unexpected exception " << e.what() << " grouping" << texts
                          << " with:\n"
                          << t;
        }
        if (HasFailure()) break;
    }
    EXPECT_GT(grouped, 100);
    EXPECT_GT(failed, 100);
}

// The whole pipeline of `fapgen synth` on mutated annotation and timing pairs.
TEST_F(Property, MutatedUtterancesSynthesizeOrFail) {
    std::mt19937_64 rng(seed() + 4);
    const auto formats = timing_formats();
    int synthesized = 0;
    for (int i = 0; i < scaled(400); ++i) {
        const Generated g = generate_utterance(rng);
        const auto& format = formats[pick(rng, formats.size())];
        std::string pw = format.key == "syllable-list" && rng() % 2 ? "" : g.pw;
        std::string t = timing_of(g, format.key, rng() % 2 == 0);
        switch (rng() % 4) {
        case 0:
            t = mutate(t, rng);
            break;
        case 1:
            if (!pw.empty()) pw = mutate(pw, rng);
            break;
        case 2:
            t = mutate(t, rng);
            if (!pw.empty()) pw = mutate(pw, rng);
            break;
        default: // unchanged: valid pairs too, with every mode and frame rate
            break;
        }
        static const std::vector<int> rates{1, 25, 30, 1000};
        static const std::vector<HeadMode> modes{HeadMode::prosodic, HeadMode::random,
                                                 HeadMode::none};
        std::optional<std::string_view> forced;
        if (rng() % 2) forced = format.key;
        synthesized += synthesize(pw, t, g.language, forced, rng(), rates[pick(rng, rates.size())],
                                  modes[pick(rng, modes.size())])
                           ? 1
                           : 0;
        if (HasFailure()) break;
    }
    EXPECT_GT(synthesized, scaled(400) / 5);
}

} // namespace
} // namespace fapgen::synth
