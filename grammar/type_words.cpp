#include "grammar/type_words.hpp"

#include <array>
#include <utility>

#include "grammar/parse_state.hpp"

namespace glim::grammar {

namespace {

using ast::Scalar;

// GL/GLU typedefs as the Mesa headers define them on LP64 Linux, and the C library type names
// glim knows (va_list; FILE, which the resolver rejects with a clear message).
constexpr std::array<std::pair<std::string_view, Scalar>, 21> gl_typedefs{{
    {"GLfloat", Scalar::float_},   {"GLclampf", Scalar::float_},   {"GLdouble", Scalar::double_},
    {"GLclampd", Scalar::double_}, {"GLint", Scalar::int_},        {"GLsizei", Scalar::int_},
    {"GLuint", Scalar::uint_},     {"GLenum", Scalar::uint_},      {"GLbitfield", Scalar::uint_},
    {"GLboolean", Scalar::uchar},  {"GLubyte", Scalar::uchar},     {"GLbyte", Scalar::schar},
    {"GLshort", Scalar::short_},   {"GLushort", Scalar::ushort},   {"GLchar", Scalar::char_},
    {"GLvoid", Scalar::void_},     {"GLUquadric", Scalar::quadric}, {"GLUquadricObj", Scalar::quadric},
    {"GLsizeiptr", Scalar::long_}, {"va_list", Scalar::va_list_}, {"FILE", Scalar::file_},
}};

constexpr std::array<std::string_view, 9> c_type_words{"void",   "char",   "short", "int",   "long",
                                                        "signed", "unsigned", "float", "double"};
constexpr std::array<std::string_view, 3> qualifiers{"const", "static", "typedef"};
constexpr std::array<std::string_view, 7> rejected_specifiers{"extern", "volatile", "register", "inline",
                                                              "auto",   "restrict", "_Bool"};

constexpr std::array<std::string_view, 14> other_keywords{
    "if", "else", "for", "while", "do", "break", "continue", "return", "switch", "case", "default", "sizeof",
    "_Complex", "_Imaginary"};
constexpr std::array<std::string_view, 5> unsupported_keywords{"goto", "struct", "union", "enum", "typedef"};

template <class Array>
bool contains(const Array& array, std::string_view word) {
    for (const auto& w : array) {
        if (w == word) return true;
    }
    return false;
}

const Scalar* gl_typedef(std::string_view word) {
    for (const auto& [name, scalar] : gl_typedefs) {
        if (name == word) return &scalar;
    }
    return nullptr;
}

[[noreturn]] void fail(SourceRange range, std::string message, std::string hint = {}) {
    throw SyntaxError{range, std::move(message), std::move(hint)};
}

}  // namespace

bool is_type_word(std::string_view word) {
    return contains(c_type_words, word) || contains(qualifiers, word) || contains(rejected_specifiers, word) ||
           gl_typedef(word) != nullptr;
}

bool is_base_type_word(std::string_view word) {
    return contains(c_type_words, word) || gl_typedef(word) != nullptr;
}

bool is_reserved_word(std::string_view word) {
    return is_type_word(word) || contains(other_keywords, word) || contains(unsupported_keywords, word);
}

const char* unsupported_keyword_message(std::string_view word) {
    if (word == "goto") return "'goto' is not supported by glim";
    return nullptr;
}

const char* unsupported_keyword_hint(std::string_view word) {
    if (word == "goto") return "use a loop with break or continue";
    return "";
}

ast::TypeSpec resolve_type_words(const std::vector<TypeWord>& words) {
    static constexpr Scalar enum_scalar = Scalar::int_;  // an enum's type is int in glim, as in gcc
    ast::TypeSpec spec;
    int n_void = 0, n_char = 0, n_short = 0, n_int = 0, n_long = 0, n_signed = 0, n_unsigned = 0, n_float = 0,
        n_double = 0, n_gl = 0, n_base = 0;
    const Scalar* gl = nullptr;
    const TypeWord* first_base = nullptr;
    const TypeWord* last_base = nullptr;
    for (const TypeWord& w : words) {
        std::string_view word = w.word;
        if (contains(rejected_specifiers, word)) {
            fail(w.range, "'" + w.word + "' is not supported by glim",
                 word == "_Bool" ? "use int" : "remove it; glim scripts are a single translation unit");
        }
        if (word == "const") {
            if (spec.is_const) fail(w.range, "duplicate 'const'");
            spec.is_const = true;
            continue;
        }
        if (word == "static" || word == "typedef") {
            if ((word == "static" && spec.is_static) || (word == "typedef" && spec.is_typedef))
                fail(w.range, "duplicate '" + w.word + "'");
            (word == "static" ? spec.is_static : spec.is_typedef) = true;
            if (spec.is_static && spec.is_typedef) fail(w.range, "cannot combine 'static' with 'typedef'");
            continue;
        }
        // A named type (GL's, the script's typedef, an enum) stands alone.
        const bool named = gl_typedef(word) != nullptr || w.enum_spec != nullptr || w.struct_spec != nullptr ||
                           !contains(c_type_words, word);
        if (first_base != nullptr && (gl != nullptr || named)) {
            fail(w.range, "cannot combine '" + w.word + "' with '" + last_base->word + "'");
        }
        if (w.struct_spec) {
            spec.struct_spec = w.struct_spec;
            gl = &enum_scalar;
            ++n_gl;
        } else if (w.enum_spec) {
            spec.enum_spec = w.enum_spec;
            gl = &enum_scalar;
            ++n_gl;
        } else if (!contains(c_type_words, word) && gl_typedef(word) == nullptr) {
            spec.typedef_name = w.word;
            gl = &enum_scalar;  // the resolver replaces it with the typedef's type
            ++n_gl;
        } else if (const Scalar* s = gl_typedef(word)) {
            gl = s;
            ++n_gl;
        } else if (word == "void") {
            ++n_void;
        } else if (word == "char") {
            ++n_char;
        } else if (word == "short") {
            ++n_short;
        } else if (word == "int") {
            ++n_int;
        } else if (word == "long") {
            ++n_long;
        } else if (word == "signed") {
            ++n_signed;
        } else if (word == "unsigned") {
            ++n_unsigned;
        } else if (word == "float") {
            ++n_float;
        } else if (word == "double") {
            ++n_double;
        }
        ++n_base;
        if (!spec.spelling.empty()) spec.spelling += ' ';
        spec.spelling += w.word;
        if (w.enum_spec && !w.enum_spec->tag.empty()) spec.spelling += " " + w.enum_spec->tag;
        if (w.struct_spec && !w.struct_spec->tag.empty()) spec.spelling += " " + w.struct_spec->tag;
        if (first_base == nullptr) first_base = &w;
        // Reject duplicates and impossible pairs at the word that makes the combination invalid.
        bool bad = n_void > 1 || n_char > 1 || n_short > 1 || n_int > 1 || n_long > 2 || n_float > 1 ||
                   n_double > 1 || n_signed + n_unsigned > 1 ||
                   (n_void + n_char + n_float + n_double + (n_short + n_long > 0 ? 1 : 0) > 1) ||
                   (n_short > 0 && n_long > 0) ||
                   ((n_void + n_float + n_double) > 0 && (n_int + n_signed + n_unsigned) > 0) ||
                   (n_char > 0 && n_int > 0);
        if (bad) {
            if (n_long > 0 && n_double > 0) fail(w.range, "'long double' is not supported by glim", "use double");
            if (last_base != nullptr && last_base->word == w.word) fail(w.range, "duplicate '" + w.word + "'");
            fail(w.range, "cannot combine '" + w.word + "' with '" + (last_base ? last_base->word : w.word) + "'");
        }
        last_base = &w;
    }
    if (n_base == 0) {
        const TypeWord& w = words.back();
        fail(w.range, "type specifier missing after '" + w.word + "'", "C99 has no implicit int; write 'int'");
    }
    spec.range = {words.front().range.begin, words.back().range.end};
    bool is_unsigned = n_unsigned > 0;
    if (gl != nullptr) {
        spec.scalar = *gl;
    } else if (n_void) {
        spec.scalar = Scalar::void_;
    } else if (n_float) {
        spec.scalar = Scalar::float_;
    } else if (n_double) {
        spec.scalar = Scalar::double_;
    } else if (n_char) {
        spec.scalar = is_unsigned ? Scalar::uchar : n_signed ? Scalar::schar : Scalar::char_;
    } else if (n_short) {
        spec.scalar = is_unsigned ? Scalar::ushort : Scalar::short_;
    } else if (n_long == 2) {
        spec.scalar = is_unsigned ? Scalar::ulonglong : Scalar::longlong;
    } else if (n_long == 1) {
        spec.scalar = is_unsigned ? Scalar::ulong : Scalar::long_;
    } else {
        spec.scalar = is_unsigned ? Scalar::uint_ : Scalar::int_;
    }
    return spec;
}

}  // namespace glim::grammar
