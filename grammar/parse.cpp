// parse_program: the lexer pre-scan, then the X3 program rule in the one context type, then
// failures turned into diagnostics.
#include "grammar/parse.hpp"

#include <new>

#include "grammar/config.hpp"
#include "grammar/lexer.hpp"
#include "grammar/program.hpp"

namespace glim {

namespace {

using grammar::ParseState;
using grammar::TokenTable;

bool starts_with_semicolon(std::string_view which) { return which.starts_with("';'"); }

// "expected X": for a missing ';' the caret goes just after the previous token, as clang does;
// otherwise it underlines the token where X was expected (or the end of the input).
void report_expectation(const ParseState& st, const TokenTable& tokens, DiagnosticSink& sink) {
    std::string message = "expected " + st.failure_which;
    if (starts_with_semicolon(st.failure_which)) {
        std::uint32_t at = tokens.end_before(st.failure_where);
        if (at == 0) at = st.failure_where;
        sink.error({at, at}, std::move(message));
        return;
    }
    const grammar::Token* token = tokens.at_or_after(st.failure_where);
    if (token == nullptr) {
        std::uint32_t at = tokens.end_before(tokens.file_size);
        sink.error({at, at}, message + " at end of input");
        return;
    }
    std::string hint;
    if (token->kind == grammar::TokenKind::directive) {
        hint = "a preprocessor directive must start on its own line";
    }
    sink.error(token->range, std::move(message), std::move(hint));
}

}  // namespace

std::optional<ast::Program> parse_program(const SourceFile& file, DiagnosticSink& sink) {
    try {
        TokenTable tokens;
        if (!grammar::lex(file, sink, tokens, max_nesting_depth)) return std::nullopt;

        ParseState st;
        st.begin = file.text().data();
        st.end = st.begin + file.size();
        st.tokens = &tokens;
        st.max_depth = max_nesting_depth;

        ast::Program program;
        const char* first = st.begin;
        try {
            namespace x3 = boost::spirit::x3;
            bool ok = x3::phrase_parse(first, st.end, x3::with<grammar::state_tag>(std::ref(st))[grammar::program],
                                       grammar::skipper, program);
            if (st.failed) {
                report_expectation(st, tokens, sink);
                return std::nullopt;
            }
            if (!ok || first != st.end) {
                ParseState at = st;
                at.failure_where = st.offset(first);
                at.failure_which = "declaration or statement";
                report_expectation(at, tokens, sink);
                return std::nullopt;
            }
        } catch (const grammar::SyntaxError& e) {
            sink.error(e.range, e.message, e.hint);
            return std::nullopt;
        }
        return program;
    } catch (const std::bad_alloc&) {
        sink.error({0, 0}, "out of memory while parsing");
        return std::nullopt;
    }
}

}  // namespace glim
