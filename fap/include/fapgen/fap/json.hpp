// A small streaming JSON writer: the machine-readable reports (`--format json`) and the data
// the browser preview embeds.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fapgen::fap {

class JsonWriter {
public:
    JsonWriter& begin_object();
    JsonWriter& end_object();
    JsonWriter& begin_array();
    JsonWriter& end_array();
    JsonWriter& key(std::string_view name);
    JsonWriter& value(std::string_view text);
    JsonWriter& value(const char* text) { return value(std::string_view(text)); }
    JsonWriter& value(const std::string& text) { return value(std::string_view(text)); }
    JsonWriter& value(double number); // non-finite numbers are written as null
    JsonWriter& value(std::int64_t number);
    JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
    JsonWriter& value(std::size_t number) { return value(static_cast<std::int64_t>(number)); }
    JsonWriter& value(bool flag);
    JsonWriter& null();

    // The document, with a final newline.
    std::string str() const { return out_ + "\n"; }

private:
    void separate();
    std::string out_;
    std::vector<bool> has_items_; // per open container
    bool after_key_ = false;
};

std::string json_quote(std::string_view text);

} // namespace fapgen::fap
