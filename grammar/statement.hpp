#pragma once
// The statement grammar: blocks, control flow, declarations.

#include "grammar/ast.hpp"
#include "grammar/config.hpp"

namespace glim::grammar {

struct statement_class;
struct block_class;
struct declaration_class;
using statement_type = x3::rule<statement_class, ast::Statement>;
using block_type = x3::rule<block_class, ast::Block>;
using declaration_type = x3::rule<declaration_class, ast::Declaration>;

inline const statement_type statement = "statement";
inline const block_type block = "'{'";
inline const declaration_type declaration = "declaration";

BOOST_SPIRIT_DECLARE(statement_type, block_type, declaration_type)

}  // namespace glim::grammar
