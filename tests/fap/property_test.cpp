// No byte sequence crashes the reader or makes it hang: random bytes, random token soup and
// mutations of valid streams either parse or throw fapgen::Error with a real location. What
// parses also converts and reads back. Fixed seeds; FAPGEN_PROPERTY_SEED and
// FAPGEN_PROPERTY_SCALE (a multiplier on the iteration counts) run it longer or elsewhere.
#include "mutation.hpp"
#include "support.hpp"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>

namespace fapgen::fap {
namespace {

std::uint64_t seed() {
    const char* s = std::getenv("FAPGEN_PROPERTY_SEED");
    return s ? std::strtoull(s, nullptr, 10) : 20240611u;
}

int scaled(int iterations) {
    const char* s = std::getenv("FAPGEN_PROPERTY_SCALE");
    const int scale = s ? std::max(1, std::atoi(s)) : 1;
    return iterations * scale;
}

// Reads `input` to the end. Returns true when it parsed; records a failure on anything but a
// well-formed fapgen::Error.
bool check(const std::string& input, std::string* parsed_back = nullptr) {
    try {
        std::istringstream in(input);
        std::vector<Diagnostic> seen;
        Reader reader(in, "fuzz.fap", [&](const Diagnostic& d) { seen.push_back(d); });
        std::vector<Frame> frames;
        std::int64_t previous = -1;
        while (auto frame = reader.next()) {
            EXPECT_GT(frame->index, previous);
            EXPECT_LT(frame->index, reader.header().frame_count);
            previous = frame->index;
            frames.push_back(*frame);
        }
        for (const Diagnostic& d : seen) {
            EXPECT_NE(d.severity, Severity::error);
            EXPECT_GE(d.where.line, 1u);
            EXPECT_GE(d.where.column, 1u);
            EXPECT_FALSE(d.code.empty());
        }
        const Header& h = reader.header();
        EXPECT_GT(h.frame_rate, 0);
        EXPECT_LE(h.frame_rate, 1000);
        EXPECT_GE(h.frame_count, 0);
        // What parses converts, and the conversion reads back clean with the same animation.
        // (Frame counts are bounded here only to keep the test fast: the writer fills gaps.)
        if (h.frame_count <= 20000) {
            std::ostringstream out;
            Writer writer(out, h);
            for (const Frame& f : frames)
                writer.write(f);
            writer.finish();
            const auto again = test::read_text(out.str(), "converted.fap");
            // FAPs 1 and 2 keep their standard layout, the one warning no layout avoids.
            for (const Diagnostic& d : again.diagnostics)
                EXPECT_EQ(d.code, "high-level-fap")
                    << "converted stream has " << d.code << " from:\n"
                    << input.substr(0, 300);
            EXPECT_EQ(again.frames.size(), static_cast<std::size_t>(h.frame_count));
            if (parsed_back) *parsed_back = out.str();
        }
        return true;
    } catch (const Error& e) {
        const Diagnostic& d = e.diagnostic();
        EXPECT_EQ(d.severity, Severity::error);
        EXPECT_GE(d.where.line, 1u) << e.what();
        EXPECT_GE(d.where.column, 1u) << e.what();
        EXPECT_FALSE(d.code.empty()) << e.what();
        EXPECT_FALSE(d.message.empty());
        EXPECT_FALSE(render(d).empty());
        EXPECT_LE(d.source_line.size(), kMaxLineLength);
        return false;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "unexpected exception " << e.what() << " on:\n" << input.substr(0, 300);
        return false;
    }
}

// Valid streams to mutate: the corpus when present, and generated streams in every dialect.
std::vector<std::string> seeds(std::mt19937_64& rng) {
    std::vector<std::string> out;
    for (const auto& path : test::corpus_files()) {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        out.push_back(s.str());
    }
    auto value = [&] { return std::to_string(static_cast<int>(rng() % 2001) - 1000); };
    const std::vector<std::string> headers{"2.1 gen 25 ", "2.0 gen 5 ", "2.1 two words 10 ",
                                           "2.2 v 29.97 "};
    for (int variant = 0; variant < 16; ++variant) {
        const int frames = 1 + variant % 5;
        const bool crlf = variant & 1, tabs = variant & 2, comments = variant & 4,
                   high = variant & 8, from1 = variant % 3 == 0;
        const std::string eol = crlf ? "\r\n" : "\n";
        const std::string sep = tabs ? "\t" : " ";
        std::string s = comments ? "# generated" + eol : "";
        s += headers[static_cast<std::size_t>(variant) % headers.size()] + std::to_string(frames) +
             eol;
        for (int i = 0; i < frames; ++i) {
            Mask m;
            m.set(48);
            m.set(3 + (variant + i) % 60);
            if (high) m.set(1), m.set(2);
            s += test::mask_line(m, variant % 7 == 0 ? 69 : 68) + eol;
            if (comments) s += "#c" + eol;
            s += std::to_string(i + (from1 ? 1 : 0));
            if (high)
                s += sep + "1" + sep + "2" + sep + "3" + sep + "4" + sep + "5" + sep + "6" + sep +
                     "7" + sep + "8" + sep + "9" + sep + "10";
            for (int k = 0; k < (m.test(48) && m.count() - (high ? 2 : 0) == 2 ? 2 : 1); ++k)
                s += sep + value() + (variant % 5 == 0 ? ".5" : "");
            s += eol;
        }
        out.push_back(s);
    }
    return out;
}

// What matters to the .fap grammar, and numbers at and beyond its limits.
const fapgen::test::MutationTokens kTokens{
    {"\n",
     "\r\n",
     "\r",
     "\t",
     " ",
     "  ",
     "#",
     "0",
     "1",
     "-",
     "+",
     ".",
     "e",
     "9",
     "nan",
     "inf",
     "1e999",
     "-0",
     "\xEF\xBB\xBF",
     std::string(1, '\0'),
     "\xff",
     "2147483648",
     "99999999999999999999"},
    {"2147483647", "2147483648", "-2147483648", "99999999999999999999", "1e999", "nan", "inf", "-0",
     "-1", "0.5", "1e-9", "9223372036854775807", "1000000000", "1000000001", "0x10"}};

std::string mutate(const std::string& s, std::mt19937_64& rng) {
    return fapgen::test::mutate(s, rng, kTokens);
}

class Property : public ::testing::Test {
protected:
    void SetUp() override { start_ = std::chrono::steady_clock::now(); }
    void TearDown() override {
        const auto elapsed = std::chrono::steady_clock::now() - start_;
        // Generous bound: a hang or a quadratic path would blow far past it.
        EXPECT_LT(std::chrono::duration_cast<std::chrono::seconds>(elapsed).count(), 60);
    }

private:
    std::chrono::steady_clock::time_point start_;
};

TEST_F(Property, SeedsAreValid) {
    std::mt19937_64 rng(seed());
    for (const std::string& s : seeds(rng)) {
        std::string converted;
        EXPECT_TRUE(check(s, &converted)) << s.substr(0, 400);
    }
}

TEST_F(Property, RandomBytesNeverCrash) {
    std::mt19937_64 rng(seed());
    for (int i = 0; i < scaled(3000); ++i) {
        std::string s(static_cast<std::size_t>(rng() % 400), '\0');
        for (char& c : s)
            c = static_cast<char>(rng() % 256);
        if (i % 3 == 0) s = "2.1 x 25 " + std::to_string(rng() % 4) + "\n" + s;
        check(s);
        if (HasFailure()) break;
    }
}

TEST_F(Property, RandomTokenSoupNeverCrashes) {
    static const std::vector<std::string> tokens{
        "0", "1",   " ",   " ",  " ",   "\n",   "\n", "\r\n", "\t",
        "#", "2.1", "2.0", "25", "-3",  "1.5",  "x",  "nan",  "\xEF\xBB\xBF",
        "",  "00",  "+",   "-",  "1e5", "1000", "0.0"};
    std::mt19937_64 rng(seed() + 1);
    int parsed = 0;
    for (int i = 0; i < scaled(3000); ++i) {
        std::string s = "2.1 soup 25 " + std::to_string(rng() % 3) + "\n";
        const int n = static_cast<int>(rng() % 300);
        for (int k = 0; k < n; ++k)
            s += tokens[rng() % tokens.size()];
        parsed += check(s) ? 1 : 0;
        if (HasFailure()) break;
    }
    RecordProperty("parsed", parsed);
}

TEST_F(Property, MutatedStreamsNeverCrash) {
    std::mt19937_64 rng(seed() + 2);
    const auto valid = seeds(rng);
    ASSERT_FALSE(valid.empty());
    int parsed = 0, failed = 0;
    for (int i = 0; i < scaled(4000); ++i) {
        const std::string& base = valid[static_cast<std::size_t>(rng() % valid.size())];
        if (check(mutate(base, rng)))
            ++parsed;
        else
            ++failed;
        if (HasFailure()) break;
    }
    // Both outcomes occur: the mutations reach past the header and into the frames.
    EXPECT_GT(parsed, 100);
    EXPECT_GT(failed, 100);
}

} // namespace
} // namespace fapgen::fap
