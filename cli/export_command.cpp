#include "cli/export_command.hpp"

#include <cstdio>
#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "cli/file_io.hpp"
#include "grammar/diagnostics.hpp"
#include "grammar/parse.hpp"
#include "gltf/gltf_export.hpp"
#include "interpreter/gl_context.hpp"
#include "interpreter/run.hpp"

namespace glim::cli {

namespace {

// Reads, parses and runs the script into `scene`, as `glim render` does.
int run_script(const Options& o, render::Scene& scene) {
    std::string error;
    std::optional<std::string> text = read_text(o.scene_path, error);
    if (!text) {
        std::fprintf(stderr, "glim: error: %s\n", error.c_str());
        return exit_io;
    }
    SourceFile file(o.scene_path == "-" ? "<stdin>" : o.scene_path, std::move(*text));
    DiagnosticSink sink;
    std::optional<ast::Program> program = parse_program(file, sink);
    interp::RunStatus status = interp::RunStatus::error;
    if (program) {
        interp::GlContext gl(scene);
        if (o.width) {
            gl.set_window_size(*o.width, *o.height);
            gl.lock_window_size();
        }
        interp::RunOptions run;
        run.gl_errors = o.gl_errors == GlErrorMode::warn ? interp::GlErrorMode::warn : interp::GlErrorMode::error;
        run.output = &std::cout;
        run.ignore_window_size = o.width.has_value();
        if (o.max_steps) run.max_steps = o.max_steps;
        status = interp::run_program(*program, file, gl, run, sink);
    }
    const std::string diagnostics = format_diagnostics(sink, file);
    std::fwrite(diagnostics.data(), 1, diagnostics.size(), stderr);
    return status == interp::RunStatus::ok ? exit_ok : exit_script_error;
}

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

int run_export(const Options& o) {
    render::Scene scene;
    if (int status = run_script(o, scene); status != exit_ok) return status;
    std::string error;
    std::optional<gltf::ExportResult> result = gltf::export_gltf(scene, ends_with(o.output_path, ".glb"), error);
    if (!result) {
        std::fprintf(stderr, "glim: error: %s\n", error.c_str());
        return exit_io;
    }
    for (const std::string& note : result->notes) std::fprintf(stderr, "glim: note: %s\n", note.c_str());
    if (!write_atomically(o.output_path, result->bytes, o.scene_path, error)) {
        std::fprintf(stderr, "glim: error: %s\n", error.c_str());
        return exit_io;
    }
    return exit_ok;
}

}  // namespace glim::cli
