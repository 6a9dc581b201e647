#pragma once
// The expression grammar: C precedence and associativity.

#include "grammar/ast.hpp"
#include "grammar/config.hpp"

namespace glim::grammar {

struct expression_class;
struct assignment_class;
using expression_type = x3::rule<expression_class, ast::Expression>;
using assignment_type = x3::rule<assignment_class, ast::Expression>;

/// A full expression, comma operator included.
inline const expression_type expression = "expression";
/// An assignment-expression: what a call argument or an initializer is (no top-level comma).
inline const assignment_type assignment = "expression";

BOOST_SPIRIT_DECLARE(expression_type, assignment_type)

}  // namespace glim::grammar
