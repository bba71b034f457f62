// fapgen-speak: speaks a prosodic-word annotation (or plain text) with espeak-ng, writes the WAV,
// and prints the syllable timing for `fapgen synth --timing -`.
//
// It links libespeak-ng (GPL-3), so this program is GPL-3 (COPYING-NOTE.md); the fapgen
// library and the `fapgen` program it uses stay MIT.
#include "espeak_speech.hpp"
#include "fapgen/fap/output.hpp"
#include "fapgen/synth/annotation.hpp"
#include "fapgen/synth/readings.hpp"
#include "syllable_timing.hpp"
#include "timing_output.hpp"
#include "wav_file.hpp"

#include <boost/program_options.hpp>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace po = boost::program_options;

namespace fapgen::speak {
namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;  // invalid input
constexpr int kExitTrouble = 2; // usage, I/O or speech-engine trouble

// The voices that read Latin text as the romanisation itself, so that each syllable is spoken
// exactly as written, tone included (plain `cmn` would read pinyin as English).
std::string voice_for(synth::Language language) {
    return language == synth::Language::yue ? "yue-Latn-jyutping" : "cmn-latn-pinyin";
}

struct Options {
    std::string pw;
    std::string text;
    std::string lang = "yue";
    std::string wav;
    std::string format = "textgrid";
    int rate = 0;
    bool verbose = false;
};

void print_diagnostic(const Diagnostic& d) {
    std::cerr << render(d) << '\n';
}

// The syllables to speak, in order, from the annotation or the plain text; warnings and notes
// go to stderr as they are found.
std::vector<std::string> syllables_to_speak(const Options& o, synth::Language language) {
    std::vector<std::string> syllables;
    if (!o.text.empty()) {
        for (const synth::TextSyllable& s :
             synth::syllables_from_text(o.text, language, {"<text>", 1, 1}, o.text)) {
            if (o.verbose && !s.alternatives.empty())
                std::cerr << fmt::format("<text>:1:{}: note: several readings; used '{}'\n",
                                         s.character.column, s.syllable);
            syllables.push_back(s.syllable);
        }
        return syllables;
    }
    std::ifstream file;
    std::istream* in = &std::cin;
    std::string name = o.pw == "-" ? "<stdin>" : o.pw;
    if (o.pw != "-") {
        file.open(o.pw);
        if (!file) throw std::runtime_error(fmt::format("{}: cannot open the annotation", o.pw));
        in = &file;
    }
    synth::ModelSettings settings;
    for (const synth::ProsodicWord& word : synth::read_annotation(*in, name, language, settings)) {
        for (const Diagnostic& d : synth::check_written_syllables(word, language))
            print_diagnostic(d);
        if (o.verbose)
            for (const Diagnostic& d : synth::reading_choice_notes(word, language))
                print_diagnostic(d);
        for (const synth::Syllable& s : word.syllables)
            syllables.push_back(synth::normalized_syllable(s.text));
    }
    return syllables;
}

int run(const Options& o) {
    std::optional<synth::Language> language = synth::find_language(o.lang);
    if (!language) {
        std::cerr << fmt::format("fapgen-speak: expected --lang yue or cmn, found '{}'\n", o.lang);
        return kExitTrouble;
    }
    const TimingOutputFormat* format = find_timing_output_format(o.format);
    if (!format) {
        std::cerr << fmt::format("fapgen-speak: expected --timing-format audacity or textgrid, "
                                 "found '{}'\n",
                                 o.format);
        return kExitTrouble;
    }
    if (o.pw.empty() == o.text.empty()) {
        std::cerr << "fapgen-speak: expected one of --pw FILE or --text TEXT\n";
        return kExitTrouble;
    }
    std::vector<std::string> syllables = syllables_to_speak(o, *language);
    if (syllables.empty()) {
        std::cerr << "fapgen-speak: expected syllables to speak, found none\n";
        return kExitFailed;
    }

    SpokenText spoken = text_for_syllables(syllables);
    Speech speech = speak(spoken.text, voice_for(*language), o.rate);
    std::vector<SpokenSyllable> timed = time_syllables(syllables, spoken, speech);
    const synth::Ticks total = speech.duration();

    if (!o.wav.empty()) write_wav_atomically(o.wav, speech.sample_rate, speech.pcm);
    std::ostringstream timing;
    format->write(timing, timed, total);
    std::cout << timing.str() << std::flush;
    if (!std::cout) throw std::runtime_error("<stdout>: cannot write the timing");

    if (o.verbose) {
        const synth::Ticks end = speech_end(speech);
        const synth::Ticks last = timed.back().syllable.end();
        std::cerr << fmt::format(
            "fapgen-speak: voice {}, {} Hz, {} syllables, {} s of audio; speech ends at {} s "
            "(last sample above -46 dBFS), the last syllable at {} s ({:+.1f} ms)\n",
            voice_for(*language), speech.sample_rate, timed.size(), seconds(total), seconds(end),
            seconds(last), static_cast<double>(last - end) / synth::kTicksPerMillisecond);
    }
    return kExitOk;
}

} // namespace
} // namespace fapgen::speak

int main(int argc, char** argv) {
    using namespace fapgen::speak;
    // A signal removes the WAV's temporary and ends the run by that signal.
    fapgen::fap::install_signal_cleanup();
    Options o;
    po::options_description options("Options");
    options.add_options()("help,h", "show this help")("version", "show the version")(
        "pw", po::value(&o.pw),
        "prosodic-word annotation to speak ('-' for stdin); lines with "
        "only TEXT P A take their syllables from the characters")(
        "text", po::value(&o.text), "plain Chinese text to speak instead of a .pw")(
        "lang", po::value(&o.lang)->default_value(o.lang), "yue (Jyutping) or cmn (Pinyin)")(
        "wav", po::value(&o.wav), "write the speech here: 16-bit mono PCM WAV")(
        "timing-format", po::value(&o.format)->default_value(o.format),
        "timing printed on stdout: audacity (syllables) or textgrid (syllable and phone tiers)")(
        "rate", po::value(&o.rate)->default_value(0),
        "speaking rate in words (syllables) per "
        "minute, 80-450; 0 keeps the voice's")("verbose,v", po::bool_switch(&o.verbose),
                                               "say which readings were chosen, and where "
                                               "the speech ends");
    po::variables_map vm;
    try {
        po::store(po::command_line_parser(argc, argv).options(options).run(), vm);
        po::notify(vm);
    } catch (const po::error& e) {
        std::cerr << "fapgen-speak: " << e.what() << "\nTry 'fapgen-speak --help'.\n";
        return kExitTrouble;
    }
    if (vm.count("help")) {
        std::cout << "Usage: fapgen-speak (--pw FILE | --text TEXT) [--lang yue|cmn] [--wav FILE]\n"
                     "\nSpeaks with espeak-ng and prints the syllable timing on stdout, e.g.\n"
                     "  fapgen-speak --pw vp.pw --wav vp.wav | fapgen synth --pw vp.pw "
                     "--timing - -o vp.fap\n\n"
                  << options
                  << "\nfapgen-speak links libespeak-ng and is therefore licensed GPL-3.\n";
        return kExitOk;
    }
    if (vm.count("version")) {
        std::cout << "fapgen-speak " << FAPGEN_VERSION << " (GPL-3; libespeak-ng)\n";
        return kExitOk;
    }
    try {
        return run(o);
    } catch (const fapgen::Error& e) {
        std::cerr << render(e.diagnostic()) << '\n';
        return kExitFailed;
    } catch (const std::exception& e) {
        std::cerr << "fapgen-speak: " << e.what() << '\n';
        return kExitTrouble;
    }
}
