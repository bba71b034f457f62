// Writes a small stream with the installed fapgen library, reads it back, and prints what it
// read; the test compares that with what was written.
#include <cstdio>
#include <fapgen/fap/reader.hpp>
#include <fapgen/fap/writer.hpp>
#include <sstream>

int main() {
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
    return frames == 3 && sum == 3000.0 ? 0 : 1;
}
