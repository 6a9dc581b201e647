#pragma once
// A readable S-expression dump of the AST, for golden tests and debugging.

#include <string>

#include "grammar/ast.hpp"

namespace glim::ast {

/// One top-level item per line group, nested nodes indented by two spaces, e.g.
///   (function void f ((param float* p))
///     (block
///       (expr (assign = (index p 0) (binary + 1 2)))))
std::string print_program(const Program& program);
/// A single-line dump: (binary + a (binary * b c))
std::string print_expression(const Expression& expr);
std::string print_statement(const Statement& stmt);

}  // namespace glim::ast
