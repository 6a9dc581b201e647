// `glim export SCENE -o OUT.gltf|OUT.glb`: runs the script and writes what it
// drew as glTF 2.0 (gltf/gltf_export.hpp says how each part maps).
#pragma once

#include "cli/options.hpp"

namespace glim::cli {

/// Returns the process exit status (cli/commands.hpp's ExitStatus).
int run_export(const Options& options);

}  // namespace glim::cli
