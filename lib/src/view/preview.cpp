// The preview page: the embedded page, style and script, filled with the stream's data, the
// audio as a data: URL and the plot inlined (docs/preview.md).
#include "fapgen/synth/preview.hpp"

#include "fapgen/fap/json.hpp"
#include "fapgen/fap/table.hpp"
#include "plot_svg.hpp"
#include "preview_page.hpp"

#include <cmath>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace fapgen::synth {
namespace {

constexpr std::array<int, 46> kPreviewFaps{
    1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 16, 17, 19, 20, 21, 22, 23, 24, 25, 26,
    31, 32, 33, 34, 35, 36, 39, 40, 41, 42, 48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60};

double seconds(Ticks t) {
    return static_cast<double>(t) / static_cast<double>(kTicksPerSecond);
}

// Seconds rounded to 100 µs: what a page needs, without the float noise of the division.
double rounded_seconds(Ticks t) {
    return std::round(seconds(t) * 1e4) / 1e4;
}

// JSON inside <script>: no '<' at all, so that neither "</script" nor "<!--" can occur. A '<'
// can only stand inside a string, where \u003c means the same.
std::string script_safe(std::string_view json) {
    std::string out;
    out.reserve(json.size());
    for (char c : json) {
        if (c == '<')
            out += "\\u003c";
        else
            out += c;
    }
    return out;
}

std::string base64(std::string_view bytes) {
    static constexpr char kDigits[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                           (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                           static_cast<unsigned char>(bytes[i + 2]);
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += kDigits[(v >> 6) & 63];
        out += kDigits[v & 63];
    }
    if (const std::size_t rest = bytes.size() - i; rest > 0) {
        unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
        if (rest == 2) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
        out += kDigits[(v >> 18) & 63];
        out += kDigits[(v >> 12) & 63];
        out += rest == 2 ? kDigits[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// Bytes as a quoted string for a message, non-printable ones as \xNN.
std::string describe_bytes(std::string_view bytes) {
    if (bytes.empty()) return "an empty file";
    std::string out = "\"";
    for (char c : bytes) {
        const auto u = static_cast<unsigned char>(c);
        if (u >= 0x20 && u < 0x7f && c != '"' && c != '\\')
            out += c;
        else
            out += fmt::format("\\x{:02x}", u);
    }
    return out + "\"";
}

// Removes the XML declaration, a DOCTYPE and every xmlns attribute: inline SVG in HTML needs
// none, and they name URLs.
std::string inline_svg(std::string_view svg) {
    std::string out(svg);
    auto erase_between = [&](std::string_view open, std::string_view close) {
        for (std::size_t at; (at = out.find(open)) != std::string::npos;) {
            const std::size_t end = out.find(close, at);
            if (end == std::string::npos) break;
            out.erase(at, end + close.size() - at);
        }
    };
    erase_between("<?xml", "?>");
    erase_between("<!DOCTYPE", ">");
    for (std::size_t at = 0; (at = out.find("xmlns", at)) != std::string::npos;) {
        // An attribute: preceded by white space, then xmlns or xmlns:prefix, '=', a quoted value.
        if (at == 0 || (out[at - 1] != ' ' && out[at - 1] != '\n' && out[at - 1] != '\t')) {
            ++at;
            continue;
        }
        std::size_t p = at + 5;
        if (p < out.size() && out[p] == ':')
            while (p < out.size() && out[p] != '=' && out[p] != ' ' && out[p] != '>')
                ++p;
        if (p >= out.size() || out[p] != '=' || p + 1 >= out.size() ||
            (out[p + 1] != '"' && out[p + 1] != '\'')) {
            ++at;
            continue;
        }
        const std::size_t close = out.find(out[p + 1], p + 2);
        if (close == std::string::npos) break;
        out.erase(at - 1, close + 1 - (at - 1));
        at -= 1;
    }
    return out;
}

// The page with each <!--fapgen:NAME--> of the template replaced by parts[NAME].
std::string fill(std::string_view page, const std::map<std::string, std::string>& parts) {
    static constexpr std::string_view kOpen = "<!--fapgen:", kClose = "-->";
    std::string out;
    std::size_t from = 0;
    for (std::size_t at; (at = page.find(kOpen, from)) != std::string_view::npos;) {
        const std::size_t end = page.find(kClose, at);
        if (end == std::string_view::npos) break;
        const std::string name(page.substr(at + kOpen.size(), end - at - kOpen.size()));
        const auto part = parts.find(name);
        if (part == parts.end()) throw std::logic_error("preview page: no part named " + name);
        out.append(page.substr(from, at - from));
        out += part->second;
        from = end + kClose.size();
    }
    out.append(page.substr(from));
    return out;
}

void write_marks(fap::JsonWriter& w, const UtteranceMarks& marks) {
    w.begin_object();
    w.key("words").begin_array();
    for (const WordMark& word : marks.words) {
        w.begin_object();
        w.key("text").value(word.text);
        w.key("pleasure").value(word.pleasure);
        w.key("arousal").value(word.arousal);
        w.key("start").value(rounded_seconds(word.span.start));
        w.key("end").value(rounded_seconds(word.span.end));
        w.key("peakFrame");
        if (word.peak_frame)
            w.value(*word.peak_frame);
        else
            w.null();
        w.key("syllables").begin_array();
        for (const SyllableMark& s : word.syllables) {
            w.begin_object();
            w.key("text").value(s.text);
            w.key("start").value(rounded_seconds(s.time.start));
            w.key("end").value(rounded_seconds(s.time.end));
            w.key("stressed").value(s.stressed);
            w.key("falling").value(s.falling);
            w.end_object();
        }
        w.end_array();
        w.end_object();
    }
    w.end_array();
    w.key("pauses").begin_array();
    for (const Interval& p : marks.pauses)
        w.begin_array().value(rounded_seconds(p.start)).value(rounded_seconds(p.end)).end_array();
    w.end_array();
    w.key("visemes").begin_array();
    for (const auto& v : marks.visemes)
        w.begin_array()
            .value(rounded_seconds(v.start()))
            .value(rounded_seconds(v.end()))
            .value(lips::viseme_info(v.value).key)
            .end_array();
    w.end_array();
    w.key("end").value(rounded_seconds(marks.end));
    w.end_object();
}

} // namespace

std::span<const int> preview_faps() {
    return kPreviewFaps;
}

void check_wav(std::string_view bytes, const std::string& name) {
    if (bytes.size() < 4 || bytes.substr(0, 4) != "RIFF")
        throw error_at({name, 1, 1}, "", 4, "not-wav",
                       fmt::format("expected a WAV file (RIFF), found {}",
                                   describe_bytes(bytes.substr(0, 4))));
    if (bytes.size() < 12 || bytes.substr(8, 4) != "WAVE")
        throw error_at({name, 1, 9}, "", 4, "not-wav",
                       fmt::format("expected a RIFF file of form WAVE, found {}",
                                   bytes.size() < 12 ? std::string("the end of the file")
                                                     : describe_bytes(bytes.substr(8, 4))));
}

std::array<lips::LipFrame, lips::kVisemeCount> viseme_shapes(const lips::LipSettings& settings) {
    // Each viseme held alone for ten seconds, as an unrounded vowel (no closure or labiodental
    // rule applies): the lip layer's own sampler gives the FAPs it writes for that shape.
    constexpr int kFps = 25;
    const Interval span{0, 10 * kTicksPerSecond};
    std::array<lips::LipFrame, lips::kVisemeCount> out{};
    for (const lips::VisemeInfo& info : lips::viseme_table()) {
        Timeline<lips::MouthShape> shapes;
        shapes.push_back(span, lips::MouthShape{info.viseme, 1.0, lips::PhoneClass::vowel, 0});
        lips::LipTrack track(shapes, settings, FrameClock{kFps});
        lips::LipFrame frame{};
        track.sample(5 * kFps, frame);
        for (double& v : frame)
            v = std::round(v * 1e6) / 1e6; // a weighted mean of one target: the target
        out[static_cast<std::size_t>(info.viseme)] = frame;
    }
    return out;
}

std::string preview_json(const StreamTracks& tracks, const UtteranceMarks* marks,
                         const PreviewInput& input) {
    if (tracks.frames > kPreviewMaxFrames)
        throw error_at({input.stream_name, 0, 0}, "", 1, "preview-too-long",
                       fmt::format("expected at most {} frames to preview, found {}",
                                   kPreviewMaxFrames, tracks.frames));
    fap::JsonWriter w;
    w.begin_object();
    w.key("format").value("fapgen-preview");
    w.key("version").value(1);
    w.key("title").value(input.title.empty() ? tracks.header.name : input.title);
    w.key("name").value(tracks.header.name);
    w.key("fps").value(tracks.header.frame_rate);
    w.key("frames").value(tracks.frames);
    w.key("audio").value(!input.wav.empty());
    w.key("plot").value(!input.plot_svg.empty());
    w.key("faps").begin_array();
    for (const FapTrack& t : tracks.faps) {
        if (!t.any()) continue;
        const fap::FapInfo& info = fap::fap_info(t.fap);
        w.begin_object();
        w.key("fap").value(t.fap);
        w.key("name").value(info.name);
        w.key("unit").value(fap::unit_info(info.unit).key);
        w.key("values").begin_array();
        for (std::size_t k = 0; k < t.values.size(); ++k) {
            if (t.animated[k])
                w.value(static_cast<std::int64_t>(std::llround(t.values[k])));
            else
                w.null();
        }
        w.end_array();
        w.end_object();
    }
    w.end_array();
    bool any_viseme = false;
    for (const auto& v : tracks.visemes)
        any_viseme = any_viseme || v.has_value();
    w.key("visemes");
    if (any_viseme) {
        w.begin_array();
        for (const auto& v : tracks.visemes) {
            if (v)
                w.begin_array().value(v->select1).value(v->select2).value(v->blend).end_array();
            else
                w.null();
        }
        w.end_array();
    } else {
        w.null();
    }
    bool any_expression = false;
    for (const auto& e : tracks.expressions)
        any_expression = any_expression || e.has_value();
    w.key("expressions");
    if (any_expression) {
        w.begin_array();
        for (const auto& e : tracks.expressions) {
            if (e)
                w.begin_array()
                    .value(e->select1)
                    .value(e->intensity1)
                    .value(e->select2)
                    .value(e->intensity2)
                    .end_array();
            else
                w.null();
        }
        w.end_array();
    } else {
        w.null();
    }
    w.key("lipFaps").begin_array();
    for (int fap : lips::kLipFaps)
        w.value(fap);
    w.end_array();
    w.key("visemeShapes").begin_array();
    const auto shapes = viseme_shapes(input.lips);
    for (const lips::VisemeInfo& info : lips::viseme_table()) {
        w.begin_object();
        w.key("key").value(info.key);
        w.key("faps").begin_array();
        for (double v : shapes[static_cast<std::size_t>(info.viseme)])
            w.value(v);
        w.end_array();
        w.end_object();
    }
    w.end_array();
    w.key("marks");
    if (marks)
        write_marks(w, *marks);
    else
        w.null();
    w.end_object();
    return w.str();
}

std::string preview_html(const StreamTracks& tracks, const UtteranceMarks* marks,
                         const PreviewInput& input) {
    const std::string data = script_safe(preview_json(tracks, marks, input));
    const std::string title = svg::escape(input.title.empty() ? tracks.header.name : input.title);
    std::string audio;
    if (!input.wav.empty())
        audio = R"(<audio id="audio" preload="auto" src="data:audio/wav;base64,)" +
                base64(input.wav) + "\"></audio>";
    std::string plot;
    if (!input.plot_svg.empty()) plot = inline_svg(input.plot_svg);
    return fill(preview_page::html, {{"title", title},
                                     {"css", std::string(preview_page::css)},
                                     {"audio", audio},
                                     {"plot", plot},
                                     {"data", data},
                                     {"js", std::string(preview_page::js)}});
}

} // namespace fapgen::synth
