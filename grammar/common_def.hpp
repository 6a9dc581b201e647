#pragma once
// Definitions of the shared rules; included only by common.cpp.

#include <algorithm>
#include <optional>
#include <string>

#include "grammar/ast.hpp"
#include "grammar/ast_adapted.hpp"
#include "grammar/common.hpp"
#include "grammar/expression.hpp"
#include "grammar/statement.hpp"
#include "grammar/parser_support.hpp"
#include "grammar/literals.hpp"
#include "grammar/type_words.hpp"

namespace glim::grammar {

// -----------------------------------------------------------------------------------------
// Rule definitions

struct SpecWordAttr {
    std::string word;
    SourceRange range;
    std::shared_ptr<const ast::EnumSpec> enum_spec;  // for the word "enum"
    std::shared_ptr<const ast::StructSpec> struct_spec = nullptr;  // for "struct" and "union"
};
struct spec_word_class {};
struct spec_item_class {};
struct enum_spec_class {};
struct enumerator_class {};
struct enum_close_class {};
struct struct_spec_class {};
struct struct_close_class {};
struct struct_keyword_class {};
const x3::rule<spec_word_class, SpecWordAttr> spec_word = "type name";
const x3::rule<spec_item_class, SpecWordAttr> spec_item = "type name";
const x3::rule<enum_spec_class, ast::EnumSpec> enum_spec = "enum specifier";
const x3::rule<enumerator_class, ast::Enumerator> enumerator = "enumerator";
const x3::rule<enum_close_class> enum_close = "'}'";
const x3::rule<struct_spec_class, ast::StructSpec> struct_spec = "struct specifier";
const x3::rule<struct_close_class> struct_close = "'}'";
const x3::rule<struct_keyword_class, bool> struct_keyword = "'struct'";

namespace actions {

inline auto make_identifier = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    std::string_view text(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin()));
    if (is_reserved_word(text)) {
        x3::_pass(ctx) = false;
        return;
    }
    auto& id = x3::_val(ctx);
    id.name = std::string(text);
    id.range = range_of_raw(ctx, raw);
};

// A script's typedef name is a type word only where the specifiers have no base type yet:
// in `typedef int T; void f(void) { float T; }` the second T is a variable's name.
inline auto make_spec_word = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    std::string_view text(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin()));
    ParseState& st = state_of(ctx);
    if (is_type_word(text)) {
        if (is_base_type_word(text)) st.spec_has_base = true;
    } else if (!st.spec_has_base && st.is_typedef_name(text)) {
        st.spec_has_base = true;
    } else {
        x3::_pass(ctx) = false;
        return;
    }
    x3::_val(ctx) = SpecWordAttr{std::string(text), range_of_raw(ctx, raw), nullptr};
};

inline auto begin_spec = [](auto& ctx) { state_of(ctx).spec_has_base = false; };

inline auto make_enum_word = [](auto& ctx) {
    auto e = std::make_shared<ast::EnumSpec>(std::move(x3::_attr(ctx)));
    // An enumerator's value may hold a cast, whose specifiers reset the flag: set it again.
    state_of(ctx).spec_has_base = true;
    x3::_val(ctx) = SpecWordAttr{"enum", e->range, std::move(e)};
};

inline auto make_struct_word = [](auto& ctx) {
    auto e = std::make_shared<ast::StructSpec>(std::move(x3::_attr(ctx)));
    // The members' specifiers reset the flag: the struct is this specifier's base type.
    state_of(ctx).spec_has_base = true;
    SpecWordAttr w{e->is_union ? "union" : "struct", e->range, nullptr};
    w.struct_spec = std::move(e);
    x3::_val(ctx) = std::move(w);
};
inline auto set_struct_keyword = [](auto& ctx) { x3::_val(ctx).is_union = x3::_attr(ctx); };
inline auto set_struct_body = [](auto& ctx) { x3::_val(ctx).has_body = true; };
inline auto push_member = [](auto& ctx) { x3::_val(ctx).members.push_back(std::move(x3::_attr(ctx))); };

inline auto set_enum_tag = [](auto& ctx) {
    x3::_val(ctx).tag = std::move(x3::_attr(ctx).name);
    x3::_val(ctx).tag_range = x3::_attr(ctx).range;
};
inline auto set_enum_body = [](auto& ctx) { x3::_val(ctx).has_body = true; };
inline auto push_enumerator = [](auto& ctx) { x3::_val(ctx).enumerators.push_back(std::move(x3::_attr(ctx))); };
inline auto set_enumerator_name = [](auto& ctx) { x3::_val(ctx).name = std::move(x3::_attr(ctx)); };
inline auto set_enumerator_value = [](auto& ctx) { x3::_val(ctx).value = std::move(x3::_attr(ctx)); };

inline auto resolve_spec = [](auto& ctx) {
    const std::vector<SpecWordAttr>& words = x3::_attr(ctx);
    std::vector<TypeWord> tw;
    for (const auto& w : words) tw.push_back({w.word, w.range, w.enum_spec, w.struct_spec});
    x3::_val(ctx) = resolve_type_words(tw);
};

inline auto zero_stars = [](auto& ctx) { x3::_val(ctx) = 0; };
inline auto add_star = [](auto& ctx) {
    auto& n = x3::_val(ctx);
    if (n == 255) {
        throw SyntaxError{{end_of_match(ctx) - 1, end_of_match(ctx)}, "too many '*' in a declarator"};
    }
    ++n;
};

inline auto make_type_name = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    auto& val = x3::_val(ctx);
    val.spec = std::move(boost::fusion::at_c<0>(attr));
    val.pointer_depth = boost::fusion::at_c<1>(attr);
};

inline auto set_function_params = [](auto& ctx) {
    auto& val = x3::_val(ctx);
    val.function_pointer = true;
    if (auto& params = x3::_attr(ctx)) val.function_params = std::move(*params);
    // `(void)` declares no parameters.
    if (val.function_params.size() == 1 && val.function_params[0].spec.scalar == ast::Scalar::void_ &&
        val.function_params[0].pointer_depth == 0 && val.function_params[0].spec.typedef_name.empty() &&
        !val.function_params[0].function_pointer)
        val.function_params.clear();
};

inline auto make_number = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    x3::_val(ctx) = parse_number_literal(std::string_view(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin())),
                                         range_of_raw(ctx, raw));
};

inline auto make_char = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    x3::_val(ctx) = parse_char_literal(std::string_view(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin())),
                                       range_of_raw(ctx, raw));
};

inline auto make_string = [](auto& ctx) {
    auto& val = x3::_val(ctx);
    const auto& pieces = x3::_attr(ctx);
    val.value.clear();
    for (const auto& raw : pieces) {
        std::string_view text(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin()));
        val.value += parse_string_piece(text, range_of_raw(ctx, raw));
    }
    val.range = {range_of_raw(ctx, pieces.front()).begin, range_of_raw(ctx, pieces.back()).end};
};

}  // namespace actions

const auto identifier_def = x3::raw[word][actions::make_identifier];
const auto spec_word_def = x3::raw[word][actions::make_spec_word];
const auto enumerator_def = identifier[actions::set_enumerator_name] >>
                            -(x3::lit('=') > assignment[actions::set_enumerator_value]);
const auto enum_close_def = x3::lit('}');
// `enum tag`, `enum tag { A, B = 2, }`, `enum { A, B }`.
const auto enum_spec_def = ranged[keyword("enum") >> -identifier[actions::set_enum_tag] >>
                                  -((x3::lit('{') > (enumerator[actions::push_enumerator] % ',') >> -x3::lit(',') >
                                     enum_close)[actions::set_enum_body])];
const auto struct_close_def = x3::lit('}');
const auto struct_keyword_def = keyword("struct") >> x3::attr(false) | keyword("union") >> x3::attr(true);
// `struct tag`, `struct tag { members }`, `struct { members }`; a member is a declaration.
const auto struct_spec_def = ranged[struct_keyword[actions::set_struct_keyword] >> -identifier[actions::set_enum_tag] >>
                                    -((x3::lit('{') > *((!x3::lit('}')) > declaration[actions::push_member]) >
                                       struct_close)[actions::set_struct_body])];
const auto spec_item_def = struct_spec[actions::make_struct_word] | enum_spec[actions::make_enum_word] | spec_word[([](auto& ctx) {
                               x3::_val(ctx) = std::move(x3::_attr(ctx));
                           })];
const auto type_spec_def = (x3::eps[actions::begin_spec] >> +spec_item)[actions::resolve_spec];
const auto stars_def = x3::eps[actions::zero_stars] >> *x3::lit('*')[actions::add_star];
// `(*)(int, float)` after a type: the abstract declarator of a pointer to a function (C99
// 6.7.6), as callbacks are cast for gluQuadricCallback and gluTessCallback.
const auto function_pointer_suffix =
    x3::lit('(') >> x3::lit('*') >> x3::lit(')') >> x3::lit('(') >> -(type_name % ',') >> x3::lit(')');
const auto type_name_def =
    ranged[(type_spec >> stars)[actions::make_type_name] >> -function_pointer_suffix[actions::set_function_params]];

// A C "preprocessing number": anything that starts like a number and continues with letters,
// digits, '.', or a sign after an exponent letter; parse_number_literal judges it.
const auto number_def = x3::raw[x3::lexeme[
    (x3::ascii::digit | (x3::lit('.') >> &x3::ascii::digit)) >>
    *((x3::char_("eEpP") >> x3::char_("+-")) | x3::ascii::alnum | x3::char_("_."))]][actions::make_number];

const auto char_literal_def = x3::raw[x3::lexeme[
    x3::lit('\'') >> *((x3::lit('\\') >> x3::char_) | (x3::char_ - x3::char_("'\r\n"))) >> x3::lit('\'')]]
    [actions::make_char];

struct string_piece_class {};
const x3::rule<string_piece_class, boost::iterator_range<const char*>> string_piece = "string literal";
const auto string_piece_def = x3::raw[x3::lexeme[
    x3::lit('"') >> *((x3::lit('\\') >> x3::char_) | (x3::char_ - x3::char_("\"\r\n"))) >> x3::lit('"')]];
const auto string_literal_def = (+string_piece)[actions::make_string];

BOOST_SPIRIT_DEFINE(identifier, spec_word, spec_item, enum_spec, enumerator, enum_close, struct_spec, struct_close,
                    struct_keyword, string_piece, type_spec, stars, type_name, number,
                    char_literal, string_literal)

struct identifier_class {};
struct type_spec_class {};
struct type_name_class {};
struct stars_class {};
struct number_class {};
struct char_literal_class {};
struct string_literal_class {};

}  // namespace glim::grammar
