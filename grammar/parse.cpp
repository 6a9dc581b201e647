// parse_program: the preprocessor, the lexer pre-scan, then the X3 program rule in the one
// context type, then failures turned into diagnostics.
#include "grammar/parse.hpp"

#include <algorithm>
#include <new>

#include "grammar/config.hpp"
#include "grammar/lexer.hpp"
#include "grammar/preprocessor.hpp"
#include "grammar/program.hpp"
#include "grammar/source_map.hpp"
#include "grammar/type_words.hpp"

namespace glim {

namespace {

using grammar::ParseState;
using grammar::TokenTable;

// The diagnostics of a syntax error, and the offset that decides whether it or an earlier
// bracket imbalance is reported.
struct PendingError {
    std::vector<Diagnostic> diagnostics;
    std::uint32_t at = 0;
};

std::string_view spelling(const grammar::Token& token, std::string_view text) {
    return text.substr(token.range.begin, token.range.end - token.range.begin);
}

// `vec3 v;` parses as the expression `vec3` followed by a stray word. When a statement is a
// single unknown word followed by another word, the first one was meant as a type (clang:
// "unknown type name").
const grammar::Token* unknown_type_name(std::uint32_t where, const TokenTable& tokens, std::string_view text) {
    const grammar::Token* next = tokens.at_or_after(where);
    if (next == nullptr || next->kind != grammar::TokenKind::word || next == tokens.tokens.data()) return nullptr;
    const grammar::Token* word = next - 1;
    if (word->kind != grammar::TokenKind::word || grammar::is_reserved_word(spelling(*word, text))) return nullptr;
    if (word != tokens.tokens.data()) {
        const grammar::Token* before = word - 1;
        std::string_view b = spelling(*before, text);
        bool starts_statement = before->kind == grammar::TokenKind::directive ||
                                (before->kind == grammar::TokenKind::punct &&
                                 (b == ";" || b == "{" || b == "}" || b == ")" || b == "("));
        if (!starts_statement) return nullptr;
    }
    return word;
}

// The preprocessor line containing offset, if any (a #define value is parsed inside one).
const grammar::Token* directive_containing(std::uint32_t offset, const TokenTable& tokens) {
    auto it = std::upper_bound(tokens.tokens.begin(), tokens.tokens.end(), offset,
                               [](std::uint32_t off, const grammar::Token& t) { return off < t.range.begin; });
    if (it == tokens.tokens.begin()) return nullptr;
    const grammar::Token& t = *std::prev(it);
    return t.kind == grammar::TokenKind::directive && offset > t.range.begin && offset <= t.range.end ? &t : nullptr;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

// "expected X": for a missing ';' the caret goes just after the previous token, as clang does;
// otherwise it underlines the token where X was expected (or marks the end of the input).
PendingError expectation_error(std::uint32_t where, const std::string& which, const TokenTable& tokens,
                               std::string_view text) {
    PendingError pending;
    std::string message = "expected " + which;
    if (const grammar::Token* line = directive_containing(where, tokens)) {
        // Inside a #define value: the lexer's tokens do not go inside the line, so point at the
        // character, or just after the last one at the end of the line.
        std::uint32_t p = where;
        while (p < line->range.end && is_blank(text[p])) ++p;
        if (p >= line->range.end) {
            std::uint32_t q = line->range.end;
            while (q > line->range.begin && is_blank(text[q - 1])) --q;
            pending.diagnostics.push_back({Severity::error, {q, q}, message + " at end of the #define line", ""});
        } else {
            pending.diagnostics.push_back({Severity::error, {p, p + 1}, std::move(message), ""});
        }
        pending.at = p;
        return pending;
    }
    if (which.starts_with("';' after expression") || which.starts_with("';' in 'for'")) {
        if (const grammar::Token* word = unknown_type_name(where, tokens, text)) {
            pending.diagnostics.push_back(
                {Severity::error, word->range, "unknown type name '" + std::string(spelling(*word, text)) + "'",
                 "glim knows the C arithmetic types, the GL typedefs (GLfloat, GLint, ...), structs, enums "
                 "and the script's typedefs declared before their use"});
            pending.at = word->range.begin;
            return pending;
        }
    }
    if (which.starts_with("';'")) {
        std::uint32_t at = tokens.end_before(where);
        if (at == 0) at = where;
        pending.diagnostics.push_back({Severity::error, {at, at}, std::move(message), ""});
        pending.at = where;
        return pending;
    }
    const grammar::Token* token = tokens.at_or_after(where);
    if (token == nullptr) {
        std::uint32_t at = tokens.end_before(tokens.file_size);
        pending.diagnostics.push_back({Severity::error, {at, at}, message + " at end of input", ""});
        pending.at = tokens.file_size;
    } else {
        std::string hint;
        if (token->kind == grammar::TokenKind::directive) hint = "a preprocessor line cannot appear inside a declaration, statement or expression";
        if (which == "variable name" && spelling(*token, text) == "(" && token != tokens.tokens.data() &&
            grammar::is_type_word(spelling(*(token - 1), text))) {
            hint = "C has no function-style casts: write (" + std::string(spelling(*(token - 1), text)) + ")x";
        }
        const grammar::Token* after = token + 1 < tokens.tokens.data() + tokens.tokens.size() ? token + 1 : nullptr;
        if (which == "expression" && token->kind == grammar::TokenKind::word &&
            grammar::is_type_word(spelling(*token, text)) && after != nullptr && spelling(*after, text) == "(") {
            hint = "C has no function-style casts: write (" + std::string(spelling(*token, text)) + ")x";
        }
        pending.diagnostics.push_back({Severity::error, token->range, std::move(message), std::move(hint)});
        pending.at = token->range.begin;
    }
    // A missing closer: point at the bracket it should match, as clang's "to match this" note.
    static constexpr std::pair<std::string_view, char> closers[] = {{"')'", '('}, {"']'", '['}, {"'}'", '{'}};
    for (const auto& [name, open] : closers) {
        if (which != name) continue;
        if (const grammar::Bracket* b = tokens.enclosing(open, where)) {
            pending.diagnostics.push_back(
                {Severity::note, {b->open_at, b->open_at + 1}, std::string("to match this '") + open + "'", ""});
        }
    }
    return pending;
}

// `N(3)` where N is an object-like macro: the parser sees the macro's value followed by '(',
// and the user needs to hear why.
void hint_object_like_call(PendingError& error, std::uint32_t where, const TokenTable& tokens, std::string_view text,
                           const SourceMap& map) {
    const grammar::Token* paren = tokens.at_or_after(where);
    if (error.diagnostics.empty() || !error.diagnostics.front().hint.empty() || paren == nullptr ||
        paren == tokens.tokens.data() || spelling(*paren, text) != "(")
        return;
    const Origin o = map.origin_of((paren - 1)->range.begin);
    if (o.expansion == 0 || o.expansion > map.expansions.size()) return;
    const Expansion& x = map.expansions[o.expansion - 1];
    if (x.function_like || map.origin_of(paren->range.begin).expansion != x.call.expansion) return;
    const std::string& name = map.macro_names[x.macro];
    error.diagnostics.front().hint = "'" + name + "' is a macro without parameters (#define " + name +
                                     " ...): the parentheses after it are not its arguments";
}

void report(const PendingError& error, const TokenTable& tokens, DiagnosticSink& sink) {
    bool brackets_first = !tokens.bracket_errors.empty() && tokens.bracket_error_at <= error.at;
    for (const Diagnostic& d : brackets_first ? tokens.bracket_errors : error.diagnostics) sink.report(d);
}

}  // namespace

std::optional<ast::Program> parse_program(const SourceFile& script, DiagnosticSink& sink) {
    try {
        // The preprocessor first. From then on every range indexes its translation unit, and the
        // sink takes each diagnostic back to the text it was spelled in.
        sink.set_source_map(nullptr);
        std::optional<grammar::Preprocessed> pp = grammar::preprocess(script, script.folder(), sink);
        if (!pp) return std::nullopt;
        sink.set_source_map(pp->map);
        // The unit keeps the script's folder: files the script names (glimDrawGLTF) are found from it.
        auto made = std::make_shared<SourceFile>(script.name(), std::move(pp->text), pp->map);
        made->set_folder(script.folder());
        std::shared_ptr<const SourceFile> unit = std::move(made);
        const SourceFile& file = *unit;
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
                PendingError error = expectation_error(st.failure_where, st.failure_which, tokens, file.text());
                hint_object_like_call(error, st.failure_where, tokens, file.text(), *pp->map);
                report(error, tokens, sink);
                return std::nullopt;
            }
            if (!ok || first != st.end) {
                report(expectation_error(st.offset(first), "declaration or statement", tokens, file.text()), tokens, sink);
                return std::nullopt;
            }
        } catch (const grammar::SyntaxError& e) {
            PendingError error;
            error.diagnostics.push_back({Severity::error, e.range, e.message, e.hint});
            error.at = e.range.begin;
            report(error, tokens, sink);
            return std::nullopt;
        }
        if (!tokens.bracket_errors.empty()) {
            // Unreachable for a successful parse (the grammar balances brackets), kept as a guard.
            for (const Diagnostic& d : tokens.bracket_errors) sink.report(d);
            return std::nullopt;
        }
        program.unit = std::move(unit);
        return program;
    } catch (const std::bad_alloc&) {
        sink.error({0, 0}, "out of memory while parsing");
        return std::nullopt;
    }
}

}  // namespace glim
