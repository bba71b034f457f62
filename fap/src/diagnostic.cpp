#include "fapgen/fap/diagnostic.hpp"

#include "fapgen/fap/utf8.hpp"

#include <algorithm>
#include <utility>

namespace fapgen {

std::string_view severity_name(Severity severity) {
    switch (severity) {
    case Severity::note:
        return "note";
    case Severity::warning:
        return "warning";
    case Severity::error:
        return "error";
    }
    return "error";
}

namespace {

// Keeps a caret line aligned with its source line as a terminal shows it: tabs stay tabs, a
// character takes its columns (two for a Chinese character), and the carets span the columns
// of the `span` bytes from `column` (a byte column, 1-based).
std::string caret_line(std::string_view source, std::size_t column, std::size_t span) {
    std::string out;
    const std::size_t before = std::min(column - 1, source.size());
    for (std::string_view piece : fap::utf8::split(source.substr(0, before)))
        out.append(piece == "\t" ? 1 : fap::utf8::column_width(piece), piece == "\t" ? '\t' : ' ');
    if (column > source.size() + 1) out.append(column - 1 - source.size(), ' ');
    std::size_t width = 1;
    if (column <= source.size()) {
        const std::string_view spanned = source.substr(column - 1, std::max<std::size_t>(span, 1));
        width = std::max<std::size_t>(fap::utf8::display_width(spanned), 1);
        if (span > spanned.size()) width += span - spanned.size(); // past the line's end
    } else {
        width = std::max<std::size_t>(span, 1);
    }
    out += '^';
    out.append(width - 1, '~');
    return out;
}

// Control bytes in a source line would garble the terminal; show them as '?'.
std::string printable(std::string_view source) {
    std::string out(source);
    for (char& c : out)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t') || c == 0x7f) c = '?';
    return out;
}

} // namespace

std::string render(const Diagnostic& d) {
    std::string out = d.where.file;
    if (d.where.line > 0) out += fmt::format(":{}", d.where.line);
    if (d.where.line > 0 && d.where.column > 0) out += fmt::format(":{}", d.where.column);
    out += fmt::format(": {}: {}", severity_name(d.severity), d.message);
    // A caret past the end of an empty line points at nothing: a message about a place whose
    // line is not at hand (a phone located in its timing file) is the location alone.
    const bool no_line = d.source_line.empty() && d.where.column > 1;
    if (d.where.line > 0 && d.where.column > 0 && !no_line) {
        constexpr std::size_t kShown = 200; // long lines are cut around the caret
        std::string_view line = d.source_line;
        std::size_t column = d.where.column;
        std::size_t first = column > kShown / 2 ? column - kShown / 2 : 0;
        if (first > line.size()) first = line.size();
        // Cut between characters, never inside a UTF-8 sequence.
        const auto continuation = [&](std::size_t i) {
            return i < line.size() && (static_cast<unsigned char>(line[i]) & 0xC0) == 0x80;
        };
        while (first > 0 && continuation(first))
            --first;
        std::size_t last = std::min(line.size(), first + kShown);
        while (last > first && continuation(last))
            --last;
        line = line.substr(first, last - first);
        column -= first;
        out += "\n    " + printable(line);
        out += "\n    " + caret_line(line, column, d.span);
    }
    return out;
}

Error::Error(Diagnostic diagnostic)
    : std::runtime_error(render(diagnostic)), diagnostic_(std::move(diagnostic)) {}

Error error_at(SourceLocation where, std::string source_line, std::size_t span, std::string code,
               std::string message) {
    Diagnostic d;
    d.severity = Severity::error;
    d.where = std::move(where);
    d.source_line = std::move(source_line);
    d.span = span == 0 ? 1 : span;
    d.code = std::move(code);
    d.message = std::move(message);
    return Error(std::move(d));
}

} // namespace fapgen
