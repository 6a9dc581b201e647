#pragma once
// The Spirit-free entry point of the grammar.

#include <optional>

#include "grammar/ast.hpp"
#include "grammar/diagnostics.hpp"
#include "grammar/source.hpp"

namespace glim {

/// Nesting limit for parentheses, brackets, braces, unary operators and statements; deeper
/// input is reported as an error instead of exhausting the stack.
inline constexpr unsigned max_nesting_depth = 256;

/// Parses a whole script. On a syntax error reports it (with notes) to `sink` and returns
/// nullopt; the parser stops at the first error. Never throws for any input.
std::optional<ast::Program> parse_program(const SourceFile& file, DiagnosticSink& sink);

}  // namespace glim
