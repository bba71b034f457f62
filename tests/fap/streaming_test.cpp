// The reader streams: frames arrive while the input is still being produced, and it never
// needs the whole file.
#include "support.hpp"

#include <gtest/gtest.h>
#include <sstream>

namespace fapgen::fap {
namespace {

// Produces a stream of `frames` frames one frame at a time, only when the reader asks for more.
class FrameGenerator : public std::streambuf {
public:
    explicit FrameGenerator(std::int64_t frames) : frames_(frames) {
        chunk_ = "2.1 generated 25 " + std::to_string(frames) + "\n";
        setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
        for (int fap = 3; fap <= kFapCount; ++fap)
            mask_.set(fap);
        mask_text_ = test::mask_line(mask_) + "\n";
    }

    std::int64_t produced() const { return produced_; } // frames handed out so far
    std::size_t bytes() const { return bytes_; }
    std::size_t largest_chunk() const { return largest_; }

    static double value(std::int64_t frame, int fap) {
        return static_cast<double>((frame * 37 + fap * 101) % 20001 - 10000);
    }

protected:
    int_type underflow() override {
        bytes_ += chunk_.size();
        if (produced_ == frames_) return traits_type::eof();
        chunk_ = mask_text_ + std::to_string(produced_);
        for (int fap = 3; fap <= kFapCount; ++fap)
            chunk_ += " " + std::to_string(static_cast<std::int64_t>(value(produced_, fap)));
        chunk_ += '\n';
        ++produced_;
        largest_ = std::max(largest_, chunk_.size());
        setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
        return traits_type::to_int_type(chunk_[0]);
    }

private:
    std::int64_t frames_;
    std::int64_t produced_ = 0;
    std::size_t bytes_ = 0;
    std::size_t largest_ = 0;
    std::string chunk_;
    Mask mask_;
    std::string mask_text_;
};

TEST(Streaming, FramesArriveBeforeTheGeneratorFinishes) {
    constexpr std::int64_t kFrames = 10000;
    FrameGenerator gen(kFrames);
    std::istream in(&gen);
    Reader reader(in, "generated.fap");
    EXPECT_EQ(reader.header().frame_count, kFrames);
    EXPECT_EQ(gen.produced(), 0); // the header alone was read

    std::int64_t seen = 0;
    while (auto frame = reader.next()) {
        // Frame k is out as soon as the generator has made it, never more than one ahead.
        ASSERT_EQ(frame->index, seen);
        ASSERT_LE(gen.produced(), seen + 2);
        if (seen % 997 == 0) {
            for (int fap : {3, 48, 68})
                ASSERT_EQ(frame->value(fap), FrameGenerator::value(seen, fap));
        }
        ++seen;
    }
    EXPECT_EQ(seen, kFrames);
    EXPECT_EQ(gen.produced(), kFrames);
    EXPECT_GT(gen.bytes(), 4u << 20);      // a multi-megabyte stream...
    EXPECT_LT(gen.largest_chunk(), 1024u); // ...handed over a frame at a time
    for (const DeviationSeen& s : reader.deviations())
        EXPECT_EQ(s.count, 0u);
}

TEST(Streaming, StoppingEarlyDoesNotReadTheRest) {
    FrameGenerator gen(1'000'000); // ~500 MB if it were all read
    std::istream in(&gen);
    Reader reader(in, "huge.fap");
    for (int i = 0; i < 100; ++i)
        ASSERT_TRUE(reader.next().has_value());
    EXPECT_LE(gen.produced(), 101);
}

TEST(Streaming, ReaderToWriterPipelineKeepsValues) {
    constexpr std::int64_t kFrames = 2000;
    FrameGenerator gen(kFrames);
    std::istream in(&gen);
    Reader reader(in, "generated.fap");
    std::ostringstream out;
    Writer writer(out, reader.header());
    while (auto frame = reader.next())
        writer.write(*frame);
    writer.finish();
    const auto r = test::read_text(out.str());
    ASSERT_EQ(r.frames.size(), static_cast<std::size_t>(kFrames));
    EXPECT_TRUE(r.diagnostics.empty());
    for (std::int64_t i = 0; i < kFrames; i += 111)
        for (int fap = 3; fap <= kFapCount; ++fap)
            ASSERT_EQ(r.frames[static_cast<std::size_t>(i)].value(fap),
                      FrameGenerator::value(i, fap));
}

// Hands out a text a few bytes per read, as a slow pipe does.
class Trickle : public std::streambuf {
public:
    Trickle(std::string text, std::size_t step) : text_(std::move(text)), step_(step) {}

protected:
    int_type underflow() override {
        if (pos_ >= text_.size()) return traits_type::eof();
        const std::size_t n = std::min(step_, text_.size() - pos_);
        setg(text_.data() + pos_, text_.data() + pos_, text_.data() + pos_ + n);
        pos_ += n;
        return traits_type::to_int_type(*gptr());
    }

private:
    std::string text_;
    std::size_t step_;
    std::size_t pos_ = 0;
};

TEST(Streaming, LinesSplitAcrossReadsReadAsInOnePiece) {
    // CRLF endings, a comment, a decimal value and a last line without its newline, cut
    // into reads of every size from 1 to 9 bytes, so that line ends and tokens straddle them.
    Mask m;
    m.set(3);
    m.set(48);
    const std::string text = "2.1 trickle 25 3\r\n# note\r\n" + test::mask_line(m) +
                             "\r\n0 12 -340\r\n" + test::mask_line(m) + "\r\n1 -7 2.5\r\n" +
                             test::mask_line(m) + "\r\n2 0 99";
    const auto whole = test::read_text(text, "trickle.fap");
    ASSERT_EQ(whole.frames.size(), 3u);
    for (std::size_t step = 1; step <= 9; ++step) {
        Trickle trickle(text, step);
        std::istream in(&trickle);
        std::vector<Diagnostic> seen;
        Reader reader(in, "trickle.fap", [&](const Diagnostic& d) { seen.push_back(d); });
        std::vector<Frame> frames;
        while (auto f = reader.next())
            frames.push_back(*f);
        EXPECT_EQ(frames, whole.frames) << "reads of " << step << " bytes";
        ASSERT_EQ(seen.size(), whole.diagnostics.size()) << "reads of " << step << " bytes";
        for (std::size_t i = 0; i < seen.size(); ++i) {
            EXPECT_EQ(seen[i].code, whole.diagnostics[i].code);
            EXPECT_EQ(seen[i].where.line, whole.diagnostics[i].where.line);
            EXPECT_EQ(seen[i].where.column, whole.diagnostics[i].where.column);
        }
    }
}

} // namespace
} // namespace fapgen::fap
