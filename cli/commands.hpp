// The tool's commands. Each returns the process exit status.
#pragma once

#include "cli/options.hpp"
#include "renderer/scene.hpp"

namespace glim::cli {

enum ExitStatus : int { exit_ok = 0, exit_script_error = 1, exit_usage = 2, exit_io = 3 };

int run_render(const Options& options);
int run_check(const Options& options);

struct Timings {
    double parse_ms = 0, interpret_ms = 0, render_ms = 0, write_ms = 0;
};

/// Reads, parses and runs the script into `scene`, printing its diagnostics.
/// Returns an exit status. (Also used by the teaching commands, cli/teach_*.)
int build_scene(const Options& o, render::Scene& scene, Timings& t);

}  // namespace glim::cli
