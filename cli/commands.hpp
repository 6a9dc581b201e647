// The tool's commands. Each returns the process exit status.
#pragma once

#include "cli/options.hpp"

namespace glim::cli {

enum ExitStatus : int { exit_ok = 0, exit_script_error = 1, exit_usage = 2, exit_io = 3 };

int run_render(const Options& options);
int run_check(const Options& options);

}  // namespace glim::cli
