// render's teaching outputs: --compare (side-by-side shading modes),
// --wireframe (triangle edges over the image), --normals (face and vertex
// normals over it) and --terms (one image per lighting term beside the output).
#pragma once

#include "cli/options.hpp"
#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::cli {

/// Applies the options to `fb`, the render of `scene` under `ro`: with
/// --compare it becomes the labelled comparison, with --wireframe the edges
/// and with --normals the normals are drawn over it (over each panel);
/// --terms writes OUT-<term>.png next to the output.
/// Returns an exit status (exit_io when a term image cannot be written).
int apply_teaching_outputs(const Options& o, const render::Scene& scene, const render::RenderOptions& ro,
                           render::Framebuffer& fb);

/// "out.png" -> "out-ambient.png" (the suffix goes before a ".png" ending).
std::string term_output_path(const std::string& output, const char* term);

}  // namespace glim::cli
