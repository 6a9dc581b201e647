#include "interpreter/machine.hpp"

#include <string>

#include "interpreter/client_memory.hpp"
#include "interpreter/run.hpp"

namespace glim::interp {

void throw_error(SourceRange range, std::string message, std::string hint) {
    throw RuntimeError{range, std::move(message), std::move(hint)};
}

Machine::Machine(gl::GlContext& gl_context, const RunOptions& run_options, DiagnosticSink& diagnostics,
                 const SourceFile& source)
    : max_steps(run_options.max_steps),
      max_depth(run_options.max_call_depth),
      max_cells(run_options.max_memory_cells),
      gl(gl_context),
      options(run_options),
      sink(diagnostics),
      file(source) {
    client_memory = std::make_unique<MachineMemory>(*this);
    gl.set_client_memory(client_memory.get());
}

Machine::~Machine() { gl.set_client_memory(nullptr); }

void Machine::reserve_cells(std::uint64_t top, SourceRange where) {
    if (top <= memory.size()) return;
    if (top > max_cells)
        throw_error(where, "out of memory: the program needs more than " + std::to_string(max_cells) + " cells",
                    "the limit is RunOptions::max_memory_cells");
    // Grow geometrically so deep call chains do not reallocate on every call.
    std::uint64_t n = memory.size() < 1024 ? 1024 : memory.size() * 2;
    while (n < top) n *= 2;
    if (n > max_cells) n = max_cells;
    memory.resize(n, Cell{Value{}, false});
    mem = memory.data();
}

void Machine::gl_failed(const gl::GlStatus& status, const char* function, SourceRange where, std::string hint) {
    // glim's own refusals (gl::GlError::unsupported) are not GL errors: glGetError never sees them.
    const bool gl_error = status.error != gl::GlError::unsupported;
    std::string message = gl_error ? std::string(gl::gl_error_name(status.error)) + " in " + function : function;
    if (!status.reason.empty()) message += ": " + std::string(status.reason);
    if (options.gl_errors == GlErrorMode::warn) {
        sink.warning(where, std::move(message), std::move(hint));
        if (gl_error) gl.latch_error(status.error);
        return;
    }
    throw_error(where, std::move(message), std::move(hint));
}

void Machine::glu_failed(std::string message, SourceRange where) {
    if (options.gl_errors == GlErrorMode::warn) {
        sink.warning(where, std::move(message));
        return;
    }
    throw_error(where, std::move(message));
}

void Machine::check_older_store(std::uint32_t target, Ptr v, SourceRange where) {
    // The pointee's frame is the youngest one starting at or below it.
    std::size_t i = frames.size();
    while (i > 0 && frames[i - 1] > v.addr) --i;
    const std::uint32_t pointee_frame = i > 0 ? frames[i - 1] : globals_end;
    if (target >= pointee_frame) return;
    throw_error(where,
                target < globals_end ? "storing a pointer to a local object into a global or static one"
                                     : "storing a pointer to a local object into an object of an older call",
                "the pointer would dangle when the local's function returns; point to a global or to a caller's object");
}

void Machine::readonly_store(SourceRange where) {
    throw_error(where, "writing to a string literal",
                "string literals are read-only in C; copy it into a char array first: char s[] = \"...\"");
}

void Machine::native_stack_exhausted(SourceRange where) {
    throw_error(where, "recursion too deep for the interpreter's stack (" + std::to_string(depth) + " nested calls)",
                "unbounded recursion? each call here nests deeply inside an expression");
}

void Machine::step_budget_exhausted(SourceRange where) {
    throw_error(where, "step budget of " + std::to_string(max_steps) + " steps exhausted",
                "an endless loop? raise the budget with --max-steps");
}

}  // namespace glim::interp
