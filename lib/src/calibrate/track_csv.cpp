// The track CSV (head_track.hpp): write_track_csv and its reader, and the plain `time,pitch`
// CSV in degrees that shares its layout.
#include "calibrate/readers.hpp"

#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <ostream>

namespace fapgen::synth {
namespace {

// Ticks as seconds with six decimals, rounded to the microsecond (halves away from zero).
std::string six_decimals(Ticks ticks) {
    const bool negative = ticks < 0;
    Ticks magnitude = negative ? -ticks : ticks;
    Ticks micros = (magnitude + 5) / 10;
    return fmt::format("{}{}.{:06d}", negative && micros != 0 ? "-" : "", micros / 1'000'000,
                       micros % 1'000'000);
}

std::string pitch_text(double pitch) {
    std::string text = fmt::format("{:.6f}", pitch);
    if (text == "-0.000000") text.erase(0, 1); // no negative zero
    return text;
}

// The rows of a two-column CSV under a header already read: time, then pitch (empty: a gap),
// the pitch scaled by `scale`.
HeadTrack read_two_columns(csv::Lines& lines, const std::vector<csv::Cell>& header,
                           std::string_view pitch_name, std::string_view format, double scale) {
    const std::size_t time_column = csv::require_column(lines, header, "time", format);
    const std::size_t pitch_column = csv::require_column(lines, header, pitch_name, format);
    HeadTrack track;
    track.source = lines.file();
    std::vector<std::size_t> sample_lines;
    while (lines.next()) {
        const std::vector<csv::Cell> cells = csv::split(lines.line());
        const csv::Cell& time = lines.cell(cells, time_column, "time");
        const csv::Cell& pitch = lines.cell(cells, pitch_column, pitch_name);
        TrackSample sample{lines.seconds(time), std::nullopt};
        if (!pitch.text.empty()) sample.pitch = lines.number(pitch, "a pitch") * scale;
        csv::append_sample(lines, time, track, sample_lines, sample);
    }
    csv::require_samples(track, "row", {lines.file(), lines.number(), 1}, lines.line());
    track.rate = csv::median_rate(track);
    return track;
}

} // namespace

void write_track_csv(const HeadTrack& track, std::ostream& out) {
    out << "time,pitch_face_heights\n";
    for (const TrackSample& s : track.samples) {
        out << six_decimals(s.time) << ',';
        if (s.pitch) out << pitch_text(*s.pitch);
        out << '\n';
    }
}

namespace track_readers {

HeadTrack read_track_csv(csv::Lines& lines, const std::vector<csv::Cell>& header,
                         const TrackReadOptions& options) {
    return read_two_columns(lines, header, "pitch_face_heights", "a track CSV",
                            options.invert ? -1.0 : 1.0);
}

HeadTrack read_degrees_csv(csv::Lines& lines, const std::vector<csv::Cell>& header,
                           const TrackReadOptions& options) {
    const double scale = std::numbers::pi / 180.0 *
                         face_heights_per_radian(options.gain_au_per_face_height) *
                         (options.invert ? -1.0 : 1.0);
    return read_two_columns(lines, header, "pitch", "a time,pitch CSV", scale);
}

} // namespace track_readers
} // namespace fapgen::synth
