// OpenFace 2's FeatureExtraction CSV: one row per frame and face, `timestamp` in seconds,
// `success` 0 or 1, `pose_Rx` the head's pitch in radians; header cells may carry leading
// spaces. Rows with success 0 are gaps. Of several faces (`face_id`), the one asked for, else
// the one with the most successful rows (the lowest id among equals).
#include "calibrate/readers.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>

namespace fapgen::synth::track_readers {
namespace {

struct Face {
    HeadTrack track;
    std::vector<std::size_t> lines;
    std::size_t successes = 0;
};

} // namespace

HeadTrack read_openface_csv(csv::Lines& lines, const std::vector<csv::Cell>& header,
                            const TrackReadOptions& options) {
    constexpr std::string_view kFormat = "an OpenFace CSV";
    const std::size_t time_column = csv::require_column(lines, header, "timestamp", kFormat);
    const std::size_t success_column = csv::require_column(lines, header, "success", kFormat);
    const std::size_t pitch_column = csv::require_column(lines, header, "pose_Rx", kFormat);
    std::optional<std::size_t> face_column;
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i].text == "face_id") face_column = i;
    const double scale =
        face_heights_per_radian(options.gain_au_per_face_height) * (options.invert ? -1.0 : 1.0);
    std::map<long long, Face> faces;
    while (lines.next()) {
        const std::vector<csv::Cell> cells = csv::split(lines.line());
        long long id = 0;
        if (face_column) {
            const csv::Cell& cell = lines.cell(cells, *face_column, "face_id");
            const double value = lines.number(cell, "a face id");
            if (value != std::floor(value) || std::abs(value) > 1e15)
                throw lines.error(
                    cell.column, cell.text.size(), "track-number",
                    fmt::format("expected a face id (a whole number), found '{}'", cell.text));
            id = static_cast<long long>(value);
        }
        const csv::Cell& time = lines.cell(cells, time_column, "timestamp");
        const csv::Cell& success = lines.cell(cells, success_column, "success");
        const csv::Cell& pitch = lines.cell(cells, pitch_column, "pose_Rx");
        if (success.text != "0" && success.text != "1")
            throw lines.error(success.column, success.text.size(), "track-number",
                              fmt::format("expected success, 0 or 1, found {}",
                                          success.text.empty()
                                              ? std::string("nothing")
                                              : fmt::format("'{}'", success.text)));
        const bool ok = success.text == "1";
        const double radians = lines.number(pitch, "pose_Rx (radians)");
        Face& face = faces[id];
        if (face.track.source.empty()) face.track.source = lines.file();
        TrackSample sample{lines.seconds(time), std::nullopt};
        if (ok) {
            sample.pitch = radians * scale;
            ++face.successes;
        }
        csv::append_sample(lines, time, face.track, face.lines, sample);
    }
    const SourceLocation end{lines.file(), lines.number(), 1};
    const std::string last_line = lines.line();
    const Face* chosen = nullptr;
    if (options.face_id) {
        auto it = faces.find(*options.face_id);
        if (it == faces.end())
            throw error_at(
                end, last_line, 1, "track-no-samples",
                fmt::format("expected rows of face {} (--face-id), found {}", *options.face_id,
                            faces.empty() ? std::string("no rows")
                                          : fmt::format("{} other faces", faces.size())));
        chosen = &it->second;
    } else {
        for (const auto& [id, face] : faces)
            if (!chosen || face.successes > chosen->successes) chosen = &face;
    }
    if (!chosen) {
        HeadTrack none;
        none.source = lines.file();
        csv::require_samples(none, "row", end, last_line);
    }
    HeadTrack track = chosen->track;
    csv::require_samples(track, "row with success 1", end, last_line);
    track.rate = csv::median_rate(track);
    return track;
}

} // namespace fapgen::synth::track_readers
