// The library's one entry from a script to a Scene: parse, resolve and run
// the script against a fresh GL context. The command line, glim export, the
// fuzzers, the benchmarks and the tests all build their scenes through it.
#pragma once

#include <optional>

#include "grammar/diagnostics.hpp"
#include "grammar/source.hpp"
#include "gl/gl_context.hpp"
#include "interpreter/run.hpp"
#include "renderer/scene.hpp"

namespace glim::interp {

struct WindowSize {
    int width = 0, height = 0;
};

struct SceneOptions {
    /// Fixes the window size, as `--size` does: glutInitWindowSize is then ignored.
    std::optional<WindowSize> window;
    gl::GlLimits gl_limits;
    /// The run's limits, printf's stream and the GL error mode (its
    /// ignore_window_size follows `window`).
    RunOptions run;
};

struct SceneBuild {
    render::Scene scene;
    bool parsed = false;
    RunStatus status = RunStatus::error;
    double parse_ms = 0, interpret_ms = 0;

    bool ok() const { return status == RunStatus::ok; }
};

/// Parses `file` and runs its entry point into a new Scene, reporting every
/// problem to `sink`; the Scene holds what was drawn until the run stopped.
SceneBuild build_scene(const SourceFile& file, const SceneOptions& options, DiagnosticSink& sink);

}  // namespace glim::interp
