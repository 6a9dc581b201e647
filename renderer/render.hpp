// The renderer's entry point: a Scene in, a Framebuffer out, matching what
// Mesa's llvmpipe draws for the same GL program (plus per-pixel Phong).
#pragma once

#include <cstdint>
#include <optional>

#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

struct RenderOptions {
    int threads = 0;  // 0 = hardware concurrency
    std::optional<ShadeModel> shading_override;  // --shading: replaces every batch's glShadeModel
    // The portable SSE2 kernels even where the CPU has AVX2; both give the
    // same bits (tests compare them), AVX2 is faster.
    bool baseline_simd = false;
};

struct RenderStats {
    std::uint64_t triangles = 0;         // submitted
    std::uint64_t fragments = 0;         // covered pixels (before the depth test)
    std::uint64_t shaded_fragments = 0;  // fragments that passed the depth test and were written
    std::uint64_t phong_evaluations = 0; // per-pixel lighting runs (deferred: once per visible pixel)
    std::uint64_t lit_vertices = 0;      // Gouraud/flat vertex lighting runs (only vertices of drawable triangles)
    std::uint64_t clipped_triangles = 0; // triangles that needed clipping
    std::uint64_t batches = 0, clears = 0;
    int threads = 1;
};

/// Executes the scene's clears and draws in order on a framebuffer with GL's
/// initial contents (colour 0, depth 1).
Framebuffer render(const Scene& scene, const RenderOptions& options = {}, RenderStats* stats = nullptr);

/// The same into `fb`, reusing its storage when the size already matches
/// (repeated renders then touch no new pages). The result is identical to
/// render()'s.
void render_into(const Scene& scene, Framebuffer& fb, const RenderOptions& options = {},
                 RenderStats* stats = nullptr);

}  // namespace glim::render
