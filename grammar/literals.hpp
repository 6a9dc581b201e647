#pragma once
// C literal conversion (no Spirit here): numbers, characters, strings with escapes.
// Every function throws SyntaxError for an invalid literal.

#include <string>
#include <string_view>

#include "grammar/ast.hpp"

namespace glim::grammar {

/// A C preprocessing number to an IntLiteral or FloatLiteral, with C99's type rules for
/// integer literals (6.4.4.1) on LP64: 2147483648 is long, 0x80000000 is unsigned int.
ast::Expression parse_number_literal(std::string_view text, SourceRange range);
/// 'x' with quotes; the value of a plain (signed) char.
ast::CharLiteral parse_char_literal(std::string_view text, SourceRange range);
/// "..." with quotes, to its bytes.
std::string parse_string_piece(std::string_view text, SourceRange range);

}  // namespace glim::grammar
