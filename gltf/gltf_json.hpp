// A small strict JSON reader for the checks glim makes before tinygltf sees a
// file. Nesting depth is measured by a flat scan first, so no input, however
// deep, can exhaust the stack of this reader or of tinygltf's.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glim::gltf {

struct JsonValue {
    enum class Kind { null, boolean, number, string, array, object };
    Kind kind = Kind::null;
    bool boolean = false;
    double number = 0;
    bool integer = false;            // a number written without fraction or exponent
    std::string_view raw;            // a string's text between its quotes, escapes undecoded; a number's literal
    std::vector<JsonValue> items;    // array
    std::vector<std::pair<std::string, JsonValue>> members;  // object, keys decoded

    const JsonValue* find(std::string_view key) const;
    bool is_object() const { return kind == Kind::object; }
    bool is_array() const { return kind == Kind::array; }
    bool is_string() const { return kind == Kind::string; }
    bool is_number() const { return kind == Kind::number; }
    /// A string's decoded text (UTF-8); empty for other kinds.
    std::string string() const;
};

/// Where arrays and objects first nest deeper than `max_depth` (a byte offset),
/// or nothing. Brackets inside strings, escaped quotes included, do not count.
std::optional<std::size_t> json_too_deep(std::string_view text, int max_depth);

/// "line L, column C" of a byte offset, as JSON parsers report positions.
std::string json_position(std::string_view text, std::size_t offset);

/// The document, or nothing if `text` is not one strict JSON value or nests
/// deeper than `max_depth` (the reader recurses once per level). The result
/// refers into `text`, which must outlive it.
std::optional<JsonValue> parse_json(std::string_view text, int max_depth);

}  // namespace glim::gltf
