// glim diff A B: renders a reference scene and a scene to check at the same
// size and options, and reports whether they agree (for grading), where they
// differ most and which quantity of the lighting equation differs there.
#pragma once

#include <string>

#include "cli/options.hpp"
#include "renderer/explain_diff.hpp"

namespace glim::cli {

/// Exit statuses of glim diff: a grading script tests them.
enum DiffStatus : int { diff_same = 0, diff_different = 1, diff_error = 2 };

/// Runs glim diff; the report goes to standard output, errors to standard error.
int run_diff(const Options& o);

/// The name of a quantity as the report prints it, e.g. "GL_LIGHT0's eye position".
std::string quantity_name(const render::PixelDifference& d);

/// The two values of a difference as the report prints them ("A ..., B ...").
std::string quantity_values(const render::PixelDifference& d);

/// What a difference in the quantity usually means for a lighting assignment
/// (empty when there is nothing more to say).
std::string quantity_hint(const render::PixelDifference& d);

}  // namespace glim::cli
