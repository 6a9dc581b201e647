#include "gltf/gltf_json.hpp"

#include <charconv>
#include <cmath>

namespace glim::gltf {

const JsonValue* JsonValue::find(std::string_view key) const {
    for (const auto& [k, v] : members)
        if (k == key) return &v;
    return nullptr;
}

namespace {

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

void append_utf8(std::string& out, std::uint32_t cp) {
    if (cp < 0x80) {
        out += static_cast<char>(cp);
    } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (cp >> 18));
        out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
    }
}

/// Decodes the text between a string's quotes, already checked by the reader.
std::string decode_string(std::string_view raw) {
    std::string out;
    out.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] != '\\' || i + 1 >= raw.size()) {
            out += raw[i];
            continue;
        }
        const char e = raw[++i];
        switch (e) {
            case 'b': out += '\b'; break;
            case 'f': out += '\f'; break;
            case 'n': out += '\n'; break;
            case 'r': out += '\r'; break;
            case 't': out += '\t'; break;
            case 'u': {
                auto code_at = [&](std::size_t at) -> int {
                    if (at + 4 > raw.size()) return -1;
                    int v = 0;
                    for (std::size_t k = at; k < at + 4; ++k) {
                        const int d = hex_digit(raw[k]);
                        if (d < 0) return -1;
                        v = v * 16 + d;
                    }
                    return v;
                };
                int cp = code_at(i + 1);
                if (cp < 0) break;
                i += 4;
                // A high surrogate followed by an escaped low one is one code point.
                if (cp >= 0xD800 && cp < 0xDC00 && i + 6 < raw.size() && raw[i + 1] == '\\' && raw[i + 2] == 'u') {
                    const int low = code_at(i + 3);
                    if (low >= 0xDC00 && low < 0xE000) {
                        cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
                        i += 6;
                    }
                }
                append_utf8(out, static_cast<std::uint32_t>(cp));
                break;
            }
            default: out += e; break;  // \" \\ \/
        }
    }
    return out;
}

struct Reader {
    std::string_view s;
    int max_depth;
    std::size_t at = 0;

    void skip_space() {
        while (at < s.size() && (s[at] == ' ' || s[at] == '\t' || s[at] == '\n' || s[at] == '\r')) ++at;
    }
    bool literal(std::string_view word) {
        if (s.substr(at, word.size()) != word) return false;
        at += word.size();
        return true;
    }
    bool string(std::string_view& raw) {
        if (at >= s.size() || s[at] != '"') return false;
        const std::size_t start = ++at;
        while (at < s.size()) {
            const unsigned char c = static_cast<unsigned char>(s[at]);
            if (c == '"') {
                raw = s.substr(start, at - start);
                ++at;
                return true;
            }
            if (c < 0x20) return false;
            if (c == '\\') {
                if (++at >= s.size()) return false;
                const char e = s[at];
                if (e == 'u') {
                    for (int k = 1; k <= 4; ++k)
                        if (at + k >= s.size() || hex_digit(s[at + k]) < 0) return false;
                    at += 4;
                } else if (e != '"' && e != '\\' && e != '/' && e != 'b' && e != 'f' && e != 'n' && e != 'r' && e != 't') {
                    return false;
                }
            }
            ++at;
        }
        return false;
    }
    bool number(JsonValue& v) {
        const std::size_t start = at;
        auto digits = [&] {
            const std::size_t from = at;
            while (at < s.size() && s[at] >= '0' && s[at] <= '9') ++at;
            return at > from;
        };
        if (at < s.size() && s[at] == '-') ++at;
        if (at < s.size() && s[at] == '0') ++at;
        else if (!digits()) return false;
        v.integer = true;
        if (at < s.size() && s[at] == '.') {
            ++at;
            if (!digits()) return false;
            v.integer = false;
        }
        if (at < s.size() && (s[at] == 'e' || s[at] == 'E')) {
            ++at;
            if (at < s.size() && (s[at] == '+' || s[at] == '-')) ++at;
            if (!digits()) return false;
            v.integer = false;
        }
        v.kind = JsonValue::Kind::number;
        v.raw = s.substr(start, at - start);
        const auto [end, ec] = std::from_chars(v.raw.data(), v.raw.data() + v.raw.size(), v.number);
        if (ec == std::errc::result_out_of_range) v.number = v.raw[0] == '-' ? -HUGE_VAL : HUGE_VAL;
        else if (ec != std::errc() || end != v.raw.data() + v.raw.size()) return false;
        return true;
    }
    bool value(JsonValue& v, int depth) {
        skip_space();
        if (at >= s.size()) return false;
        const char c = s[at];
        if (c == '{' || c == '[') {
            if (depth >= max_depth) return false;
            ++at;
            const bool object = c == '{';
            v.kind = object ? JsonValue::Kind::object : JsonValue::Kind::array;
            skip_space();
            if (at < s.size() && s[at] == (object ? '}' : ']')) {
                ++at;
                return true;
            }
            for (;;) {
                if (object) {
                    skip_space();
                    std::string_view key;
                    if (!string(key)) return false;
                    skip_space();
                    if (at >= s.size() || s[at] != ':') return false;
                    ++at;
                    v.members.emplace_back(decode_string(key), JsonValue{});
                    if (!value(v.members.back().second, depth + 1)) return false;
                } else {
                    v.items.emplace_back();
                    if (!value(v.items.back(), depth + 1)) return false;
                }
                skip_space();
                if (at >= s.size()) return false;
                if (s[at] == ',') {
                    ++at;
                    continue;
                }
                if (s[at] != (object ? '}' : ']')) return false;
                ++at;
                return true;
            }
        }
        if (c == '"') {
            v.kind = JsonValue::Kind::string;
            return string(v.raw);
        }
        if (c == 't' || c == 'f') {
            v.kind = JsonValue::Kind::boolean;
            v.boolean = c == 't';
            return literal(c == 't' ? "true" : "false");
        }
        if (c == 'n') return literal("null");
        return number(v);
    }
};

}  // namespace

std::string JsonValue::string() const { return kind == Kind::string ? decode_string(raw) : std::string(); }

std::optional<std::size_t> json_too_deep(std::string_view text, int max_depth) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;  // the escaped character, a quote included, is part of the string
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_depth) return i;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return std::nullopt;
}

std::string json_position(std::string_view text, std::size_t offset) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::optional<JsonValue> parse_json(std::string_view text, int max_depth) {
    Reader r{text, max_depth};
    // A UTF-8 byte order mark is not JSON, but tinygltf and many writers accept it.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") r.at = 3;
    JsonValue root;
    if (!r.value(root, 0)) return std::nullopt;
    r.skip_space();
    if (r.at != text.size()) return std::nullopt;
    return root;
}

}  // namespace glim::gltf
