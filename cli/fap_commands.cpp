// fapgen validate | info | convert | diff: the commands that rest on the format layer alone.
#include "command.hpp"
#include "fapgen/fap/compare.hpp"
#include "fapgen/fap/diagnostic.hpp"
#include "fapgen/fap/json.hpp"
#include "fapgen/fap/output.hpp"
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/statistics.hpp"
#include "fapgen/fap/writer.hpp"
#include "input.hpp"
#include "options.hpp"
#include "progress.hpp"

#include <algorithm>
#include <bitset>
#include <charconv>
#include <cmath>
#include <ext/stdio_filebuf.h>
#include <fmt/format.h>
#include <map>
#include <optional>
#include <vector>

namespace fapgen::cli {
namespace {

// Frames convert writes at most unless --max-frames says otherwise: 111 hours at 25 fps, and
// at most 1.4 GB of frames the input skips (an empty frame takes 140 bytes).
constexpr std::int64_t kConvertMaxFrames = 10'000'000;

using fap::Deviation;
using fap::JsonWriter;
using fap::Player;

// --target: one player, every player, or none given.
struct Target {
    std::optional<Player> player;
    bool all = false;
    bool given() const { return player || all; }
};

std::string target_choices() {
    std::string out;
    for (const fap::PlayerInfo& p : fap::player_table())
        out += std::string(p.key) + "|";
    return out + "all";
}

std::optional<Target> parse_target(std::string_view command, const std::string& text) {
    if (text.empty()) return Target{};
    if (text == "all") return Target{std::nullopt, true};
    if (auto p = fap::find_player(text)) return Target{p, false};
    print_usage_error(command,
                      fmt::format("--target: expected {}, found '{}'", target_choices(), text));
    return std::nullopt;
}

// Which deviations a report shows: all of them without --target; with it, only those that
// trip up the targeted players.
bool concerns(const fap::DeviationInfo& info, const Target& target) {
    if (!target.given()) return true;
    if (target.all) return !info.players.empty();
    return info.players.contains(*target.player);
}

// A deviation that a targeted player cannot play at all (a crash, a hang, a misread header)
// is an error for that target, not a warning.
bool fatal_for(const fap::DeviationInfo& info, const Target& target) {
    if (!target.given()) return false;
    if (target.all) return !info.fatal.empty();
    return info.fatal.contains(*target.player);
}

const fap::DeviationInfo* deviation_by_key(std::string_view key) {
    for (const fap::DeviationInfo& d : fap::deviation_table())
        if (d.key == key) return &d;
    return nullptr;
}

void write_diagnostic_json(JsonWriter& j, const Diagnostic& d) {
    j.begin_object();
    j.key("severity").value(severity_name(d.severity));
    j.key("code").value(d.code);
    j.key("file").value(d.where.file);
    j.key("line").value(d.where.line);
    j.key("column").value(d.where.column);
    j.key("message").value(d.message);
    if (const fap::DeviationInfo* info = deviation_by_key(d.code)) {
        j.key("players").begin_array();
        for (const fap::PlayerInfo& p : fap::player_table())
            if (info->players.contains(p.player)) j.value(p.key);
        j.end_array();
    }
    j.end_object();
}

void write_header_json(JsonWriter& j, const fap::Header& h) {
    j.begin_object();
    j.key("version").value(h.version);
    j.key("name").value(h.name);
    j.key("frame_rate").value(h.frame_rate);
    j.key("frame_count").value(h.frame_count);
    j.key("duration_seconds").value(h.duration_seconds());
    j.end_object();
}

// "1 frame", "3 frames".
std::string frames(std::int64_t n) {
    return fmt::format("{} frame{}", n, n == 1 ? "" : "s");
}

// ---------------------------------------------------------------------------------- validate

struct Validation {
    std::string file;
    bool opened = false;
    std::string io_error;
    std::optional<fap::Header> header;
    std::int64_t frames_present = 0;
    std::optional<Diagnostic> error;
    std::vector<Diagnostic> diagnostics; // shown warnings and notes
    std::vector<std::size_t> counts;     // how often each shown diagnostic occurred
    std::size_t warnings = 0;
    std::size_t target_errors = 0; // deviations fatal to a targeted player
};

Validation validate_file(const std::string& path, const Target& target, bool quiet) {
    Validation v;
    v.file = path;
    try {
        InputFile input(path);
        v.opened = true;
        v.file = input.display_name();
        std::vector<Diagnostic> seen;
        auto sink = [&](const Diagnostic& d) { seen.push_back(d); };
        try {
            Progress progress(input.display_name(), regular_file_size(path), ProgressUnit::bytes,
                              quiet);
            CountingInput counted(input.stream(), progress);
            fap::Reader reader(counted.stream(), input.display_name(), sink);
            v.header = reader.header();
            while (auto frame = reader.next())
                ++v.frames_present;
            for (const Diagnostic& d : seen) {
                const fap::DeviationInfo* info = deviation_by_key(d.code);
                if (info && !concerns(*info, target)) continue;
                v.diagnostics.push_back(d);
                if (info && fatal_for(*info, target)) {
                    Diagnostic& fatal = v.diagnostics.back();
                    fatal.severity = Severity::error;
                    const fap::PlayerSet hit =
                        target.all ? info->fatal : fap::PlayerSet{*target.player};
                    fatal.message += fmt::format(": {} cannot play this file", hit.names());
                    ++v.target_errors;
                }
                v.counts.push_back(
                    info ? reader.deviations()[static_cast<std::size_t>(info->deviation)].count
                         : 1);
                if (v.diagnostics.back().severity == Severity::warning) ++v.warnings;
            }
        } catch (const Error& e) {
            v.error = e.diagnostic();
        }
    } catch (const std::runtime_error& e) {
        v.io_error = e.what();
    }
    return v;
}

int run_validate_command(const std::vector<std::string>& args) {
    CommandLine cl{"validate", "fapgen validate [options] FILE...",
                   "Checks .fap files. Malformed input is an error (FILE:LINE:COL); every "
                   "departure from the most compatible form is a warning naming the players "
                   "that would fail on it, or a note when no known player does.\nExit status: "
                   "0 all valid, 1 any invalid (or any warning with --strict), 2 usage or I/O "
                   "trouble."};
    std::vector<std::string> files;
    std::string target_text, format_text;
    cl.options.add_options()("strict", "count warnings as failures")(
        "target", po::value(&target_text),
        fmt::format("report only what these players would fail on, and what they cannot play "
                    "at all as an error: {}",
                    target_choices())
            .c_str())("quiet,q", "print nothing but errors (and no progress line)")(
        "verbose,v", "also print notes: departures from the most compatible form that no "
                     "known player fails on")("file", po::value(&files)->multitoken(),
                                              "files to check ('-' is standard input)");
    add_format_option(cl, format_text);
    cl.positional.add("file", -1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    auto format = parse_format(cl.command, format_text);
    auto target = parse_target(cl.command, target_text);
    if (!format || !target) return kExitTrouble;
    if (files.empty()) {
        print_usage_error(cl.command, "expected at least one FILE");
        return kExitTrouble;
    }
    const bool strict = vm.count("strict") > 0;
    const bool quiet = vm.count("quiet") > 0;
    const bool verbose = vm.count("verbose") > 0;

    bool any_invalid = false, any_trouble = false;
    JsonWriter j;
    j.begin_object().key("files").begin_array();
    for (const std::string& path : files) {
        Validation v = validate_file(path, *target, quiet);
        const bool valid =
            v.opened && !v.error && v.target_errors == 0 && !(strict && v.warnings > 0);
        if (!v.opened || (v.error && v.error->code == "read-error")) any_trouble = true;
        if (v.opened && !valid) any_invalid = true;
        if (*format == ReportFormat::json) {
            j.begin_object().key("file").value(v.file);
            j.key("valid").value(valid);
            if (!v.opened) j.key("io_error").value(v.io_error);
            if (v.header) {
                j.key("header");
                write_header_json(j, *v.header);
            }
            j.key("frames_present").value(v.frames_present);
            j.key("error");
            if (v.error)
                write_diagnostic_json(j, *v.error);
            else
                j.null();
            j.key("diagnostics").begin_array();
            for (std::size_t i = 0; i < v.diagnostics.size(); ++i) {
                write_diagnostic_json(j, v.diagnostics[i]);
            }
            j.end_array();
            j.key("occurrences").begin_array();
            for (std::size_t c : v.counts)
                j.value(c);
            j.end_array().end_object();
            continue;
        }
        if (!v.opened) {
            fmt::print(stderr, "fapgen validate: {}\n", v.io_error);
            continue;
        }
        if (!quiet)
            for (std::size_t i = 0; i < v.diagnostics.size(); ++i) {
                if (v.diagnostics[i].severity == Severity::note && !verbose) continue;
                fmt::print(stderr, "{}\n", v.diagnostics[i]);
                if (v.counts[i] > 1)
                    fmt::print(stderr, "    (seen {} times in this file)\n", v.counts[i]);
            }
        if (v.error) fmt::print(stderr, "{}\n", *v.error);
        if (!quiet)
            fmt::print("{}: {}{}\n", v.file,
                       valid                                      ? "valid"
                       : v.error && v.error->code == "read-error" ? "unreadable"
                                                                  : "invalid",
                       v.target_errors > 0
                           ? fmt::format(" ({} error{} for the target, {} warning{})",
                                         v.target_errors, v.target_errors == 1 ? "" : "s",
                                         v.warnings, v.warnings == 1 ? "" : "s")
                       : v.warnings > 0
                           ? fmt::format(" ({} warning{}{})", v.warnings,
                                         v.warnings == 1 ? "" : "s", strict ? ", --strict" : "")
                           : "");
    }
    j.end_array().key("valid").value(!any_invalid && !any_trouble).end_object();
    if (*format == ReportFormat::json) fmt::print("{}", j.str());
    if (any_trouble) return kExitTrouble;
    return any_invalid ? kExitFailed : kExitOk;
}

// -------------------------------------------------------------------------------------- info

int run_info_command(const std::vector<std::string>& args) {
    CommandLine cl{"info", "fapgen info [options] FILE",
                   "Summarises a .fap stream: header, duration, and for each FAP present the "
                   "number of frames that animate it and its min / max / mean, in its FAP unit "
                   "and, for angle FAPs, in degrees."};
    std::string file, format_text;
    bool quiet = false;
    cl.options.add_options()("quiet,q", po::bool_switch(&quiet), "no progress line")(
        "file", po::value(&file), "the stream ('-' is standard input)");
    add_format_option(cl, format_text);
    cl.positional.add("file", 1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    auto format = parse_format(cl.command, format_text);
    if (!format) return kExitTrouble;
    if (file.empty()) {
        print_usage_error(cl.command, "expected a FILE");
        return kExitTrouble;
    }
    InputFile input(file);
    fap::FapStatistics stats;
    std::optional<fap::Header> header;
    try {
        Progress progress(input.display_name(), regular_file_size(file), ProgressUnit::bytes,
                          quiet);
        CountingInput counted(input.stream(), progress);
        fap::Reader reader(counted.stream(), input.display_name());
        header = reader.header();
        stats = fap::read_statistics(reader);
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }

    if (*format == ReportFormat::json) {
        JsonWriter j;
        j.begin_object().key("file").value(input.display_name());
        j.key("header");
        write_header_json(j, *header);
        j.key("frames_present").value(stats.frames());
        j.key("faps").begin_array();
        for (int fap = 1; fap <= fap::kFapCount; ++fap) {
            const fap::ValueStatistics& s = stats.of(fap);
            if (s.frames == 0) continue;
            const fap::FapInfo& info = fap::fap_info(fap);
            j.begin_object().key("fap").value(fap).key("name").value(info.name);
            j.key("unit").value(fap::unit_info(info.unit).key);
            j.key("frames").value(s.frames);
            if (fap <= fap::kExpressionFap) j.key("of").value("select1");
            j.key("min").value(s.min).key("max").value(s.max).key("mean").value(s.mean());
            if (info.unit == fap::Unit::AU) {
                j.key("degrees").begin_object();
                j.key("min").value(fap::au_to_degrees(s.min));
                j.key("max").value(fap::au_to_degrees(s.max));
                j.key("mean").value(fap::au_to_degrees(s.mean()));
                j.end_object();
            }
            j.end_object();
        }
        j.end_array().end_object();
        fmt::print("{}", j.str());
        return kExitOk;
    }

    fmt::print("file:        {}\n", input.display_name());
    fmt::print("version:     {}\n", header->version);
    fmt::print("name:        {}\n", header->name);
    fmt::print("frame rate:  {} fps\n", header->frame_rate);
    fmt::print("frames:      {} ({} present in the file)\n", header->frame_count, stats.frames());
    fmt::print("duration:    {:.3f} s\n", header->duration_seconds());
    const std::size_t shown = stats.animated();
    fmt::print("FAPs:        {} animated\n", shown);
    if (shown == 0) return kExitOk;
    fmt::print("\n  {:>3}  {:<22} {:<5} {:>7} {:>10} {:>10} {:>10}   {}\n", "FAP", "name", "unit",
               "frames", "min", "max", "mean", "degrees min / max / mean");
    for (int fap = 1; fap <= fap::kFapCount; ++fap) {
        const fap::ValueStatistics& s = stats.of(fap);
        if (s.frames == 0) continue;
        const fap::FapInfo& info = fap::fap_info(fap);
        std::string name(info.name);
        if (fap <= fap::kExpressionFap) name += " (select1)";
        fmt::print("  {:>3}  {:<22} {:<5} {:>7} {:>10.6g} {:>10.6g} {:>10.6g}", fap, name,
                   fap::unit_info(info.unit).key, s.frames, s.min, s.max, s.mean());
        if (info.unit == fap::Unit::AU)
            fmt::print("   {:.3f} / {:.3f} / {:.3f}", fap::au_to_degrees(s.min),
                       fap::au_to_degrees(s.max), fap::au_to_degrees(s.mean()));
        fmt::print("\n");
    }
    return kExitOk;
}

// ----------------------------------------------------------------------------------- convert

// What convert refuses before writing anything: a version 2.0 stream without a reading of its
// values (a 2.1 stream cannot show what every player showed), and a stream a targeted player
// cannot play whatever its form (VREng and a frame count above 65535).
// `header_warnings` are what the reader said about the header, where those refusals point.
void refuse_unplayable(const fap::Header& h, const std::vector<Diagnostic>& header_warnings,
                       std::optional<fap::Version20Reading> reading, const Target& target) {
    const auto fail = [&](Deviation d, std::string code, std::string message) {
        const std::string_view key = fap::deviation_info(d).key;
        for (const Diagnostic& w : header_warnings)
            if (w.code == key)
                throw error_at(w.where, w.source_line, w.span, std::move(code), std::move(message));
        throw error_at({}, "", 1, std::move(code), std::move(message));
    };
    if (fap::is_version_2_0(h.version) && !reading)
        fail(Deviation::version_2_0, "version-2.0-reading",
             "expected --version-2.0 vreng or --version-2.0 as-written: the players "
             "disagree on the values of a version 2.0 stream (VREng divides each by "
             "20, Xface, Greta, Greta Java and visage show them as written), and a "
             "version 2.1 stream shows one reading on every player");
    // An open count ("until the stream ends") is checked on the frames present, once read.
    if (h.frame_count > fap::kVrengMaxFrameCount && h.frame_count != fap::kMaxFrameCount &&
        target.player == Player::vreng)
        fail(Deviation::frame_count_past_16_bits, "frame-count-over-65535",
             fmt::format("expected at most {} frames for VREng, found {}: it stores "
                         "the frame count in 16 bits and would play {}",
                         fap::kVrengMaxFrameCount, h.frame_count,
                         h.frame_count % (fap::kVrengMaxFrameCount + 1)));
}

int run_convert_command(const std::vector<std::string>& args) {
    CommandLine cl{"convert", "fapgen convert [options] IN [-o OUT]",
                   "Rewrites any readable .fap dialect in the most compatible form: version 2.1, "
                   "a one-token name, no comments, 68-token masks, single spaces, LF, integers, "
                   "every frame present and numbered from 0, FAPs 1 and 2 masked off. Values are "
                   "kept; decimals are rounded to the nearest integer. With --target, writes the "
                   "form that player needs: FAPs 1 and 2 kept as 4 and 6 fields for xface, greta "
                   "and visage, as one token each for vreng and greta-java ('all' is the "
                   "default form). The output file is complete or not written at all. A header "
                   "announcing 1000000000 frames (\"until the stream ends\") is written with "
                   "the count of frames up to the file's last; a stream whose output would pass "
                   "--max-frames is refused before anything is written. A version 2.0 stream "
                   "needs --version-2.0: VREng divides its values by 20 and the other players do "
                   "not, and a 2.1 stream keeps one of the two readings."};
    std::string in_path, out_path, target_text, reading_text;
    std::int64_t max_frames = 0;
    cl.options.add_options()("output,o", po::value(&out_path)->default_value("-"),
                             "output file ('-' is standard output)")(
        "target", po::value(&target_text),
        fmt::format("write the form these players need: {}", target_choices()).c_str())(
        "version-2.0", po::value(&reading_text),
        "what the values of a version 2.0 stream mean: 'vreng' (divided by 20 and rounded, as "
        "VREng shows them) or 'as-written' (as Xface, Greta, Greta Java and visage show them)")(
        "verbose,v", "also print what the reader warned about")("quiet,q", "no progress line")(
        "in", po::value(&in_path), "input stream ('-' is standard input)");
    add_max_frames_option(cl, max_frames, kConvertMaxFrames, "write");
    cl.positional.add("in", 1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    auto target = parse_target(cl.command, target_text);
    if (!target || !check_max_frames(cl.command, max_frames)) return kExitTrouble;
    std::optional<fap::Version20Reading> reading;
    if (reading_text == "vreng")
        reading = fap::Version20Reading::vreng;
    else if (reading_text == "as-written")
        reading = fap::Version20Reading::as_written;
    else if (!reading_text.empty()) {
        print_usage_error(
            cl.command,
            fmt::format("--version-2.0: expected vreng or as-written, found '{}'", reading_text));
        return kExitTrouble;
    }
    if (in_path.empty()) {
        print_usage_error(cl.command, "expected an input FILE");
        return kExitTrouble;
    }
    const bool verbose = vm.count("verbose") > 0;
    const bool quiet = vm.count("quiet") > 0;
    InputFile input(in_path);
    fap::WriteReport report;
    std::optional<std::int64_t> open_count_written; // frames written under an open count
    double writer_rate = 0;
    std::int64_t frame_count = 0;
    try {
        Progress progress(input.display_name(), regular_file_size(in_path), ProgressUnit::bytes,
                          quiet);
        CountingInput counted(input.stream(), progress);
        std::vector<Diagnostic> header_warnings;
        bool header_read = false;
        fap::Reader reader(counted.stream(), input.display_name(), [&](const Diagnostic& d) {
            if (!header_read) header_warnings.push_back(d);
            if (!verbose) return;
            progress.clear();
            fmt::print(stderr, "{}\n", d);
        });
        // Every frame up to the count is written, skipped ones filled: a count past the limit is
        // refused at the header, and an open count ("until the stream ends") at the first frame
        // past the limit, before the output is committed.
        header_read = true;
        const fap::Header& header = reader.header();
        refuse_unplayable(header, header_warnings, reading, *target);
        writer_rate = header.frame_rate;
        frame_count = header.frame_count;
        const bool open_count = header.frame_count == fap::kMaxFrameCount;
        if (!open_count && header.frame_count > max_frames)
            throw error_at(reader.frame_count_location(), reader.header_source_line(),
                           fmt::format("{}", header.frame_count).size(), "too-many-frames",
                           fmt::format("expected at most {} frames to write (--max-frames), "
                                       "found a header announcing {}",
                                       max_frames, header.frame_count));
        std::int64_t frames_out = 0;
        auto convert_frames = [&](std::ostream& out) {
            fap::WriteOptions options{target->player};
            options.version_2_0 = reading.value_or(fap::Version20Reading::as_written);
            fap::Writer writer(out, header, options);
            while (auto frame = reader.next()) {
                if (frame->index >= max_frames)
                    throw frame_limit_error(reader.frame_location(), reader.frame_source_line(),
                                            frame->index, max_frames, header.frame_rate, "write");
                writer.write(*frame);
                frames_out = frame->index + 1;
            }
            progress.finish();
            report = writer.finish();
        };
        if (!open_count) {
            fap::OutputFile output(out_path);
            convert_frames(output.stream());
            output.commit();
        } else {
            // The frames wait in a temporary until their count is known; then the header with
            // that count, and the frames after it.
            const fap::OutputTarget target_file = fap::resolve_output(out_path);
            std::filesystem::path beside;
            if (target_file.kind == fap::OutputTarget::Kind::file) {
                beside = std::filesystem::path(target_file.path).parent_path();
                if (beside.empty()) beside = ".";
            }
            fap::Spool frames(out_path == "-" ? std::string("standard output") : out_path, beside);
            frames.set_write_error(fmt::format("{}: cannot write the frames",
                                               out_path == "-" ? "standard output" : out_path));
            convert_frames(frames.stream());
            frames.flush();
            if (frames_out > fap::kVrengMaxFrameCount && target->player == Player::vreng)
                throw error_at({input.display_name(), 0, 0}, "", 1, "frame-count-over-65535",
                               fmt::format("expected at most {} frames for VREng, found {} up "
                                           "to the stream's end: it stores the frame count in "
                                           "16 bits and would play {}",
                                           fap::kVrengMaxFrameCount, frames_out,
                                           frames_out % (fap::kVrengMaxFrameCount + 1)));
            fap::Header written = header;
            const std::size_t announced = fap::header_line(written).size();
            written.frame_count = frames_out;
            fap::OutputFile output(out_path);
            output.stream() << fap::header_line(written);
            output.append_from(frames.fd(), static_cast<std::int64_t>(announced));
            output.commit();
            open_count_written = frames_out;
            frame_count = frames_out;
        }
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }
    const std::string& in = input.display_name();
    if (open_count_written)
        fmt::print(stderr,
                   "{}: warning: the header announces {} frames (\"until the stream ends\"); "
                   "written with a count of {}, up to the file's last frame\n",
                   in, fap::kMaxFrameCount, *open_count_written);
    if (report.version_changed) fmt::print(stderr, "{}: note: version written as 2.1\n", in);
    if (report.values_divided)
        fmt::print(stderr,
                   "{}: note: values divided by 20 and rounded, as VREng shows a version 2.0 "
                   "stream: every player now shows them so\n",
                   in);
    if (report.name_changed)
        fmt::print(stderr, "{}: note: spaces in the name written as '_'\n", in);
    if (report.name_shortened)
        fmt::print(stderr,
                   "{}: note: name shortened to {} bytes, so that the header line fits the {} "
                   "bytes VREng reads\n",
                   in, fap::max_name_length(writer_rate), fap::kVrengHeaderBuffer);
    if (frame_count > fap::kVrengMaxFrameCount)
        fmt::print(stderr,
                   "{}: warning: {}: VREng stores the frame count in 16 bits and plays only {} "
                   "of them\n",
                   in, frames(frame_count), frame_count % (fap::kVrengMaxFrameCount + 1));
    if (report.high_level_past_limit > 0)
        fmt::print(stderr,
                   "{}: warning: FAPs 1 and 2 masked off in {} after the first {}: Greta holds "
                   "them for {} frames only, and crashes past them\n",
                   in, frames(report.high_level_past_limit), fap::kGretaHighLevelFrames,
                   fap::kGretaHighLevelFrames);
    if (report.frames_filled > 0)
        fmt::print(stderr, "{}: note: {} missing from the input, written with nothing masked\n", in,
                   frames(report.frames_filled));
    if (report.values_rounded > 0)
        fmt::print(stderr, "{}: note: {} decimal values rounded to integers\n", in,
                   report.values_rounded);
    if (report.high_level_dropped > 0)
        fmt::print(stderr,
                   "{}: note: FAPs 1 and 2 masked off in {}: no layout of them suits every "
                   "player; --target xface, greta or visage keeps them\n",
                   in, frames(report.high_level_dropped));
    if (report.high_level_narrowed > 0)
        fmt::print(stderr, "{}: note: FAPs 1 and 2 written as one token in {}\n", in,
                   frames(report.high_level_narrowed));
    return kExitOk;
}

// -------------------------------------------------------------------------------------- diff

// A tolerance: a finite, non-negative decimal number.
std::optional<double> parse_tolerance(std::string_view text) {
    double value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value,
                                     std::chars_format::fixed | std::chars_format::scientific);
    if (text.empty() || ec != std::errc{} || end != text.data() + text.size() ||
        !std::isfinite(value) || value < 0)
        return std::nullopt;
    return value;
}

// --tolerance: "5" for every FAP, "48=100,3=5" per FAP (by number or name), or both. A value
// for every FAP applies first, FAP=VALUE items after it, whatever their order.
std::optional<fap::Tolerances> parse_tolerances(const std::vector<std::string>& specs) {
    std::optional<double> every;
    std::vector<std::pair<int, double>> per_fap;
    for (const std::string& spec : specs) {
        std::string_view rest = spec;
        while (!rest.empty()) {
            const std::size_t comma = rest.find(',');
            const std::string_view item = rest.substr(0, comma);
            rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
            const std::size_t eq = item.find('=');
            if (eq == std::string_view::npos) {
                every = parse_tolerance(item);
                if (!every) {
                    print_usage_error("diff", fmt::format("--tolerance: expected a non-negative "
                                                          "number or FAP=NUMBER, found '{}'",
                                                          item));
                    return std::nullopt;
                }
                continue;
            }
            auto fap = fap::find_fap(item.substr(0, eq));
            auto v = parse_tolerance(item.substr(eq + 1));
            if (!fap || !v) {
                print_usage_error("diff",
                                  fmt::format("--tolerance: expected FAP=NUMBER with a FAP number "
                                              "1-68 or name and a non-negative number, found '{}'",
                                              item));
                return std::nullopt;
            }
            per_fap.emplace_back(*fap, *v);
        }
    }
    fap::Tolerances t = fap::Tolerances::uniform(every.value_or(0.0));
    for (auto [fap, v] : per_fap)
        t.set(fap, v);
    return t;
}

// --only: FAPs by number or name, separated by commas; may be repeated.
std::optional<std::bitset<fap::kFapCount + 1>> parse_only(const std::vector<std::string>& specs) {
    std::bitset<fap::kFapCount + 1> kept;
    for (const std::string& spec : specs) {
        std::size_t start = 0;
        while (start <= spec.size()) {
            std::size_t comma = spec.find(',', start);
            std::string item =
                spec.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            auto fap = fap::find_fap(item);
            if (!fap) {
                print_usage_error("diff", fmt::format("--only: expected FAP numbers (1-68) or "
                                                      "names separated by commas, found '{}'",
                                                      item));
                return std::nullopt;
            }
            kept.set(static_cast<std::size_t>(*fap));
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    return kept;
}

int run_diff_command(const std::vector<std::string>& args) {
    CommandLine cl{
        "diff", "fapgen diff [options] A B",
        "Compares two .fap streams frame by frame. A FAP masked on in one stream and off in the "
        "other is a mask difference, never compared as 0. Name differences are reported but "
        "do not make streams differ; nor do version differences, unless a player scales the "
        "values of one stream and not the other's (VREng divides those of version 2.0 by 20) "
        "and they differ as it shows them. --target compares the values as one player shows "
        "them. With equal frame rates, frames are compared "
        "by index; with different rates the streams differ, and each frame of A is compared "
        "with the frame of B shown at that time (the latest one starting at or before it).\n"
        "Exit status: 0 equal within tolerance, 1 different, 2 trouble (usage, I/O, a file "
        "that does not parse)."};
    std::string a_path, b_path, format_text, target_text;
    std::vector<std::string> tolerance_specs, only_specs;
    std::string player_choices;
    for (const fap::PlayerInfo& p : fap::player_table())
        player_choices += (player_choices.empty() ? "" : "|") + std::string(p.key);
    cl.options.add_options()(
        "target", po::value(&target_text),
        fmt::format("compare the values as this player shows them: {} (default: as written, "
                    "and as every player that scales them shows them)",
                    player_choices)
            .c_str())(
        "only", po::value(&only_specs)->composing(),
        "compare only these FAPs (numbers or names, e.g. 48 or head_pitch,open_jaw); the others "
        "are ignored, masks included; may be repeated")(
        "tolerance", po::value(&tolerance_specs)->composing(),
        "allowed absolute difference in FAP units: N for every FAP, or FAP=N,... per FAP "
        "(number or name); may be repeated")("quiet,q", "print nothing; only the exit status")(
        "a", po::value(&a_path), "first stream")("b", po::value(&b_path), "second stream");
    add_format_option(cl, format_text);
    cl.positional.add("a", 1).add("b", 1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    auto format = parse_format(cl.command, format_text);
    auto tolerances = parse_tolerances(tolerance_specs);
    auto only = parse_only(only_specs);
    if (!format || !tolerances || !only) return kExitTrouble;
    std::optional<Player> shown_by;
    if (!target_text.empty()) {
        shown_by = fap::find_player(target_text);
        if (!shown_by) {
            print_usage_error(cl.command, fmt::format("--target: expected {}, found '{}'",
                                                      player_choices, target_text));
            return kExitTrouble;
        }
    }
    if (a_path.empty() || b_path.empty()) {
        print_usage_error(cl.command, "expected two files A and B");
        return kExitTrouble;
    }
    if (a_path == "-" && b_path == "-") {
        print_usage_error(cl.command, "expected at most one of A and B to be '-' (standard "
                                      "input can be read once)");
        return kExitTrouble;
    }
    const bool quiet = vm.count("quiet") > 0;

    std::optional<fap::StreamDifference> diff;
    try {
        InputFile in_a(a_path), in_b(b_path);
        const std::optional<std::uint64_t> size_a = regular_file_size(a_path),
                                           size_b = regular_file_size(b_path);
        Progress progress(fmt::format("{} vs {}", in_a.display_name(), in_b.display_name()),
                          size_a && size_b ? std::optional(*size_a + *size_b) : std::nullopt,
                          ProgressUnit::bytes, quiet);
        CountingInput counted_a(in_a.stream(), progress), counted_b(in_b.stream(), progress);
        fap::Reader ra(counted_a.stream(), in_a.display_name());
        fap::Reader rb(counted_b.stream(), in_b.display_name());
        // Two regular files are read on two threads (B ahead of the comparison); a pipe
        // could block for good, and is read in step.
        diff = fap::compare_streams(ra, rb, *tolerances, size_a && size_b, shown_by);
        if (!only_specs.empty()) diff->keep_only(*only);
    } catch (const Error& e) {
        if (!quiet) fmt::print(stderr, "{}\n", e.diagnostic());
        return kExitTrouble;
    }
    const fap::Header &ha = diff->a, &hb = diff->b;
    const bool equal = diff->equal();
    if (quiet) return equal ? kExitOk : kExitFailed;

    if (*format == ReportFormat::json) {
        JsonWriter j;
        j.begin_object().key("equal").value(equal);
        j.key("a");
        write_header_json(j, ha);
        j.key("b");
        write_header_json(j, hb);
        j.key("header_differences").begin_array();
        for (const fap::HeaderDifference& h : diff->header_differences()) {
            j.begin_object().key("field").value(fap::header_field_key(h.field));
            j.key("a").value(h.a).key("b").value(h.b);
            j.key("counts").value(h.counts).end_object();
        }
        j.end_array();
        j.key("shown_by");
        if (shown_by)
            j.value(fap::player_info(*shown_by).key);
        else
            j.null();
        j.key("scaled_by").begin_array();
        for (const fap::PlayerInfo& p : fap::player_table())
            if (diff->scaled_by.contains(p.player)) j.value(p.key);
        j.end_array();
        j.key("scaled_values_beyond_tolerance").value(diff->scaled_beyond());
        j.key("frames_compared").value(diff->frames_compared);
        j.key("values").begin_array();
        for (int fap = 1; fap <= fap::kFapCount; ++fap) {
            const fap::FapDifference& d = diff->of(fap);
            if (d.compared == 0 || d.max == 0) continue;
            j.begin_object().key("fap").value(fap).key("name").value(fap::fap_info(fap).name);
            j.key("max").value(d.max).key("rms").value(d.rms());
            j.key("tolerance").value(diff->tolerances.of(fap));
            j.key("frames_beyond_tolerance").value(d.beyond);
            j.key("first_frame_beyond");
            if (d.first_beyond >= 0)
                j.value(d.first_beyond);
            else
                j.null();
            j.end_object();
        }
        j.end_array().key("masks").begin_array();
        for (int fap = 1; fap <= fap::kFapCount; ++fap) {
            const fap::FapDifference& d = diff->of(fap);
            if (!d.mask_differs()) continue;
            j.begin_object().key("fap").value(fap).key("name").value(fap::fap_info(fap).name);
            j.key("frames_only_in_a").value(d.mask_only_a);
            j.key("frames_only_in_b").value(d.mask_only_b);
            j.key("first_frame").value(d.first_mask).end_object();
        }
        j.end_array().end_object();
        fmt::print("{}", j.str());
        return equal ? kExitOk : kExitFailed;
    }

    for (const fap::HeaderDifference& h : diff->header_differences()) {
        switch (h.field) {
        case fap::HeaderField::version:
            if (shown_by)
                fmt::print("version: {} vs {} (values compared as {} shows them)\n", h.a, h.b,
                           fap::player_info(*shown_by).display);
            else if (diff->scaled_by.empty())
                fmt::print("version: {} vs {} (does not count)\n", h.a, h.b);
            else if (diff->scaled_beyond() == 0)
                fmt::print("version: {} vs {} (does not count: the values agree as {} shows "
                           "them too)\n",
                           h.a, h.b, diff->scaled_by.names());
            else
                fmt::print("version: {} vs {} (counts: {} divides the values of version 2.0 by "
                           "20, and shows {} values differently, max {:g}, first at frame {}; "
                           "--target compares as one player shows them)\n",
                           h.a, h.b, diff->scaled_by.names(), diff->scaled_beyond(),
                           diff->scaled_max(), diff->scaled_first_beyond());
            break;
        case fap::HeaderField::name:
            fmt::print("name: '{}' vs '{}' (does not count)\n", h.a, h.b);
            break;
        case fap::HeaderField::frame_rate:
            fmt::print("frame rate: {} vs {} fps (B compared at A's frame times)\n", h.a, h.b);
            break;
        case fap::HeaderField::frame_count:
            fmt::print("frame count: {} vs {}\n", h.a, h.b);
            break;
        }
    }
    for (int fap = 1; fap <= fap::kFapCount; ++fap) {
        const fap::FapDifference& d = diff->of(fap);
        const fap::FapInfo& info = fap::fap_info(fap);
        if (d.compared > 0 && d.max > 0) {
            const double tol = diff->tolerances.of(fap);
            fmt::print("FAP {} {}: max {:g}, RMS {:.4g} {} over {}; ", fap, info.name, d.max,
                       d.rms(), fap::unit_info(info.unit).key, frames(d.compared));
            if (d.beyond > 0)
                fmt::print("{} beyond tolerance {:g}, first at frame {}\n", d.beyond, tol,
                           d.first_beyond);
            else
                fmt::print("within tolerance {:g}\n", tol);
        }
        if (d.mask_differs())
            fmt::print("mask of FAP {} {}: on only in A in {}, only in B in {}; first at frame "
                       "{}\n",
                       fap, info.name, frames(d.mask_only_a), d.mask_only_b, d.first_mask);
    }
    fmt::print("{}\n", equal ? "streams are equal" : "streams differ");
    return equal ? kExitOk : kExitFailed;
}

} // namespace

int run_validate(const std::vector<std::string>& args) {
    return run_validate_command(args);
}
int run_info(const std::vector<std::string>& args) {
    return run_info_command(args);
}
int run_convert(const std::vector<std::string>& args) {
    return run_convert_command(args);
}
int run_diff(const std::vector<std::string>& args) {
    return run_diff_command(args);
}

} // namespace fapgen::cli
