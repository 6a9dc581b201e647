#include "interpreter/run.hpp"

#include <new>

#include "interpreter/machine.hpp"
#include "interpreter/resolver.hpp"

namespace glim::interp {

namespace {

void run_entry(Machine& m, const ResolvedProgram& rp) {
    m.reserve_cells(std::uint64_t{rp.global_cells} + rp.script_frame_cells, {});
    m.fp = rp.global_cells;
    m.sp = rp.global_cells + rp.script_frame_cells;
    m.globals_end = rp.global_cells;
    m.frames.reserve(64);
    m.frames.assign(1, rp.global_cells);  // the top-level script's frame
    for (const ResolvedProgram::StringObject& s : rp.strings) {
        const std::string& t = *s.text;
        for (std::size_t i = 0; i <= t.size(); ++i)
            m.mem[s.addr + i] = {make_int(i < t.size() ? static_cast<signed char>(t[i]) : 0), true, s.readonly};
    }
    m.frame_serials.assign(1, 0);
    const bool has_entry = rp.main || rp.display || rp.init;
    // Globals and statics are initialised in source order; top-level statements
    // (quick scripts) run interleaved with them when there is no entry point.
    for (const ResolvedProgram::Item& item : rp.prelude) {
        if (!item.is_initializer && has_entry) continue;
        m.tick(item.stmt->range);
        if (item.stmt->exec(m) == Flow::return_) return;
    }
    if (rp.main) {
        Value args[2] = {make_int(1), Value{}};  // argc = 1; argv only goes on to glutInit
        call_function(m, *rp.main, args, rp.main->params.size(), rp.main->range);
        return;
    }
    if (rp.init) call_function(m, *rp.init, nullptr, 0, rp.init->range);
    if (rp.display) call_function(m, *rp.display, nullptr, 0, rp.display->range);
}

}  // namespace

RunStatus run_program(const ast::Program& program, const SourceFile& file, gl::GlContext& ctx, const RunOptions& options,
                      DiagnosticSink& sink) {
    const std::size_t errors_before = sink.error_count();
    Machine m(ctx, options, sink, file);
    ResolvedProgram rp;
    try {
        if (!resolve_program(program, options, m, sink, rp)) return RunStatus::error;
    } catch (const std::bad_alloc&) {
        sink.error({}, "out of memory while resolving the program");
        return RunStatus::error;
    }
    m.functions = &rp.functions;
    if (rp.has_top_level_statements && (rp.main || rp.display || rp.init)) {
        for (const auto& item : rp.prelude)
            if (!item.is_initializer) {
                sink.warning(item.stmt->range, "top-level statements do not run in a program with an entry point",
                             "move them into " + std::string(rp.main ? "main()" : rp.init ? "init()" : "display()"));
                break;
            }
    }
    char stack_marker;
    m.stack_base = &stack_marker;
    bool stopped = false;
    try {
        run_entry(m, rp);
    } catch (const ProgramExit&) {
    } catch (const RuntimeError& e) {
        sink.error(e.range, e.message, e.hint);
        stopped = true;
    } catch (const std::bad_alloc&) {
        sink.error({}, "out of memory");
        stopped = true;
    }
    if (!stopped) {
        gl::GlStatus s = ctx.finish_scene();
        if (!s) {
            // An open glBegin is the likely cause: point at it when there is one.
            const SourceRange end = ctx.inside_begin_end() && !m.last_begin.empty() ? m.last_begin
                                                                                     : SourceRange{file.size(), file.size()};
            std::string message = std::string(gl::gl_error_name(s.error)) + " at the end of the program";
            if (!s.reason.empty()) message += ": " + std::string(s.reason);
            if (options.gl_errors == GlErrorMode::warn) sink.warning(end, message);
            else sink.error(end, message);
        }
    }
    return sink.error_count() > errors_before ? RunStatus::error : RunStatus::ok;
}

}  // namespace glim::interp
