#include "fapgen/synth/batch.hpp"
#include "fapgen/synth/timing.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <system_error>
#include <utility>

namespace fapgen::synth {
namespace {

namespace fs = std::filesystem;

constexpr std::array<ManifestKeyInfo, 10> kKeys{{
    {ManifestKey::seed, "seed", "a whole number from 0 to 18446744073709551615"},
    {ManifestKey::lang, "lang", "yue|cmn"},
    {ManifestKey::model, "model", "a model settings file"},
    {ManifestKey::fps, "fps", "a whole number from 1 to 1000"},
    {ManifestKey::timing_format, "timing-format", "auto or a timing format"},
    {ManifestKey::tier, "tier", "a TextGrid tier"},
    {ManifestKey::name, "name", "the header's stream name"},
    {ManifestKey::strict, "strict", "true|false"},
    {ManifestKey::verbose, "verbose", "true|false"},
    {ManifestKey::living, "living", "true|false"},
}};

bool is_blank(char c) {
    return c == ' ' || c == '\t';
}

// "seed, lang, ..., head, lips": every key a line may set.
std::string key_names() {
    std::string out;
    for (const ManifestKeyInfo& k : kKeys)
        out += (out.empty() ? "" : ", ") + std::string(k.name);
    for (const LayerInfo* layer : layer_table())
        out += ", " + std::string(layer->key);
    return out;
}

std::string mode_names(const LayerInfo& layer) {
    std::string out;
    for (const LayerMode& m : layer.modes)
        out += (out.empty() ? "" : "|") + std::string(m.key);
    return out;
}

std::string language_names() {
    std::string out;
    for (const LanguageInfo& l : language_table())
        out += (out.empty() ? "" : "|") + std::string(l.key);
    return out;
}

template <class Number>
bool parse_whole(std::string_view text, Number& value) {
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    return ec == std::errc{} && end == text.data() + text.size();
}

// A path of the manifest as the jobs open it: relative ones below the manifest's folder.
std::string resolve(const std::string& folder, const std::string& path) {
    if (folder.empty() || fs::path(path).is_absolute()) return path;
    return (fs::path(folder) / path).string();
}

// The same file for the clash checks, however it was spelt ("out/./a.fap", an absolute path).
std::string same_file_key(const std::string& path) {
    std::error_code ec;
    fs::path absolute = fs::absolute(path, ec);
    return (ec ? fs::path(path) : absolute).lexically_normal().string();
}

// Where the paths of an accepted line were written, for the clash checks.
struct PathFields {
    ManifestField output;
};

class LineParser {
public:
    LineParser(const std::string& name, const std::string& folder, std::size_t line_number,
               std::string_view line)
        : name_(name), folder_(folder), line_number_(line_number), line_(line) {}

    ManifestEntry parse(std::size_t ordinal, PathFields& paths) {
        const std::vector<ManifestField> fields =
            split_manifest_line(line_, {name_, line_number_, 0});
        ManifestEntry e;
        e.where = {name_, line_number_, 1};
        e.source_line = std::string(line_);
        e.ordinal = ordinal;
        e.layers = default_layers();
        static constexpr std::array<std::string_view, 3> kWhat{
            "an ANNOTATION file (or '-' when the timing carries its own)",
            "a TIMING file (or '-' for nominal durations) after the annotation",
            "an OUTPUT file after the timing"};
        if (fields.size() < 3)
            throw error(line_.size() + 1, 1, "manifest-fields",
                        fmt::format("expected {}, found end of line", kWhat[fields.size()]));
        for (std::size_t i = 0; i < 3; ++i)
            if (fields[i].text.empty())
                throw error(fields[i], "manifest-fields",
                            fmt::format("expected {}, found an empty field", kWhat[i]));
        const ManifestField &annotation = fields[0], &timing = fields[1], &output = fields[2];
        if (annotation.text == "-" && timing.text == "-")
            throw error(annotation, "manifest-fields",
                        "expected an ANNOTATION, or a TIMING that carries its own (the "
                        "syllable-list format), found '-' for both");
        if (output.text == "-")
            throw error(output, "manifest-fields",
                        "expected an OUTPUT file (a batch does not write to standard output), "
                        "found '-'");
        e.annotation = annotation.text == "-" ? "" : resolve(folder_, annotation.text);
        e.timing = timing.text == "-" ? "" : resolve(folder_, timing.text);
        e.output = resolve(folder_, output.text);
        paths.output = output;

        std::map<std::string, std::size_t, std::less<>> seen; // key -> its column
        for (std::size_t i = 3; i < fields.size(); ++i) {
            const ManifestField& f = fields[i];
            const std::size_t equals = f.text.find('=');
            if (equals == std::string::npos || equals == 0)
                throw error(f, "manifest-key",
                            fmt::format("expected KEY=VALUE after the three paths (keys: {}), "
                                        "found '{}'",
                                        key_names(), f.text));
            const std::string key = f.text.substr(0, equals), value = f.text.substr(equals + 1);
            if (auto first = seen.find(key); first != seen.end())
                throw error(f, "manifest-key-twice",
                            fmt::format("expected each key once on a line, found '{}' again "
                                        "(first at column {})",
                                        key, first->second));
            seen.emplace(key, f.column);
            set(e, f, key, value);
        }
        // living=true: as synth's --living, where the line gives no mode of its own.
        if (living_) {
            std::vector<const LayerInfo*> chosen;
            for (const LayerInfo* layer : layer_table())
                if (seen.count(std::string(layer->key)) != 0) chosen.push_back(layer);
            make_living(e.layers, chosen);
        }
        return e;
    }

private:
    Error error(std::size_t column, std::size_t span, std::string code, std::string message) const {
        return error_at({name_, line_number_, column}, std::string(line_), span, std::move(code),
                        std::move(message));
    }
    Error error(const ManifestField& f, std::string code, std::string message) const {
        return error(f.column, std::max<std::size_t>(f.width, 1), std::move(code),
                     std::move(message));
    }
    Error bad_value(const ManifestField& f, std::string_view key, std::string_view expected,
                    std::string_view value) const {
        return error(f, "manifest-value",
                     fmt::format("{}: expected {}, found '{}'", key, expected, value));
    }

    bool parse_bool(const ManifestField& f, std::string_view key, std::string_view value) const {
        if (value == "true") return true;
        if (value == "false") return false;
        throw bad_value(f, key, "true or false", value);
    }

    void set(ManifestEntry& e, const ManifestField& f, const std::string& key,
             const std::string& value) const {
        if (value.empty())
            throw error(f, "manifest-value",
                        fmt::format("{}: expected a value after '=', found nothing", key));
        if (const LayerInfo* layer = find_layer(key)) {
            if (!has_mode(*layer, value)) throw bad_value(f, key, mode_names(*layer), value);
            for (LayerChoice& c : e.layers)
                if (c.layer == layer) c.mode = value;
            return;
        }
        auto info = std::find_if(kKeys.begin(), kKeys.end(),
                                 [&](const ManifestKeyInfo& k) { return k.name == key; });
        if (info == kKeys.end())
            throw error(f, "manifest-key",
                        fmt::format("expected a key: {}; found '{}'", key_names(), key));
        switch (info->key) {
        case ManifestKey::seed: {
            std::uint64_t seed = 0;
            if (!parse_whole(value, seed)) throw bad_value(f, key, info->value, value);
            e.seed = seed;
            return;
        }
        case ManifestKey::lang: {
            auto language = find_language(value);
            if (!language) throw bad_value(f, key, language_names(), value);
            e.language = *language;
            return;
        }
        case ManifestKey::model:
            e.model = resolve(folder_, value);
            return;
        case ManifestKey::fps: {
            int fps = 0;
            if (!parse_whole(value, fps) || fps < 1 || fps > 1000)
                throw bad_value(f, key, info->value, value);
            e.fps = fps;
            return;
        }
        case ManifestKey::timing_format:
            if (value == "auto") {
                e.timing_format.reset();
                return;
            }
            if (!find_timing_format(value))
                throw bad_value(f, key, "auto or one of " + timing_format_keys(), value);
            e.timing_format = value;
            return;
        case ManifestKey::tier:
            e.tier = value;
            return;
        case ManifestKey::name:
            e.name = value;
            return;
        case ManifestKey::strict:
            e.strict = parse_bool(f, key, value);
            return;
        case ManifestKey::verbose:
            e.verbose = parse_bool(f, key, value);
            return;
        case ManifestKey::living:
            living_ = parse_bool(f, key, value);
            return;
        }
    }

    const std::string& name_;
    const std::string& folder_;
    std::size_t line_number_;
    std::string_view line_;
    mutable bool living_ = false;
};

// A file some line reads, and which line and as what.
struct Reader {
    std::size_t line = 0; // 0: the manifest itself
    std::string_view role;
};

} // namespace

std::span<const ManifestKeyInfo> manifest_key_table() {
    return kKeys;
}

std::vector<ManifestField> split_manifest_line(std::string_view line, const SourceLocation& where) {
    auto fail = [&](std::size_t column, std::size_t span, std::string code, std::string message) {
        return error_at({where.file, where.line, column}, std::string(line), span, std::move(code),
                        std::move(message));
    };
    std::vector<ManifestField> fields;
    std::size_t i = 0;
    while (true) {
        while (i < line.size() && is_blank(line[i]))
            ++i;
        if (i == line.size() || line[i] == '#') break; // '#' opening a field: a comment
        ManifestField f;
        f.column = i + 1;
        bool quoted = false;
        std::size_t quote = 0; // where the open quote is
        while (i < line.size() && (quoted || !is_blank(line[i]))) {
            const char c = line[i];
            if (c == '"') {
                quoted = !quoted;
                quote = i;
                ++i;
            } else if (quoted && c == '\\' && i + 1 < line.size()) {
                const char next = line[i + 1];
                if (next != '"' && next != '\\')
                    throw fail(i + 1, 2, "manifest-escape",
                               fmt::format("expected \\\" or \\\\ after a backslash in quotes, "
                                           "found '\\{}'",
                                           next));
                f.text += next;
                i += 2;
            } else {
                f.text += c;
                ++i;
            }
        }
        if (quoted)
            throw fail(quote + 1, line.size() - quote, "manifest-quote",
                       "expected a closing '\"' for the quote opened here, found end of line");
        f.width = i - (f.column - 1);
        fields.push_back(std::move(f));
    }
    return fields;
}

Manifest parse_manifest(std::string_view text, const std::string& name, const std::string& folder) {
    Manifest m;
    std::vector<PathFields> paths;
    std::size_t line_number = 0, start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line_number == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string_view::npos || line[first] == '#') continue;
        const std::size_t ordinal = m.utterance_lines++;
        try {
            PathFields p;
            m.entries.push_back(LineParser(name, folder, line_number, line).parse(ordinal, p));
            paths.push_back(std::move(p));
        } catch (const Error& e) {
            m.errors.push_back(e.diagnostic());
        }
    }

    // Outputs: each line writes a file of its own, and no line reads what another writes.
    std::map<std::string, Reader> read;
    read.emplace(same_file_key(name), Reader{0, "the manifest"});
    for (const ManifestEntry& e : m.entries) {
        for (auto [path, role] :
             {std::pair<const std::string&, std::string_view>{e.annotation, "annotation"},
              {e.timing, "timing"},
              {e.model, "model"}})
            if (!path.empty()) read.emplace(same_file_key(path), Reader{e.where.line, role});
    }
    std::map<std::string, std::size_t> written; // output -> the line that writes it
    std::vector<bool> clash(m.entries.size(), false);
    for (std::size_t i = 0; i < m.entries.size(); ++i) {
        const ManifestEntry& e = m.entries[i];
        const ManifestField& f = paths[i].output;
        const std::string key = same_file_key(e.output);
        auto fail = [&](std::string code, std::string message) {
            m.errors.push_back(error_at({name, e.where.line, f.column}, e.source_line,
                                        std::max<std::size_t>(f.width, 1), std::move(code),
                                        std::move(message))
                                   .diagnostic());
            clash[i] = true;
        };
        if (auto [first, added] = written.emplace(key, e.where.line); !added) {
            fail("manifest-output-twice",
                 fmt::format("expected an OUTPUT no other line writes, found '{}', which line {} "
                             "writes too",
                             f.text, first->second));
        } else if (auto r = read.find(key); r != read.end()) {
            fail("manifest-output-read",
                 r->second.line == 0 ? fmt::format("expected an OUTPUT no line reads, found "
                                                   "'{}', which is the manifest itself",
                                                   f.text)
                 : r->second.line == e.where.line
                     ? fmt::format("expected an OUTPUT no line reads, found '{}', which this "
                                   "line reads as its {}",
                                   f.text, r->second.role)
                     : fmt::format("expected an OUTPUT no line reads, found '{}', which line {} "
                                   "reads as its {}",
                                   f.text, r->second.line, r->second.role));
        }
    }
    for (std::size_t i = m.entries.size(); i-- > 0;)
        if (clash[i]) m.entries.erase(m.entries.begin() + static_cast<std::ptrdiff_t>(i));
    std::stable_sort(
        m.errors.begin(), m.errors.end(),
        [](const Diagnostic& a, const Diagnostic& b) { return a.where.line < b.where.line; });
    return m;
}

std::optional<Shard> parse_shard(std::string_view text) {
    const std::size_t slash = text.find('/');
    if (slash == std::string_view::npos) return std::nullopt;
    Shard s;
    if (!parse_whole(text.substr(0, slash), s.index) ||
        !parse_whole(text.substr(slash + 1), s.count))
        return std::nullopt;
    if (s.index < 1 || s.index > s.count) return std::nullopt;
    return s;
}

} // namespace fapgen::synth
