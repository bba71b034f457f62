// fapgen calibrate: the head model fitted to a speaker from a head-pose track (docs/calibrate.md).
#include "analysis_report.hpp"
#include "command.hpp"
#include "fapgen/fap/json.hpp"
#include "fapgen/fap/output.hpp"
#include "fapgen/synth/calibrate.hpp"
#include "fapgen/synth/settings.hpp"
#include "input.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "utterance_options.hpp"

#ifdef FAPGEN_HAVE_VIDEO
#include "fapgen/synth/video_track.hpp"
#endif

#include <cmath>
#include <fmt/format.h>
#include <iostream>

namespace fapgen::cli {
namespace {

using namespace fapgen::synth;
using fap::JsonWriter;

std::size_t measured_words(const StreamAnalysis& a) {
    std::size_t n = 0;
    for (const WordMeasure& m : a.words)
        n += m.frames > 0 ? 1 : 0;
    return n;
}

void print_text(const HeadTrack& track, std::string_view format, std::string_view reference,
                const Calibration& c, std::string_view estimator, std::string_view avg_estimator) {
    fmt::print("{}: {} track (reference {}), {} samples at {:.3f} per second, measured at {} fps "
               "({} of {} "
               "frames gaps); {} of {} prosodic words measured; positions in face heights "
               "(head_pitch / {}), downward positive\n",
               track.source, format, reference, track.samples.size(), track.rate, c.fps,
               c.gap_frames, c.frames, measured_words(c.analysis), c.analysis.words.size(),
               c.settings.gain_au_per_face_height);
    print_groups_text(c.analysis.groups);
    print_peaks_text(c.analysis);
    fmt::print("\nThe model's points (Avg by the {} of the PWs' averages; Eq. 1 Amp = lowest - "
               "Avg per PW, its range by the {} estimator):\n",
               avg_estimator, estimator);
    fmt::print("  {:<6} {:<9} {:>4}  {:>15} {:>7} {:>7}  {:>17} {:>8}  {}\n", "point", "(P,A)",
               "PWs", "Eq.1 Amp seen", "mean", "sd", "Amp range", "Avg", "");
    for (const PointCalibration& p : c.points) {
        const ExpressivityPoint& e = p.after;
        std::string seen = p.words ? fmt::format("{:.4f}-{:.4f}", p.amp_min_seen, p.amp_max_seen)
                                   : std::string("-");
        fmt::print("  {:<6} {:<9} {:>4}  {:>15} {:>7.4f} {:>7.4f}  [{:.4f}, {:.4f}] {:>8.4f}  {}\n",
                   p.index + 1, pa_text(p.pleasure, p.arousal), p.words, seen, p.amp_mean, p.amp_sd,
                   e.amp_min, e.amp_max, e.avg,
                   p.calibrated ? "measured"
                                : fmt::format("kept (fewer than {} PWs)", c.min_words));
    }
}

void print_json(const HeadTrack& track, std::string_view format, std::string_view reference,
                const Calibration& c, std::string_view estimator, std::string_view avg_estimator) {
    JsonWriter j;
    j.begin_object();
    j.key("track").value(track.source);
    j.key("format").value(format);
    j.key("reference").value(reference);
    j.key("samples").value(track.samples.size());
    j.key("rate").value(track.rate);
    j.key("fps").value(c.fps);
    j.key("frames").value(c.frames);
    j.key("gap_frames").value(c.gap_frames);
    j.key("gain_au_per_face_height").value(c.settings.gain_au_per_face_height);
    j.key("estimator").value(estimator);
    j.key("avg_estimator").value(avg_estimator);
    j.key("min_words").value(c.min_words);
    j.key("words").begin_array();
    for (const WordMeasure& m : c.analysis.words) {
        j.begin_object();
        j.key("index").value(m.word_index + 1);
        j.key("pleasure").value(m.pleasure);
        j.key("arousal").value(m.arousal);
        j.key("frames").value(m.frames);
        if (m.frames > 0) {
            j.key("amplitude").value(m.amplitude);
            j.key("average").value(m.average);
            j.key("lowest").value(m.lowest);
            j.key("eq1_amp").value(m.nod_amp);
            j.key("peak_frame").value(m.peak_frame);
            j.key("peak_syllable");
            if (m.peak_syllable)
                j.value(*m.peak_syllable + 1);
            else
                j.null();
            j.key("peak_is");
            if (m.peak_syllable)
                j.value(peak_rule_info(m.peak_class).key);
            else
                j.null();
        }
        j.key("rule_syllable").value(m.rule_choice.syllable + 1);
        j.key("peak_on_rule_syllable").value(m.peak_on_rule_syllable);
        j.end_object();
    }
    j.end_array();
    groups_json(j, c.analysis.groups);
    peaks_json(j, c.analysis);
    j.key("points").begin_array();
    for (const PointCalibration& p : c.points) {
        j.begin_object();
        j.key("point").value(p.index + 1);
        j.key("pleasure").value(p.pleasure);
        j.key("arousal").value(p.arousal);
        j.key("words").value(p.words);
        j.key("calibrated").value(p.calibrated);
        j.key("amp_min").value(p.after.amp_min);
        j.key("amp_max").value(p.after.amp_max);
        j.key("avg").value(p.after.avg);
        j.key("base_amp_min").value(p.before.amp_min);
        j.key("base_amp_max").value(p.before.amp_max);
        j.key("base_avg").value(p.before.avg);
        if (p.words) {
            j.key("eq1_amp_min_seen").value(p.amp_min_seen);
            j.key("eq1_amp_max_seen").value(p.amp_max_seen);
            j.key("eq1_amp_mean").value(p.amp_mean);
            j.key("eq1_amp_sd").value(p.amp_sd);
            j.key("average_sd").value(p.avg_sd);
        }
        j.end_object();
    }
    j.end_array();
    j.end_object();
    std::cout << j.str();
}

int run_calibrate_command(const std::vector<std::string>& args) {
    CommandLine cl{
        "calibrate",
        "fapgen calibrate (--track FILE | --video FILE) --pw ANNOTATION --timing TIMING "
        "[-o MODEL.toml] [options]",
        "Fits the head model to a speaker (docs/calibrate.md): reads the speaker's head track "
        "(a track CSV, OpenFace 2's CSV, a time,pitch CSV in degrees, a .fap stream's FAP 48, "
        "or a video with the video component), takes its time 0 as the timing's, resamples it "
        "onto a frame clock and measures each prosodic word as `fapgen analyze` does. Prints "
        "the statistics by (P,A) (Table 3), where the peaks fell (Table 4) and each model "
        "point's Amp range and Avg; -o writes them as the model file `fapgen synth --model` "
        "reads. Points with fewer than --min-words PWs keep the base model's values (--model). "
        "Input errors are reported as FILE:LINE:COL and exit with status 1; nothing is "
        "written then."};
    UtteranceOptions uo;
    std::string track_path, video_path, method_text = "refined", track_format = "auto";
    std::string out_path, dump_path, format_text, estimator_text = "order", avg_text = "mode";
    std::string reference_text;
    double gain = 0, offset = 0;
    int fps = 0;
    long long face_id = -1;
    std::size_t min_words = 10;
    bool invert = false, quiet = false;
    uo.add(cl);
    add_format_option(cl, format_text);
    std::string formats = "auto";
    for (const TrackFormatInfo& f : track_format_table())
        formats += "|" + std::string(f.key);
    std::string format_help =
        fmt::format("the track's format, {} (auto: from its first line)", formats);
    for (const TrackFormatInfo& f : track_format_table())
        format_help += fmt::format("\n  {:<9} {}", f.key, f.description);
    cl.options.add_options()("track", po::value(&track_path),
                             "the head track to measure (a file; see --track-format)")(
        "video", po::value(&video_path),
        "a video of the speaker, tracked by the video component (built with "
        "-DFAPGEN_BUILD_VIDEO=ON)")("method", po::value(&method_text)->default_value("refined"),
                                    "--video: box (the detector's box) or refined (template "
                                    "matching on the first face)")(
        "track-format", po::value(&track_format)->default_value("auto"),
        format_help.c_str())("output,o", po::value(&out_path), "write the model file (TOML) here")(
        "dump-track", po::value(&dump_path),
        "write the track read or measured as a track CSV (time,pitch_face_heights)")(
        "gain", po::value(&gain),
        "AU of head_pitch per face height, to turn angles into face heights (default: the "
        "model's head.gain_au_per_face_height, 50000)")(
        "reference", po::value(&reference_text),
        "the track's pitch 0: first (the first sample with a pitch, as the paper measures from "
        "the video's first frame; the default for openface and degrees tracks and videos) or "
        "zero (as read; the default for track CSVs and .fap streams)")(
        "invert-pitch", po::bool_switch(&invert),
        "the track's pitch is upward positive: negate it")(
        "face-id", po::value(&face_id),
        "OpenFace: the face_id to take (default: the face with the most successful frames)")(
        "offset", po::value(&offset)->default_value(0),
        "the track's time, in seconds, at the timing's time 0")(
        "fps", po::value(&fps)->default_value(0),
        "frame clock of the measurement, 1 to 1000 (default: the track's rate rounded up)")(
        "min-words", po::value(&min_words)->default_value(10),
        "fewest PWs a model point is fitted from (2 or more)")(
        "estimator", po::value(&estimator_text)->default_value("order"),
        "Amp range estimator: order (the unbiased ends of a uniform from its extremes) or sd "
        "(mean +- sqrt(3) sd)")("avg-estimator", po::value(&avg_text)->default_value("mode"),
                                "Avg estimator: mode (the half-sample mode of the PWs' average "
                                "positions), median or mean (as the paper)")(
        "quiet,q", po::bool_switch(&quiet), "no progress line");
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    auto format = parse_format(cl.command, format_text);
    if (!format) return kExitTrouble;
    if (track_path.empty() == video_path.empty()) {
        print_usage_error(cl.command, "expected one of --track FILE and --video FILE");
        return kExitTrouble;
    }
    if (track_path == "-" && (uo.pw_path == "-" || uo.timing_path == "-")) {
        print_usage_error(cl.command, "expected at most one input on standard input ('-')");
        return kExitTrouble;
    }
    if (*format == ReportFormat::json && (out_path == "-" || dump_path == "-")) {
        print_usage_error(cl.command, "--format json: the report takes standard output; expected "
                                      "-o and --dump-track to name files");
        return kExitTrouble;
    }
    if (!out_path.empty() && out_path == dump_path) {
        print_usage_error(cl.command, fmt::format("-o and --dump-track both name '{}': expected "
                                                  "two outputs",
                                                  out_path));
        return kExitTrouble;
    }
    if (uo.pw_path.empty()) {
        print_usage_error(cl.command, "expected --pw ANNOTATION");
        return kExitTrouble;
    }
    if (auto exit = check_utterance_options(cl.command, uo)) return *exit;
    auto language = parse_language(cl.command, uo.lang);
    if (!language) return kExitTrouble;
    std::optional<TrackFormat> forced;
    if (track_format != "auto") {
        forced = find_track_format(track_format);
        if (!forced) {
            print_usage_error(cl.command, fmt::format("--track-format: expected {}, found '{}'",
                                                      formats, track_format));
            return kExitTrouble;
        }
    }
    auto estimator = find_amp_estimator(estimator_text);
    if (!estimator) {
        print_usage_error(cl.command, fmt::format("--estimator: expected {}, found '{}'",
                                                  choices(amp_estimator_table()), estimator_text));
        return kExitTrouble;
    }
    std::optional<TrackReference> reference;
    if (!reference_text.empty()) {
        reference = find_track_reference(reference_text);
        if (!reference) {
            print_usage_error(cl.command,
                              fmt::format("--reference: expected {}, found '{}'",
                                          choices(track_reference_table()), reference_text));
            return kExitTrouble;
        }
    }
    auto avg_estimator = find_avg_estimator(avg_text);
    if (!avg_estimator) {
        print_usage_error(cl.command, fmt::format("--avg-estimator: expected {}, found '{}'",
                                                  choices(avg_estimator_table()), avg_text));
        return kExitTrouble;
    }
    if (vm.count("gain") && !(gain > 0 && gain <= 1e6)) {
        print_usage_error(
            cl.command,
            fmt::format("--gain: expected (0, 1000000] AU per face height, found {}", gain));
        return kExitTrouble;
    }
    if (fps < 0 || fps > 1000) {
        print_usage_error(cl.command, fmt::format("--fps: expected 1 to 1000, found {}", fps));
        return kExitTrouble;
    }
    if (min_words < 2) {
        print_usage_error(cl.command,
                          fmt::format("--min-words: expected 2 or more, found {}", min_words));
        return kExitTrouble;
    }
    if (!std::isfinite(offset) || std::abs(offset) > 1e6) {
        print_usage_error(cl.command, fmt::format("--offset: expected seconds, found {}", offset));
        return kExitTrouble;
    }
    if (method_text != "box" && method_text != "refined") {
        print_usage_error(cl.command,
                          fmt::format("--method: expected box|refined, found '{}'", method_text));
        return kExitTrouble;
    }
#ifndef FAPGEN_HAVE_VIDEO
    if (!video_path.empty()) {
        print_usage_error(cl.command,
                          "--video: this fapgen was built without the video component; build it "
                          "with `cmake -DFAPGEN_BUILD_VIDEO=ON` (needs OpenCV, Debian package "
                          "libopencv-dev), or track the video with another tool and pass its "
                          "CSV with --track");
        return kExitTrouble;
    }
#endif
    try {
        ModelSettings settings = load_settings(uo.model_path);
        if (vm.count("gain")) settings.gain_au_per_face_height = gain;
        HeadTrack track;
        std::string format_key;
        TrackReference used = TrackReference::zero;
        if (!track_path.empty()) {
            TrackReadOptions ro;
            ro.format = forced;
            ro.gain_au_per_face_height = settings.gain_au_per_face_height;
            ro.invert = invert;
            if (vm.count("face-id")) ro.face_id = face_id;
            InputFile input(track_path);
            TrackFormat read_as = TrackFormat::track;
            track = read_track(input.stream(), input.display_name(), ro, &read_as);
            format_key = track_format_info(read_as).key;
            used = reference.value_or(default_reference(read_as));
        } else {
#ifdef FAPGEN_HAVE_VIDEO
            VideoOptions vo;
            vo.method = method_text == "box" ? VideoMethod::box : VideoMethod::refined;
            Progress progress(video_path, std::nullopt, ProgressUnit::frames, quiet);
            vo.progress = [&](std::int64_t done, std::int64_t total) {
                if (total > 0) progress.set_total(static_cast<std::uint64_t>(total));
                const auto now = static_cast<std::uint64_t>(std::max<std::int64_t>(done, 0));
                if (now > progress.done()) progress.advance(now - progress.done());
            };
            track = measure_video(video_path, vo);
            progress.finish();
            if (invert)
                for (TrackSample& s : track.samples)
                    if (s.pitch) s.pitch = -*s.pitch;
            format_key = fmt::format("video ({})", method_text);
            used = reference.value_or(TrackReference::first);
#endif
        }
        apply_reference(track, used);
        const std::string_view reference_key =
            track_reference_table()[static_cast<std::size_t>(used)].key;
        CalibrationOptions co;
        co.offset = std::llround(offset * kTicksPerSecond);
        co.fps = fps;
        co.min_words = min_words;
        co.estimator = *estimator;
        co.avg_estimator = *avg_estimator;
        const int clock_fps =
            fps > 0 ? fps : std::clamp(static_cast<int>(std::ceil(track.rate - 1e-6)), 1, 1000);
        Utterance utterance = read_utterance(uo, *language, settings, clock_fps);
        co.fps = clock_fps;
        const std::string timing_name = uo.timing_path.empty() ? uo.pw_path : uo.timing_path;
        Calibration c = calibrate(track, utterance, settings, co, timing_name);
        for (const Diagnostic& d : c.notes)
            fmt::print(stderr, "{}\n", d);
        // Every output only once everything is measured: complete or not written.
        std::optional<fap::OutputFile> model_out, dump_out;
        if (!out_path.empty()) {
            model_out.emplace(out_path);
            model_out->stream() << format_calibrated_model(c, track.source);
        }
        if (!dump_path.empty()) {
            dump_out.emplace(dump_path);
            write_track_csv(track, dump_out->stream());
        }
        if (model_out) model_out->commit();
        if (dump_out) dump_out->commit();
        if (*format == ReportFormat::json)
            print_json(track, format_key, reference_key, c, estimator_text, avg_text);
        else if (!(model_out && model_out->to_stdout()) && !(dump_out && dump_out->to_stdout()))
            print_text(track, format_key, reference_key, c, estimator_text, avg_text);
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }
    return kExitOk;
}

} // namespace

int run_calibrate(const std::vector<std::string>& args) {
    return run_calibrate_command(args);
}

} // namespace fapgen::cli
