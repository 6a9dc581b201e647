// glim render --normals: each drawn triangle's face normal at its centroid
// and each of its vertices' normals at the vertex, as short segments in eye
// space over the rendered image, so a student sees the vectors the lighting
// used (and how uniform, area and angle weights tilt a vertex normal).
#pragma once

#include <cstddef>

#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

/// Which normals the overlay draws (bits).
enum NormalKind : unsigned { face_normals = 1u, vertex_normals = 2u };

/// The default length is this fraction of the scene's bounding radius
/// (default_normal_length).
inline constexpr float default_normal_length_fraction = 0.2f;

/// Largest window-space depth slope (per pixel) that widens the depth
/// tolerance; steeper, nearly edge-on triangles do not hide anything less.
inline constexpr float normals_max_depth_slope = 1.0f / 64.0f;

struct NormalsOptions {
    unsigned kinds = face_normals | vertex_normals;
    /// Eye-space length of every segment; 0 (or anything not positive and
    /// finite) means default_normal_length(scene).
    float length = 0.0f;
    /// For batches drawn with GL_DEPTH_TEST, a segment pixel is drawn only
    /// where it is not behind the depth buffer by more than
    /// wireframe_depth_tolerance plus the largest depth change over one pixel
    /// of the triangles at its foot (capped at normals_max_depth_slope): the
    /// foot lies on the surface, but the depth buffer holds the surface at
    /// pixel centres.
    bool honour_depth = true;
    RGBA8 face_color{255, 0, 255, 255};   // magenta
    RGBA8 vertex_color{0, 255, 0, 255};   // green
};

struct NormalsCounts {
    std::size_t face_segments = 0;    // face normals handed to clipping (non-degenerate triangles)
    std::size_t vertex_segments = 0;  // vertex normals handed to clipping (non-zero normals), once per vertex and batch
};

/// default_normal_length_fraction times half the diagonal of the eye-space
/// box around every vertex the scene's draw batches reference; 0 when there
/// is none (then nothing is drawn).
float default_normal_length(const Scene& scene);

/// Draws, over `fb` (the render of `scene` under `options`), for every
/// triangle that render rasterizes (same plan: viewport, clip planes,
/// scissor, culling), its face normal normalize((p1 - p0) x (p2 - p0)) from
/// its centroid (the lecture's computeNormal, on eye positions, so a back
/// face's normal points away from the viewer) and, once per batch, each of its
/// vertices' normals (the scene's eye normals, which the lighting used,
/// normalized) from the vertex: segments of `length` in eye space, projected
/// with the batch's projection and viewport and clipped as --wireframe clips
/// an edge. Vertex normals are drawn first, face normals over them. A
/// zero-length or non-finite normal draws nothing.
NormalsCounts draw_normals(const Scene& scene, const RenderOptions& options, Framebuffer& fb,
                           const NormalsOptions& normals = {});

}  // namespace glim::render
