// The original system's input: one syllable per line,
//   syllable pause dur pw_boundary tone stressed P A D
// `pause` is the silence before the syllable and `dur` the syllable's duration, both in
// milliseconds; pw_boundary 1 starts a prosodic word; tone a digit; stressed 0/1; P and A in
// [0,1] and D in [-1,1], the same on every syllable of a PW. `#` starts a comment line.
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <array>
#include <cmath>
#include <fmt/format.h>

namespace fapgen::synth {
namespace {

using namespace timing_text;

enum Column : std::size_t { syllable, pause, dur, pw_boundary, tone, stressed, p, a, d, count };

constexpr std::array<std::string_view, Column::count> kColumnNames{
    "syllable", "pause", "dur", "pw_boundary", "tone", "stressed", "P", "A", "D"};

bool is_flag(std::string_view s) {
    return s == "0" || s == "1";
}

bool is_signed_decimal(std::string_view s) {
    if (!s.empty() && s.front() == '-') s.remove_prefix(1);
    return text::is_plain_decimal(s);
}

bool looks_like_list_line(std::string_view line) {
    std::vector<text::Token> t = text::split_blank(line);
    return t.size() == Column::count && !text::is_plain_decimal(t[syllable].text) &&
           text::is_plain_decimal(t[pause].text) && text::is_plain_decimal(t[dur].text) &&
           is_flag(t[pw_boundary].text) && is_unsigned_integer(t[tone].text) &&
           is_flag(t[stressed].text) && is_signed_decimal(t[p].text) &&
           is_signed_decimal(t[a].text) && is_signed_decimal(t[d].text);
}

bool is_comment(std::string_view line) {
    std::string_view t = trim(line);
    return t.empty() || t.front() == '#';
}

double signed_decimal(std::string_view s) {
    bool negative = !s.empty() && s.front() == '-';
    double v = text::parse_decimal(negative ? s.substr(1) : s).value_or(0);
    return negative ? -v : v;
}

} // namespace

bool detect_syllable_list(std::string_view head) {
    for (std::string_view line : split_lines(head))
        if (!is_comment(line)) return looks_like_list_line(line);
    return false;
}

Timing read_syllable_list(std::istream& in, const std::string& file_name,
                          const TimingOptions& options) {
    SourceText source = SourceText::read(in, file_name);
    Timing timing;
    timing.format = "syllable-list";
    timing.level = SegmentLevel::syllable;
    Ticks now = 0;
    std::optional<SyllableAnnotation> word_start; // a copy: segments may move
    std::size_t word_line = 0;
    for (std::size_t n = 1; n <= source.lines.size(); ++n) {
        const std::string& line = source.line(n);
        if (is_comment(line)) continue;
        std::vector<text::Token> t = text::split_blank(line);
        auto fail = [&](Column c, std::string code, std::string message) {
            return source.error(n, t[c].column, t[c].text.size(), std::move(code),
                                std::move(message));
        };
        if (t.size() < Column::count)
            throw source.error(n, line.size() + 1, 1, "truncated",
                               fmt::format("expected 9 columns 'syllable pause dur pw_boundary "
                                           "tone stressed P A D', found the end of the line "
                                           "after {} (missing {})",
                                           t.size(), kColumnNames[t.size()]));
        if (t.size() > Column::count)
            throw fail(static_cast<Column>(Column::count), "extra-column",
                       fmt::format("expected 9 columns 'syllable pause dur pw_boundary tone "
                                   "stressed P A D', found a 10th: '{}'",
                                   t[Column::count].text));
        std::string_view name = t[syllable].text;
        std::size_t letters = name.size();
        while (letters > 0 && name[letters - 1] >= '0' && name[letters - 1] <= '9')
            --letters;
        if (letters == 0)
            throw fail(syllable, "bad-syllable",
                       fmt::format("expected a romanised syllable, found '{}'", name));
        std::optional<Ticks> pause_ticks = milliseconds_to_ticks(t[pause].text);
        if (!pause_ticks)
            throw fail(
                pause, "bad-time",
                bad_time_message("pause before the syllable", t[pause].text, "milliseconds"));
        std::optional<Ticks> dur_ticks = milliseconds_to_ticks(t[dur].text);
        if (!dur_ticks)
            throw fail(dur, "bad-time",
                       bad_time_message("syllable's duration", t[dur].text, "milliseconds"));
        if (*dur_ticks < options.shortest_listed_syllable)
            throw fail(dur, "implausible-duration",
                       fmt::format("expected a syllable of at least {} ms (dur is read as "
                                   "milliseconds), found {} ms; if these are frames at 25 fps it "
                                   "would be {} ms, if seconds {} ms",
                                   options.shortest_listed_syllable / kTicksPerMillisecond,
                                   t[dur].text, signed_decimal(t[dur].text) * 40,
                                   signed_decimal(t[dur].text) * 1000));
        SyllableAnnotation note;
        if (!is_flag(t[pw_boundary].text))
            throw fail(pw_boundary, "bad-flag",
                       fmt::format("expected pw_boundary 1 (the syllable starts a prosodic "
                                   "word) or 0, found '{}'",
                                   t[pw_boundary].text));
        note.starts_word = t[pw_boundary].text == "1";
        if (!word_start && !note.starts_word)
            throw fail(pw_boundary, "bad-flag",
                       "expected pw_boundary 1 on the first syllable, which starts the first "
                       "prosodic word, found 0");
        if (t[tone].text.size() != 1 || !is_unsigned_integer(t[tone].text))
            throw fail(tone, "bad-tone",
                       fmt::format("expected a tone digit, found '{}'", t[tone].text));
        note.tone = t[tone].text[0] - '0';
        if (letters < name.size() && name.substr(letters) != t[tone].text)
            throw fail(syllable, "tone-mismatch",
                       fmt::format("expected the syllable's tone digit to match the tone "
                                   "column {}, found '{}'",
                                   t[tone].text, name));
        if (!is_flag(t[stressed].text))
            throw fail(stressed, "bad-flag",
                       fmt::format("expected stressed 1 or 0, found '{}'", t[stressed].text));
        note.stressed = t[stressed].text == "1";
        for (Column c : {p, a, d}) {
            double low = c == d ? -1 : 0;
            if (!is_signed_decimal(t[c].text) || signed_decimal(t[c].text) < low ||
                signed_decimal(t[c].text) > 1)
                throw fail(c, "bad-expressivity",
                           fmt::format("expected {} as a number in [{}, 1], found '{}'",
                                       kColumnNames[c], low, t[c].text));
        }
        note.pleasure = signed_decimal(t[p].text);
        note.arousal = signed_decimal(t[a].text);
        note.dominance = signed_decimal(t[d].text);
        if (!note.starts_word) {
            std::array<double, 3> was{word_start->pleasure, word_start->arousal,
                                      word_start->dominance};
            std::array<double, 3> is{note.pleasure, note.arousal, note.dominance};
            for (std::size_t k = 0; k < 3; ++k)
                if (was[k] != is[k]) {
                    Column c = static_cast<Column>(p + k);
                    throw fail(c, "expressivity-mismatch",
                               fmt::format("expected {} {} as on the first syllable of this "
                                           "prosodic word (line {}), found {}",
                                           kColumnNames[c], was[k], word_line, t[c].text));
                }
        }
        // Pauses and durations add up: stop at the latest time, before the sum could overflow.
        if (*pause_ticks > options.latest_time - now ||
            *dur_ticks > options.latest_time - now - *pause_ticks)
            throw fail(*pause_ticks > options.latest_time - now ? pause : dur, "implausible-time",
                       late_time_message(t[syllable].text, now + *pause_ticks + *dur_ticks,
                                         "milliseconds", options));
        if (*pause_ticks > 0)
            add_segment(timing, now, now + *pause_ticks, "sil", source, n, t[pause].column);
        now += *pause_ticks;
        // The label carries the tone digit so that it pairs like any other syllable label.
        add_segment(timing, now, now + *dur_ticks,
                    std::string(name.substr(0, letters)) + std::string(t[tone].text), source, n,
                    t[syllable].column);
        now += *dur_ticks;
        timing.segments.back().annotation = note;
        if (note.starts_word) {
            word_start = note;
            word_line = n;
        }
    }
    if (timing.segments.empty())
        throw source.error_at_end("empty-timing",
                                  "expected lines 'syllable pause dur pw_boundary tone stressed P "
                                  "A D', found none");
    check_plausible_timing(timing, "milliseconds", options);
    return timing;
}

} // namespace fapgen::synth
