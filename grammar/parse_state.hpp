#pragma once
// State shared by all rules of one parse, reached through the X3 context (state_tag).

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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

    /// The script's typedef names in scope, each with the block depth it was declared at: a
    /// declaration's first word that is one of them is its type (C's typedef-name).
    std::vector<std::pair<std::string, unsigned>> typedef_names;
    unsigned block_depth = 0;
    /// Whether the type specifier being parsed already has its base type, after which a
    /// typedef name is the declarator's name (`typedef int T; { float T; }`).
    bool spec_has_base = false;

    bool is_typedef_name(std::string_view word) const {
        for (const auto& [name, depth] : typedef_names)
            if (name == word) return true;
        return false;
    }
    void leave_block() {
        --block_depth;
        while (!typedef_names.empty() && typedef_names.back().second > block_depth) typedef_names.pop_back();
    }

    /// The first failed expectation, recorded by the program rule's on_error handler.
    bool failed = false;
    std::uint32_t failure_where = 0;
    std::string failure_which;

    std::uint32_t offset(const char* it) const { return static_cast<std::uint32_t>(it - begin); }
    SourceRange range(const char* first, const char* last) const { return {offset(first), offset(last)}; }
};

}  // namespace glim::grammar
