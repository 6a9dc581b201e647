#pragma once
// Rules shared by the expression, statement and program grammars: names, types, literals.
// Rules are identified by their type, so every TU may hold its own copy of a rule object.

#include "grammar/ast.hpp"
#include "grammar/config.hpp"

namespace glim::grammar {

struct identifier_class;
struct type_spec_class;
struct type_name_class;
struct stars_class;
struct number_class;
struct char_literal_class;
struct string_literal_class;

using identifier_type = x3::rule<identifier_class, ast::Identifier>;
using type_spec_type = x3::rule<type_spec_class, ast::TypeSpec>;
using type_name_type = x3::rule<type_name_class, ast::TypeName>;
using stars_type = x3::rule<stars_class, std::uint8_t>;
using number_type = x3::rule<number_class, ast::Expression>;
using char_literal_type = x3::rule<char_literal_class, ast::CharLiteral>;
using string_literal_type = x3::rule<string_literal_class, ast::StringLiteral>;

inline const identifier_type identifier = "identifier";
inline const type_spec_type type_spec = "type name";
inline const type_name_type type_name = "type name";
inline const stars_type stars = "'*'";
inline const number_type number = "number";
inline const char_literal_type char_literal = "character literal";
inline const string_literal_type string_literal = "string literal";

BOOST_SPIRIT_DECLARE(identifier_type, type_spec_type, type_name_type, stars_type, number_type,
                     char_literal_type, string_literal_type)

}  // namespace glim::grammar
