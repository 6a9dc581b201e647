#pragma once
// State shared by all rules of one parse, reached through the X3 context (state_tag).

#include <cstdint>
#include <string>

#include "grammar/lexer.hpp"
#include "grammar/source.hpp"

namespace glim::grammar {

struct state_tag;

/// Thrown by semantic actions and guards for errors that are not a failed expectation
/// (a bad literal, an unsupported keyword, nesting too deep). parse.cpp reports it.
struct SyntaxError {
    SourceRange range;
    std::string message;
    std::string hint = {};
};

struct ParseState {
    const char* begin = nullptr;  ///< start of the file text: offsets are relative to it
    const char* end = nullptr;
    const TokenTable* tokens = nullptr;
    unsigned depth = 0;
    unsigned max_depth = 256;
    /// Operator nodes in the current full expression. Binary chains, postfix chains and comma
    /// lists build trees taller than their syntactic nesting, so their size is bounded too:
    /// later phases (and the AST's destructor) recurse over the tree.
    unsigned expression_nodes = 0;
    unsigned max_expression_nodes = 1024;

    /// The first failed expectation, recorded by the program rule's on_error handler.
    bool failed = false;
    std::uint32_t failure_where = 0;
    std::string failure_which;

    std::uint32_t offset(const char* it) const { return static_cast<std::uint32_t>(it - begin); }
    SourceRange range(const char* first, const char* last) const { return {offset(first), offset(last)}; }
};

}  // namespace glim::grammar
