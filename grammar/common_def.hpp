#pragma once
// Definitions of the shared rules; included only by common.cpp.

#include <algorithm>
#include <optional>
#include <string>

#include "grammar/ast.hpp"
#include "grammar/ast_adapted.hpp"
#include "grammar/common.hpp"
#include "grammar/parser_support.hpp"
#include "grammar/literals.hpp"
#include "grammar/type_words.hpp"

namespace glim::grammar {

// -----------------------------------------------------------------------------------------
// Rule definitions

struct SpecWordAttr {
    std::string word;
    SourceRange range;
};
struct spec_word_class {};
const x3::rule<spec_word_class, SpecWordAttr> spec_word = "type name";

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

inline auto make_spec_word = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    std::string_view text(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin()));
    if (!is_type_word(text)) {
        x3::_pass(ctx) = false;
        return;
    }
    x3::_val(ctx) = SpecWordAttr{std::string(text), range_of_raw(ctx, raw)};
};

inline auto resolve_spec = [](auto& ctx) {
    const std::vector<SpecWordAttr>& words = x3::_attr(ctx);
    std::vector<TypeWord> tw;
    for (const auto& w : words) tw.push_back({w.word, w.range});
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
const auto type_spec_def = (+spec_word)[actions::resolve_spec];
const auto stars_def = x3::eps[actions::zero_stars] >> *x3::lit('*')[actions::add_star];
const auto type_name_def = ranged[(type_spec >> stars)[actions::make_type_name]];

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

BOOST_SPIRIT_DEFINE(identifier, spec_word, string_piece, type_spec, stars, type_name, number,
                    char_literal, string_literal)

struct identifier_class {};
struct type_spec_class {};
struct type_name_class {};
struct stars_class {};
struct number_class {};
struct char_literal_class {};
struct string_literal_class {};

}  // namespace glim::grammar
