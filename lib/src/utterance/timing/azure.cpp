// Azure Speech SDK events, one JSON object per line:
//   {"AudioOffset": 500000, "VisemeId": 21}                    VisemeReceived
//   {"AudioOffset": 500000, "Duration": 2000000, "Text": "taai3"} WordBoundary
// AudioOffset and Duration in 100 ns ticks from the start of the audio; member names as the SDK
// spells them or in snake case (audio_offset, viseme_id, duration, text). Words are the
// segments, with silences between them (and from time 0 to the first word); the visemes within
// a word are its phones, labelled with their decimal ID. Without word events the visemes are
// the (phone-level) segments, each ending at the next; ID 0 is silence.
#include "json_line.hpp"
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>

namespace fapgen::synth {
namespace {

using namespace timing_text;

constexpr int kLastVisemeId = 21;

// A member by either spelling; both in one event is an error.
const json_line::Member* member(const json_line::Object& o, std::string_view sdk,
                                std::string_view snake, const SourceText& source, std::size_t n) {
    const json_line::Member* a = o.find(sdk);
    const json_line::Member* b = o.find(snake);
    if (a && b)
        throw source.error(
            n, b->key_column, snake.size() + 2, "bad-event",
            fmt::format("expected either \"{}\" or \"{}\" in an event, found both", sdk, snake));
    return a ? a : b;
}

struct Event {
    enum class Kind { viseme, word, other } kind = Kind::other;
    Ticks offset = 0;
    Ticks duration = 0;
    int viseme = 0;
    std::string text;
    std::size_t line = 0, column = 0; // of the viseme ID or the text, for segments and messages
};

Ticks ticks_member(const json_line::Member& m, std::string_view name, const SourceText& source,
                   std::size_t n) {
    std::optional<Ticks> ticks =
        m.value.kind == json_line::Value::Kind::number ? integer_ticks(m.value.text) : std::nullopt;
    if (!ticks) {
        bool fraction = m.value.kind == json_line::Value::Kind::number &&
                        m.value.text.find_first_of(".eE") != std::string::npos;
        throw source.error(n, m.value.column, m.value.span, "bad-time",
                           fmt::format("expected \"{}\" as whole 100 ns ticks >= 0, found {}{}",
                                       name, m.value.text.empty() ? "\"\"" : m.value.text,
                                       fraction ? " (a fraction: seconds or milliseconds? Azure "
                                                  "writes 100 ns ticks)"
                                                : ""));
    }
    return *ticks;
}

Event read_event(const SourceText& source, std::size_t n) {
    const json_line::Object o = json_object_at(source, n);
    const std::string& line = source.line(n);
    Event e;
    e.line = n;
    const json_line::Member* offset = member(o, "AudioOffset", "audio_offset", source, n);
    const json_line::Member* viseme = member(o, "VisemeId", "viseme_id", source, n);
    const json_line::Member* text = member(o, "Text", "text", source, n);
    const json_line::Member* duration = member(o, "Duration", "duration", source, n);
    if (!viseme && !text)
        throw source.error(n, line.size(), 1, "truncated",
                           "expected a \"VisemeId\" (a viseme event) or a \"Text\" (a word "
                           "boundary) member in this event, found neither");
    if (viseme && text)
        throw source.error(n, text->key_column, text->key.size() + 2, "bad-event",
                           "expected a viseme event or a word boundary, found both \"VisemeId\" "
                           "and \"Text\"");
    if (!offset)
        throw source.error(n, line.size(), 1, "truncated",
                           "expected an \"AudioOffset\" member in this event, found none");
    e.offset = ticks_member(*offset, offset->key, source, n);
    if (viseme) {
        e.kind = Event::Kind::viseme;
        const json_line::Value& v = viseme->value;
        std::optional<Ticks> id = v.kind == json_line::Value::Kind::number && v.text.size() <= 3
                                      ? integer_ticks(v.text)
                                      : std::nullopt;
        if (!id || *id > kLastVisemeId)
            throw source.error(n, v.column, v.span, "bad-viseme",
                               fmt::format("expected \"{}\" as a viseme ID from 0 to {}, found {}",
                                           viseme->key, kLastVisemeId,
                                           v.text.empty() ? "\"\"" : v.text));
        e.viseme = static_cast<int>(*id);
        e.column = v.column;
        return e;
    }
    if (text->value.kind != json_line::Value::Kind::string)
        throw source.error(
            n, text->value.column, text->value.span, "bad-event",
            fmt::format("expected \"{}\" to be a string, found {}", text->key, text->value.text));
    // Word boundaries of punctuation and sentences (BoundaryType) carry no syllable.
    if (const json_line::Member* type = member(o, "BoundaryType", "boundary_type", source, n);
        type && type->value.kind == json_line::Value::Kind::string &&
        type->value.text.find("Word") == std::string::npos &&
        type->value.text.find("word") == std::string::npos)
        return e; // Kind::other
    if (!duration)
        throw source.error(n, line.size(), 1, "truncated",
                           fmt::format("expected a \"Duration\" member in the word boundary of "
                                       "'{}', found none",
                                       text->value.text));
    e.kind = Event::Kind::word;
    e.duration = ticks_member(*duration, duration->key, source, n);
    e.text = text->value.text;
    e.column = text->value.column + 1; // inside the quotes
    return e;
}

} // namespace

bool detect_azure(std::string_view head) {
    for (std::string_view line : split_lines(head)) {
        line = trim(line);
        if (line.empty()) continue;
        return line.front() == '{' && (line.find("\"AudioOffset\"") != line.npos ||
                                       line.find("\"audio_offset\"") != line.npos);
    }
    return false;
}

Timing read_azure(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    SourceText source = SourceText::read(in, file_name);
    std::vector<Event> words, visemes;
    for (std::size_t n = 1; n <= source.lines.size(); ++n) {
        if (is_blank(source.line(n))) continue;
        Event e = read_event(source, n);
        if (e.kind == Event::Kind::other) continue;
        std::vector<Event>& same = e.kind == Event::Kind::word ? words : visemes;
        // Each kind in time order; the SDK raises word boundaries ahead of the visemes.
        if (!same.empty() && e.offset < same.back().offset)
            throw source.error(n, 1, source.line(n).size(), "non-monotonic",
                               fmt::format("expected {} events in time order, found an "
                                           "AudioOffset of {} after {} (line {})",
                                           e.kind == Event::Kind::word ? "word" : "viseme",
                                           e.offset, same.back().offset, same.back().line));
        same.push_back(std::move(e));
    }
    if (words.empty() && visemes.empty())
        throw source.error_at_end("empty-timing",
                                  "expected viseme or word boundary events, found none");
    Timing timing;
    timing.format = "azure";
    if (words.empty()) {
        timing.level = SegmentLevel::phone;
        for (std::size_t i = 0; i + 1 < visemes.size(); ++i) {
            const Event& v = visemes[i];
            if (visemes[i + 1].offset == v.offset) continue; // the later one counts
            add_segment(timing, v.offset, visemes[i + 1].offset,
                        v.viseme == 0 ? "sil" : std::to_string(v.viseme), source, v.line, v.column);
        }
        if (const Event& last = visemes.back(); last.viseme != 0)
            throw source.error(last.line, last.column, std::to_string(last.viseme).size(),
                               "truncated",
                               fmt::format("expected a later viseme event to tell where viseme "
                                           "{} ends (the SDK ends on viseme 0), found the end of "
                                           "the file",
                                           last.viseme));
        if (timing.segments.empty())
            throw source.error_at_end(
                "empty-timing",
                "expected viseme events that span some time (each ends at the next), found "
                "none that does");
        check_plausible_timing(timing, "100 ns", options);
        return timing;
    }
    timing.level = SegmentLevel::word;
    Ticks t = 0;
    for (const Event& w : words) {
        if (w.offset > t) add_segment(timing, t, w.offset, "sil", source, w.line, w.column);
        add_segment(timing, w.offset, w.offset + w.duration, w.text, source, w.line, w.column);
        t = std::max(t, w.offset + w.duration);
    }
    // The audio ends at the last viseme (the SDK closes with a silence viseme) when it is later.
    if (!visemes.empty() && visemes.back().offset > t)
        add_segment(timing, t, visemes.back().offset, "sil", source, visemes.back().line,
                    visemes.back().column);
    check_plausible_timing(timing, "100 ns", options);
    // A word keeps the visemes spoken within it, each until the next, for lip synchronisation.
    for (TimedSegment& s : timing.segments) {
        if (is_silence_label(s.label)) continue;
        auto v = std::lower_bound(visemes.begin(), visemes.end(), s.time.start,
                                  [](const Event& e, Ticks at) { return e.offset < at; });
        // A silence viseme within a word ends the phone before it and is dropped.
        for (; v != visemes.end() && v->offset < s.time.end; ++v) {
            if (!s.phones.empty() && s.phones.back().time.start == v->offset) s.phones.pop_back();
            s.phones.push_back({{v->offset, v->offset},
                                std::to_string(v->viseme),
                                {file_name, v->line, v->column}});
        }
        for (std::size_t k = 0; k < s.phones.size(); ++k)
            s.phones[k].time.end =
                k + 1 < s.phones.size() ? s.phones[k + 1].time.start : s.time.end;
        std::erase_if(s.phones, [](const TimedPhone& p) { return p.label == "0"; });
    }
    return timing;
}

} // namespace fapgen::synth
