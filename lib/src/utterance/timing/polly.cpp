// Amazon Polly speech marks: one JSON object per line,
//   {"time":373,"type":"word","start":5,"end":8,"value":"had"}
// `time` in milliseconds from the start of the audio; `start`/`end` are byte offsets in the
// input text (validated, not used). Marks give only start times: a word or viseme ends where
// the next one of its type starts, a word earlier at a `sil` viseme (a pause), and the last
// one at the next `sil` viseme or else after the median gap between its type's marks.
#include "json_line.hpp"
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <algorithm>
#include <array>
#include <fmt/format.h>
#include <limits>

namespace fapgen::synth {
namespace {

using namespace timing_text;

enum class MarkType { sentence, word, viseme, ssml };

struct MarkTypeInfo {
    MarkType type;
    std::string_view key;
};

constexpr std::array<MarkTypeInfo, 4> kMarkTypes{{
    {MarkType::sentence, "sentence"},
    {MarkType::word, "word"},
    {MarkType::viseme, "viseme"},
    {MarkType::ssml, "ssml"},
}};

struct Mark {
    MarkType type = MarkType::word;
    Ticks time = 0;
    std::string value;
    std::size_t line = 0, value_column = 0;
};

const json_line::Value& required(const json_line::Object& o, std::string_view key,
                                 json_line::Value::Kind kind, const SourceText& source,
                                 std::size_t n) {
    const json_line::Member* m = o.find(key);
    const std::string& line = source.line(n);
    if (!m)
        throw source.error(
            n, line.size(), 1, "truncated",
            fmt::format("expected a \"{}\" member in this speech mark, found none", key));
    if (m->value.kind != kind)
        throw source.error(n, m->value.column, m->value.span, "bad-mark",
                           fmt::format("expected \"{}\" to be a {}, found {}", key,
                                       kind == json_line::Value::Kind::string ? "string" : "number",
                                       m->value.text.empty() ? "\"\"" : m->value.text));
    return m->value;
}

Mark read_mark(const SourceText& source, std::size_t n) {
    const json_line::Object o = json_object_at(source, n);
    Mark mark;
    mark.line = n;
    const json_line::Value& type = required(o, "type", json_line::Value::Kind::string, source, n);
    auto info = std::find_if(kMarkTypes.begin(), kMarkTypes.end(),
                             [&](const MarkTypeInfo& t) { return t.key == type.text; });
    if (info == kMarkTypes.end())
        throw source.error(n, type.column, type.span, "bad-mark",
                           fmt::format("expected the type sentence, word, viseme or ssml, found "
                                       "\"{}\"",
                                       type.text));
    mark.type = info->type;
    const json_line::Value& time = required(o, "time", json_line::Value::Kind::number, source, n);
    // Whole milliseconds, read as the other millisecond formats read them (so as many digits).
    std::optional<Ticks> ticks =
        is_unsigned_integer(time.text) ? milliseconds_to_ticks(time.text) : std::nullopt;
    if (!ticks) {
        bool fraction = time.text.find_first_of(".eE") != std::string::npos && time.text[0] != '-';
        throw source.error(n, time.column, time.span, "bad-time",
                           fmt::format("expected \"time\" as whole milliseconds >= 0, found {}{}",
                                       time.text,
                                       fraction ? " (a fraction: seconds? Polly writes "
                                                  "milliseconds)"
                                                : ""));
    }
    mark.time = *ticks;
    const json_line::Value& value = required(o, "value", json_line::Value::Kind::string, source, n);
    mark.value = value.text;
    mark.value_column = value.column;
    if (mark.type != MarkType::viseme)
        for (std::string_view offset : {"start", "end"})
            if (const json_line::Member* m = o.find(offset);
                m && (m->value.kind != json_line::Value::Kind::number ||
                      !is_unsigned_integer(m->value.text)))
                throw source.error(
                    n, m->value.column, m->value.span, "bad-mark",
                    fmt::format("expected \"{}\" as a byte offset (an integer >= 0), "
                                "found {}",
                                offset, m->value.text));
    return mark;
}

Ticks median_gap(const std::vector<const Mark*>& marks) {
    std::vector<Ticks> gaps;
    for (std::size_t i = 1; i < marks.size(); ++i)
        gaps.push_back(marks[i]->time - marks[i - 1]->time);
    if (gaps.empty()) return 0;
    std::nth_element(gaps.begin(), gaps.begin() + static_cast<std::ptrdiff_t>(gaps.size() / 2),
                     gaps.end());
    return gaps[gaps.size() / 2];
}

bool is_sil(const Mark& m) {
    return m.value == "sil";
}

} // namespace

bool detect_polly(std::string_view head) {
    for (std::string_view line : split_lines(head)) {
        line = trim(line);
        if (line.empty()) continue;
        return line.front() == '{' && line.find("\"time\"") != line.npos &&
               line.find("\"type\"") != line.npos;
    }
    return false;
}

Timing read_polly(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    SourceText source = SourceText::read(in, file_name);
    std::vector<Mark> marks;
    for (std::size_t n = 1; n <= source.lines.size(); ++n) {
        if (is_blank(source.line(n))) continue;
        Mark mark = read_mark(source, n);
        if (!marks.empty() && mark.time < marks.back().time)
            throw source.error(n, 1, source.line(n).size(), "non-monotonic",
                               fmt::format("expected speech marks in time order, found {} ms "
                                           "after {} ms (line {})",
                                           mark.time / kTicksPerMillisecond,
                                           marks.back().time / kTicksPerMillisecond,
                                           marks.back().line));
        marks.push_back(std::move(mark));
    }
    std::vector<const Mark*> words, visemes;
    for (const Mark& m : marks) {
        if (m.type == MarkType::word) words.push_back(&m);
        if (m.type == MarkType::viseme) visemes.push_back(&m);
    }
    const std::vector<const Mark*>& timed = words.empty() ? visemes : words;
    if (timed.empty())
        throw source.error_at_end("empty-timing",
                                  "expected word or viseme speech marks, found none");

    // Marks are in time order, so the visemes are too: look them up by binary search, since
    // a long text has tens of thousands of them.
    std::vector<Ticks> sil_times;
    for (const Mark* v : visemes)
        if (is_sil(*v)) sil_times.push_back(v->time);
    auto first_sil_after = [&](Ticks t, Ticks before) -> std::optional<Ticks> {
        auto it = std::upper_bound(sil_times.begin(), sil_times.end(), t);
        if (it != sil_times.end() && *it < before) return *it;
        return std::nullopt;
    };
    Timing timing;
    timing.format = "polly";
    timing.level = words.empty() ? SegmentLevel::phone : SegmentLevel::word;
    const Ticks gap = median_gap(timed);
    for (std::size_t i = 0; i < timed.size(); ++i) {
        const Mark& m = *timed[i];
        bool last = i + 1 == timed.size();
        Ticks next = last ? std::numeric_limits<Ticks>::max() : timed[i + 1]->time;
        if (!words.empty() || !is_sil(m)) {
            std::optional<Ticks> sil = words.empty() ? std::nullopt : first_sil_after(m.time, next);
            if (last && !sil && gap == 0)
                throw source.error(m.line, m.value_column, m.value.size() + 2, "truncated",
                                   fmt::format("expected a later mark to tell where '{}' ends "
                                               "(a viseme 'sil' or another {}), found the end of "
                                               "the file",
                                               m.value, words.empty() ? "viseme" : "word"));
            Ticks end = sil ? *sil : last ? m.time + gap : next;
            if (!words.empty() || end > m.time) // visemes sharing a time: the later one counts
                add_segment(timing, m.time, end, m.value, source, m.line, m.value_column + 1);
            if (sil && !last)
                add_segment(timing, *sil, next, "sil", source, m.line, m.value_column + 1);
        } else if (!last && next > m.time) {
            add_segment(timing, m.time, next, "sil", source, m.line, m.value_column + 1);
        }
    }
    if (timing.segments.empty()) // 'sil' visemes at one time: no mark tells where they end
        throw source.error_at_end("empty-timing",
                                  fmt::format("expected word or viseme speech marks that span some "
                                              "time, found only 'sil' visemes at {} ms",
                                              timed.back()->time / kTicksPerMillisecond));
    // A word keeps the visemes spoken within it, for lip synchronisation.
    if (!words.empty())
        for (TimedSegment& s : timing.segments) {
            if (is_silence_label(s.label)) continue;
            auto v = std::lower_bound(visemes.begin(), visemes.end(), s.time.start,
                                      [](const Mark* m, Ticks t) { return m->time < t; });
            for (; v != visemes.end() && (*v)->time < s.time.end; ++v)
                if (!is_sil(**v))
                    s.phones.push_back({{(*v)->time, (*v)->time},
                                        (*v)->value,
                                        {file_name, (*v)->line, (*v)->value_column + 1}});
        }
    for (TimedSegment& s : timing.segments)
        for (std::size_t k = 0; k < s.phones.size(); ++k)
            s.phones[k].time.end =
                k + 1 < s.phones.size() ? s.phones[k + 1].time.start : s.time.end;
    check_plausible_timing(timing, "milliseconds", options);
    return timing;
}

} // namespace fapgen::synth
