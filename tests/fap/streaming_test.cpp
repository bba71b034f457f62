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

} // namespace
} // namespace fapgen::fap
