// Reading a head track: the format from the first line (or --track-format), then its reader;
// and a .fap stream's FAP 48 as a track.
#include "calibrate/readers.hpp"
#include "fapgen/fap/reader.hpp"

#include <array>
#include <fmt/format.h>
#include <sstream>

namespace fapgen::synth {
namespace {

constexpr std::array<TrackFormatInfo, 4> kTrackFormats{{
    {TrackFormat::track, "track",
     "time,pitch_face_heights: seconds and face heights, downward positive (--dump-track)"},
    {TrackFormat::openface, "openface",
     "OpenFace 2 FeatureExtraction CSV: timestamp, success, pose_Rx in radians"},
    {TrackFormat::degrees, "degrees", "time,pitch: seconds and degrees, downward positive"},
    {TrackFormat::fap, "fap", "a .fap stream's FAP 48 (head_pitch)"},
}};

} // namespace

std::span<const TrackFormatInfo> track_format_table() {
    return kTrackFormats;
}

const TrackFormatInfo& track_format_info(TrackFormat format) {
    return kTrackFormats[static_cast<std::size_t>(format)];
}

std::optional<TrackFormat> find_track_format(std::string_view key) {
    for (const TrackFormatInfo& f : kTrackFormats)
        if (f.key == key) return f.format;
    return std::nullopt;
}

TrackFormat sniff_track_format(std::string_view first_line, const std::string& file_name) {
    if (first_line.starts_with("\xEF\xBB\xBF")) first_line.remove_prefix(3);
    if (first_line.find(',') == std::string_view::npos) return TrackFormat::fap;
    const std::vector<csv::Cell> cells = csv::split(first_line);
    auto has = [&](std::string_view name) {
        for (const csv::Cell& c : cells)
            if (c.text == name) return true;
        return false;
    };
    if (has("pitch_face_heights")) return TrackFormat::track;
    if (has("pose_Rx") || has("timestamp")) return TrackFormat::openface;
    if (has("time") && has("pitch")) return TrackFormat::degrees;
    throw error_at({file_name, 1, 1}, std::string(first_line), first_line.size(), "track-format",
                   fmt::format("expected the header of a head track (time,pitch_face_heights; "
                               "time,pitch in degrees; OpenFace's timestamp, success, pose_Rx), "
                               "found '{}'; --track-format names the format",
                               first_line));
}

namespace track_readers {

HeadTrack read_fap_track(std::istream& in, const std::string& file_name,
                         const TrackReadOptions& options, const std::string& first_line) {
    fap::Reader reader(in, file_name);
    HeadTrack track;
    track.source = file_name;
    track.rate = reader.header().frame_rate;
    const double scale = (options.invert ? -1.0 : 1.0) / options.gain_au_per_face_height;
    const auto rate = static_cast<std::int64_t>(track.rate);
    const bool whole = static_cast<double>(rate) == track.rate;
    std::int64_t last = -1;
    while (auto frame = reader.next()) {
        if (frame->index < 0 || frame->index <= last) continue;
        last = frame->index;
        // Whole rates on FrameClock's exact base; others rounded to the tick.
        const Ticks time =
            whole ? FrameClock{static_cast<int>(rate)}.time_of(frame->index)
                  : std::llround(static_cast<double>(frame->index) * kTicksPerSecond / track.rate);
        TrackSample sample{time, std::nullopt};
        if (frame->mask.test(fap::kHeadPitchFap))
            sample.pitch = frame->value(fap::kHeadPitchFap) * scale;
        track.samples.push_back(sample);
    }
    csv::require_samples(track, "frame animating FAP 48 (head_pitch)", {file_name, 1, 1},
                         first_line);
    return track;
}

} // namespace track_readers

HeadTrack read_track(std::istream& in, const std::string& file_name,
                     const TrackReadOptions& options, TrackFormat* format_read) {
    // The first line decides the format; a .fap stream is then read from the start.
    std::string first;
    std::getline(in, first);
    if (in.bad())
        throw error_at({file_name, 0, 0}, "", 1, "read-error",
                       "expected a readable file, found a read error");
    if (first.empty() && in.eof())
        throw error_at({file_name, 1, 1}, "", 1, "track-empty",
                       "expected a head track, found an empty file");
    if (!first.empty() && first.back() == '\r') first.pop_back();
    const TrackFormat format =
        options.format ? *options.format : sniff_track_format(first, file_name);
    if (format_read) *format_read = format;
    if (format == TrackFormat::fap) {
        std::stringstream whole;
        whole << first << '\n';
        if (in.peek() != std::char_traits<char>::eof()) whole << in.rdbuf();
        if (in.bad())
            throw error_at({file_name, 0, 0}, "", 1, "read-error",
                           "expected a readable file, found a read error");
        return track_readers::read_fap_track(whole, file_name, options, first);
    }
    std::istringstream header_line(first + "\n");
    csv::Lines header_lines(header_line, file_name);
    if (!header_lines.next())
        throw error_at({file_name, 1, 1}, first, 1, "track-empty",
                       "expected a header line, found a blank line");
    const std::vector<csv::Cell> header = csv::split(header_lines.line());
    csv::Lines lines(in, file_name);
    lines.skip_to(1, header_lines.line());
    switch (format) {
    case TrackFormat::track:
        return track_readers::read_track_csv(lines, header, options);
    case TrackFormat::degrees:
        return track_readers::read_degrees_csv(lines, header, options);
    case TrackFormat::openface:
        return track_readers::read_openface_csv(lines, header, options);
    case TrackFormat::fap:
        break;
    }
    return {};
}

} // namespace fapgen::synth
