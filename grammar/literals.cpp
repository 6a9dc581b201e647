#include "grammar/literals.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "grammar/parse_state.hpp"

namespace glim::grammar {

namespace {

[[noreturn]] void fail(SourceRange range, std::string message, std::string hint = {}) {
    throw SyntaxError{range, std::move(message), std::move(hint)};
}

int digit_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return 99;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

SourceRange sub_range(SourceRange whole, std::size_t from, std::size_t to) {
    return {whole.begin + static_cast<std::uint32_t>(from), whole.begin + static_cast<std::uint32_t>(to)};
}

ast::Expression parse_float(std::string_view text, SourceRange range) {
    // digits [. digits] [e [+-] digits] [f|F]  or  . digits ...
    std::size_t i = 0;
    std::size_t n = text.size();
    while (i < n && is_digit(text[i])) ++i;
    if (i < n && text[i] == '.') {
        ++i;
        while (i < n && is_digit(text[i])) ++i;
    }
    if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t e = i++;
        if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
        if (i >= n || !is_digit(text[i])) fail(sub_range(range, e, n), "exponent has no digits");
        while (i < n && is_digit(text[i])) ++i;
    }
    std::string_view suffix = text.substr(i);
    bool is_float = false;
    if (suffix == "f" || suffix == "F") {
        is_float = true;
    } else if (suffix == "l" || suffix == "L") {
        fail(range, "'long double' literals are not supported by glim", "drop the 'L' suffix");
    } else if (!suffix.empty()) {
        fail(sub_range(range, i, n), "invalid suffix '" + std::string(suffix) + "' on floating constant");
    }
    std::string digits(text.substr(0, i));
    ast::FloatLiteral lit;
    lit.is_float = is_float;
    lit.spelling = std::string(text);
    lit.range = range;
    errno = 0;
    // strtof rounds the decimal once, straight to float, as a C compiler does; (float)strtod
    // would round twice. glim never changes the C locale, so '.' is the decimal point.
    if (is_float) {
        float v = std::strtof(digits.c_str(), nullptr);
        if (std::isinf(v)) fail(range, "floating constant exceeds the range of 'float'");
        lit.value = v;
    } else {
        double v = std::strtod(digits.c_str(), nullptr);
        if (std::isinf(v)) fail(range, "floating constant exceeds the range of 'double'");
        lit.value = v;
    }
    return ast::Expression(std::move(lit));
}

ast::Expression parse_integer(std::string_view text, SourceRange range) {
    std::size_t n = text.size();
    std::size_t i = 0;
    unsigned base = 10;
    if (n >= 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
        base = 16;
        i = 2;
        if (i >= n || digit_value(text[i]) >= 16) fail(range, "hexadecimal constant has no digits");
    } else if (text[0] == '0') {
        base = 8;
    }
    std::uint64_t value = 0;
    bool overflow = false;
    while (i < n) {
        int d = digit_value(text[i]);
        if (base != 16 && d >= 10) break;
        if (base == 16 && d >= 16) break;
        if (base == 8 && d >= 8) {
            fail(sub_range(range, i, i + 1), std::string("invalid digit '") + text[i] + "' in octal constant",
                 "a leading 0 makes a number octal; write it without the 0");
        }
        if (value > (std::numeric_limits<std::uint64_t>::max() - static_cast<unsigned>(d)) / base) overflow = true;
        value = value * base + static_cast<unsigned>(d);
        ++i;
    }
    if (overflow) fail(range, "integer constant is too large");
    std::string_view suffix = text.substr(i);
    bool has_u = false;
    int longs = 0;
    {
        std::string_view s = suffix;
        auto take_u = [&] {
            if (!s.empty() && (s[0] == 'u' || s[0] == 'U')) {
                has_u = true;
                s.remove_prefix(1);
            }
        };
        auto take_l = [&] {
            if (s.starts_with("ll") || s.starts_with("LL")) {
                longs = 2;
                s.remove_prefix(2);
            } else if (!s.empty() && (s[0] == 'l' || s[0] == 'L')) {
                longs = 1;
                s.remove_prefix(1);
            }
        };
        take_u();
        take_l();
        if (!has_u) take_u();
        if (!s.empty()) {
            fail(sub_range(range, i, n), "invalid suffix '" + std::string(suffix) + "' on integer constant");
        }
    }
    // C99 6.4.4.1: the first type of the list that can represent the value (LP64 sizes).
    constexpr std::uint64_t int_max = 0x7fffffff, uint_max = 0xffffffff, long_max = 0x7fffffffffffffff;
    using ast::IntType;
    IntType type = IntType::int_;
    bool decimal = base == 10;
    if (has_u) {
        if (longs == 0 && value <= uint_max) type = IntType::uint_;
        else if (longs <= 1) type = IntType::ulong;
        else type = IntType::ulonglong;
    } else if (longs == 0) {
        if (value <= int_max) type = IntType::int_;
        else if (!decimal && value <= uint_max) type = IntType::uint_;
        else if (value <= long_max) type = IntType::long_;
        else if (!decimal) type = IntType::ulong;
        else fail(range, "integer constant is too large for its type", "add a 'u' suffix");
    } else if (longs == 1) {
        if (value <= long_max) type = IntType::long_;
        else if (!decimal) type = IntType::ulong;
        else fail(range, "integer constant is too large for its type", "add a 'u' suffix");
    } else {
        if (value <= long_max) type = IntType::longlong;
        else if (!decimal) type = IntType::ulonglong;
        else fail(range, "integer constant is too large for its type", "add a 'u' suffix");
    }
    ast::IntLiteral lit;
    lit.value = value;
    lit.type = type;
    lit.spelling = std::string(text);
    lit.range = range;
    return ast::Expression(std::move(lit));
}

// Decodes one escape sequence starting after the backslash at text[i]; advances i.
unsigned decode_escape(std::string_view text, std::size_t& i, SourceRange range) {
    std::size_t start = i - 1;  // the backslash
    char c = text[i++];
    switch (c) {
        case 'n': return '\n';
        case 't': return '\t';
        case 'r': return '\r';
        case 'a': return '\a';
        case 'b': return '\b';
        case 'f': return '\f';
        case 'v': return '\v';
        case '\\': return '\\';
        case '\'': return '\'';
        case '"': return '"';
        case '?': return '?';
        case 'x': {
            unsigned value = 0;
            std::size_t digits = 0;
            while (i < text.size() && digit_value(text[i]) < 16) {
                value = value * 16 + static_cast<unsigned>(digit_value(text[i++]));
                if (value > 0xff) fail(sub_range(range, start, i), "hex escape sequence out of range");
                ++digits;
            }
            if (digits == 0) fail(sub_range(range, start, i), "\\x used with no following hex digits");
            return value;
        }
        default:
            if (c >= '0' && c <= '7') {
                unsigned value = static_cast<unsigned>(c - '0');
                for (int k = 0; k < 2 && i < text.size() && text[i] >= '0' && text[i] <= '7'; ++k) {
                    value = value * 8 + static_cast<unsigned>(text[i++] - '0');
                }
                if (value > 0xff) fail(sub_range(range, start, i), "octal escape sequence out of range");
                return value;
            }
            fail(sub_range(range, start, i), std::string("unknown escape sequence '\\") + c + "'");
    }
}

// The bytes between the quotes of a character or string literal.
std::string decode_body(std::string_view text, SourceRange range) {
    std::string out;
    std::string_view body = text.substr(1, text.size() - 2);
    SourceRange body_range{range.begin + 1, range.end - 1};
    for (std::size_t i = 0; i < body.size();) {
        if (body[i] == '\\' && i + 1 < body.size()) {
            ++i;
            out.push_back(static_cast<char>(decode_escape(body, i, body_range)));
        } else {
            out.push_back(body[i++]);
        }
    }
    return out;
}

}  // namespace

ast::Expression parse_number_literal(std::string_view text, SourceRange range) {
    bool hex = text.size() >= 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
    if (hex) {
        if (text.find_first_of(".pP") != std::string_view::npos) {
            fail(range, "hexadecimal floating constants are not supported by glim");
        }
        return parse_integer(text, range);
    }
    if (text.find_first_of(".eE") != std::string_view::npos) return parse_float(text, range);
    return parse_integer(text, range);
}

ast::CharLiteral parse_char_literal(std::string_view text, SourceRange range) {
    std::string bytes = decode_body(text, range);
    if (bytes.empty()) fail(range, "empty character constant");
    if (bytes.size() > 1) fail(range, "multi-character character constant", "a character literal holds one character");
    ast::CharLiteral lit;
    lit.value = static_cast<signed char>(bytes[0]);
    lit.spelling = std::string(text);
    lit.range = range;
    return lit;
}

std::string parse_string_piece(std::string_view text, SourceRange range) { return decode_body(text, range); }

}  // namespace glim::grammar
