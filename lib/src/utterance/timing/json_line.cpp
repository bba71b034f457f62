#include "json_line.hpp"

#include "fapgen/fap/utf8.hpp"
#include "timing_text.hpp"

#include <fmt/format.h>
#include <unordered_set>

namespace fapgen::synth::json_line {
namespace {

class Parser {
public:
    explicit Parser(std::string_view line) : s_(line) {}

    Object object() {
        skip_space();
        expect('{', "'{' starting a speech mark");
        Object o;
        // The keys seen so far, looked up by hash: a line of 100,000 keys (1 MB) is checked
        // in 0.1 s, where comparing each key with every earlier one took 20 s.
        std::unordered_set<std::string> keys;
        skip_space();
        if (peek() == '}') {
            ++i_;
        } else {
            for (;;) {
                skip_space();
                Member m;
                m.key_column = i_ + 1;
                if (peek() != '"') fail("a \"key\" in double quotes");
                m.key = string_value().text;
                if (!keys.insert(m.key).second)
                    throw ParseError{m.key_column, fmt::format("expected each key once, found "
                                                               "\"{}\" again",
                                                               m.key)};
                skip_space();
                expect(':', "':' after the key");
                skip_space();
                m.value = value();
                o.members.push_back(std::move(m));
                skip_space();
                if (peek() == ',') {
                    ++i_;
                    continue;
                }
                expect('}', "',' or '}'");
                break;
            }
        }
        skip_space();
        if (i_ < s_.size()) fail("the end of the line after the object");
        return o;
    }

private:
    char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }

    [[noreturn]] void fail(std::string_view expected) const {
        std::string found =
            i_ >= s_.size() ? "the end of the line" : fmt::format("'{}'", s_.substr(i_, 1));
        throw ParseError{i_ + 1, fmt::format("expected {}, found {}", expected, found)};
    }

    void expect(char c, std::string_view what) {
        if (peek() != c) fail(what);
        ++i_;
    }

    void skip_space() {
        while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t'))
            ++i_;
    }

    Value value() {
        char c = peek();
        if (c == '"') return string_value();
        if (c == '-' || (c >= '0' && c <= '9')) return number();
        for (std::string_view literal : {"true", "false", "null"})
            if (s_.substr(i_, literal.size()) == literal) {
                Value v{literal == "null" ? Value::Kind::null : Value::Kind::boolean,
                        std::string(literal), i_ + 1, literal.size()};
                i_ += literal.size();
                return v;
            }
        if (c == '{' || c == '[')
            fail("a string, number, true, false or null (speech marks are flat)");
        fail("a value");
    }

    Value number() {
        std::size_t start = i_;
        auto digits = [&] {
            std::size_t from = i_;
            while (peek() >= '0' && peek() <= '9')
                ++i_;
            return i_ > from;
        };
        if (peek() == '-') ++i_;
        if (peek() == '0')
            ++i_;
        else if (!digits())
            fail("a digit");
        if (peek() == '.') {
            ++i_;
            if (!digits()) fail("a digit after the decimal point");
        }
        if (peek() == 'e' || peek() == 'E') {
            ++i_;
            if (peek() == '+' || peek() == '-') ++i_;
            if (!digits()) fail("a digit in the exponent");
        }
        return {Value::Kind::number, std::string(s_.substr(start, i_ - start)), start + 1,
                i_ - start};
    }

    unsigned hex4() {
        unsigned v = 0;
        for (int k = 0; k < 4; ++k) {
            char c = peek();
            unsigned d = c >= '0' && c <= '9'   ? static_cast<unsigned>(c - '0')
                         : c >= 'a' && c <= 'f' ? static_cast<unsigned>(c - 'a' + 10)
                         : c >= 'A' && c <= 'F' ? static_cast<unsigned>(c - 'A' + 10)
                                                : 16u;
            if (d == 16) fail("four hex digits after \\u");
            v = v * 16 + d;
            ++i_;
        }
        return v;
    }

    Value string_value() {
        Value v{Value::Kind::string, "", i_ + 1, 1};
        ++i_; // opening quote
        for (;;) {
            if (i_ >= s_.size()) fail("the closing '\"' of the string");
            char c = s_[i_];
            if (c == '"') break;
            if (static_cast<unsigned char>(c) < 0x20) fail("no control characters in a string");
            if (c != '\\') {
                v.text += c;
                ++i_;
                continue;
            }
            ++i_;
            char e = peek();
            ++i_;
            switch (e) {
            case '"':
                v.text += '"';
                break;
            case '\\':
                v.text += '\\';
                break;
            case '/':
                v.text += '/';
                break;
            case 'b':
                v.text += '\b';
                break;
            case 'f':
                v.text += '\f';
                break;
            case 'n':
                v.text += '\n';
                break;
            case 'r':
                v.text += '\r';
                break;
            case 't':
                v.text += '\t';
                break;
            case 'u': {
                unsigned cp = hex4();
                if (cp >= 0xD800 && cp < 0xDC00 && s_.substr(i_, 2) == "\\u") {
                    i_ += 2;
                    unsigned low = hex4();
                    if (low < 0xDC00 || low >= 0xE000) fail("a low surrogate after a high one");
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                }
                fap::utf8::append(v.text, cp);
                break;
            }
            default:
                --i_;
                fail("an escape: \\\" \\\\ \\/ \\b \\f \\n \\r \\t or \\uXXXX");
            }
        }
        ++i_; // closing quote
        v.span = i_ - v.column + 1;
        return v;
    }

    std::string_view s_;
    std::size_t i_ = 0;
};

} // namespace

const Member* Object::find(std::string_view key) const {
    for (const Member& m : members)
        if (m.key == key) return &m;
    return nullptr;
}

ParseResult parse_object(std::string_view line) {
    try {
        return {Parser(line).object(), {}};
    } catch (const ParseError& e) {
        return {std::nullopt, e};
    }
}

} // namespace fapgen::synth::json_line
