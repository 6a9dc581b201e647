#pragma once
// The top level: preprocessor lines, function definitions and prototypes, global
// declarations and (glim's extension) top-level statements.

#include "grammar/ast.hpp"
#include "grammar/config.hpp"

namespace glim::grammar {

struct program_class;
using program_type = x3::rule<program_class, ast::Program>;
inline const program_type program = "program";

BOOST_SPIRIT_DECLARE(program_type)

}  // namespace glim::grammar
