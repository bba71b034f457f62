// One error type with a source location, shared by every reader in fapgen.
#pragma once

#include <cstddef>
#include <fmt/format.h>
#include <functional>
#include <stdexcept>
#include <string>

namespace fapgen {

struct SourceLocation {
    std::string file;       // as the user named it; "<stdin>" for standard input
    std::size_t line = 0;   // 1-based; 0 when the problem is not tied to a line
    std::size_t column = 0; // 1-based, in bytes; 0 when not tied to a column
};

enum class Severity { note, warning, error };

struct Diagnostic {
    Severity severity = Severity::error;
    SourceLocation where;
    std::string message;     // "expected ..., found ..."
    std::string source_line; // the offending line without its line ending; may be empty
    std::size_t span = 1;    // caret width under source_line
    std::string code;        // stable identifier for machine-readable reports, e.g. "mask-length"
};

// `file:line:col: error: message`, then the source line and a caret when known.
std::string render(const Diagnostic& diagnostic);
std::string_view severity_name(Severity severity);

// Receives warnings and notes as they are found.
using DiagnosticSink = std::function<void(const Diagnostic&)>;

// The error every fapgen reader throws on malformed input.
class Error : public std::runtime_error {
public:
    explicit Error(Diagnostic diagnostic);
    const Diagnostic& diagnostic() const { return diagnostic_; }

private:
    Diagnostic diagnostic_;
};

// Builds an error at a point of a line; the caret covers `span` bytes from `column`.
Error error_at(SourceLocation where, std::string source_line, std::size_t span, std::string code,
               std::string message);

} // namespace fapgen

template <>
struct fmt::formatter<fapgen::Diagnostic> : fmt::formatter<std::string_view> {
    auto format(const fapgen::Diagnostic& d, fmt::format_context& ctx) const {
        return fmt::formatter<std::string_view>::format(fapgen::render(d), ctx);
    }
};
