// The lips as a user sees them: streams written by the fapgen program, read back with the
// library's reader and checked against what each syllable's romanisation and the timing file
// say the mouth must do. No oracle here comes from the lip code: bilabials and open vowels are
// read off the Jyutping or Pinyin text, syllable and pause times off the timing file the test
// wrote, and the figures (closure margin, widest jaw opening, lead) from `fapgen model` or, where
// it does not print them, from docs/lips.md.
#include "fapgen/fap/reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The closure margin and the aa viseme's jaw opening (the widest of the table) are read from
// what `fapgen model` prints; the visual lead is the documented one (docs/lips.md: "frame k
// shows audio time (k + 1) / fps").
constexpr double kLeadFrames = 1;

// The lip FAPs of `--lips fap` (README, docs/lips.md "The FAPs written").
bool is_lip_fap(int fap) {
    return (fap >= 3 && fap <= 13) || fap == 16 || fap == 17 || (fap >= 51 && fap <= 60);
}

// A small seeded generator (splitmix64), so that the utterances do not depend on the standard
// library's distributions.
struct Rng {
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    int between(int lo, int hi) { return lo + static_cast<int>(next() % (hi - lo + 1)); }
    template <class T>
    const T& pick(const std::vector<T>& v) {
        return v[next() % v.size()];
    }
};

enum class Lang { yue, cmn };

std::string lang_key(Lang l) {
    return l == Lang::yue ? "yue" : "cmn";
}

// The syllable without its tone digit and stress mark.
std::string base_of(const std::string& syllable) {
    std::string b = syllable;
    while (!b.empty() && (std::isdigit(static_cast<unsigned char>(b.back())) || b.back() == '*'))
        b.pop_back();
    return b;
}

// The romanisation's initial, as written.
std::string initial_of(Lang lang, const std::string& base) {
    static const std::vector<std::string> yue{"gw", "kw", "ng", "b", "p", "m", "f", "d", "t", "n",
                                              "l",  "g",  "k",  "h", "w", "z", "c", "s", "j"};
    static const std::vector<std::string> cmn{"zh", "ch", "sh", "b", "p", "m", "f",
                                              "d",  "t",  "n",  "l", "g", "k", "h",
                                              "j",  "q",  "x",  "r", "z", "c", "s"};
    // Syllabic m and ng are finals of their own.
    if (lang == Lang::yue && (base == "m" || base == "ng")) return "";
    for (const std::string& i : lang == Lang::yue ? yue : cmn)
        if (base.rfind(i, 0) == 0 && base.size() > i.size()) return i;
    return "";
}

// A Jyutping syllable has a bilabial when its initial is b, p or m, it ends in -p or -m, or it
// is syllabic m; a Pinyin syllable when its initial is b, p or m.
bool starts_bilabial(Lang lang, const std::string& syllable) {
    std::string b = base_of(syllable);
    std::string i = initial_of(lang, b);
    return i == "b" || i == "p" || i == "m" || (lang == Lang::yue && b == "m");
}
bool ends_bilabial(Lang lang, const std::string& syllable) {
    std::string b = base_of(syllable);
    return lang == Lang::yue && (b.back() == 'p' || b.back() == 'm');
}
bool has_bilabial(Lang lang, const std::string& syllable) {
    return starts_bilabial(lang, syllable) || ends_bilabial(lang, syllable);
}

// The open vowel: Jyutping's long aa; Pinyin's final a (a, ia, ua), not the a of an, ang, ai,
// ao, ian, whose vowel is fronted, raised or backed towards what follows.
bool has_open_vowel(Lang lang, const std::string& syllable) {
    std::string b = base_of(syllable);
    if (lang == Lang::yue) return b.find("aa") != std::string::npos;
    return b.back() == 'a';
}

struct Syllable {
    std::string text; // with its tone digit
    int start = 0;    // ms
    int end = 0;      // ms
};

struct Pause {
    int start = 0, end = 0; // ms
};

struct Utterance {
    std::string name;
    Lang lang = Lang::yue;
    int fps = 25;
    std::vector<std::vector<Syllable>> words;
    std::vector<Pause> pauses; // every silence of the timing, leading and trailing included
    int end = 0;               // ms

    std::vector<Syllable> syllables() const {
        std::vector<Syllable> all;
        for (const auto& w : words)
            all.insert(all.end(), w.begin(), w.end());
        return all;
    }
};

// Syllables the phone splitter knows, with and without bilabials and open vowels.
const std::vector<std::string> kJyutping{
    "baa",   "paa", "maa",  "baak", "maan", "saam", "gaap", "sap",  "jam",  "m",    "taai",
    "daa",   "gaa", "haa",  "laa",  "caa",  "faa",  "zaa",  "ngaa", "si",   "sik",  "gong",
    "hoeng", "jat", "ding", "ling", "gwok", "kau",  "dou",  "tung", "sing", "fu",   "ho",
    "nei",   "hou", "bei",  "pei",  "mei",  "dim",  "ham",  "lap",  "zip",  "ceot", "wu",
    "jyu",   "gam", "bong", "mun",  "pun",  "gaam", "taap", "aa",   "waa",  "kaa"};
const std::vector<std::string> kPinyin{
    "ba",   "pa",   "ma",   "bai",   "pao", "man", "bang", "mei", "bu",  "pi",  "mi",
    "bing", "pian", "miao", "da",    "ta",  "na",  "la",   "ga",  "ka",  "ha",  "sha",
    "zha",  "cha",  "xia",  "jia",   "qia", "de",  "shi",  "zhi", "si",  "lu",  "hu",
    "gou",  "tou",  "long", "zhong", "hao", "ni",  "li",   "xue", "jiu", "dui", "fa",
    "fei",  "ren",  "re",   "ke",    "zai", "cai", "san",  "hua", "gua", "sa"};

// An utterance of `count` prosodic words of 1-5 syllables, fast (80-130 ms) and slow
// (220-420 ms), with pauses between words of none, 1-2 frames or 3-8 frames, a leading and a
// trailing silence.
Utterance generate(const std::string& name, Lang lang, int fps, std::uint64_t seed, int count) {
    Rng rng{seed};
    Utterance u;
    u.name = name;
    u.lang = lang;
    u.fps = fps;
    const double frame_ms = 1000.0 / fps;
    int t = rng.between(200, 400);
    u.pauses.push_back({0, t});
    const auto& pool = lang == Lang::yue ? kJyutping : kPinyin;
    for (int w = 0; w < count; ++w) {
        std::vector<Syllable> word;
        int n = rng.between(1, 5);
        for (int s = 0; s < n; ++s) {
            std::string base = rng.pick(pool);
            int tone = lang == Lang::yue ? rng.between(1, 6) : rng.between(1, 4);
            int d = rng.between(0, 2) == 0 ? rng.between(80, 130) : rng.between(220, 420);
            word.push_back({base + std::to_string(tone), t, t + d});
            t += d;
        }
        u.words.push_back(std::move(word));
        if (w + 1 == count) break;
        int kind = rng.between(0, 2);
        int gap = 0;
        if (kind == 1) gap = static_cast<int>(std::lround(frame_ms * rng.between(10, 20) / 10.0));
        if (kind == 2) gap = static_cast<int>(std::lround(frame_ms * rng.between(30, 80) / 10.0));
        if (gap > 0) {
            u.pauses.push_back({t, t + gap});
            t += gap;
        }
    }
    int tail = rng.between(300, 500);
    u.pauses.push_back({t, t + tail});
    u.end = t + tail;
    return u;
}

std::string seconds(int ms) {
    std::ostringstream s;
    s << ms / 1000 << '.' << std::string(ms % 1000 < 100 ? (ms % 1000 < 10 ? "00" : "0") : "")
      << ms % 1000;
    return s.str();
}

// Reads an Audacity label file back: syllables and silences in order.
Utterance read_audacity(const fs::path& file, const std::string& name, Lang lang, int fps,
                        const std::vector<std::size_t>& word_sizes) {
    Utterance u;
    u.name = name;
    u.lang = lang;
    u.fps = fps;
    std::ifstream in(file);
    std::string line;
    std::vector<Syllable> all;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '\\') continue;
        std::istringstream row(line);
        double a = 0, b = 0;
        std::string label;
        row >> a >> b;
        std::getline(row >> std::ws, label);
        int s = static_cast<int>(std::lround(a * 1000)),
            e = static_cast<int>(std::lround(b * 1000));
        u.end = std::max(u.end, e);
        if (label.empty() || label == "sil" || label == "sp" || label == "pau" || label == "_") {
            u.pauses.push_back({s, e});
            continue;
        }
        std::istringstream parts(label);
        std::string first;
        parts >> first;
        all.push_back({first, s, e});
    }
    // Silences between syllables that the labels leave out are pauses too.
    std::vector<Pause> gaps;
    for (std::size_t i = 0; i + 1 < all.size(); ++i)
        if (all[i + 1].start > all[i].end) {
            bool labelled = false;
            for (const Pause& p : u.pauses)
                if (p.start <= all[i].end && p.end >= all[i + 1].start) labelled = true;
            if (!labelled) gaps.push_back({all[i].end, all[i + 1].start});
        }
    u.pauses.insert(u.pauses.end(), gaps.begin(), gaps.end());
    std::size_t k = 0;
    for (std::size_t size : word_sizes) {
        std::vector<Syllable> word;
        for (std::size_t i = 0; i < size && k < all.size(); ++i)
            word.push_back(all[k++]);
        u.words.push_back(std::move(word));
    }
    return u;
}

void write_pw(const Utterance& u, const fs::path& file) {
    std::ofstream out(file);
    out << "# generated: " << u.name << '\n';
    int i = 0;
    for (const auto& w : u.words) {
        static const char* pa[] = {"0 0", "0 0.5", "1 0.5", "1 1"};
        ++i;
        out << "W" << i << ' ' << pa[i % 4];
        for (const Syllable& s : w)
            out << ' ' << s.text;
        out << '\n';
    }
}

// Every syllable and silence in time order.
struct Segment {
    int start, end;
    std::string label; // empty for a silence
};

std::vector<Segment> segments(const Utterance& u) {
    std::vector<Segment> all;
    for (const Syllable& s : u.syllables())
        all.push_back({s.start, s.end, s.text});
    for (const Pause& p : u.pauses)
        all.push_back({p.start, p.end, ""});
    std::sort(all.begin(), all.end(),
              [](const Segment& a, const Segment& b) { return a.start < b.start; });
    return all;
}

void write_audacity(const Utterance& u, const fs::path& file) {
    std::ofstream out(file);
    for (const Segment& s : segments(u))
        out << seconds(s.start) << '\t' << seconds(s.end) << '\t'
            << (s.label.empty() ? "sil" : s.label) << '\n';
}

// The syllable's phones as a phonetician would label them: the initial, then the final with
// the tone digit (`b aa1`, `s aam1`, `m4`), each given a share of the syllable.
std::vector<Segment> phones_of(Lang lang, const Syllable& s) {
    std::string base = base_of(s.text);
    std::string tone = s.text.substr(base.size());
    std::string initial = initial_of(lang, base);
    if (initial.empty()) return {{s.start, s.end, s.text}};
    int split = s.start + (s.end - s.start) * 35 / 100;
    return {{s.start, split, initial}, {split, s.end, base.substr(initial.size()) + tone}};
}

void write_htk_phones(const Utterance& u, const fs::path& file) {
    std::ofstream out(file);
    for (const Segment& s : segments(u)) {
        if (s.label.empty()) {
            out << s.start * 10000LL << ' ' << s.end * 10000LL << " sil\n";
            continue;
        }
        for (const Segment& p : phones_of(u.lang, {s.label, s.start, s.end}))
            out << p.start * 10000LL << ' ' << p.end * 10000LL << ' ' << p.label << '\n';
    }
}

void write_textgrid(const Utterance& u, const fs::path& file) {
    std::vector<Segment> syl = segments(u), ph;
    for (const Segment& s : syl) {
        if (s.label.empty()) {
            ph.push_back(s);
            continue;
        }
        for (const Segment& p : phones_of(u.lang, {s.label, s.start, s.end}))
            ph.push_back(p);
    }
    std::ofstream out(file);
    out << "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0\nxmax = "
        << seconds(u.end) << "\ntiers? <exists>\nsize = 2\nitem []:\n";
    auto tier = [&](int n, const char* name, const std::vector<Segment>& v) {
        out << "    item [" << n << "]:\n        class = \"IntervalTier\"\n        name = \""
            << name << "\"\n        xmin = 0\n        xmax = " << seconds(u.end)
            << "\n        intervals: size = " << v.size() << '\n';
        for (std::size_t i = 0; i < v.size(); ++i)
            out << "        intervals [" << i + 1
                << "]:\n            xmin = " << seconds(v[i].start)
                << "\n            xmax = " << seconds(v[i].end) << "\n            text = \""
                << v[i].label << "\"\n";
    };
    tier(1, "syllables", syl);
    tier(2, "phones", ph);
}

// A directory per test, since ctest runs the tests of this program side by side.
fs::path work_dir() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path d = fs::path(FAPGEN_LIPS_WORK) / (test ? test->name() : "common");
    fs::create_directories(d);
    return d;
}

struct Process {
    int status = -1;
    std::string out, err;
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

Process run(const std::string& program, const std::vector<std::string>& args,
            const std::string& tag) {
    fs::path out = work_dir() / (tag + ".stdout"), err = work_dir() / (tag + ".stderr");
    std::string cmd = quoted(program);
    for (const std::string& a : args)
        cmd += ' ' + quoted(a);
    cmd += " >" + quoted(out.string()) + " 2>" + quoted(err.string());
    int raw = std::system(cmd.c_str());
    Process r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
}

Process fapgen(const std::vector<std::string>& args, const std::string& tag) {
    return run(FAPGEN_BIN, args, tag);
}

std::vector<fapgen::fap::Frame> read_stream(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    fapgen::fap::Reader reader(in, file.string());
    std::vector<fapgen::fap::Frame> frames;
    while (auto f = reader.next())
        frames.push_back(*f);
    return frames;
}

// A number `fapgen model` prints (TOML): `key` is "TABLE.NAME", found as `NAME = VALUE` under
// `[TABLE]`. The test stops when the model does not print it.
double model_setting(const std::string& key) {
    static const std::string text = fapgen({"model"}, "model").out;
    const std::string table = "[" + key.substr(0, key.rfind('.')) + "]";
    const std::string name = key.substr(key.rfind('.') + 1);
    std::istringstream in(text);
    std::string line, current;
    while (std::getline(in, line)) {
        if (!line.empty() && line[0] == '[') current = line;
        std::smatch m;
        if (current == table &&
            std::regex_search(line, m, std::regex("^" + name + " = (-?[0-9.]+)")))
            return std::stod(m[1]);
    }
    ADD_FAILURE() << "fapgen model prints no " << key;
    return 0;
}

double closure_margin() {
    return model_setting("lips.closure.margin");
}
double widest_jaw() {
    return model_setting("lips.targets.aa.open_jaw");
}

// The audio time (ms) frame k shows, the lead taken into account.
double shown_ms(std::int64_t k, int fps) {
    return (static_cast<double>(k) + kLeadFrames) * 1000.0 / fps;
}

// Frames that show [start, end): their shown time lies within it.
std::vector<std::int64_t> frames_showing(int start, int end, int fps, std::int64_t count) {
    std::vector<std::int64_t> v;
    for (std::int64_t k = 0; k < count; ++k) {
        double t = shown_ms(k, fps);
        if (t >= start - 1e-6 && t < end - 1e-6) v.push_back(k);
    }
    return v;
}

bool closed(const fapgen::fap::Frame& f, double margin) {
    if (!f.mask.test(3) || !f.mask.test(4) || !f.mask.test(5)) return false;
    return f.value(4) + f.value(5) >= f.value(3) + margin;
}

// The time (ms) at which frame k is displayed, in step with the audio.
double display_ms(std::int64_t k, int fps) {
    return static_cast<double>(k) * 1000.0 / fps;
}

// Check 1's rule: a closed frame among those displayed during [from, to) (ms).
bool closes_between(const std::vector<fapgen::fap::Frame>& frames, double from, double to, int fps,
                    double margin) {
    for (const auto& f : frames) {
        double t = display_ms(f.index, fps);
        if (t >= from - 1e-6 && t < to - 1e-6 && closed(f, margin)) return true;
    }
    return false;
}

// A closed frame displayed within the syllable or at most one frame before it (the visual
// lead of one frame).
bool closes_in(const std::vector<fapgen::fap::Frame>& frames, const Syllable& s, int fps,
               double margin) {
    return closes_between(frames, s.start - 1000.0 / fps, s.end, fps, margin);
}

std::string frame_values(const fapgen::fap::Frame& f) {
    std::ostringstream s;
    s << "frame " << f.index << ": F3 " << f.value(3) << " F4 " << f.value(4) << " F5 "
      << f.value(5);
    return s.str();
}

std::string describe(const std::vector<fapgen::fap::Frame>& frames, const Syllable& s, int fps) {
    std::ostringstream out;
    out << s.text << " [" << s.start << ", " << s.end << ") ms:";
    double one_frame = 1000.0 / fps;
    for (const auto& f : frames) {
        double t = display_ms(f.index, fps);
        if (t >= s.start - one_frame - 1e-6 && t < s.end - 1e-6) out << "\n  " << frame_values(f);
    }
    return out.str();
}

// One test input: its files, the syllable timing they were written from.
struct Input {
    Utterance u;
    fs::path pw, audacity;
};

Input write_input(const Utterance& u) {
    Input in{u, work_dir() / (u.name + ".pw"), work_dir() / (u.name + ".txt")};
    write_pw(u, in.pw);
    write_audacity(u, in.audacity);
    return in;
}

// The bundled example, its syllables and pauses read off its Audacity file.
Input example_input() {
    // The sizes of the prosodic words of examples/victoria-peak.pw.
    const std::vector<std::size_t> words{4, 3, 4, 4, 4, 3, 2, 4};
    fs::path pw = fs::path(FAPGEN_EXAMPLES) / "victoria-peak.pw";
    fs::path txt = fs::path(FAPGEN_EXAMPLES) / "victoria-peak.txt";
    return {read_audacity(txt, "victoria-peak", Lang::yue, 25, words), pw, txt};
}

const std::vector<Input>& inputs() {
    static const std::vector<Input> all = [] {
        std::vector<Input> v;
        v.push_back(example_input());
        v.push_back(write_input(generate("yue-25", Lang::yue, 25, 101, 9)));
        v.push_back(write_input(generate("yue-30", Lang::yue, 30, 202, 9)));
        v.push_back(write_input(generate("cmn-25", Lang::cmn, 25, 303, 9)));
        v.push_back(write_input(generate("cmn-30", Lang::cmn, 30, 404, 9)));
        return v;
    }();
    return all;
}

fs::path synth(const Input& in, const std::string& lips, const std::string& head = "prosodic",
               const std::vector<std::string>& timing = {}) {
    std::string tag = in.u.name + "-" + lips + "-" + head + (timing.empty() ? "" : "-t");
    fs::path out = work_dir() / (tag + ".fap");
    std::vector<std::string> args{"synth",
                                  "--pw",
                                  in.pw.string(),
                                  "--lang",
                                  lang_key(in.u.lang),
                                  "--fps",
                                  std::to_string(in.u.fps),
                                  "--lips",
                                  lips,
                                  "--head",
                                  head};
    if (timing.empty()) {
        args.insert(args.end(), {"--timing", in.audacity.string()});
    } else {
        args.insert(args.end(), timing.begin(), timing.end());
    }
    args.insert(args.end(), {"-o", out.string()});
    Process r = fapgen(args, tag);
    EXPECT_EQ(r.status, 0) << "fapgen synth for " << tag << ":\n" << r.err;
    return out;
}

TEST(LipStreams, EveryBilabialSyllableCloses) {
    double margin = closure_margin();
    for (const Input& in : inputs()) {
        auto frames = read_stream(synth(in, "fap"));
        std::size_t checked = 0;
        for (const Syllable& s : in.u.syllables()) {
            if (!has_bilabial(in.u.lang, s.text)) continue;
            ++checked;
            EXPECT_TRUE(closes_in(frames, s, in.u.fps, margin))
                << in.u.name << ": no frame with F4 + F5 >= F3 + " << margin << " for "
                << describe(frames, s, in.u.fps);
        }
        EXPECT_GE(checked, 3u) << in.u.name;
    }
}

TEST(LipStreams, OpenVowelsReachTheWidestJaw) {
    // Every Jyutping aa and Pinyin a syllable, fast ones included, opens the jaw to at least
    // the table's widest opening (the aa target; half a unit for the rounding to whole FAP
    // units) on some frame showing it. (Without the
    // vowel-apex rule, 25 of the 37 of 160 ms or more stayed at 59-94 %: the neighbouring
    // consonants held the blend down.)
    double target = widest_jaw() - 0.5;
    for (const Input& in : inputs()) {
        auto frames = read_stream(synth(in, "fap"));
        std::size_t checked = 0;
        for (const Syllable& s : in.u.syllables()) {
            if (!has_open_vowel(in.u.lang, s.text)) continue;
            ++checked;
            double top = -1e9;
            for (std::int64_t k :
                 frames_showing(s.start, s.end, in.u.fps, static_cast<std::int64_t>(frames.size())))
                top = std::max(top, frames[static_cast<std::size_t>(k)].value(3));
            EXPECT_GE(top, target) << in.u.name << ": " << describe(frames, s, in.u.fps);
        }
        if (in.u.name != "victoria-peak") {
            EXPECT_GE(checked, 2u) << in.u.name;
        }
    }
}

TEST(LipStreams, LongPausesCloseTheMouthInTheirMiddle) {
    for (const Input& in : inputs()) {
        auto frames = read_stream(synth(in, "fap"));
        std::size_t checked = 0;
        for (const Pause& p : in.u.pauses) {
            auto shown =
                frames_showing(p.start, p.end, in.u.fps, static_cast<std::int64_t>(frames.size()));
            if (shown.size() < 3) continue;
            ++checked;
            const auto& f = frames[static_cast<std::size_t>(shown[shown.size() / 2])];
            for (int fap = 3; fap <= 60; ++fap) {
                if (!is_lip_fap(fap)) continue;
                EXPECT_TRUE(f.mask.test(fap) && f.value(fap) == 0)
                    << in.u.name << ": pause [" << p.start << ", " << p.end << ") ms, frame "
                    << f.index << ", FAP " << fap << " = " << f.value(fap);
            }
        }
        EXPECT_GE(checked, 2u) << in.u.name;
    }
}

// How many phones a syllable has at most, from its romanisation: its initial, its nucleus, a
// medial before it (Pinyin i u ü) and a coda or offglide after it.
int phone_count(Lang lang, const std::string& syllable) {
    std::string b = base_of(syllable);
    std::string final = b.substr(initial_of(lang, b).size());
    auto vowel = [](char c) { return std::string("aeiouyv").find(c) != std::string::npos; };
    int n = initial_of(lang, b).empty() ? 1 : 2;
    if (lang == Lang::cmn && final.size() > 1 &&
        (final[0] == 'i' || final[0] == 'u' || final[0] == 'v') && vowel(final[1]))
        ++n;
    if (final.size() > 1) ++n; // a coda or an offglide
    return n;
}

// The phones shown from audio time `from` to `to` (ms): those of every syllable and pause that
// overlaps it.
int phone_bound(const Utterance& u, double from, double to) {
    int n = 0;
    for (const Syllable& s : u.syllables())
        if (s.end > from && s.start <= to) n += phone_count(u.lang, s.text);
    for (const Pause& p : u.pauses)
        if (p.end > from && p.start <= to) ++n;
    return n;
}

// The share of viseme v in a FAP 1 value.
double share(const fapgen::fap::Viseme& v, int viseme) {
    double s = 0;
    if (v.select1 == viseme) s += v.blend / 63.0;
    if (v.select2 == viseme) s += 1 - v.blend / 63.0;
    return s;
}

TEST(LipStreams, VisemeStreamsAreInRangeAndBlendOneWay) {
    for (const Input& in : inputs()) {
        auto frames = read_stream(synth(in, "viseme"));
        ASSERT_FALSE(frames.empty());
        for (const auto& f : frames) {
            ASSERT_TRUE(f.mask.test(1)) << in.u.name << " frame " << f.index;
            EXPECT_TRUE(f.viseme.select1 >= 0 && f.viseme.select1 <= 14 && f.viseme.select2 >= 0 &&
                        f.viseme.select2 <= 14 && f.viseme.blend >= 0 && f.viseme.blend <= 63 &&
                        f.viseme.def == 0)
                << in.u.name << " frame " << f.index << ": " << f.viseme.select1 << ' '
                << f.viseme.select2 << ' ' << f.viseme.blend << ' ' << f.viseme.def;
            for (int fap = 3; fap <= 68; ++fap) {
                EXPECT_FALSE(is_lip_fap(fap) && f.mask.test(fap))
                    << in.u.name << " frame " << f.index << " FAP " << fap;
            }
        }
        // Within a run of frames with the same pair of visemes, the share of the pair's lower
        // viseme moves one way between consecutive visemes: it turns only where the run passes
        // through a shape (I p I: p peaks; k Q k: Q does), so at most as often as the run shows
        // phones, counted from the romanisation (phone_bound).
        std::size_t begin = 0;
        for (std::size_t i = 1; i <= frames.size(); ++i) {
            auto pair = [&](std::size_t k) {
                const auto& v = frames[k].viseme;
                return std::minmax(v.select1, v.select2);
            };
            if (i < frames.size() && pair(i) == pair(begin)) continue;
            auto [low, high] = pair(begin);
            int direction = 0, turns = 0;
            std::string where;
            for (std::size_t k = begin + 1; k < i; ++k) {
                double d = share(frames[k].viseme, low) - share(frames[k - 1].viseme, low);
                int step = d > 1e-9 ? 1 : d < -1e-9 ? -1 : 0;
                if (step == 0) continue;
                if (direction != 0 && step != direction) {
                    ++turns;
                    where += " " + std::to_string(k - 1);
                }
                direction = step;
            }
            int bound = phone_bound(in.u, shown_ms(static_cast<std::int64_t>(begin), in.u.fps),
                                    shown_ms(static_cast<std::int64_t>(i - 1), in.u.fps));
            EXPECT_LE(turns, bound) << in.u.name << ": visemes " << low << ", " << high
                                    << " (frames " << begin << "-" << i - 1 << ") turn at" << where;
            begin = i;
        }
        // Silence in the middle of long pauses.
        for (const Pause& p : in.u.pauses) {
            auto shown =
                frames_showing(p.start, p.end, in.u.fps, static_cast<std::int64_t>(frames.size()));
            if (shown.size() < 3) continue;
            const auto& v = frames[static_cast<std::size_t>(shown[shown.size() / 2])].viseme;
            EXPECT_TRUE(v.select1 == 0 && v.select2 == 0)
                << in.u.name << ": pause [" << p.start << ", " << p.end << ") ms: " << v.select1
                << ' ' << v.select2 << ' ' << v.blend;
        }
    }
}

TEST(LipStreams, BothNeverPutsFap1WithLipFaps) {
    for (const Input& in : inputs()) {
        auto frames = read_stream(synth(in, "both"));
        std::size_t visemes = 0, lips = 0;
        for (const auto& f : frames) {
            bool lip = false;
            for (int fap = 3; fap <= 68; ++fap)
                lip = lip || (is_lip_fap(fap) && f.mask.test(fap));
            EXPECT_FALSE(lip && f.mask.test(1)) << in.u.name << " frame " << f.index;
            visemes += f.mask.test(1);
            lips += lip;
        }
        // Half the frames each way.
        EXPECT_EQ(visemes, (frames.size() + 1) / 2) << in.u.name;
        EXPECT_EQ(lips, frames.size() / 2) << in.u.name;
    }
}

// FAP 48 of two streams, frame by frame: the same mask and the same value.
std::string head_difference(const fs::path& a, const fs::path& b) {
    auto fa = read_stream(a), fb = read_stream(b);
    if (fa.size() != fb.size())
        return "frame counts " + std::to_string(fa.size()) + " and " + std::to_string(fb.size());
    for (std::size_t i = 0; i < fa.size(); ++i) {
        bool ma = fa[i].mask.test(48), mb = fb[i].mask.test(48);
        if (ma != mb || (ma && fa[i].value(48) != fb[i].value(48)))
            return "frame " + std::to_string(i) + ": " + std::to_string(fa[i].value(48)) + " vs " +
                   std::to_string(fb[i].value(48));
    }
    return "";
}

TEST(LipStreams, LipsNeverMoveTheHead) {
    // `fapgen diff A B --only 48` reports no difference; FAP 48 compared through the reader
    // agrees, and the whole streams differ in the lip FAPs (or FAP 1), never in head_pitch.
    for (const Input& in : inputs())
        for (std::string head : {"prosodic", "random"}) {
            fs::path none = synth(in, "none", head);
            for (std::string lips : {"fap", "viseme", "both"}) {
                fs::path with = synth(in, lips, head);
                const std::string what = in.u.name + " --head " + head + " --lips " + lips;
                Process only = fapgen({"diff", none.string(), with.string(), "--only", "48"},
                                      in.u.name + "-diff-only-" + lips + "-" + head);
                EXPECT_EQ(only.status, 0) << what << "\n" << only.out << only.err;
                EXPECT_NE(only.out.find("streams are equal"), std::string::npos) << only.out;
                EXPECT_EQ(head_difference(none, with), "") << what;
                Process d = fapgen({"diff", none.string(), with.string()},
                                   in.u.name + "-diff-" + lips + "-" + head);
                EXPECT_EQ(d.status, 1) << d.out << d.err;
                EXPECT_EQ(d.out.find("head_pitch"), std::string::npos) << d.out;
                EXPECT_NE(d.out.find(lips == "viseme" ? "viseme" : "open_jaw"), std::string::npos)
                    << d.out;
            }
        }
}

// The syllables of an utterance that close by check 1's rule, with the frames a syllable without
// a bilabial shares with a neighbour's closure left out: those displayed before the end of a
// preceding syllable with a final -p or -m (its closure and the hold of a final -p over a
// pause's first frame are displayed up to there), and those displayed less than two frames
// before a following syllable with a b, p or m initial (shown up to one frame before the phone,
// docs/lips.md "Which frames", and displayed a frame earlier still by the lead).
// So a syllable closes only when a closure falls in its own frames.
std::set<std::size_t> closing_syllables(Lang lang, const std::vector<Syllable>& syllables,
                                        const fs::path& stream, int fps) {
    auto frames = read_stream(stream);
    const double frame = 1000.0 / fps, margin = closure_margin();
    std::set<std::size_t> v;
    for (std::size_t i = 0; i < syllables.size(); ++i) {
        const Syllable& s = syllables[i];
        double from = s.start - frame, to = s.end;
        if (!has_bilabial(lang, s.text)) {
            if (i > 0 && ends_bilabial(lang, syllables[i - 1].text))
                from = std::max(from, static_cast<double>(syllables[i - 1].end));
            if (i + 1 < syllables.size() && starts_bilabial(lang, syllables[i + 1].text))
                to = std::min(to, syllables[i + 1].start - 2 * frame);
        }
        if (closes_between(frames, from, to, fps, margin)) v.insert(i);
    }
    return v;
}

std::string list(const std::vector<Syllable>& syllables, const std::set<std::size_t>& set) {
    std::string s;
    for (std::size_t i : set)
        s += " " + std::to_string(i) + ":" + syllables[i].text;
    return s;
}

TEST(LipStreams, ClosuresFallInTheSameSyllablesWhateverTheTimingFormat) {
    for (const Input& in : inputs()) {
        std::vector<Syllable> syl = in.u.syllables();
        std::set<std::size_t> expected;
        for (std::size_t i = 0; i < syl.size(); ++i)
            if (has_bilabial(in.u.lang, syl[i].text)) expected.insert(i);
        std::map<std::string, std::vector<std::string>> formats;
        if (in.u.name == "victoria-peak") {
            fs::path data = FAPGEN_TIMING_DATA;
            formats["htk-phones"] = {"--timing", (data / "vp-phones.lab").string()};
            formats["textgrid-phones"] = {"--timing", (data / "vp-phones.TextGrid").string()};
            formats["textgrid"] = {"--timing", (data / "vp.TextGrid").string()};
        } else {
            fs::path lab = work_dir() / (in.u.name + "-phones.lab");
            fs::path grid = work_dir() / (in.u.name + ".TextGrid");
            write_htk_phones(in.u, lab);
            write_textgrid(in.u, grid);
            formats["htk-phones"] = {"--timing", lab.string()};
            formats["textgrid-phones"] = {"--timing", grid.string(), "--tier", "phones"};
            formats["textgrid"] = {"--timing", grid.string()};
        }
        formats["audacity"] = {"--timing", in.audacity.string()};
        for (const auto& [format, timing] : formats) {
            Input renamed = in;
            renamed.u.name = in.u.name + "-" + format;
            auto got = closing_syllables(in.u.lang, syl, synth(renamed, "fap", "prosodic", timing),
                                         in.u.fps);
            EXPECT_EQ(got, expected)
                << in.u.name << " as " << format << ": closing" << list(syl, got)
                << "\nwith a bilabial" << list(syl, expected);
        }
    }
}

TEST(LipStreams, ClosuresFallInTheBilabialSyllablesThroughFapgenSpeak) {
#ifndef FAPGEN_SPEAK_BIN
    GTEST_SKIP() << "fapgen-speak is not built";
#else
    for (const Input& in : inputs()) {
        // The synthesis reads fapgen-speak's TextGrid (syllables with espeak-ng's phones); the
        // test takes the syllables' times from the same speech printed as Audacity labels
        // (espeak-ng speaks the same text the same way).
        fs::path timing = work_dir() / (in.u.name + "-speak.TextGrid");
        fs::path labels = work_dir() / (in.u.name + "-speak.txt");
        fs::path wav = work_dir() / (in.u.name + "-speak.wav");
        Process r =
            run(FAPGEN_SPEAK_BIN,
                {"--pw", in.pw.string(), "--lang", lang_key(in.u.lang), "--wav", wav.string()},
                in.u.name + "-speak");
        ASSERT_EQ(r.status, 0) << r.err;
        { std::ofstream(timing) << r.out; }
        Process a = run(FAPGEN_SPEAK_BIN,
                        {"--pw", in.pw.string(), "--lang", lang_key(in.u.lang), "--wav",
                         wav.string(), "--timing-format", "audacity"},
                        in.u.name + "-speak-labels");
        ASSERT_EQ(a.status, 0) << a.err;
        { std::ofstream(labels) << a.out; }
        std::vector<std::size_t> sizes;
        for (const auto& w : in.u.words)
            sizes.push_back(w.size());
        Utterance spoken = read_audacity(labels, in.u.name + "-speak", in.u.lang, in.u.fps, sizes);
        std::vector<Syllable> syl = spoken.syllables();
        ASSERT_EQ(syl.size(), in.u.syllables().size()) << r.out;
        std::set<std::size_t> expected;
        for (std::size_t i = 0; i < syl.size(); ++i)
            if (has_bilabial(in.u.lang, in.u.syllables()[i].text)) expected.insert(i);
        Input renamed = in;
        renamed.u.name = in.u.name + "-speak";
        auto got = closing_syllables(
            in.u.lang, syl, synth(renamed, "fap", "prosodic", {"--timing", timing.string()}),
            in.u.fps);
        EXPECT_EQ(got, expected) << in.u.name << " through fapgen-speak: closing" << list(syl, got)
                                 << "\nwith a bilabial" << list(syl, expected);
    }
#endif
}

} // namespace
