// Writes a small stream with the installed fapgen library, reads it back, and prints what it
// read; the test compares that with what was written.
#include <cstdio>
#include <fapgen/fap/reader.hpp>
#include <fapgen/fap/writer.hpp>
#include <sstream>
#ifdef FAPGEN_HAVE_VIDEO
#include <fapgen/fap/diagnostic.hpp>
#include <fapgen/synth/video_track.hpp>
#endif

int main(int, char** argv) {
    using namespace fapgen::fap;
    Header header;
    header.name = "consumer";
    header.frame_count = 3;
    std::stringstream text;
    Writer writer(text, header);
    for (int i = 0; i < 3; ++i) {
        Frame frame;
        frame.index = i;
        frame.animate(kHeadPitchFap, 1000.0 * i);
        writer.write(frame);
    }
    writer.finish();

    Reader reader(text, "consumer.fap");
    double sum = 0;
    int frames = 0;
    while (auto frame = reader.next()) {
        sum += frame->value(kHeadPitchFap);
        ++frames;
    }
    std::printf("%d frames, %s sum %.0f\n", frames,
                std::string(fap_info(kHeadPitchFap).name).c_str(), sum);
#ifdef FAPGEN_HAVE_VIDEO
    // The video component loads its module and reports a file that is no video (this program).
    try {
        fapgen::synth::measure_video(argv[0], {});
        return 1;
    } catch (const fapgen::Error& e) {
        std::printf("video: %s: %s\n", e.diagnostic().code.c_str(), e.diagnostic().message.c_str());
        if (e.diagnostic().code != "read-error") return 1;
    }
#endif
    return frames == 3 && sum == 3000.0 ? 0 : 1;
}
