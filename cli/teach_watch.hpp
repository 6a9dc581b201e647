// glim render --watch: render again whenever the scene file changes.
#pragma once

#include "cli/options.hpp"

namespace glim::cli {

/// Renders, then polls the scene's modification time and size every 200 ms
/// and renders again when they change. A failing render prints its
/// diagnostics and the loop goes on (the previous image stays). Runs until
/// interrupted, or for o.watch_iterations renders; returns the last status.
int run_watch(const Options& o);

}  // namespace glim::cli
