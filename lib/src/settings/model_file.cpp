// The model file in TOML: `fapgen model` writes it, `--model FILE` reads it with toml++. Every
// problem is located at the line and byte column of the key or value concerned.
#include "old_format.hpp"
#include "setting_rows.hpp"

#include <algorithm>
#include <cctype>
#include <fapgen/fap/diagnostic.hpp>
#include <fapgen/fap/utf8.hpp>
#include <fmt/format.h>
#include <functional>
#include <map>
#include <toml++/toml.h>

namespace fapgen::synth {
namespace {

// ------------------------------------------------------------------------------- writing

std::string toml_string(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        auto byte = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\')
            out += {'\\', c};
        else if (byte < 0x20 || byte == 0x7f)
            out += fmt::format("\\u{:04X}", byte);
        else
            out += c;
    }
    return out + "\"";
}

std::string toml_value(const SettingValue& value) {
    if (const double* d = std::get_if<double>(&value)) return fmt::format("{}", *d);
    if (const std::int64_t* i = std::get_if<std::int64_t>(&value)) return fmt::format("{}", *i);
    if (const std::string* s = std::get_if<std::string>(&value)) return toml_string(*s);
    std::vector<std::string> items;
    for (const std::string& s : std::get<std::vector<std::string>>(value))
        items.push_back(toml_string(s));
    return fmt::format("[{}]", fmt::join(items, ", "));
}

// Width in code points, so that comments line up in a terminal (CJK aside).
std::size_t width(std::string_view text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
    }));
}

// ------------------------------------------------------------------------------- reading

// Where a problem is: 1-based line, byte column and caret width.
struct Place {
    std::size_t line = 1, column = 1, span = 1;
    bool operator<(const Place& o) const {
        return line != o.line ? line < o.line : column < o.column;
    }
};

// A problem found while walking the file; the first in the file is reported. Its message is
// made only then, since a suggestion costs a search of every key.
struct Problem {
    Place where;
    std::string code;
    std::function<std::string()> message;
};

std::string_view type_name(toml::node_type type) {
    switch (type) {
    case toml::node_type::string:
        return "a string";
    case toml::node_type::integer:
        return "an integer";
    case toml::node_type::floating_point:
        return "a float";
    case toml::node_type::boolean:
        return "a boolean";
    case toml::node_type::date:
        return "a date";
    case toml::node_type::time:
        return "a time";
    case toml::node_type::date_time:
        return "a date-time";
    case toml::node_type::array:
        return "an array";
    case toml::node_type::table:
        return "a table";
    case toml::node_type::none:
        break;
    }
    return "nothing";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            std::size_t above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = above;
        }
    }
    return row[b.size()];
}

// The candidate nearest to a misspelt name, if it is near enough to be meant.
std::optional<std::string> nearest(std::string_view name, const std::vector<std::string>& all) {
    const std::string* best = nullptr;
    std::size_t best_distance = 0;
    for (const std::string& c : all) {
        std::size_t d = edit_distance(name, c);
        if (!best || d < best_distance) best = &c, best_distance = d;
    }
    // Near enough: a slip of two characters, or of a third of the last part's.
    std::string_view last = name.substr(name.rfind('.') + 1);
    if (best && best_distance <= std::max<std::size_t>(2, last.size() / 3)) return *best;
    // A name that is part of a key: "gain" for head.gain_au_per_face_height.
    if (last.size() >= 3)
        for (const std::string& c : all)
            if (c.substr(c.rfind('.') + 1).find(last) != std::string::npos) return c;
    return std::nullopt;
}

// The deepest key a model file may have: its tables are a few levels deep, and a key of tens
// of thousands of parts would exhaust the stack of the TOML reader.
constexpr std::size_t kMaxKeyDots = 32;

// The byte offset of the dot that makes a key (a [header], a dotted key, an inline table's
// key) deeper than kMaxKeyDots, if any. A small scanner of TOML's keys, strings and comments.
std::optional<std::size_t> too_deep_key(std::string_view s) {
    enum class Mode { key, header, value, rest_of_line };
    Mode mode = Mode::key;
    std::vector<char> open; // '[' and '{' of the value being read
    std::size_t dots = 0;
    bool line_start = true;
    for (std::size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '"' || c == '\'') { // a string: skip it (keys may be quoted too)
            bool triple = s.substr(i, 3) == std::string(3, c);
            std::string_view close = triple ? s.substr(i, 3) : s.substr(i, 1);
            std::size_t j = i + close.size();
            while (j < s.size() && s.substr(j, close.size()) != close) {
                if (!triple && s[j] == '\n') break;
                j += c == '"' && s[j] == '\\' ? 2 : 1;
            }
            i = std::min(s.size(), j + close.size()) - 1;
            line_start = false;
            continue;
        }
        if (c == '#') {
            while (i + 1 < s.size() && s[i + 1] != '\n')
                ++i;
            continue;
        }
        if (c == '\n') {
            if (open.empty()) mode = Mode::key, dots = 0, line_start = true;
            continue;
        }
        if (c == ' ' || c == '\t' || c == '\r') continue;
        bool first = line_start;
        line_start = false;
        switch (mode) {
        case Mode::key:
            if (c == '[' && first && open.empty()) mode = Mode::header;
            if (c == '.' && ++dots > kMaxKeyDots) return i;
            if (c == '=') mode = Mode::value, dots = 0;
            if (c == '}' && !open.empty()) open.pop_back(), mode = Mode::value; // `{}`
            break;
        case Mode::header:
            if (c == '.' && ++dots > kMaxKeyDots) return i;
            if (c == ']') mode = Mode::rest_of_line;
            break;
        case Mode::value:
            if (c == '[') open.push_back('[');
            if (c == '{') open.push_back('{'), mode = Mode::key, dots = 0;
            if ((c == ']' || c == '}') && !open.empty()) open.pop_back();
            if (c == ',' && !open.empty() && open.back() == '{') mode = Mode::key, dots = 0;
            break;
        case Mode::rest_of_line:
            break;
        }
    }
    return std::nullopt;
}

std::vector<std::string> all_keys() {
    std::vector<std::string> keys;
    for (const SettingInfo& s : setting_table())
        keys.push_back(s.key());
    return keys;
}

// Every table of the model file and the tables that contain them, in `fapgen model`'s order.
std::vector<std::string> all_tables() {
    std::vector<std::string> tables;
    for (const SettingInfo& s : setting_table())
        for (std::size_t dot = 0; dot != std::string::npos;) {
            dot = s.table.find('.', dot + 1);
            std::string t = s.table.substr(0, dot);
            if (std::find(tables.begin(), tables.end(), t) == tables.end()) tables.push_back(t);
        }
    return tables;
}

std::string join_key(std::string_view path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

class ModelFileReader {
public:
    ModelFileReader(std::string_view text, const std::string& file) : text_(text), file_(file) {
        for (std::size_t i = 0; i < text_.size(); ++i)
            if (text_[i] == '\n') line_starts_.push_back(i + 1);
    }

    ModelSettings read(const ModelSettings& base) {
        if (auto dot = too_deep_key(text_)) {
            Place where = place_at(*dot);
            throw error(where, "model-too-deep",
                        fmt::format("expected a key of at most {} dotted parts, found a deeper "
                                    "one (the model file's tables are a few levels deep)",
                                    kMaxKeyDots + 1));
        }
        toml::table document;
        try {
            document = toml::parse(text_, std::string_view(file_));
        } catch (const toml::parse_error& e) {
            if (auto old = settings::find_old_format_line(text_))
                throw error({old->line, old->column, old->span}, "model-old-format",
                            settings::old_format_message(old->section, old->key));
            throw parse_failure(e);
        }
        check_old_tables(document);
        ModelSettings settings = base;
        walk(document, "", settings);
        if (!problems_.empty()) {
            const Problem& first = *std::min_element(
                problems_.begin(), problems_.end(),
                [](const Problem& a, const Problem& b) { return a.where < b.where; });
            throw error(first.where, first.code, first.message());
        }
        if (auto problem = check_settings(settings)) throw conflict(*problem);
        return settings;
    }

private:
    std::string_view text_;
    const std::string& file_;
    std::vector<std::size_t> line_starts_{0};
    std::vector<Problem> problems_;
    std::map<std::string, Place> set_keys_; // where each setting the file sets has its key

    std::string_view line_text(std::size_t line) const {
        if (line == 0 || line > line_starts_.size()) return {};
        std::size_t start = line_starts_[line - 1];
        std::size_t end = line < line_starts_.size() ? line_starts_[line] - 1 : text_.size();
        std::string_view out = text_.substr(start, end - start);
        if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
        return out;
    }

    Place place_at(std::size_t offset) const {
        auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
        std::size_t line = static_cast<std::size_t>(after - line_starts_.begin());
        return {line, offset - line_starts_[line - 1] + 1, 1};
    }

    // toml++ counts columns in code points; diagnostics count bytes.
    std::size_t byte_column(std::size_t line, std::size_t code_point_column) const {
        std::string_view s = line_text(line);
        std::size_t i = 0;
        for (std::size_t cp = 1; cp < code_point_column && i < s.size(); ++cp) {
            ++i;
            while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80)
                ++i;
        }
        return i + 1;
    }

    Place place_of(const toml::source_region& region) const {
        Place p;
        p.line = region.begin.line == 0 ? 1 : region.begin.line;
        p.column = byte_column(p.line, region.begin.column == 0 ? 1 : region.begin.column);
        if (region.end.line == region.begin.line && region.end.column > region.begin.column) {
            std::size_t end = byte_column(p.line, region.end.column);
            p.span = end > p.column ? end - p.column : 1;
        }
        return p;
    }

    // The text of a value as written, for "found ..." (its first line when it spans several).
    std::string written(const toml::node& node) const {
        Place p = place_of(node.source());
        std::string_view line = line_text(p.line);
        if (p.column > line.size()) return std::string(type_name(node.type()));
        std::string_view text = line.substr(p.column - 1, p.span);
        if (node.source().end.line != node.source().begin.line) text = line.substr(p.column - 1);
        return fmt::format("{} {}", type_name(node.type()), text);
    }

    Error error(Place where, std::string code, std::string message) const {
        return error_at({file_, where.line, where.column}, std::string(line_text(where.line)),
                        where.span, std::move(code), std::move(message));
    }

    void add(Place where, std::string code, std::string message) {
        problems_.push_back({where, std::move(code), [m = std::move(message)] { return m; }});
    }
    void add(Place where, std::string code, std::function<std::string()> message) {
        problems_.push_back({where, std::move(code), std::move(message)});
    }

    // ---- TOML errors

    Error parse_failure(const toml::parse_error& e) const {
        std::string_view description = e.description();
        Place where = place_of(e.source());
        where.span = 1;
        if (description.find("utf-8") != std::string_view::npos) {
            // toml++ stops before the bad sequence; the caret goes on the byte at fault.
            if (auto bad = fap::utf8::first_invalid(text_))
                return error(place_at(bad->offset), "model-encoding", bad->message);
            return error(where, "model-encoding",
                         "expected UTF-8 text, found a byte sequence that is not UTF-8");
        }
        if (description.find("cannot redefine existing") != std::string_view::npos)
            return duplicate(description, where);
        std::string_view context, detail = description;
        constexpr std::string_view kPrefix = "Error while parsing ";
        if (std::size_t colon = description.find(": ");
            description.starts_with(kPrefix) && colon != std::string_view::npos) {
            context = description.substr(kPrefix.size(), colon - kPrefix.size());
            detail = description.substr(colon + 2);
        }
        return error(where, "model-syntax",
                     context.empty()
                         ? fmt::format("expected TOML, found a syntax error: {}", detail)
                         : fmt::format("expected TOML, found a syntax error in the {}: {}", context,
                                       detail));
    }

    // toml++ stops at the second definition of a key or table; the first is found by reading
    // the lines before it again, with a probe key that shows which table they end in.
    Error duplicate(std::string_view description, Place where) const {
        std::size_t open = description.find('\'');
        std::size_t close = description.find('\'', open + 1);
        std::string name(open == std::string_view::npos || close == std::string_view::npos
                             ? std::string_view{}
                             : description.substr(open + 1, close - open - 1));
        bool header = description.find("table header") != std::string_view::npos;
        std::string_view line = line_text(where.line);
        std::string dotted_key;
        if (header) {
            std::size_t first = line.find_first_not_of("[ \t");
            std::size_t last = line.find(']');
            if (first != std::string_view::npos) {
                std::string_view inside = line.substr(
                    first, last == std::string_view::npos ? std::string_view::npos : last - first);
                inside = inside.substr(0, inside.find_last_not_of(" \t") + 1);
                where = {where.line, first + 1, std::max<std::size_t>(inside.size(), 1)};
            }
        } else if (name.empty()) {
            // A dotted key that adds to a table another [header] defined: at the key.
            std::string_view rest = line.substr(std::min(where.column - 1, line.size()));
            std::string_view key = rest.substr(0, rest.find('='));
            key = key.substr(0, key.find_last_not_of(" \t") + 1);
            where.span = std::max<std::size_t>(key.size(), 1);
            dotted_key = key;
        } else {
            where = key_before_value(where);
        }

        std::optional<std::size_t> first_line;
        bool first_is_table = true;
        std::size_t line_start =
            where.line <= line_starts_.size() ? line_starts_[where.line - 1] : text_.size();
        std::string prefix(text_.substr(0, line_start));
        constexpr std::string_view kProbe = "fapgen probe: the table the lines end in";
        if (!header) prefix += fmt::format("\n\"{}\" = 0\n", kProbe);
        try {
            toml::table before = toml::parse(std::string_view(prefix));
            std::string path = header ? "" : probe_path(before, kProbe).value_or("");
            // The table a dotted key extends: the longest of its prefixes that is a table.
            for (std::size_t dot = dotted_key.find('.'); dot != std::string::npos;
                 dot = dotted_key.find('.', dot + 1)) {
                std::string table = join_key(path, dotted_key.substr(0, dot));
                table.erase(std::remove_if(table.begin(), table.end(),
                                           [](char c) { return c == ' ' || c == '\t'; }),
                            table.end());
                if (before.at_path(table).is_table()) name = table;
            }
            std::string full = dotted_key.empty() ? join_key(path, name) : name;
            if (const toml::node* node = before.at_path(full).node()) {
                first_line = node->source().begin.line;
                first_is_table = node->is_table();
            }
        } catch (const toml::parse_error&) {
        }
        // Both in one inline table: `{ a = 1, a = 2 }`.
        if (!first_line && !header && !name.empty() &&
            line.substr(0, where.column - 1).find(name) != std::string_view::npos)
            first_line = where.line;
        std::string first =
            first_line ? fmt::format(" (first at line {})", *first_line) : std::string();
        std::string message;
        if (!dotted_key.empty())
            message = fmt::format("expected each table once, found [{}] extended again, by the "
                                  "dotted key '{}'{}: put the key under [{}]",
                                  name, dotted_key, first, name);
        else if (header && first_is_table)
            message = fmt::format("expected each table once, found [{}] again{}", name, first);
        else if (header)
            message =
                fmt::format("expected each key once, found '{}' again, as a table{}", name, first);
        else
            message = fmt::format("expected each key once, found '{}' again{}", name, first);
        return error(where, "duplicate-setting", message);
    }

    static std::optional<std::string> probe_path(const toml::table& table, std::string_view probe,
                                                 const std::string& path = "") {
        for (auto&& [key, node] : table) {
            if (key.str() == probe) return path;
            if (const toml::table* sub = node.as_table())
                if (auto found = probe_path(*sub, probe, join_key(path, key.str()))) return found;
        }
        return std::nullopt;
    }

    // toml++ reports a duplicate key at its value; the key is before the '=' on that line.
    Place key_before_value(Place value) const {
        std::string_view line = line_text(value.line);
        std::size_t i = std::min(value.column - 1, line.size());
        while (i > 0 && (line[i - 1] == ' ' || line[i - 1] == '\t'))
            --i;
        if (i == 0 || line[i - 1] != '=') return value;
        --i;
        while (i > 0 && (line[i - 1] == ' ' || line[i - 1] == '\t'))
            --i;
        std::size_t end = i;
        while (i > 0) {
            char c = line[i - 1];
            if (c == '{' || c == ',') break;
            if (c == '"' || c == '\'') { // a quoted part of the key: back to its opening quote
                std::size_t open = i >= 2 ? line.rfind(c, i - 2) : std::string_view::npos;
                if (open == std::string_view::npos) break;
                i = open;
            } else {
                --i;
            }
        }
        while (i < end && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        return {value.line, i + 1, std::max<std::size_t>(end - i, 1)};
    }

    // A dotted key (`head.point1.amp_min = ...`) is reported from its first part: toml++ places
    // each part of it on its own.
    Place whole_key(Place part) const {
        std::string_view line = line_text(part.line);
        std::size_t start = std::min(part.column - 1, line.size());
        std::size_t end = std::min(start + part.span, line.size());
        auto blank = [&](std::size_t i) { return line[i] == ' ' || line[i] == '\t'; };
        for (;;) {
            std::size_t i = start;
            while (i > 0 && blank(i - 1))
                --i;
            if (i == 0 || line[i - 1] != '.') break;
            --i;
            while (i > 0 && blank(i - 1))
                --i;
            if (i == 0) break;
            if (char q = line[i - 1]; q == '"' || q == '\'') {
                std::size_t open = i >= 2 ? line.rfind(q, i - 2) : std::string_view::npos;
                if (open == std::string_view::npos) break;
                i = open;
            } else {
                while (i > 0 && (std::isalnum(static_cast<unsigned char>(line[i - 1])) ||
                                 line[i - 1] == '_' || line[i - 1] == '-'))
                    --i;
            }
            start = i;
        }
        return {part.line, start + 1, std::max<std::size_t>(end - start, 1)};
    }

    // ---- the settings

    // A file that parses as TOML but has fapgen 0.1's sections (possible when its values are
    // numbers): one message at the first of them.
    void check_old_tables(const toml::table& document) const {
        std::optional<Place> first;
        std::string section;
        for (auto&& [key, node] : document) {
            if (!settings::is_old_section(key.str())) continue;
            Place p = place_of(key.source());
            if (!first || p < *first) first = p, section = key.str();
        }
        if (first) throw error(*first, "model-old-format", settings::old_format_message(section));
    }

    void walk(const toml::table& table, const std::string& path, ModelSettings& settings) {
        for (auto&& [key, node] : table) {
            std::string full = join_key(path, key.str());
            Place key_place = place_of(key.source());
            const SettingInfo* row = find_setting(full);
            if (const toml::table* sub = node.as_table(); sub && is_setting_table(full)) {
                walk(*sub, full, settings);
            } else if (row) {
                if (auto value = convert(*row, node)) {
                    if (store(*row, node, *value, settings)) set_keys_[full] = whole_key(key_place);
                }
            } else if (is_setting_table(full)) {
                add(place_of(node.source()), "setting-type",
                    fmt::format("expected the table [{}], found {}", full, written(node)));
            } else if (node.is_table()) {
                add(key_place, "unknown-setting", std::function<std::string()>([full] {
                        auto suggestion = nearest(full, all_tables());
                        return fmt::format(
                            "expected a table of the model file, found [{}]; {}", full,
                            suggestion ? fmt::format("did you mean [{}]?", *suggestion)
                                       : fmt::format("the tables are [{}]",
                                                     fmt::join(all_tables(), "], [")));
                    }));
            } else {
                add(whole_key(key_place), "unknown-setting", std::function<std::string()>([full] {
                        auto suggestion = nearest(full, all_keys());
                        return fmt::format(
                            "expected a setting that `fapgen model` prints, found '{}'{}", full,
                            suggestion ? fmt::format("; did you mean '{}'?", *suggestion)
                                       : std::string());
                    }));
            }
        }
    }

    // The node as the row's kind; a wrong type is a problem at the value.
    std::optional<SettingValue> convert(const SettingInfo& row, const toml::node& node) {
        auto wrong = [&](const toml::node& at, std::string_view expected) {
            add(place_of(at.source()), "setting-type",
                fmt::format("expected {} for {}, found {}", expected, row.key(), written(at)));
            return std::nullopt;
        };
        std::string_view expected = setting_kind_info(row.kind).description;
        switch (row.kind) {
        case SettingKind::number:
            if (auto f = node.as_floating_point()) return SettingValue(f->get());
            if (auto i = node.as_integer()) return SettingValue(static_cast<double>(i->get()));
            return wrong(node, expected);
        case SettingKind::whole_number:
            if (auto i = node.as_integer()) return SettingValue(i->get());
            return wrong(node, expected);
        case SettingKind::text:
            if (auto s = node.as_string()) return SettingValue(s->get());
            return wrong(node, expected);
        case SettingKind::text_list: {
            const toml::array* array = node.as_array();
            if (!array) return wrong(node, expected);
            std::vector<std::string> items;
            for (const toml::node& item : *array) {
                auto s = item.as_string();
                if (!s) return wrong(item, "a string");
                items.push_back(s->get());
            }
            return SettingValue(std::move(items));
        }
        }
        return std::nullopt;
    }

    bool store(const SettingInfo& row, const toml::node& node, const SettingValue& value,
               ModelSettings& settings) {
        if (auto message = settings::range_problem(row, value)) {
            add(place_of(node.source()), "setting-range", *message);
            return false;
        }
        auto message = row.set(settings, value);
        if (!message) return true;
        // A list's content is checked item by item, so that the message points at the item.
        const toml::node* at = &node;
        if (const toml::array* array = node.as_array())
            for (const toml::node& item : *array) {
                ModelSettings scratch;
                auto single =
                    row.set(scratch, std::vector<std::string>{*item.value<std::string>()});
                if (single) {
                    at = &item, message = single;
                    break;
                }
            }
        add(place_of(at->source()), "bad-setting", fmt::format("{} ({})", *message, row.key()));
        return false;
    }

    // A relation between settings: at a key the file sets, saying which ones are defaults.
    Error conflict(const SettingProblem& problem) const {
        const Place* at = nullptr;
        std::vector<std::string> not_here;
        for (const std::string& key : problem.keys) {
            auto found = set_keys_.find(key);
            if (found == set_keys_.end())
                not_here.push_back(key);
            else if (!at)
                at = &found->second;
        }
        if (!at)
            return error({1, 1, 1}, "setting-conflict",
                         fmt::format("{} (this file sets none of {}: the settings it is read "
                                     "over disagree)",
                                     problem.message, fmt::join(problem.keys, ", ")));
        std::string defaults =
            not_here.empty() ? std::string()
                             : fmt::format(" ({} not set in this file)", fmt::join(not_here, ", "));
        return error(*at, "setting-conflict", problem.message + defaults);
    }
};

} // namespace

std::string format_model_file(const ModelSettings& settings) {
    std::string out =
        "# fapgen's model (TOML): the head-movement model of Zhang, Wu, Meng and Cai under "
        "[head],\n"
        "# the lip layer under [lips]. Edit a copy and pass it with --model FILE; every key is "
        "optional.\n"
        "# Sources: the paper's tables, published measures, or fapgen's decision where they are "
        "silent;\n"
        "# ranges in docs/model.md and docs/lips.md.\n";
    const std::vector<SettingInfo>& rows = setting_table();
    for (std::size_t first = 0; first < rows.size();) {
        std::size_t last = first;
        while (last < rows.size() && rows[last].table == rows[first].table)
            ++last;
        std::vector<std::string> assignments;
        std::size_t column = 28; // comments line up within a table, at least here
        for (std::size_t i = first; i < last; ++i) {
            assignments.push_back(
                fmt::format("{} = {}", rows[i].name, toml_value(rows[i].get(settings))));
            column = std::max(column, width(assignments.back()));
        }
        out += fmt::format("\n[{}]\n", rows[first].table);
        for (std::size_t i = first; i < last; ++i) {
            const std::string& a = assignments[i - first];
            out +=
                fmt::format("{}{} # {}\n", a, std::string(column - width(a), ' '), rows[i].source);
        }
        first = last;
    }
    return out;
}

ModelSettings read_model_text(std::string_view text, const std::string& file_name,
                              const ModelSettings& base) {
    if (text.size() > kMaxModelFileBytes)
        throw error_at({file_name, 0, 0}, "", 1, "model-too-large",
                       fmt::format("expected a model file of at most {} bytes (1 MiB), found "
                                   "more: is it the model file?",
                                   kMaxModelFileBytes));
    // A UTF-8 byte-order mark is not part of the first line; columns count after it.
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    return ModelFileReader(text, file_name).read(base);
}

ModelSettings read_model_file(std::istream& in, const std::string& file_name,
                              const ModelSettings& base) {
    std::string text(kMaxModelFileBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (in.bad())
        throw error_at({file_name, 0, 0}, "", 1, "model-read",
                       "expected a readable model file, found a read error");
    text.resize(static_cast<std::size_t>(in.gcount()));
    return read_model_text(text, file_name, base);
}

} // namespace fapgen::synth
