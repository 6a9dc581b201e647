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

/// A memory cell: a value, whether it was ever written (reads of unwritten cells are errors)
/// and whether it belongs to a string literal, which C forbids to modify.
struct Cell {
    Value v;
    bool init;
    bool readonly = false;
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
    bool variadic = false;  // `, ...` after params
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
    const Function* error_callback = nullptr;  // gluQuadricCallback(q, GLU_ERROR, f)
};

/// A GLUT menu made by glutCreateMenu: its callback and entries, kept for the event loop.
struct GlutMenuItem {
    std::string label;
    int value = 0;         // the value passed to the callback, or the submenu's id
    bool submenu = false;
};
struct GlutMenu {
    const Function* callback = nullptr;
    std::vector<GlutMenuItem> items;
    bool alive = true;
};

/// A glutTimerFunc registration: `callback(value)` is due at `due_ms` on the virtual clock.
struct GlutTimer {
    std::uint64_t due_ms = 0;
    const Function* callback = nullptr;
    int value = 0;
};

/// Everything a GLUT program registered or set, in the run state, so that an event loop can
/// replay it; glim's first-frame run uses display, reshape and visibility/window status.
struct GlutState {
    // Callbacks of the window (glim has one) and the global ones (idle, menu status).
    const Function* display = nullptr;
    const Function* reshape = nullptr;
    const Function* keyboard = nullptr;
    const Function* keyboard_up = nullptr;
    const Function* special = nullptr;
    const Function* special_up = nullptr;
    const Function* mouse = nullptr;
    const Function* mouse_wheel = nullptr;
    const Function* motion = nullptr;
    const Function* passive_motion = nullptr;
    const Function* entry = nullptr;
    const Function* visibility = nullptr;     // freeglut shares one slot between these two:
    const Function* window_status = nullptr;  // registering one clears the other
    const Function* position = nullptr;
    const Function* close = nullptr;
    const Function* idle = nullptr;
    const Function* menu_state = nullptr;   // void(int status)
    const Function* menu_status = nullptr;  // void(int status, int x, int y)
    std::vector<GlutTimer> timers;          // in registration order
    std::vector<GlutMenu> menus;            // menu id k is menus[k - 1]
    int current_menu = 0;
    int attached_menu[3] = {0, 0, 0};       // per GLUT_LEFT/MIDDLE/RIGHT_BUTTON
    // glutInit* state, with freeglut's defaults.
    bool initialized = false;
    std::uint32_t display_mode = 0x10;      // GLUT_RGBA | GLUT_SINGLE | GLUT_DEPTH
    int init_x = -1, init_y = -1;
    int init_width = 300, init_height = 300;
    // The window (glim renders one).
    int window = 0;                         // its id once created (1), else 0
    int current_window = 0;
    int window_x = 0, window_y = 0;
    std::string title, icon_title;
    int cursor = 0;                         // GLUT_CURSOR_INHERIT is set at creation
    bool full_screen = false;
    bool shown = true;
    bool ignore_key_repeat = false;
    int key_repeat = 1;                     // GLUT_KEY_REPEAT_ON
    bool redisplay = false;                 // glutPostRedisplay since the last display
    bool leave_main_loop = false;
    int pending_width = 0, pending_height = 0;  // glutReshapeWindow inside the main loop
    // The virtual clock in milliseconds: 0 during the first frame, so output is deterministic.
    std::uint64_t elapsed_ms = 0;
    bool warned_modifiers = false;
};

/// glibc's random(): the TYPE_3 additive feedback generator rand() uses, seeded by srand as
/// glibc seeds it (31 words, the separation 3, 310 outputs discarded), so the sequence matches.
struct GlibcRandom {
    std::uint32_t r[31];
    int front = 3, rear = 0;
    GlibcRandom() { seed(1); }
    void seed(std::uint32_t s) {
        if (s == 0) s = 1;
        r[0] = s;
        std::int32_t word = static_cast<std::int32_t>(s);
        for (int i = 1; i < 31; ++i) {
            // 16807 * word % 2147483647 without overflow (Schrage), as glibc computes it.
            const std::int64_t hi = word / 127773, lo = word % 127773;
            std::int64_t w = 16807 * lo - 2836 * hi;
            if (w < 0) w += 2147483647;
            word = static_cast<std::int32_t>(w);
            r[i] = static_cast<std::uint32_t>(word);
        }
        front = 3;
        rear = 0;
        for (int i = 0; i < 310; ++i) next();
    }
    std::int32_t next() {
        r[front] += r[rear];
        const std::int32_t result = static_cast<std::int32_t>(r[front] >> 1);
        front = front == 30 ? 0 : front + 1;
        rear = rear == 30 ? 0 : rear + 1;
        return result;
    }
};

/// The variable arguments of one active call of a variadic function, in the order passed,
/// each with its kind after the default argument promotions (i8 marks a char pointer).
struct VarArgs {
    std::uint32_t fp = 0;      // the call's frame
    std::uint32_t serial = 0;  // tells a va_list of this call from one of an ended call
    std::vector<Value> values;
    std::vector<ScalarKind> kinds;
};

class MachineMemory;

class Machine {
  public:
    Machine(gl::GlContext& gl, const RunOptions& options, DiagnosticSink& sink, const SourceFile& file);
    ~Machine();
    Machine(const Machine&) = delete;
    Machine& operator=(const Machine&) = delete;

    std::vector<Cell> memory;
    Cell* mem = nullptr;  // memory.data(), refreshed whenever memory grows
    std::uint32_t fp = 0;  // first cell of the current frame
    std::uint32_t globals_end = 0;  // cells below it are globals and statics
    /// The first cell of every active frame, oldest first (the top-level script's, then each
    /// call's): a pointer to a local may not be stored where it would outlive that frame.
    std::vector<std::uint32_t> frames;
    /// Each active frame's call number (frames[i] began call frame_serials[i]), so that
    /// a pointer kept by GL (a vertex array) can tell its frame from a later one at the
    /// same place.
    std::vector<std::uint32_t> frame_serials;
    std::uint32_t frame_serial = 0;
    /// Checks that storing `v` at cell `target` cannot leave a dangling pointer: a pointer to a
    /// local must not be stored into a global or into a frame older than the local's.
    void check_pointer_store(std::uint32_t target, Ptr v, SourceRange where) {
        if (target >= fp || v.addr < globals_end || v.len == 0) return;  // the common cases
        check_older_store(target, v, where);
    }
    std::uint32_t sp = 0;  // first free cell
    std::uint64_t steps = 0;
    std::uint64_t max_steps;
    int depth = 0;
    int max_depth;
    std::uint64_t max_cells;
    Value ret{};

    gl::GlContext& gl;
    /// The vertex arrays' view of `memory` (client_memory.hpp), given to `gl` for the
    /// machine's lifetime.
    std::unique_ptr<MachineMemory> client_memory;
    const RunOptions& options;
    DiagnosticSink& sink;
    const SourceFile& file;

    const std::vector<std::unique_ptr<Function>>* functions = nullptr;  // for callbacks by index
    std::vector<QuadricSlot> quadrics;  // handle h is quadrics[h - 1]
    geometry::GlutTeapotCache teapot;
    GlutState glut;
    GlibcRandom random;
    std::vector<VarArgs> varargs;  // one per active call of a variadic function, innermost last
    std::uint32_t varargs_serial = 0;
    /// gluErrorString's strings by error code, in global memory (made by the resolver).
    std::vector<std::pair<std::uint32_t, Ptr>> glu_error_strings;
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

    /// Stores through a pointer check this: the cells of string literals are read-only.
    void check_writable(std::uint32_t a, SourceRange where) const {
        if (mem[a].readonly) [[unlikely]] readonly_store(where);
    }
    [[noreturn]] static void readonly_store(SourceRange where);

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
    void gl_failed(const gl::GlStatus& status, const char* function, SourceRange where, std::string hint = {});
    void check_gl(const gl::GlStatus& status, const char* function, SourceRange where) {
        if (!status) gl_failed(status, function, where);
    }
    /// A GLU/GLUT failure (not a GL error: glGetError does not see it), reported like one.
    void glu_failed(std::string message, SourceRange where);
    /// Tells gl::GlContext where the call that is about to run sits.
    void set_call_position(SourceLoc loc) { gl.set_source_position(loc.line, loc.column); }

  private:
    void check_older_store(std::uint32_t target, Ptr v, SourceRange where);
    [[noreturn]] void step_budget_exhausted(SourceRange where);
    [[noreturn]] void native_stack_exhausted(SourceRange where);
};

}  // namespace glim::interp
