// The resolver: turns the AST into the resolved node tree (nodes.hpp). It binds
// every name to a frame slot, a global address, a function or a builtin, gives
// every expression its C type, inserts C's implicit conversions as nodes, folds
// constant expressions and checks everything that can be checked before running.
#pragma once

#include <memory>
#include <vector>

#include "grammar/ast.hpp"
#include "grammar/diagnostics.hpp"
#include "interpreter/nodes.hpp"
#include "interpreter/run.hpp"

namespace glim::interp {

struct ResolvedProgram {
    NodeArena arena;
    std::vector<std::unique_ptr<Function>> functions;
    std::vector<std::unique_ptr<Record>> records;  // the script's structs, which Types point to

    /// Global and static initializers and top-level statements, in source order.
    struct Item {
        const Stmt* stmt;
        bool is_initializer;
    };
    std::vector<Item> prelude;
    std::uint32_t global_cells = 0;
    std::uint32_t script_frame_cells = 0;  // locals of the top-level statements
    bool has_top_level_statements = false;

    const Function* main = nullptr;
    const Function* init = nullptr;
    const Function* display = nullptr;
    /// main's argv[0]: the script's file name (main runs with argc = 1).
    std::string argv0;
    /// The char arrays of string literals and of argv[0], written into global memory before
    /// the program runs; a literal's cells are read-only.
    struct StringObject {
        std::uint32_t addr;
        const std::string* text;
        bool readonly;
    };
    std::vector<StringObject> strings;
};

/// Resolves `program`; reports every error found (one per statement) and returns
/// false if there was any. `m` is used to fold constant expressions.
bool resolve_program(const ast::Program& program, const RunOptions& options, Machine& m, DiagnosticSink& sink,
                     ResolvedProgram& out);

}  // namespace glim::interp
