#include "interpreter/build_scene.hpp"

#include <chrono>

#include "grammar/parse.hpp"

namespace glim::interp {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

SceneBuild build_scene(const SourceFile& file, const SceneOptions& options, DiagnosticSink& sink) {
    SceneBuild out;
    auto t0 = Clock::now();
    std::optional<ast::Program> program = parse_program(file, sink);
    out.parse_ms = ms_since(t0);
    out.parsed = program.has_value();
    if (!program) return out;

    t0 = Clock::now();
    gl::GlContext gl(out.scene, options.gl_limits);
    RunOptions run = options.run;
    run.ignore_window_size = options.window.has_value();
    if (options.window) {
        gl.set_window_size(options.window->width, options.window->height);
        gl.lock_window_size();
    }
    // The program's ranges index the preprocessor's output, which maps them back to `file`.
    out.status = run_program(*program, program->unit ? *program->unit : file, gl, run, sink);
    out.interpret_ms = ms_since(t0);
    return out;
}

}  // namespace glim::interp
