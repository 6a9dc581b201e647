// glim explain SCENE X Y: how one pixel got its colour, term by term.
#pragma once

#include <string>

#include "cli/options.hpp"
#include "renderer/explain.hpp"

namespace glim::cli {

/// Builds the scene, explains pixel (explain_x, explain_y) and prints the
/// report on standard output. Returns an exit status.
int run_explain(const Options& o);

/// The report for an explanation; `source` is the scene's text (for the
/// drawing call's line), `scene_name` its file name.
std::string format_explanation(const render::Scene& scene, const render::PixelExplanation& e,
                               const std::string& scene_name, const std::string& source, bool y_down);

}  // namespace glim::cli
