// The renderer's entry point: a Scene in, a Framebuffer out, matching what
// Mesa's llvmpipe draws for the same GL program (plus per-pixel Phong).
#pragma once

#include <cstdint>
#include <optional>

#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

/// The instruction sets of the renderer's kernel instances: SSE2 (baseline
/// x86-64, 4 lanes), AVX2 (8 lanes) and AVX-512 (the lighting in 16 lanes,
/// deferred Phong's walk of small triangles in 8 or 16, the rest of
/// rasterization as AVX2). All give the same bits; tests compare them.
enum class SimdKernels { sse2, avx2, avx512, best };

struct RenderOptions {
    int threads = 0;  // 0 = hardware concurrency
    std::optional<ShadeModel> shading_override;  // --shading: replaces every batch's glShadeModel
    // The widest kernels to use, where the CPU runs them (best: the widest it runs).
    SimdKernels kernels = SimdKernels::best;
};

/// The kernels a render with `requested` runs on this CPU (never best).
SimdKernels usable_kernels(SimdKernels requested);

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
