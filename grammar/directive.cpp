#include "grammar/directive.hpp"

#include <string>
#include <string_view>

#include "grammar/type_words.hpp"

namespace glim::grammar {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
bool is_ident_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Skips blanks and /* */ comments on the directive line.
const char* skip_blanks(const char* p, const char* last) {
    for (;;) {
        while (p < last && is_blank(*p)) ++p;
        if (last - p >= 2 && p[0] == '/' && p[1] == '*') {
            std::string_view rest(p + 2, static_cast<std::size_t>(last - p - 2));
            std::size_t close = rest.find("*/");
            p = close == std::string_view::npos ? last : p + 2 + close + 2;
        } else {
            return p;
        }
    }
}

// The headers whose declarations glim builds in (GL, GLU, GLUT and the C library); a
// quoted #include of any other file is the script's own header, which glim cannot read yet.
bool is_built_in_header(std::string_view h) {
    static constexpr std::string_view built_in[] = {
        "GL/gl.h",    "GL/glu.h",  "GL/glut.h",   "GL/freeglut.h", "GL/freeglut_std.h", "GL/freeglut_ext.h",
        "GL/glext.h", "GLUT/glut.h", "OpenGL/gl.h", "OpenGL/glu.h", "stdio.h", "stdlib.h", "string.h",
        "math.h",     "time.h",    "stdbool.h",   "stddef.h",      "stdint.h",          "limits.h",
        "float.h",    "ctype.h",   "assert.h"};
    for (std::string_view b : built_in)
        if (h == b) return true;
    return false;
}

// True if only blanks and comments remain.
bool at_end(const char* p, const char* last) {
    p = skip_blanks(p, last);
    return p >= last || (last - p >= 2 && p[0] == '/' && p[1] == '/');
}

}  // namespace

ast::TopLevel parse_directive(ParseState& st, const char* first, const char* last,
                              const ParseExpressionFn& parse_expression) {
    SourceRange whole = st.range(first, last);
    const char* p = skip_blanks(first + 1, last);  // past '#'
    const char* name_begin = p;
    while (p < last && is_ident_char(*p)) ++p;
    std::string_view name(name_begin, static_cast<std::size_t>(p - name_begin));
    SourceRange name_range = st.range(first, p);

    if (name.empty()) {
        if (at_end(p, last)) return ast::TopLevel(ast::Pragma{"", whole});  // the null directive "#"
        throw SyntaxError{st.range(p, p + 1), "invalid preprocessor directive",
                          "glim understands #include, #define and #pragma"};
    }
    if (name == "include") {
        p = skip_blanks(p, last);
        char close = p < last && *p == '<' ? '>' : p < last && *p == '"' ? '"' : '\0';
        if (close == '\0') {
            throw SyntaxError{p < last ? st.range(p, p + 1) : st.range(last, last),
                              "#include expects \"FILENAME\" or <FILENAME>"};
        }
        const char* header_begin = p + 1;
        const char* header_end = header_begin;
        while (header_end < last && *header_end != close) ++header_end;
        if (header_end >= last) {
            throw SyntaxError{st.range(p, p + 1), std::string("missing terminating ") + close + " in #include"};
        }
        const std::string header(header_begin, header_end);
        if (close == '"' && !is_built_in_header(header)) {
            throw SyntaxError{st.range(p, header_end + 1),
                              "glim does not read a script's own headers yet: \"" + header + "\"",
                              "paste what the script needs from it into the script"};
        }
        return ast::TopLevel(ast::Include{header, close == '>', whole});
    }
    if (name == "define") {
        p = skip_blanks(p, last);
        const char* macro_begin = p;
        while (p < last && is_ident_char(*p)) ++p;
        std::string_view macro(macro_begin, static_cast<std::size_t>(p - macro_begin));
        SourceRange macro_range = st.range(macro_begin, p);
        if (macro.empty() || (macro[0] >= '0' && macro[0] <= '9')) {
            throw SyntaxError{macro.empty() ? st.range(p, p) : macro_range, "macro name must be an identifier"};
        }
        if (is_reserved_word(macro)) {
            throw SyntaxError{macro_range, "cannot #define '" + std::string(macro) + "': it is a keyword or type name"};
        }
        if (p < last && *p == '(') {
            throw SyntaxError{st.range(macro_begin, p + 1), "function-like macros are not supported by glim",
                              "write a function instead; #define only names a constant"};
        }
        ast::Define define;
        define.name = ast::Identifier{std::string(macro), macro_range};
        define.range = whole;
        if (at_end(p, last)) return ast::TopLevel(std::move(define));
        const char* value_begin = skip_blanks(p, last);
        ast::Expression value;
        auto [ok, stop] = parse_expression(value_begin, last, value);
        if (!ok) {
            throw SyntaxError{st.range(value_begin, value_begin + 1),
                              "the value of #define " + std::string(macro) + " is not an expression",
                              "glim's #define names a constant expression, it does not substitute text"};
        }
        if (!at_end(stop, last)) {
            throw SyntaxError{st.range(stop, stop + 1), "extra tokens after the value of #define " + std::string(macro),
                              "glim's #define names a constant expression, it does not substitute text"};
        }
        define.value = std::move(value);
        return ast::TopLevel(std::move(define));
    }
    if (name == "pragma") {
        const char* text = skip_blanks(p, last);
        return ast::TopLevel(ast::Pragma{std::string(text, last), whole});
    }
    if (name == "if" || name == "ifdef" || name == "ifndef" || name == "elif" || name == "else" || name == "endif") {
        throw SyntaxError{name_range, "preprocessor conditionals (#" + std::string(name) + ") are not supported by glim",
                          "GL, GLU, GLUT and math.h are built in, so no #if/#ifdef block is needed; remove it"};
    }
    throw SyntaxError{name_range, "unsupported preprocessor directive '#" + std::string(name) + "'",
                      "glim understands #include, #define and #pragma"};
}

}  // namespace glim::grammar
