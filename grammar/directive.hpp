#pragma once
// Preprocessor lines: #include (recorded), #define NAME [constant-expression], #pragma
// (recorded), and clear errors for everything else (glim has no preprocessor).

#include <functional>
#include <utility>

#include "grammar/ast.hpp"
#include "grammar/parse_state.hpp"

namespace glim::grammar {

/// Parses an expression over [first, last); returns success and where parsing stopped.
using ParseExpressionFn = std::function<std::pair<bool, const char*>(const char*, const char*, ast::Expression&)>;

/// Takes apart one directive line [first, last) (from '#' to the end of the line). Throws
/// SyntaxError for unsupported or malformed directives.
ast::TopLevel parse_directive(ParseState& state, const char* first, const char* last,
                              const ParseExpressionFn& parse_expression);

}  // namespace glim::grammar
