// What `glim --version` prints: glim's version and those of the libraries it was built with.
#pragma once

#include <string>

namespace glim::cli {

/// "glim VERSION [(git DESCRIBE)]" on the first line, then one line per library.
std::string version_text();

}  // namespace glim::cli
