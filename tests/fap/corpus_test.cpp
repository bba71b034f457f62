// The real-world files in ../shared/fap-corpus/ (FAPGEN_CORPUS_DIR): all parse, a few frames
// have the values the files say, and read -> write -> read keeps every value.
#include "support.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <map>

namespace fapgen::fap {
namespace {

using test::codes;
using test::corpus_dir;
using test::corpus_files;
using test::read_file;
using test::read_text;
using Codes = std::vector<std::string>;

#define REQUIRE_CORPUS()                                                                           \
    if (corpus_dir().empty()) GTEST_SKIP() << "no corpus at " << FAPGEN_CORPUS_DIR

bool has(const Codes& c, const std::string& code) {
    return std::find(c.begin(), c.end(), code) != c.end();
}

const Frame& frame_at(const test::ReadResult& r, std::int64_t index) {
    for (const Frame& f : r.frames)
        if (f.index == index) return f;
    throw std::out_of_range("no frame " + std::to_string(index));
}

TEST(Corpus, EveryFileParses) {
    REQUIRE_CORPUS();
    const auto files = corpus_files();
    EXPECT_GE(files.size(), 24u);
    for (const auto& path : files) {
        SCOPED_TRACE(path.string());
        try {
            const auto r = read_file(path);
            EXPECT_GT(r.header.frame_count, 0);
            EXPECT_FALSE(r.frames.empty());
            EXPECT_EQ(r.frames.back().index, r.header.frame_count - 1);
        } catch (const Error& e) {
            ADD_FAILURE() << e.what();
        }
    }
}

TEST(Corpus, WarningsNameWhatEachPlayerWrote) {
    REQUIRE_CORPUS();
    for (const auto& path : corpus_files()) {
        SCOPED_TRACE(path.string());
        const std::string folder = path.parent_path().filename().string();
        const auto r = read_file(path);
        const Codes c = codes(r.diagnostics);
        if (folder == "greta") {
            EXPECT_TRUE(has(c, "name-with-spaces"));
            EXPECT_TRUE(has(c, "mask-69-tokens"));
            for (const Diagnostic& d : r.diagnostics)
                if (d.code == "mask-69-tokens") {
                    EXPECT_EQ(d.severity, Severity::warning);
                    EXPECT_NE(d.message.find("Xface and visage"), std::string::npos);
                }
        } else if (folder == "xface") {
            EXPECT_TRUE(has(c, "crlf"));
            EXPECT_FALSE(has(c, "mask-69-tokens"));
            EXPECT_FALSE(has(c, "numbered-from-1"));
        }
    }
}

TEST(Corpus, XfaceAngerFrames) {
    REQUIRE_CORPUS();
    const auto r = read_file(corpus_dir() / "xface" / "anger.fap");
    EXPECT_EQ(r.header.version, "2.1");
    EXPECT_EQ(r.header.name, "C:\\Users\\balci\\Work\\FACE\\exml2fap\\files\\TempFile");
    EXPECT_EQ(r.header.frame_rate, 25);
    EXPECT_EQ(r.header.frame_count, 108);
    ASSERT_EQ(r.frames.size(), 108u);
    // Frame 1 (lines 4-5): 48 FAPs masked, FAP 1-2 and 21-22 off.
    const Frame& f = r.frames[1];
    EXPECT_EQ(f.index, 1);
    EXPECT_EQ(f.mask.count(), 48u);
    EXPECT_FALSE(f.mask.test(1));
    EXPECT_FALSE(f.mask.test(21));
    EXPECT_FALSE(f.mask.test(61));
    EXPECT_TRUE(f.mask.test(63));
    const std::map<int, double> expected{{3, 0},   {4, 8},   {5, 10},  {6, 1},   {8, 8},
                                         {10, 10}, {19, -2}, {23, 1},  {25, -1}, {31, -1},
                                         {37, 1},  {48, 2},  {49, -5}, {50, -2}, {51, 8},
                                         {53, 1},  {57, 10}, {60, 0},  {63, 0}};
    for (auto [fap, value] : expected)
        EXPECT_EQ(f.value(fap), value) << "FAP " << fap;
    EXPECT_EQ(r.frames[0].value(4), 10);
    EXPECT_EQ(r.frames[0].value(48), 0);
}

TEST(Corpus, VrengJagHeadPitch) {
    REQUIRE_CORPUS();
    const auto r = read_file(corpus_dir() / "vreng" / "jag.fap");
    EXPECT_EQ(r.header.version, "2.0");
    EXPECT_EQ(r.header.name, "jag");
    EXPECT_EQ(r.header.frame_rate, 5);
    EXPECT_EQ(r.header.frame_count, 169);
    EXPECT_TRUE(has(codes(r.diagnostics), "tab-separator"));
    EXPECT_TRUE(has(codes(r.diagnostics), "version-2.0"));
    ASSERT_EQ(r.frames.size(), 169u);
    const Frame& f0 = r.frames[0];
    EXPECT_EQ(f0.mask.count(), 66u); // every low-level FAP
    EXPECT_FALSE(f0.mask.test(1));
    EXPECT_EQ(f0.value(kHeadPitchFap), -7716);
    EXPECT_EQ(f0.value(49), 2665);
    EXPECT_EQ(f0.value(50), -1389);
    EXPECT_EQ(f0.value(3), 57);
    EXPECT_EQ(f0.value(68), 0);
    const Frame& f1 = r.frames[1];
    EXPECT_EQ(f1.value(kHeadPitchFap), -7519);
    EXPECT_EQ(f1.value(49), 2705);
    EXPECT_EQ(f1.value(50), -1363);
    EXPECT_EQ(r.frames[168].value(49), 9486);
    EXPECT_EQ(r.frames[168].value(50), -10108);
}

TEST(Corpus, VrengEyesNumberedFromOne) {
    REQUIRE_CORPUS();
    const auto r = read_file(corpus_dir() / "vreng" / "eyes.fap");
    EXPECT_EQ(r.header.version, "2.0");
    EXPECT_EQ(r.header.frame_rate, 2);
    EXPECT_EQ(r.header.frame_count, 52);
    EXPECT_TRUE(has(codes(r.diagnostics), "numbered-from-1"));
    ASSERT_EQ(r.frames.size(), 52u);
    EXPECT_EQ(r.frames.front().index, 0); // the file's frame 1
    EXPECT_EQ(r.frames.back().index, 51); // the file's frame 52
    const Frame& last = r.frames.back();
    EXPECT_EQ(last.mask.count(), 8u);
    for (int fap = 19; fap <= 26; ++fap)
        EXPECT_TRUE(last.mask.test(fap));
    EXPECT_EQ(last.value(19), -500);
    EXPECT_EQ(last.value(21), 100);
    EXPECT_EQ(last.value(23), 0);
    EXPECT_EQ(last.value(26), -100);
}

TEST(Corpus, GretaSixtyNineTokenMask) {
    REQUIRE_CORPUS();
    const auto r = read_file(corpus_dir() / "greta" / "AU_Interpolation_1130.fap");
    EXPECT_EQ(r.header.name, "AU Interpolation_1130.fap");
    EXPECT_EQ(r.header.frame_count, 1);
    ASSERT_EQ(r.frames.size(), 1u);
    const Frame& f = r.frames[0];
    EXPECT_EQ(f.mask.count(), 4u);
    EXPECT_EQ(f.value(19), 313);
    EXPECT_EQ(f.value(20), 313);
    EXPECT_EQ(f.value(21), 66);
    EXPECT_EQ(f.value(22), 66);
    const Codes c = codes(r.diagnostics);
    EXPECT_TRUE(has(c, "mask-69-tokens"));
    EXPECT_TRUE(has(c, "name-with-spaces"));
}

TEST(Corpus, VrengAngerSecondFrame) {
    REQUIRE_CORPUS();
    const auto r = read_file(corpus_dir() / "vreng" / "anger.fap");
    EXPECT_EQ(r.header.frame_rate, 10);
    EXPECT_EQ(r.header.frame_count, 23);
    const Frame& f = frame_at(r, 1);
    EXPECT_EQ(f.mask.count(), 18u); // 31-38 and 51-60
    EXPECT_EQ(f.value(32), -18);
    EXPECT_EQ(f.value(38), 9);
    EXPECT_EQ(f.value(51), 0);
}

void expect_round_trip(const std::filesystem::path& path, WriteOptions options) {
    SCOPED_TRACE(path.string());
    const auto original = read_file(path);
    const std::string written = test::write_text(original.header, original.frames, options);
    const auto again = read_text(written, "rewritten.fap");
    EXPECT_TRUE(again.diagnostics.empty()) << again.diagnostics.front().message;
    EXPECT_EQ(again.header.frame_rate, original.header.frame_rate);
    EXPECT_EQ(again.header.frame_count, original.header.frame_count);
    EXPECT_EQ(again.header.version, "2.1");
    EXPECT_EQ(again.header.name, compatible_name(original.header.name));
    ASSERT_EQ(again.frames.size(), static_cast<std::size_t>(original.header.frame_count));
    std::size_t k = 0;
    for (const Frame& f : again.frames) {
        ASSERT_EQ(f.index, static_cast<std::int64_t>(&f - again.frames.data()));
        if (k < original.frames.size() && original.frames[k].index == f.index) {
            EXPECT_TRUE(test::same_animation(f, original.frames[k])) << "frame " << f.index;
            ++k;
        } else {
            EXPECT_TRUE(f.mask.none()) << "filled frame " << f.index; // a skipped frame
        }
    }
    EXPECT_EQ(k, original.frames.size());
}

TEST(Corpus, ReadWriteReadIsValueIdentical) {
    REQUIRE_CORPUS();
    for (const auto& path : corpus_files()) {
        expect_round_trip(path, {});
        expect_round_trip(path, {Player::xface});
    }
}

} // namespace
} // namespace fapgen::fap
