// Praat TextGrids in the long and the short text form. Both are read as Praat itself reads
// text files: a sequence of numbers, "strings" and <flags>, with everything else (the long
// form's `xmin =`, `item [1]:`, `intervals: size =`) skipped as labels.
#include "common/text.hpp"
#include "timing_readers.hpp"
#include "timing_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace fapgen::synth {
namespace {

using text::lower;
using text::upper;

using namespace timing_text;

enum class TokenKind { number, string, flag, end };

struct Token {
    TokenKind kind = TokenKind::end;
    std::string text; // a string's value (quotes undone), or the number/flag as written
    std::size_t line = 0, column = 0, span = 1;
};

class Tokenizer {
public:
    explicit Tokenizer(const SourceText& source) : source_(source) {}

    Token next() {
        while (line_ <= source_.lines.size()) {
            const std::string& l = source_.line(line_);
            while (col_ < l.size() && std::isspace(static_cast<unsigned char>(l[col_])))
                ++col_;
            if (col_ >= l.size() || l[col_] == '!') { // `!` starts a comment in Praat text
                ++line_;
                col_ = 0;
                continue;
            }
            char c = l[col_];
            std::size_t start = col_;
            if (c == '"') return string_token();
            if (c == '<') {
                std::size_t close = l.find('>', col_);
                col_ = close == l.npos ? l.size() : close + 1;
                return {TokenKind::flag, l.substr(start, col_ - start), line_, start + 1,
                        col_ - start};
            }
            if (c == '[') { // an index such as item [1]
                std::size_t close = l.find(']', col_);
                col_ = close == l.npos ? l.size() : close + 1;
                continue;
            }
            while (col_ < l.size() && !std::isspace(static_cast<unsigned char>(l[col_])))
                ++col_;
            std::string word = l.substr(start, col_ - start);
            if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.')
                return {TokenKind::number, word, line_, start + 1, word.size()};
            // a label such as `xmin`, `=`, `intervals:`: skipped
        }
        return {TokenKind::end, "", 0, 0, 1};
    }

private:
    Token string_token() {
        Token t{TokenKind::string, "", line_, col_ + 1, 1};
        ++col_;
        // Strings may run over lines; "" inside stands for one quote.
        while (line_ <= source_.lines.size()) {
            const std::string& l = source_.line(line_);
            while (col_ < l.size()) {
                char c = l[col_++];
                if (c == '"') {
                    if (col_ < l.size() && l[col_] == '"') {
                        t.text += '"';
                        ++col_;
                        continue;
                    }
                    if (line_ == t.line) t.span = col_ - t.column + 1;
                    return t;
                }
                t.text += c;
            }
            t.text += '\n';
            ++line_;
            col_ = 0;
        }
        throw source_.error(t.line, t.column, 1, "truncated",
                            "expected the closing quote of this string, found the end of the file");
    }

    const SourceText& source_;
    std::size_t line_ = 1, col_ = 0;
};

class TextGridParser {
public:
    explicit TextGridParser(const SourceText& source) : source_(source), tokens_(source) {}

    Token expect(TokenKind kind, std::string_view what) {
        Token t = tokens_.next();
        if (t.kind == TokenKind::end)
            throw source_.error_at_end("truncated",
                                       fmt::format("expected {}, found the end of the file", what));
        if (t.kind != kind)
            throw source_.error(t.line, t.column, t.span, "bad-textgrid",
                                fmt::format("expected {}, found '{}'", what, t.text));
        return t;
    }

    Ticks time(std::string_view what) {
        Token t = expect(TokenKind::number, what);
        if (std::optional<Ticks> ticks = seconds_to_ticks(t.text)) return *ticks;
        double value = 0; // Praat may write exponents, e.g. 1e-05
        auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), value);
        if (ec != std::errc{} || end != t.text.data() + t.text.size() || !std::isfinite(value) ||
            value < 0 || value > 1e9)
            throw source_.error(t.line, t.column, t.span, "bad-time",
                                bad_time_message(what, t.text, "seconds"));
        return std::llround(value * static_cast<double>(kTicksPerSecond));
    }

    std::size_t count(std::string_view what) {
        Token t = expect(TokenKind::number, what);
        if (!is_unsigned_integer(t.text) || t.text.size() > 9)
            throw source_.error(
                t.line, t.column, t.span, "bad-textgrid",
                fmt::format("expected {} as a whole number, found '{}'", what, t.text));
        return std::stoul(t.text);
    }

    const SourceText& source_;
    Tokenizer tokens_;
};

struct TierItem {
    Interval time;
    std::string text;
    std::size_t line = 0, column = 0;
};

struct Tier {
    std::string name;
    bool intervals = true;
    std::vector<TierItem> items;
};

bool name_in(std::string_view name, std::initializer_list<std::string_view> names) {
    std::string l = lower(trim(name));
    return std::find(names.begin(), names.end(), l) != names.end();
}

// Names forced aligners and annotators give syllable and phone tiers.
bool syllable_like(std::string_view name) {
    return name_in(name, {"syllable", "syllables", "syl", "syll", "syls", "sylls", "音節", "音节",
                          "字", "jyutping", "pinyin"});
}
bool phone_like(std::string_view name) {
    return name_in(name, {"phone", "phones", "phoneme", "phonemes", "segment", "segments", "seg",
                          "segs", "音素", "phn"});
}

std::vector<Tier> parse_tiers(const SourceText& source) {
    TextGridParser p(source);
    Token type = p.expect(TokenKind::string, "the file type \"ooTextFile\"");
    if (type.text != "ooTextFile")
        throw source.error(type.line, type.column, type.span, "bad-textgrid",
                           fmt::format("expected the file type \"ooTextFile\" (a Praat text "
                                       "file), found \"{}\"",
                                       type.text));
    Token object = p.expect(TokenKind::string, "the object class \"TextGrid\"");
    if (object.text != "TextGrid")
        throw source.error(
            object.line, object.column, object.span, "bad-textgrid",
            fmt::format("expected the object class \"TextGrid\", found \"{}\"", object.text));
    p.time("the TextGrid's xmin");
    p.time("the TextGrid's xmax");
    Token exists = p.expect(TokenKind::flag, "<exists> or <absent>");
    std::vector<Tier> tiers;
    if (exists.text != "<exists>") return tiers;
    std::size_t tier_count = p.count("the number of tiers");
    for (std::size_t k = 0; k < tier_count; ++k) {
        Tier tier;
        Token cls = p.expect(TokenKind::string,
                             fmt::format("the class of tier {} of {}", k + 1, tier_count));
        if (cls.text != "IntervalTier" && cls.text != "TextTier")
            throw source.error(
                cls.line, cls.column, cls.span, "bad-textgrid",
                fmt::format("expected \"IntervalTier\" or \"TextTier\", found \"{}\"", cls.text));
        tier.intervals = cls.text == "IntervalTier";
        tier.name = p.expect(TokenKind::string, "the tier's name").text;
        p.time("the tier's xmin");
        p.time("the tier's xmax");
        std::size_t n =
            p.count(tier.intervals ? "the number of intervals" : "the number of points");
        for (std::size_t i = 0; i < n; ++i) {
            std::string what =
                fmt::format("{} {} of {} in tier \"{}\"", tier.intervals ? "interval" : "point",
                            i + 1, n, tier.name);
            TierItem item;
            item.time.start = p.time(fmt::format("the xmin of {}", what));
            item.time.end =
                tier.intervals ? p.time(fmt::format("the xmax of {}", what)) : item.time.start;
            Token label = p.expect(TokenKind::string, fmt::format("the text of {}", what));
            item.text = std::string(trim(label.text));
            item.line = label.line;
            item.column = label.column;
            tier.items.push_back(std::move(item));
        }
        tiers.push_back(std::move(tier));
    }
    return tiers;
}

const Tier& choose_tier(const std::vector<Tier>& tiers, const TimingOptions& options,
                        const SourceText& source) {
    std::string names;
    for (const Tier& t : tiers)
        names += fmt::format("{}\"{}\"{}", names.empty() ? "" : ", ", t.name,
                             t.intervals ? "" : " (points)");
    if (!options.tier.empty()) {
        for (const Tier& t : tiers)
            if (t.name == options.tier) {
                if (!t.intervals)
                    throw source.error(1, 1, 1, "bad-tier",
                                       fmt::format("expected an IntervalTier named \"{}\", found "
                                                   "a TextTier of points",
                                                   options.tier));
                return t;
            }
        throw source.error(1, 1, 1, "unknown-tier",
                           fmt::format("expected a tier named \"{}\" (--tier), found {}",
                                       options.tier, names.empty() ? "no tiers" : names));
    }
    for (auto like : {syllable_like, phone_like})
        for (const Tier& t : tiers)
            if (t.intervals && like(t.name)) return t;
    for (const Tier& t : tiers)
        if (t.intervals) return t;
    throw source.error_at_end("no-interval-tier", fmt::format("expected an IntervalTier, found {}",
                                                              names.empty() ? "no tiers" : names));
}

// A syllable tier read with a phone tier beside it (as fapgen-speak and aligners write them):
// each spoken phone belongs to the syllable that holds its midpoint, for lip synchronisation;
// a phone of no duration (espeak-ng's unreleased final -p -t -k) to the syllable it ends.
void attach_phones(Timing& timing, const std::vector<Tier>& tiers, const Tier& chosen,
                   const SourceText& source) {
    const Tier* phones = nullptr;
    for (const Tier& t : tiers)
        if (&t != &chosen && t.intervals && phone_like(t.name)) {
            phones = &t;
            break;
        }
    if (!phones) return;
    std::size_t s = 0;
    for (const TierItem& p : phones->items) {
        if (p.time.end < p.time.start || is_silence_label(p.text)) continue;
        const Ticks mid = p.time.duration() == 0 ? p.time.start - 1 : p.time.midpoint();
        while (s < timing.segments.size() && timing.segments[s].time.end <= mid)
            ++s;
        if (s == timing.segments.size()) break;
        TimedSegment& syllable = timing.segments[s];
        if (mid < syllable.time.start || is_silence_label(syllable.label)) continue;
        syllable.phones.push_back({p.time, p.text, {source.file, p.line, p.column}});
    }
}

} // namespace

bool detect_textgrid(std::string_view head) {
    // UTF-16 heads have NULs between the letters.
    std::string ascii;
    for (char c : head.substr(0, 256))
        if (c != '\0') ascii += c;
    return ascii.find("ooTextFile") != ascii.npos && ascii.find("TextGrid") != ascii.npos;
}

Timing read_textgrid(std::istream& in, const std::string& file_name, const TimingOptions& options) {
    SourceText source = SourceText::read(in, file_name);
    std::vector<Tier> tiers = parse_tiers(source);
    const Tier& tier = choose_tier(tiers, options, source);
    Timing timing;
    timing.format = "textgrid";
    timing.level = phone_like(tier.name) ? SegmentLevel::phone : SegmentLevel::syllable;
    for (const TierItem& i : tier.items) {
        // Praat's intervals tile their tier; a gap or an overlap means the file was edited by
        // hand or cut.
        if (!timing.segments.empty() && i.time.start > timing.segments.back().time.end)
            throw source.error(i.line, i.column, 1, "gap-in-tier",
                               fmt::format("expected interval \"{}\" of tier \"{}\" to start where "
                                           "the previous one ends, {}, found {}",
                                           i.text, tier.name,
                                           seconds_text(timing.segments.back().time.end),
                                           seconds_text(i.time.start)));
        add_segment(timing, i.time.start, i.time.end, i.text, source, i.line, i.column);
    }
    if (timing.segments.empty())
        throw source.error_at_end(
            "empty-timing",
            fmt::format("expected intervals in tier \"{}\", found none", tier.name));
    check_plausible_timing(timing, "seconds", options);
    if (timing.level == SegmentLevel::syllable) attach_phones(timing, tiers, tier, source);
    return timing;
}

} // namespace fapgen::synth
