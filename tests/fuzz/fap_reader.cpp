// The .fap reader as `validate` and `convert` drive it: the header, then every frame, each
// written again by the writer (to memory) in the form of one of the players or of all of them;
// what the writer wrote must read back with every frame in place.
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/writer.hpp"
#include "fuzz_target.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace {

// Frames the writer fills between a frame and the next one it is given; beyond this an input of
// a few bytes (a header and one frame numbered 999,999,998) would make the target write a billion
// empty frames, which measures the disk, not the reader.
constexpr std::int64_t kMaxWrittenFrames = 100'000;

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace fapgen;
    std::istringstream in{std::string(fuzz::as_text(data, size))};
    std::size_t warnings = 0;
    try {
        fap::Reader reader(in, "fuzz.fap", [&](const Diagnostic&) { ++warnings; });
        // The input's size picks the form written, so that every player's is reached.
        const auto players = fap::player_table();
        fap::WriteOptions options;
        if (const std::size_t pick = size % (players.size() + 1); pick < players.size())
            options.target = players[pick].player;
        std::ostringstream out;
        fap::Writer writer(out, reader.header(), options);
        bool writing = true;
        while (auto frame = reader.next()) {
            if (frame->index >= kMaxWrittenFrames) writing = false;
            if (writing) writer.write(*frame);
        }
        if (!writing || reader.header().frame_count > kMaxWrittenFrames) return 0;
        writer.finish();
        // What `convert` writes is a stream every reader takes, with every frame present.
        std::istringstream written(out.str());
        try {
            fap::Reader again(written, "converted.fap");
            std::int64_t frames = 0;
            while (auto frame = again.next())
                if (frame->index != frames++) std::abort();
            if (frames != again.header().frame_count) std::abort();
        } catch (const Error& e) {
            std::fprintf(stderr, "the converted stream does not read back: %s\n",
                         render(e.diagnostic()).c_str());
            std::abort();
        }
    } catch (const Error& e) {
        fuzz::check_located(e.diagnostic(), {"fuzz.fap"});
    }
    return 0;
}
