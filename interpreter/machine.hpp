// The run-time state of a glim program: one flat memory of cells (globals,
// then the call stack), the frame pointer, the step and depth counters, and
// the GL context builtins talk to. Resolved nodes (nodes.hpp) evaluate against it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "grammar/diagnostics.hpp"
#include "grammar/source.hpp"
#include "gl/gl_context.hpp"
#include "geometry/glu_quadric.hpp"
#include "geometry/glut_shapes.hpp"
#include "interpreter/types.hpp"

namespace glim::interp {

struct RunOptions;

/// A checked reference to `len` consecutive cells starting at `addr`: what an
/// array decays to and what a pointer holds. Every access through it is
/// bounds-checked against len, so no script can reach outside its object.
struct Ptr {
    std::uint32_t addr;
    std::uint32_t len;
};

/// One scalar in a register: the field used is fixed by the static type's Rep.
union Value {
    std::int32_t i;
    std::uint32_t u;
    std::int64_t l;
    std::uint64_t ul;
    float f;
    double d;
    Ptr p;
};
static_assert(sizeof(Value) == 8);

/// A memory cell: a value and whether it was ever written (reads of unwritten cells are errors).
struct Cell {
    Value v;
    bool init;
};

/// The one exception of the run-time path: thrown by a node, caught once in run_program.
struct RuntimeError {
    SourceRange range;
    std::string message;
    std::string hint;
};

[[noreturn]] void throw_error(SourceRange range, std::string message, std::string hint = {});

/// Thrown by exit() and after glutMainLoop's callbacks: the program ends normally.
struct ProgramExit {};

struct Stmt;

/// A resolved user function.
struct Function {
    std::string name;
    Type return_type;
    std::vector<Type> params;
    const Stmt* body = nullptr;
    std::uint32_t frame_size = 0;  // cells: parameters first, then every local of the body
    SourceRange range;             // the name in the definition
    SourceRange end_range;         // the closing brace, for "fell off the end"
    bool defined = false;
    bool is_main = false;
};

/// A GLUquadric * handle's object; deleted handles stay so that using one is an error.
struct QuadricSlot {
    bool alive = true;
    geometry::QuadricState state;
};

class Machine {
  public:
    Machine(gl::GlContext& gl, const RunOptions& options, DiagnosticSink& sink, const SourceFile& file);

    std::vector<Cell> memory;
    Cell* mem = nullptr;  // memory.data(), refreshed whenever memory grows
    std::uint32_t fp = 0;  // first cell of the current frame
    std::uint32_t sp = 0;  // first free cell
    std::uint64_t steps = 0;
    std::uint64_t max_steps;
    int depth = 0;
    int max_depth;
    std::uint64_t max_cells;
    Value ret{};

    gl::GlContext& gl;
    const RunOptions& options;
    DiagnosticSink& sink;
    const SourceFile& file;

    const std::vector<std::unique_ptr<Function>>* functions = nullptr;  // for callbacks by index
    std::vector<QuadricSlot> quadrics;  // handle h is quadrics[h - 1]
    geometry::GlutTeapotCache teapot;
    const Function* display_callback = nullptr;
    const Function* reshape_callback = nullptr;
    bool in_main_loop = false;
    SourceRange last_begin;  // the latest glBegin call, cited if the script never closes it

    /// The native stack: deep recursion through deeply nested expressions must stop
    /// with an error before it exhausts the thread's stack.
    const char* stack_base = nullptr;
    std::size_t stack_budget = 4u << 20;
    void check_native_stack(SourceRange where) {
        char probe;
        if (stack_base && static_cast<std::size_t>(stack_base - &probe) > stack_budget) native_stack_exhausted(where);
    }

    /// Counts one step (a statement or loop iteration) against the budget.
    void tick(SourceRange where) {
        if (++steps > max_steps) step_budget_exhausted(where);
    }
    /// Counts work proportional to `cells` (clearing or filling an array, a call's
    /// frame) against the step budget, one step per 16 cells.
    void charge(std::uint64_t cells, SourceRange where) {
        steps += cells >> 4;
        if (steps > max_steps) step_budget_exhausted(where);
    }
    std::uint64_t output_bytes = 0;
    /// Makes sure cells [0, top) exist; may move `mem`.
    void reserve_cells(std::uint64_t top, SourceRange where);

    /// Reports a GL error at a call: an error (stop) or, in warn mode, a warning
    /// and the error latched for glGetError.
    void gl_failed(const gl::GlStatus& status, const char* function, SourceRange where);
    void check_gl(const gl::GlStatus& status, const char* function, SourceRange where) {
        if (!status) gl_failed(status, function, where);
    }
    /// A GLU/GLUT failure (not a GL error: glGetError does not see it), reported like one.
    void glu_failed(std::string message, SourceRange where);
    /// Tells gl::GlContext where the call that is about to run sits.
    void set_call_position(SourceLoc loc) { gl.set_source_position(loc.line, loc.column); }

  private:
    [[noreturn]] void step_budget_exhausted(SourceRange where);
    [[noreturn]] void native_stack_exhausted(SourceRange where);
};

}  // namespace glim::interp
