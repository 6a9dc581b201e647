#pragma once
// Parser-internal attribute structs and their Fusion adaptations. The AST itself is built by
// semantic actions (so that every node gets its range), which keeps this file small.

#include <boost/fusion/include/adapt_struct.hpp>

#include "grammar/ast.hpp"

namespace glim::grammar {

/// An operator token: its text and where it is.
struct OpToken {
    std::string text;
    SourceRange range;
};

/// One `op operand` step of a binary-operator chain, folded by precedence afterwards.
struct BinaryTail {
    OpToken op;
    ast::Expression operand;
};

}  // namespace glim::grammar

BOOST_FUSION_ADAPT_STRUCT(glim::grammar::BinaryTail, op, operand)
