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

/// Preprocesses and parses a whole script (its own headers are read from file.folder()). On an
/// error reports it (with notes) to `sink` and returns nullopt; it stops at the first error.
/// Never throws for any input. The program's ranges index program.unit, the preprocessor's
/// translation unit: run it with that file, and format the sink's diagnostics with `file`
/// (the sink has been given the map between the two).
std::optional<ast::Program> parse_program(const SourceFile& file, DiagnosticSink& sink);

}  // namespace glim
