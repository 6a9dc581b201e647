// Running a parsed glim program: resolve it, run its entry point against a
// gl::GlContext, and report every problem to a DiagnosticSink.
#pragma once

#include <cstdint>
#include <iostream>

#include "grammar/ast.hpp"
#include "grammar/diagnostics.hpp"
#include "grammar/source.hpp"
#include "gl/gl_context.hpp"

namespace glim::interp {

enum class GlErrorMode : std::uint8_t {
    error,  ///< a GL error stops the run (the default, as `glim render`)
    warn,   ///< reported as a warning, latched for glGetError, and the call is ignored (GL's behaviour)
};

struct RunOptions {
    /// Where printf writes; null discards the output.
    std::ostream* output = nullptr;
    /// Where fprintf(stderr, ...) writes: the process's standard error unless the caller
    /// redirects it; null discards it.
    std::ostream* error_output = &std::cerr;
    GlErrorMode gl_errors = GlErrorMode::error;
    /// Statements plus loop iterations a run may execute (clearing, filling or
    /// allocating 16 cells of memory counts as one more).
    std::uint64_t max_steps = 200'000'000;
    /// Nested user-function calls; each frame costs at most one native frame of the
    /// evaluator per nesting level of the script's expressions, far below the native stack.
    int max_call_depth = 256;
    /// Elements of one array object.
    std::uint64_t max_array_elements = 16'000'000;
    /// Scalar cells of all globals and frames together (16 bytes each).
    std::uint64_t max_memory_cells = 32'000'000;
    /// Bytes printf and puts may write in one run.
    std::uint64_t max_output_bytes = 64u << 20;
    /// glutInitWindowSize is ignored when the caller fixes the size (`--size`).
    bool ignore_window_size = false;
};

enum class RunStatus { ok, error };

/// Resolves and runs `program` (parsed from `file`) and calls ctx.finish_scene().
/// Entry point: main() if defined; else init() (if defined) then display(); else the
/// top-level statements in order. Returns error if any error was reported.
RunStatus run_program(const ast::Program& program, const SourceFile& file, gl::GlContext& ctx, const RunOptions& options,
                      DiagnosticSink& sink);

}  // namespace glim::interp
