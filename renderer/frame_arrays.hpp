// A frame's working memory: the vertex stage's results and vertex colours,
// the bins the bin pass fills, the deferred ids, and each worker's draw
// context. Frame owns one; the stages read and write it.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec4.hpp>

#include "renderer/cpu.hpp"
#include "renderer/huge_pages.hpp"
#include "renderer/line_raster.hpp"
#include "renderer/post_vertex.hpp"
#include "renderer/raster.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

struct BatchPlan;

/// A triangle of a batch that can draw, as the bin stage classified it: the
/// raster stage walks only the triangles binned to the band it draws.
struct BinnedTriangle {
    enum Flags : std::uint32_t { back = 1, clipped = 2, ccw = 4 };
    static constexpr std::uint32_t max_plans = 1u << 24;  // per run
    std::uint32_t triangle;  // within the batch
    std::uint32_t flags : 8;
    std::uint32_t plan : 24;  // the batch's position in its run
    std::int64_t area;        // fixed_area, for direct (unclipped) triangles
};

/// The triangles one slice of a run (render.cpp's RunSlices) classified for
/// one band of rows, for every batch of the run in order (ascending `plan`).
struct alignas(cache_line) Bin {
    std::vector<BinnedTriangle> triangles;
};

/// Scratch buffers of the frame, indexed by scene vertex index.
/// Point or line set-ups of one slice of a batch and, per band of rows, the
/// indices of those that touch it (frame_primitives.cpp).
template <class Setup>
struct SetupSlice {
    std::vector<Setup> setups;
    std::vector<std::vector<std::uint32_t>> bins;
    void bin(int band_count);
};

struct FrameArrays {
    HugeVector<PostVertex> post;
    // Per vertex: 1 when a triangle that can draw uses it (set concurrently,
    // hence atomic; relaxed stores are plain byte stores).
    std::unique_ptr<std::atomic<std::uint8_t>[]> needed;
    std::size_t needed_size = 0;
    HugeVector<glm::vec4> lit[2];  // Gouraud/flat colours of the front and back face
    HugeVector<std::uint32_t> deferred_ids;                // per pixel, for deferred Phong
    bool deferred_ids_clean = false;  // every entry is no_deferred (true after a complete frame)
    std::vector<DeferredArena> deferred;    // per worker
    std::vector<Bin> bins;  // [slice * band count + band]
    std::vector<SetupSlice<LineSetup>> line_slices;    // points and lines: per slice
    std::vector<SetupSlice<PointSetup>> point_slices;
};

/// What one worker needs to draw a batch (and its counters).
struct alignas(cache_line) DrawContext {
    const Scene* scene = nullptr;
    FrameArrays* arrays = nullptr;
    RasterTarget target;
    RowBand band;  // the rows being drawn: one band at a time
    RasterCounters counters;
    std::uint64_t clipped = 0;
};

}  // namespace glim::render
