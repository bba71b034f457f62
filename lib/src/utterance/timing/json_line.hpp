// A strict parser for one flat JSON object per line (Polly speech marks): string, number,
// true/false/null values; nested values are rejected. No dependencies.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::synth::json_line {

struct Value {
    enum class Kind { string, number, boolean, null } kind = Kind::null;
    std::string text;       // a string's decoded value, or the number/literal as written
    std::size_t column = 0; // 1-based byte column of the value
    std::size_t span = 1;
};

struct Member {
    std::string key;
    std::size_t key_column = 0;
    Value value;
};

struct Object {
    std::vector<Member> members;
    const Member* find(std::string_view key) const;
};

struct ParseError {
    std::size_t column = 0; // 1-based
    std::string message;    // "expected ..., found ..."
};

// The object on `line`, or the first problem.
struct ParseResult {
    std::optional<Object> object;
    ParseError error;
};
ParseResult parse_object(std::string_view line);

} // namespace fapgen::synth::json_line
