#pragma once
// Parsing helpers for every *_def.hpp: state access, ranges, the nesting guard, tokens.

#include <string>

#include "grammar/config.hpp"

namespace glim::grammar {

template <class Context>
ParseState& state_of(const Context& ctx) {
    return x3::get<state_tag>(ctx).get();
}

/// The byte range of a matched raw[] iterator range.
template <class Context, class Range>
SourceRange range_of_raw(const Context& ctx, const Range& raw) {
    return state_of(ctx).range(raw.begin(), raw.end());
}

/// The offset just after what an action's subject matched (X3 1.74's _where begins there).
template <class Context>
std::uint32_t end_of_match(const Context& ctx) {
    return state_of(ctx).offset(x3::_where(ctx).begin());
}

/// ranged[p]: on success, sets the rule's attribute `range` to the text p matched (leading
/// whitespace excluded). Works for rules built by semantic actions, whose right-hand side X3
/// parses without an attribute (so on_success handlers would not see the node).
template <class Subject>
struct ranged_directive : x3::unary_parser<Subject, ranged_directive<Subject>> {
    using base_type = x3::unary_parser<Subject, ranged_directive<Subject>>;
    static const bool is_pass_through_unary = true;
    static const bool handles_container = Subject::handles_container;

    constexpr ranged_directive(const Subject& subject) : base_type(subject) {}

    template <class Iterator, class Context, class RContext, class Attribute>
    bool parse(Iterator& first, const Iterator& last, const Context& ctx, RContext& rctx, Attribute& attr) const {
        x3::skip_over(first, last, ctx);
        Iterator begin = first;
        if (!this->subject.parse(first, last, ctx, rctx, attr)) return false;
        // rctx is the enclosing rule's attribute (what _val() returns in its actions).
        if constexpr (requires { rctx.range = SourceRange{}; }) {
            rctx.range = state_of(ctx).range(begin, first);
        }
        return true;
    }
};

struct ranged_gen {
    template <class Subject>
    constexpr ranged_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](const Subject& s) const {
        return {x3::as_parser(s)};
    }
};
inline constexpr ranged_gen ranged{};

/// deep[p]: counts nesting through p and reports an error instead of recursing without bound.
template <class Subject>
struct deep_directive : x3::unary_parser<Subject, deep_directive<Subject>> {
    using base_type = x3::unary_parser<Subject, deep_directive<Subject>>;
    static const bool is_pass_through_unary = true;
    static const bool handles_container = Subject::handles_container;

    constexpr deep_directive(const Subject& subject) : base_type(subject) {}

    template <class Iterator, class Context, class RContext, class Attribute>
    bool parse(Iterator& first, const Iterator& last, const Context& ctx, RContext& rctx, Attribute& attr) const {
        ParseState& st = state_of(ctx);
        if (st.depth >= st.max_depth) {
            Iterator at = first;
            x3::skip_over(at, last, ctx);
            std::uint32_t offset = st.offset(at);
            throw SyntaxError{{offset, offset + (at != last ? 1u : 0u)},
                              "nesting too deep (more than " + std::to_string(st.max_depth) + " levels)",
                              "split the expression or statement into smaller parts"};
        }
        ++st.depth;
        struct Leave {
            ParseState& st;
            ~Leave() { --st.depth; }
        } leave{st};
        return this->subject.parse(first, last, ctx, rctx, attr);
    }
};

}  // namespace glim::grammar

namespace boost::spirit::x3 {
template <class Subject>
struct get_info<glim::grammar::deep_directive<Subject>> {
    using result_type = std::string;
    std::string operator()(const glim::grammar::deep_directive<Subject>& p) const { return what(p.subject); }
};
}  // namespace boost::spirit::x3

namespace glim::grammar {

struct deep_gen {
    template <class Subject>
    constexpr deep_directive<typename x3::extension::as_parser<Subject>::value_type> operator[](const Subject& s) const {
        return {x3::as_parser(s)};
    }
};
inline constexpr deep_gen deep{};

/// A whole preprocessor line, as delimited by the lexer (comments and continuations included).
struct directive_token_parser : x3::parser<directive_token_parser> {
    using attribute_type = boost::iterator_range<const char*>;
    static const bool has_attribute = true;

    template <class Iterator, class Context, class RContext, class Attribute>
    bool parse(Iterator& first, const Iterator& last, const Context& ctx, RContext&, Attribute& attr) const {
        x3::skip_over(first, last, ctx);
        if (first == last || *first != '#') return false;
        const ParseState& st = state_of(ctx);
        const Token* token = st.tokens->at_or_after(st.offset(first));
        if (token == nullptr || token->kind != TokenKind::directive || token->range.begin != st.offset(first)) return false;
        Iterator end = st.begin + token->range.end;
        x3::traits::move_to(first, end, attr);
        first = end;
        return true;
    }
};
inline constexpr directive_token_parser directive_token{};

using TextRange = boost::iterator_range<const char*>;

/// raw[p] with a concrete attribute type, so it can sit inside a sequence whose attribute a
/// semantic action reads.
template <class Tag, class Parser>
auto raw_as(const char* name, const Parser& p) {
    return x3::rule<Tag, TextRange>{name} = x3::raw[p];
}

/// A C identifier-shaped word (keywords included).
inline const auto word = x3::lexeme[(x3::ascii::alpha | x3::lit('_')) >> *(x3::ascii::alnum | x3::lit('_'))];

/// A keyword: the word itself, not the prefix of a longer identifier (`doubleValue`).
inline auto keyword(const char* text) {
    return x3::lexeme[x3::lit(text) >> !(x3::ascii::alnum | x3::lit('_'))];
}

/// One C punctuator, longest match first, so `<<=` is never read as `<` then `<=`.
inline const auto punctuator = x3::lexeme[
    x3::lit("<<=") | ">>=" | "<<" | ">>" | "<=" | ">=" | "==" | "!=" | "&&" | "||" | "+=" | "-=" | "*=" |
    "/=" | "%=" | "&=" | "|=" | "^=" | "++" | "--" | "->" | x3::char_("-+*/%<>=!&|^~?:.")];

}  // namespace glim::grammar
