// fapgen synth | analyze | model: the head-movement model of Zhang, Wu, Meng and Cai.
#include "analysis_report.hpp"
#include "command.hpp"
#include "fapgen/fap/json.hpp"
#include "fapgen/fap/output.hpp"
#include "fapgen/fap/reader.hpp"
#include "fapgen/fap/writer.hpp"
#include "fapgen/synth/analysis.hpp"
#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/model.hpp"
#include "fapgen/synth/pipeline.hpp"
#include "fapgen/synth/readings.hpp"
#include "fapgen/synth/settings.hpp"
#include "fapgen/synth/timing.hpp"
#include "fapgen/synth/timing_input.hpp"
#include "fapgen/synth/view.hpp" // kViewMaxFrames
#include "input.hpp"
#include "options.hpp"
#include "progress.hpp"
#include "synth_job.hpp"
#include "utterance_options.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>

namespace fapgen::cli {
namespace {

using namespace fapgen::synth;
using fap::JsonWriter;

// -------------------------------------------------------------------------- shared options

// `--KEY MODE` of a layer: its modes, each with its description.
std::string layer_help(const LayerInfo& layer) {
    std::string out = fmt::format("{}: {}", layer.description, choices(layer.modes));
    for (const LayerMode& m : layer.modes)
        out += fmt::format("\n  {:<9} {}", m.key, m.description);
    return out;
}

// --living: the layers it turns on, from the layer table.
std::string living_help() {
    std::string out;
    for (const LayerInfo* layer : layer_table())
        if (!layer->living_mode.empty())
            out +=
                fmt::format("{}--{} {}", out.empty() ? "" : ", ", layer->key, layer->living_mode);
    return fmt::format("a living face: {} (docs/face.md); a layer's own --KEY MODE wins", out);
}

// ------------------------------------------------------------------------------------ synth

int run_synth_command(const std::vector<std::string>& args) {
    CommandLine cl{"synth",
                   "fapgen synth --pw ANNOTATION [--timing TIMING|-] [-o OUT.fap|-] "
                   "[--lang yue|cmn] [--fps N] [--seed N] [--head prosodic|random|none] "
                   "[--lips fap|viseme|both|none] [--model FILE] [--strict] [--tier NAME] "
                   "[--name NAME] [--target PLAYER] [--live] [--living]",
                   "Writes a .fap stream of a face in layers: the lips move with the phones "
                   "(docs/lips.md), and head_pitch (FAP 48) nods once per prosodic word by the "
                   "sine model of Zhang, Wu, Meng and Cai (docs/model.md): Amp and Avg by the "
                   "PW's (P,A), the lowest point on the stressed, else falling-tone, else first "
                   "syllable. With the default --lips fap the stream is in the form every known "
                   "player reads (--lips viseme and both keep FAP 1, for the players that show "
                   "it). It goes to standard output unless -o names a file, which is complete or "
                   "not written at all. The PWs are synthesized as they arrive, in constant "
                   "memory; since the header's frame count is known only at the end, the frames "
                   "wait in a temporary file until then (--live writes them at once under a "
                   "header announcing 1000000000 frames). Input errors are reported as "
                   "FILE:LINE:COL and exit with status 1."};
    UtteranceOptions uo;
    std::string out_path = "-", stream_name, target_text;
    std::string player_choices;
    for (const fap::PlayerInfo& p : fap::player_table())
        player_choices += (player_choices.empty() ? "" : "|") + std::string(p.key);
    bool strict = false, quiet = false, live = false, living = false;
    std::vector<std::string> layer_modes;
    for (const LayerInfo* layer : layer_table())
        layer_modes.emplace_back(layer->default_mode);
    int fps = 25;
    std::string seed_text; // parsed here: Boost would take "-1" as 2^64 - 1
    uo.add(cl);
    cl.options.add_options()("output,o", po::value(&out_path)->default_value("-"),
                             "output .fap ('-' is standard output, the default)")(
        "fps", po::value(&fps)->default_value(25), "frames per second (1 to 1000)")(
        "seed", po::value(&seed_text),
        "random seed, 0 to 18446744073709551615 (default: rng.seed of the model, 1)")(
        "name", po::value(&stream_name),
        "stream name in the header (default: the output file's name, or fapgen.fap on standard "
        "output); with it, the bytes do not depend on where the stream is written")(
        "target", po::value(&target_text),
        fmt::format("write the form this player reads, within its limits: {} (default: the "
                    "form every player reads; FAP 1 in Xface's layout with --lips viseme or both)",
                    player_choices)
            .c_str())(
        "strict", po::bool_switch(&strict),
        "input a layer can only guess at is an error, not a warning (a phone no table maps)")(
        "quiet,q", po::bool_switch(&quiet), "no progress line")(
        "live", po::bool_switch(&live),
        "write each PW's frames as soon as they are final, flushed, under a header that "
        "announces the most frames the format allows (1000000000, until the stream ends): "
        "for a player or pipe that reads as the timing comes (docs/streaming.md); frames "
        "written before an input error stay written")("living", po::bool_switch(&living),
                                                      living_help().c_str());
    for (std::size_t i = 0; i < layer_table().size(); ++i) {
        const LayerInfo& layer = *layer_table()[i];
        cl.options.add_options()(
            std::string(layer.key).c_str(),
            po::value(&layer_modes[i])->default_value(std::string(layer.default_mode)),
            layer_help(layer).c_str());
    }
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    if (auto exit = check_utterance_options(cl.command, uo)) return *exit;
    auto language = parse_language(cl.command, uo.lang);
    if (!language) return kExitTrouble;
    std::vector<LayerChoice> layers;
    std::vector<const LayerInfo*> chosen; // the layers given as --KEY MODE
    for (std::size_t i = 0; i < layer_table().size(); ++i) {
        const LayerInfo& layer = *layer_table()[i];
        if (!has_mode(layer, layer_modes[i])) {
            print_usage_error(cl.command, fmt::format("--{}: expected {}, found '{}'", layer.key,
                                                      choices(layer.modes), layer_modes[i]));
            return kExitTrouble;
        }
        layers.push_back({&layer, layer_modes[i]});
        if (!vm[std::string(layer.key)].defaulted()) chosen.push_back(&layer);
    }
    if (living) make_living(layers, chosen);
    std::optional<std::uint64_t> seed;
    if (!seed_text.empty()) {
        std::uint64_t value = 0;
        auto [end, ec] =
            std::from_chars(seed_text.data(), seed_text.data() + seed_text.size(), value);
        if (ec != std::errc{} || end != seed_text.data() + seed_text.size()) {
            print_usage_error(cl.command, fmt::format("--seed: expected a whole number from 0 to "
                                                      "18446744073709551615, found '{}'",
                                                      seed_text));
            return kExitTrouble;
        }
        seed = value;
    }
    std::optional<fap::Player> target;
    if (!target_text.empty()) {
        target = fap::find_player(target_text);
        if (!target) {
            print_usage_error(cl.command, fmt::format("--target: expected {}, found '{}'",
                                                      player_choices, target_text));
            return kExitTrouble;
        }
    }
    if (fps < 1 || fps > 1000) {
        print_usage_error(cl.command, fmt::format("--fps: expected 1 to 1000, found {}", fps));
        return kExitTrouble;
    }
    SynthJob job;
    job.input = uo;
    job.language = *language;
    job.output = out_path;
    job.stream_name = stream_name;
    job.fps = fps;
    job.seed = seed;
    job.layers = layers;
    job.strict = strict;
    job.quiet = quiet;
    job.live = live;
    job.target = target;
    try {
        synthesize(job, [](const Diagnostic& d) { fmt::print(stderr, "{}\n", d); });
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }
    return kExitOk;
}

// ---------------------------------------------------------------------------------- analyze

std::string syllable_text(const TimedWord& w, std::optional<std::size_t> i) {
    return i ? w.word.syllables[*i].text : std::string("(pause)");
}

// ----------------------------------------------------------------------------- analyze: lips

std::string seconds_text(Interval t) {
    return fmt::format("{:.3f}-{:.3f}", static_cast<double>(t.start) / kTicksPerSecond,
                       static_cast<double>(t.end) / kTicksPerSecond);
}

std::string visemes_text(const std::vector<VisemeSpan>& spans) {
    std::string out;
    for (const VisemeSpan& v : spans)
        out += fmt::format("{}{} {}", out.empty() ? "" : ", ", lips::viseme_info(v.viseme).key,
                           seconds_text(v.time));
    return out;
}

std::string shown_text(const std::vector<lips::Viseme>& shown) {
    std::string out;
    for (lips::Viseme v : shown)
        out += (out.empty() ? "" : " ") + std::string(lips::viseme_info(v).key);
    return out.empty() ? "-" : out;
}

std::string lips_syllable_name(const std::vector<TimedWord>& words, const SyllableLips& s) {
    return fmt::format("{} (PW {}, syllable {})",
                       words[s.word_index].word.syllables[s.syllable].text, s.word_index + 1,
                       s.syllable + 1);
}

std::string pause_name(const std::vector<TimedWord>& words, const LipAnalysis& a,
                       const PauseLips& p) {
    auto text = [&](std::size_t i) {
        const SyllableLips& s = a.syllables[i];
        return words[s.word_index].word.syllables[s.syllable].text;
    };
    std::string out = fmt::format("pause {} s", seconds_text(p.time));
    if (p.after && p.before)
        out += fmt::format(" (after {}, before {})", text(*p.after), text(*p.before));
    else if (p.after)
        out += fmt::format(" (after {})", text(*p.after));
    else if (p.before)
        out += fmt::format(" (before {})", text(*p.before));
    return out;
}

std::string pause_mouth_text(const PauseLips& p) {
    std::string out = fmt::format("frame {}", p.middle_frame);
    if (p.opening) out += fmt::format(", opening {:.0f}", *p.opening);
    if (p.viseme) out += fmt::format(", viseme {}", lips::viseme_info(*p.viseme).key);
    return out;
}

void print_lips_text(const std::vector<TimedWord>& words, const LipAnalysis& a) {
    const bool openings = a.lip_frames > 0, visemes = a.viseme_frames > 0;
    fmt::print("\nLips: {} frames animate FAPs 3-5, {} FAP 1; phones read as {}\n", a.lip_frames,
               a.viseme_frames, lips::phone_set_info(a.phone_set).key);
    if (openings)
        fmt::print("Opening: max over the syllable's frames of FAP 3 - FAP 4 - FAP 5 (MNS units; "
                   "0: lips in contact)\n");
    fmt::print("A bilabial closes where FAP 4 + FAP 5 >= FAP 3 + {}{}, from 1 + lead frames "
               "before it to its end\n\n",
               a.closure_margin, visemes ? " or FAP 1 shows pbm" : "");
    // The opening column for lip FAPs, the visemes shown for FAP 1, whichever the stream has.
    auto row = [&](auto pw, const std::string& syllable, const std::string& time,
                   const std::string& opening, const std::string& bilabial,
                   const std::string& shown, const std::string& asked) {
        std::string line = fmt::format("{:>4} {:<10} {:<11}", pw, syllable, time);
        if (openings) line += fmt::format(" {:>7}", opening);
        line += fmt::format("  {:<8}  ", bilabial);
        if (visemes) line += shown + " / ";
        fmt::print("{}{}\n", line, asked);
    };
    row("PW", "syllable", "time", "opening", "bilabial", "FAP 1 shows", "visemes");
    for (const SyllableLips& s : a.syllables)
        row(s.word_index + 1, words[s.word_index].word.syllables[s.syllable].text,
            seconds_text(s.time), s.opening ? fmt::format("{:.0f}", *s.opening) : "-",
            s.bilabials.empty()    ? "-"
            : s.bilabials_closed() ? "yes"
                                   : "NO",
            shown_text(s.shown), visemes_text(s.visemes));
    fmt::print("\nBilabials closed: {} of {}\n", a.bilabials_closed, a.bilabials);
    fmt::print("Pauses with the mouth closed: {} of {}\n", a.pauses_closed, a.pauses_measured);
    for (const SyllableLips& s : a.syllables)
        for (const BilabialMeasure& b : s.bilabials)
            if (!b.closed)
                fmt::print("  bilabial not closed: {} {} at {} s (frames {}-{})\n",
                           lips_syllable_name(words, s), b.phone, seconds_text(b.time),
                           b.first_frame, b.last_frame);
    for (const PauseLips& p : a.pauses)
        if (p.measured && !p.closed)
            fmt::print("  mouth open in the {} at its middle {}\n", pause_name(words, a, p),
                       pause_mouth_text(p));
}

void lips_json(JsonWriter& j, const std::vector<TimedWord>& words, const LipAnalysis& a) {
    auto seconds = [](Ticks t) { return static_cast<double>(t) / kTicksPerSecond; };
    auto viseme = [&](lips::Viseme v) { j.value(lips::viseme_info(v).key); };
    j.begin_object();
    j.key("phone_set").value(lips::phone_set_info(a.phone_set).key);
    j.key("lip_frames").value(a.lip_frames);
    j.key("viseme_frames").value(a.viseme_frames);
    j.key("closure_margin").value(a.closure_margin);
    j.key("syllables").begin_array();
    for (const SyllableLips& s : a.syllables) {
        j.begin_object();
        j.key("word").value(s.word_index + 1);
        j.key("syllable").value(s.syllable + 1);
        j.key("text").value(words[s.word_index].word.syllables[s.syllable].text);
        j.key("start").value(seconds(s.time.start));
        j.key("end").value(seconds(s.time.end));
        j.key("visemes").begin_array();
        for (const VisemeSpan& v : s.visemes) {
            j.begin_object();
            j.key("viseme");
            viseme(v.viseme);
            j.key("start").value(seconds(v.time.start));
            j.key("end").value(seconds(v.time.end));
            j.end_object();
        }
        j.end_array();
        j.key("first_frame").value(s.first_frame);
        j.key("last_frame").value(s.last_frame);
        j.key("opening");
        if (s.opening)
            j.value(*s.opening);
        else
            j.null();
        j.key("opening_frame");
        if (s.opening)
            j.value(s.opening_frame);
        else
            j.null();
        j.key("shown").begin_array();
        for (lips::Viseme v : s.shown)
            viseme(v);
        j.end_array();
        j.key("bilabials").begin_array();
        for (const BilabialMeasure& b : s.bilabials) {
            j.begin_object();
            j.key("phone").value(b.phone);
            j.key("start").value(seconds(b.time.start));
            j.key("end").value(seconds(b.time.end));
            j.key("first_frame").value(b.first_frame);
            j.key("last_frame").value(b.last_frame);
            j.key("closed").value(b.closed);
            j.key("closed_frame");
            if (b.closed)
                j.value(b.closed_frame);
            else
                j.null();
            j.end_object();
        }
        j.end_array();
        j.end_object();
    }
    j.end_array();
    j.key("pauses").begin_array();
    for (const PauseLips& p : a.pauses) {
        j.begin_object();
        j.key("start").value(seconds(p.time.start));
        j.key("end").value(seconds(p.time.end));
        j.key("first_frame").value(p.first_frame);
        j.key("last_frame").value(p.last_frame);
        for (auto [name, syllable] : {std::pair{"after", p.after}, std::pair{"before", p.before}}) {
            j.key(name);
            if (syllable) {
                const SyllableLips& s = a.syllables[*syllable];
                j.value(words[s.word_index].word.syllables[s.syllable].text);
            } else {
                j.null();
            }
        }
        j.key("measured").value(p.measured);
        if (p.measured) {
            j.key("middle_frame").value(p.middle_frame);
            j.key("opening");
            if (p.opening)
                j.value(*p.opening);
            else
                j.null();
            j.key("viseme");
            if (p.viseme)
                viseme(*p.viseme);
            else
                j.null();
            j.key("closed").value(p.closed);
        }
        j.end_object();
    }
    j.end_array();
    j.key("bilabials").value(a.bilabials);
    j.key("bilabials_closed").value(a.bilabials_closed);
    j.key("pauses_measured").value(a.pauses_measured);
    j.key("pauses_closed").value(a.pauses_closed);
    j.key("flags").begin_array();
    for (const SyllableLips& s : a.syllables)
        for (const BilabialMeasure& b : s.bilabials)
            if (!b.closed) {
                j.begin_object();
                j.key("kind").value("bilabial-open");
                j.key("word").value(s.word_index + 1);
                j.key("syllable").value(s.syllable + 1);
                j.key("text").value(words[s.word_index].word.syllables[s.syllable].text);
                j.key("phone").value(b.phone);
                j.key("start").value(seconds(b.time.start));
                j.key("end").value(seconds(b.time.end));
                j.end_object();
            }
    for (const PauseLips& p : a.pauses)
        if (p.measured && !p.closed) {
            j.begin_object();
            j.key("kind").value("pause-open");
            j.key("start").value(seconds(p.time.start));
            j.key("end").value(seconds(p.time.end));
            j.key("middle_frame").value(p.middle_frame);
            j.end_object();
        }
    j.end_array();
    j.end_object();
}

// ------------------------------------------------------------------ analyze: blinks and brows

std::string frame_seconds(FrameClock clock, std::int64_t frame) {
    return fmt::format("{:.3f}", static_cast<double>(clock.time_of(frame)) / kTicksPerSecond);
}

void print_face_text(const std::vector<TimedWord>& words, const FaceAnalysis& a, FrameClock clock) {
    if (a.lid_frames > 0) {
        fmt::print("\nBlinks: {} frames animate FAPs 19-22; {} blinks in {:.2f} min, {:.1f} per "
                   "minute\n",
                   a.lid_frames, a.blinks.size(), a.minutes, a.blinks_per_minute());
        fmt::print("An eye is closed where FAP 19 + FAP 21 (20 + 22) >= {:.0f} IRISD units; a "
                   "blink's time is the middle of its closed frames\n\n",
                   kClosedEye);
        fmt::print("{:>5} {:>13} {:>8} {:>8} {:>7}  {:<9} {}\n", "blink", "frames", "time",
                   "closure", "closed", "where", "PW");
        for (std::size_t i = 0; i < a.blinks.size(); ++i) {
            const BlinkMeasure& b = a.blinks[i];
            fmt::print("{:>5} {:>13} {:>8.3f} {:>8.0f} {:>7}  {:<9} {}\n", i + 1,
                       fmt::format("{}-{}", b.first_frame, b.last_frame),
                       static_cast<double>(b.time) / kTicksPerSecond, b.closure,
                       b.closes_fully() ? fmt::format("{}", b.closed_last - b.closed_first + 1)
                                        : "NO",
                       blink_place_info(b.place).key,
                       b.word ? fmt::format("{} {}", *b.word + 1, words[*b.word].word.text) : "-");
        }
        fmt::print("\nWhere the blinks fell:\n");
        for (const BlinkPlaceInfo& p : blink_place_table()) {
            std::size_t c = a.blink_places[static_cast<std::size_t>(p.place)];
            fmt::print("  {:<24} {:>5}  {:>5.1f} %\n", p.description, c,
                       a.blinks.empty()
                           ? 0.0
                           : 100.0 * static_cast<double>(c) / static_cast<double>(a.blinks.size()));
        }
        fmt::print("Blinks that close fully: {} of {}\n", a.blinks_closed, a.blinks.size());
        if (a.smallest_gap)
            fmt::print("Smallest gap between blinks: {:.3f} s (before blink {})\n", *a.smallest_gap,
                       a.smallest_gap_blink + 1);
    }
    if (a.brow_frames > 0) {
        fmt::print("\nBrows: {} frames animate FAPs 31-36; {} raise{} (mean of FAPs 31-36, "
                   "ENS)\n\n",
                   a.brow_frames, a.raises.size(), a.raises.size() == 1 ? "" : "s");
        fmt::print("{:>5} {:>13} {:>6} {:>8} {:>6}  {:<10} {:<8} {}\n", "raise", "frames", "peak",
                   "at", "raise", "syllable", "stressed", "starts before");
        for (std::size_t i = 0; i < a.raises.size(); ++i) {
            const BrowRaiseMeasure& r = a.raises[i];
            fmt::print("{:>5} {:>13} {:>6} {:>8} {:>6.0f}  {:<10} {:<8} {}\n", i + 1,
                       fmt::format("{}-{}", r.first_frame, r.last_frame), r.peak_frame,
                       frame_seconds(clock, r.peak_frame), r.peak,
                       r.word ? words[*r.word].word.syllables[*r.syllable].text : "-",
                       r.word ? (r.stressed ? "yes" : "no") : "-",
                       r.word ? (r.starts_before ? "yes" : "no") : "-");
        }
        fmt::print(
            "\nRaises peaking within a stressed syllable: {} of {} ({} stressed syllables)\n",
            a.raises_on_stressed, a.raises.size(), a.stressed_syllables);
        fmt::print("Raises starting before the syllable they peak in: {} of {}\n",
                   a.raises_starting_before, a.raises_in_syllable);
    }
}

void face_json(JsonWriter& j, const FaceAnalysis& a, FrameClock clock) {
    auto seconds = [](Ticks t) { return static_cast<double>(t) / kTicksPerSecond; };
    j.begin_object();
    j.key("lid_frames").value(a.lid_frames);
    j.key("brow_frames").value(a.brow_frames);
    j.key("minutes").value(a.minutes);
    j.key("blinks_per_minute").value(a.blinks_per_minute());
    j.key("blinks").begin_array();
    for (const BlinkMeasure& b : a.blinks) {
        j.begin_object();
        j.key("first_frame").value(b.first_frame);
        j.key("last_frame").value(b.last_frame);
        j.key("time").value(seconds(b.time));
        j.key("closure").value(b.closure);
        j.key("closes_fully").value(b.closes_fully());
        j.key("closed_frames").value(b.closes_fully() ? b.closed_last - b.closed_first + 1 : 0);
        j.key("place").value(blink_place_info(b.place).key);
        j.key("word");
        if (b.word)
            j.value(*b.word + 1);
        else
            j.null();
        j.end_object();
    }
    j.end_array();
    j.key("blink_places").begin_object();
    for (const BlinkPlaceInfo& p : blink_place_table())
        j.key(p.key).value(a.blink_places[static_cast<std::size_t>(p.place)]);
    j.end_object();
    j.key("blinks_closed").value(a.blinks_closed);
    j.key("smallest_gap");
    if (a.smallest_gap)
        j.value(*a.smallest_gap);
    else
        j.null();
    j.key("raises").begin_array();
    for (const BrowRaiseMeasure& r : a.raises) {
        j.begin_object();
        j.key("first_frame").value(r.first_frame);
        j.key("last_frame").value(r.last_frame);
        j.key("peak_frame").value(r.peak_frame);
        j.key("peak_time").value(seconds(clock.time_of(r.peak_frame)));
        j.key("peak").value(r.peak);
        j.key("word");
        if (r.word)
            j.value(*r.word + 1);
        else
            j.null();
        j.key("syllable");
        if (r.syllable)
            j.value(*r.syllable + 1);
        else
            j.null();
        j.key("stressed").value(r.stressed);
        j.key("starts_before").value(r.starts_before);
        j.key("arousal").value(r.arousal);
        j.end_object();
    }
    j.end_array();
    j.key("raises_on_stressed").value(a.raises_on_stressed);
    j.key("raises_in_syllable").value(a.raises_in_syllable);
    j.key("raises_starting_before").value(a.raises_starting_before);
    j.key("stressed_syllables").value(a.stressed_syllables);
    j.end_object();
}

// ----------------------------------------------------------------------- analyze: expression

std::string expression_text(const WordExpression& m) {
    if (m.expression_frames == 0) return "-";
    if (m.expression == FacialExpression::neutral) return "neutral";
    return fmt::format("{} {:.1f} (max {})", facial_expression_info(m.expression).key,
                       m.intensity_mean, m.intensity_max);
}

void print_expression_text(const std::vector<TimedWord>& words, const ExpressionAnalysis& a) {
    fmt::print("\nExpression per PW ({} frames with cheek FAPs, {} with FAP 2): "
               "means over the PW's frames of the lip corners' lift (FAPs 12, 13, 59, 60, "
               "MNS), the upper lids' raise (minus FAPs 19, 20, IRISD) and the brows' lift "
               "(FAPs 31-36, ENS); FAP 2's strongest expression, its mean and largest "
               "intensity (0-63)\n",
               a.low_level_frames, a.expression_frames);
    fmt::print("{:>4} {:<9} {:>6} {:>7} {:>7} {:>7}  {:<22} {}\n", "PW", "(P,A)", "frames",
               "corners", "lids", "brows", "FAP 2", "text");
    for (const WordExpression& m : a.words)
        fmt::print("{:>4} {:<9} {:>6} {:>7.1f} {:>7.1f} {:>7.1f}  {:<22} {}\n", m.word_index + 1,
                   pa_text(m.pleasure, m.arousal), m.frames, m.corner_lift, m.lid_raise,
                   m.brow_lift, expression_text(m), words[m.word_index].word.text);
}

void expression_json(JsonWriter& j, const ExpressionAnalysis& a) {
    j.begin_object();
    j.key("low_level_frames").value(a.low_level_frames);
    j.key("expression_frames").value(a.expression_frames);
    j.key("words").begin_array();
    for (const WordExpression& m : a.words) {
        j.begin_object();
        j.key("index").value(m.word_index + 1);
        j.key("pleasure").value(m.pleasure);
        j.key("arousal").value(m.arousal);
        j.key("first_frame").value(m.first_frame);
        j.key("last_frame").value(m.last_frame);
        j.key("frames").value(m.frames);
        j.key("corner_lift").value(m.corner_lift);
        j.key("lid_raise").value(m.lid_raise);
        j.key("brow_lift").value(m.brow_lift);
        j.key("expression_frames").value(m.expression_frames);
        j.key("expression").value(facial_expression_info(m.expression).key);
        j.key("expression_number").value(static_cast<int>(m.expression));
        j.key("intensity_mean").value(m.intensity_mean);
        j.key("intensity_max").value(m.intensity_max);
        j.end_object();
    }
    j.end_array();
    j.end_object();
}

void print_analysis_text(const std::string& stream, const fap::Header& header,
                         const std::vector<TimedWord>& words, const StreamAnalysis& a, double gain,
                         const LipAnalysis& lip, const FaceAnalysis& face,
                         const ExpressionAnalysis& expression, FrameClock clock) {
    fmt::print("{}: {} prosodic words, {} frames at {} fps; positions in face heights "
               "(head_pitch / {}), downward positive\n\n",
               stream, words.size(), header.frame_count, header.frame_rate, gain);
    fmt::print("{:>4} {:<9} {:>9} {:>9} {:>6}  {:<10} {:<13} {:<9} {:>8}  {}\n", "PW", "(P,A)",
               "amplitude", "average", "peak", "syllable", "is", "rules", "Eq.1 Amp", "text");
    for (const WordMeasure& m : a.words) {
        const TimedWord& w = words[m.word_index];
        if (m.frames == 0) {
            fmt::print("{:>4} {:<9} (no head_pitch frames)  {}\n", m.word_index + 1,
                       pa_text(m.pleasure, m.arousal), w.word.text);
            continue;
        }
        std::string rules =
            w.word.syllables[m.rule_choice.syllable].text + (m.peak_on_rule_syllable ? " =" : " x");
        fmt::print("{:>4} {:<9} {:>9.4f} {:>9.4f} {:>6}  {:<10} {:<13} {:<9} {:>8.4f}{} {}\n",
                   m.word_index + 1, pa_text(m.pleasure, m.arousal), m.amplitude, m.average,
                   m.peak_frame, syllable_text(w, m.peak_syllable),
                   m.peak_syllable ? peak_rule_info(m.peak_class).key : "-", rules, m.nod_amp,
                   m.nod_amp_in_range ? " " : "!", w.word.text);
    }
    print_groups_text(a.groups);
    print_peaks_text(a);
    std::size_t total = 0;
    for (std::size_t c : a.peak_counts)
        total += c;
    fmt::print("Eq. 1 Amp (lowest - Avg) in its Table 5 range: {} of {}\n", a.peaks_in_range,
               total);
    fmt::print("Largest frame step: {} AU at frame {}; bound from the nods: {:.1f} AU\n",
               a.max_step_au, a.max_step_frame, a.step_bound_au);
    if (lip.animated()) print_lips_text(words, lip);
    if (face.animated()) print_face_text(words, face, clock);
    if (expression.animated()) print_expression_text(words, expression);
}

void print_analysis_json(const std::string& stream, const fap::Header& header,
                         const std::vector<TimedWord>& words, const StreamAnalysis& a, double gain,
                         const LipAnalysis& lip, const FaceAnalysis& face,
                         const ExpressionAnalysis& expression, FrameClock clock) {
    auto seconds = [](Ticks t) { return static_cast<double>(t) / kTicksPerSecond; };
    JsonWriter j;
    j.begin_object();
    j.key("stream").value(stream);
    j.key("fps").value(header.frame_rate);
    j.key("frames").value(header.frame_count);
    j.key("gain_au_per_face_height").value(gain);
    j.key("words").begin_array();
    for (const WordMeasure& m : a.words) {
        const TimedWord& w = words[m.word_index];
        j.begin_object();
        j.key("index").value(m.word_index + 1);
        j.key("text").value(w.word.text);
        j.key("line").value(w.word.where.line);
        j.key("pleasure").value(m.pleasure);
        j.key("arousal").value(m.arousal);
        j.key("start").value(seconds(m.span.start));
        j.key("end").value(seconds(m.span.end));
        j.key("frames").value(m.frames);
        if (m.frames > 0) {
            j.key("amplitude").value(m.amplitude);
            j.key("average").value(m.average);
            j.key("highest").value(m.highest);
            j.key("lowest").value(m.lowest);
            j.key("peak_frame").value(m.peak_frame);
            j.key("peak_syllable");
            if (m.peak_syllable)
                j.value(*m.peak_syllable + 1);
            else
                j.null();
            j.key("peak_syllable_text").value(syllable_text(w, m.peak_syllable));
            j.key("peak_is");
            if (m.peak_syllable)
                j.value(peak_rule_info(m.peak_class).key);
            else
                j.null();
        }
        j.key("rule_syllable").value(m.rule_choice.syllable + 1);
        j.key("rule").value(peak_rule_info(m.rule_choice.rule).key);
        j.key("peak_on_rule_syllable").value(m.peak_on_rule_syllable);
        j.key("model_amp_min").value(m.model.amp_min);
        j.key("model_amp_max").value(m.model.amp_max);
        j.key("model_avg").value(m.model.avg);
        if (m.frames > 0) {
            j.key("eq1_amp").value(m.nod_amp);
            j.key("eq1_amp_in_range").value(m.nod_amp_in_range);
        }
        j.end_object();
    }
    j.end_array();
    groups_json(j, a.groups);
    peaks_json(j, a);
    j.key("eq1_amp_in_range").value(a.peaks_in_range);
    j.key("max_step_au").value(a.max_step_au);
    j.key("max_step_frame").value(a.max_step_frame);
    j.key("step_bound_au").value(a.step_bound_au);
    if (lip.animated()) {
        j.key("lips");
        lips_json(j, words, lip);
    }
    if (face.animated()) {
        j.key("face");
        face_json(j, face, clock);
    }
    if (expression.animated()) {
        j.key("expression");
        expression_json(j, expression);
    }
    j.end_object();
    std::cout << j.str();
}

int run_analyze_command(const std::vector<std::string>& args) {
    CommandLine cl{
        "analyze", "fapgen analyze STREAM --pw ANNOTATION [--timing TIMING] [options]",
        "Measures a stream's head nods the way Section 4 of the paper measured its "
        "speaker (docs/analyze.md): per prosodic word its (P,A), the amplitude (max - "
        "min) and average of head_pitch in face heights, the peak point (frame of "
        "the lowest head position), the syllable it falls on and what that syllable "
        "is; then summaries by (P,A) (Table 3) and of where the peaks fell (Table 4). "
        "When the stream moves the lips (FAPs 3-5 or FAP 1), then per syllable the "
        "visemes its phones ask for, the mouth opening the stream shows and whether "
        "its bilabials close, and whether the long pauses close the mouth. When it "
        "moves the lids (FAPs 19-22) or brows (31-36), its blinks per minute, where "
        "each falls (pause, PW boundary, stressed syllable, other), whether it closes "
        "fully and the smallest gap, and the brow raises against stressed syllables. When it "
        "moves the cheeks (the expression layer) or carries FAP 2, then per prosodic "
        "word the expression it shows."};
    UtteranceOptions uo;
    std::string stream_path, format_text;
    std::int64_t max_frames = 0;
    uo.add(cl);
    add_format_option(cl, format_text);
    add_max_frames_option(cl, max_frames, kViewMaxFrames, "keep");
    cl.options.add_options()("stream", po::value(&stream_path), "the .fap stream to measure");
    cl.positional.add("stream", 1);
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    auto format = parse_format(cl.command, format_text);
    if (!format || !check_max_frames(cl.command, max_frames)) return kExitTrouble;
    if (stream_path.empty()) {
        print_usage_error(cl.command, "expected a STREAM to analyze");
        return kExitTrouble;
    }
    if (auto exit = check_utterance_options(cl.command, uo, stream_path)) return *exit;
    auto language = parse_language(cl.command, uo.lang);
    if (!language) return kExitTrouble;
    try {
        ModelSettings settings = load_settings(uo.model_path);
        InputFile stream_input(stream_path);
        fap::Reader reader(stream_input.stream(), stream_input.display_name());
        const fap::Header header = reader.header();
        const int rate = utterance_fps(header.frame_rate, stream_input.display_name());
        Utterance utterance = read_utterance(uo, *language, settings, rate);
        FrameClock clock{rate};
        // Grown as frames arrive: the header's count alone is no reason to allocate. The mouth
        // is kept for the frames that show the utterance only.
        const std::int64_t mouth_limit = clock.frames_to_show(utterance.end);
        std::vector<std::optional<double>> head_pitch;
        std::vector<MouthFrame> mouth;
        std::vector<LidsBrowsFrame> lids_brows;
        std::vector<ExpressionFrame> faces;
        while (auto frame = reader.next()) {
            if (frame->index < 0) continue;
            // A frame numbered past the limit is refused before anything is kept for it.
            if (frame->index >= max_frames)
                throw frame_limit_error(reader.frame_location(), reader.frame_source_line(),
                                        frame->index, max_frames, header.frame_rate, "measure");
            auto k = static_cast<std::size_t>(frame->index);
            if (k >= head_pitch.size()) head_pitch.resize(k + 1);
            if (k >= lids_brows.size()) lids_brows.resize(k + 1);
            lids_brows[k] = lids_brows_frame(*frame);
            if (frame->mask.test(fap::kHeadPitchFap))
                head_pitch[k] = frame->value(fap::kHeadPitchFap);
            if (frame->index < mouth_limit) {
                if (k >= mouth.size()) mouth.resize(k + 1);
                mouth[k] = mouth_frame(*frame);
                if (k >= faces.size()) faces.resize(k + 1);
                faces[k] = expression_frame(*frame);
            }
        }
        StreamAnalysis analysis =
            analyze_head(utterance.words, head_pitch, clock, settings, *language);
        LipAnalysis lip =
            analyze_lips(utterance, mouth, clock, settings, lips::choose_phone_set(utterance),
                         [](const Diagnostic& d) { fmt::print(stderr, "{}\n", d); });
        FaceAnalysis face = analyze_face(utterance, lids_brows, clock, settings);
        ExpressionAnalysis expression = analyze_expression(utterance.words, faces, clock);
        if (*format == ReportFormat::json)
            print_analysis_json(stream_input.display_name(), header, utterance.words, analysis,
                                settings.gain_au_per_face_height, lip, face, expression, clock);
        else
            print_analysis_text(stream_input.display_name(), header, utterance.words, analysis,
                                settings.gain_au_per_face_height, lip, face, expression, clock);
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }
    return kExitOk;
}

// ------------------------------------------------------------------------------------ model

int run_model_command(const std::vector<std::string>& args) {
    CommandLine cl{
        "model", "fapgen model [--model FILE]",
        "Prints the model's settings, the head's under [head] and the lips' under [lips], in "
        "the "
        "TOML form --model reads, each with a comment saying where its number comes from (a "
        "table of the paper, a published measure, or fapgen's decision where they are silent). "
        "With --model, prints that file's settings merged over the defaults."};
    std::string model_path;
    cl.options.add_options()("model", po::value(&model_path),
                             "settings file to merge (TOML, as `fapgen model` prints it)");
    po::variables_map vm;
    if (auto exit = parse_command_line(cl, args, vm)) return *exit;
    try {
        std::cout << format_model_file(load_settings(model_path));
    } catch (const Error& e) {
        fmt::print(stderr, "{}\n", e.diagnostic());
        return error_exit_status(e);
    }
    return kExitOk;
}

} // namespace

int run_synth(const std::vector<std::string>& args) {
    return run_synth_command(args);
}
int run_analyze(const std::vector<std::string>& args) {
    return run_analyze_command(args);
}
int run_model(const std::vector<std::string>& args) {
    return run_model_command(args);
}

} // namespace fapgen::cli
