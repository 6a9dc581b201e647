// Points and lines from a Scene's PrimitiveBatch to set-ups ready for raster:
// per-vertex operations (clip position, lighting of the front face),
// clipping (GL 1.x section 2.12: a line is cut at the view volume, a point
// is dropped when it lies outside), the window transform, line stipple
// (section 3.4.2), and set-up (line_raster.hpp).
#pragma once

#include <cstdint>
#include <vector>

#include "renderer/line_raster.hpp"
#include "renderer/lighting.hpp"
#include "renderer/post_vertex.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

struct RenderOptions;

/// What a batch of points or lines needs from its state.
struct PrimitivePlan {
    const RenderState* state = nullptr;
    Scissor scissor;
    ViewportTransform viewport;
    bool lighting = false;
    LightingContext lighting_context;
    bool flat = false;
    bool per_pixel = false;  // lit under GL_PHONG_WIN: lighting per fragment, as for polygons
    int fb_height = 0;
    /// The enabled user clip planes in clip space (clip.hpp user_clip_planes).
    glm::vec4 user_planes[max_clip_planes];
    int user_plane_count = 0;
    /// When set, the vertices' colours lit for the front and back face
    /// (light_vertices), instead of lighting each use of a vertex again.
    const glm::vec4* lit[2] = {nullptr, nullptr};
};

/// The colours vertices [begin, end) have in points and lines of the plan's
/// state: lit for the front face into lit0 and, with two-sided lighting, for
/// the back face into lit1 (else lit1 is not written).
void light_vertices(const Scene& scene, const PrimitivePlan& plan, std::uint32_t begin, std::uint32_t end,
                    glm::vec4* lit0, glm::vec4* lit1);

/// Whether a clip position lies inside the view volume, where a point is kept.
bool inside_view_volume(const glm::vec4& clip);
struct PrimitivePlan;
/// Whether a clip position lies inside the view volume and the plan's user clip planes.
bool inside_clip_volume(const PrimitivePlan& plan, const glm::vec4& clip);

/// False when the batch can draw nothing (bad state index, empty viewport).
bool plan_primitives(const Scene& scene, std::uint32_t state, const RenderOptions& options, PrimitivePlan& plan);

struct BatchPlan;
/// Polygons drawn as outlines or vertices (glPolygonMode GL_LINE, GL_POINT):
/// for each triangle of the triangle batch `tri_plan` plans whose facing is
/// not filled and not culled, the set-ups of its polygon edges (from vertex
/// k to k + 1 for each set edge flag, the last edge first, as Mesa's draw
/// module emits them) or of its vertices, lit for its face.
/// `sources`, when given, receives for each line 4 t + k (triangle t's
/// edge from vertex k) and for each point 4 t + k (its vertex k).
struct UnfilledSources {
    std::vector<std::uint32_t> lines, points;
};
void setup_unfilled_batch(const Scene& scene, const BatchPlan& tri_plan, const PrimitivePlan& plan,
                          std::vector<LineSetup>& lines, std::vector<PointSetup>& points,
                          UnfilledSources* sources = nullptr, std::uint32_t begin = 0, std::uint32_t end = ~0u);

/// The set-ups of a line batch's segments (stippled segments become their
/// "on" runs), in order; `sources`, when given, receives each one's line
/// number within the batch.
/// [begin, end) limit the work to those lines (points, triangles) of the
/// batch; the stipple count of a stippled batch must start at line 0.
void setup_line_batch(const Scene& scene, const PrimitiveBatch& batch, const PrimitivePlan& plan,
                      std::vector<LineSetup>& out, std::vector<std::uint32_t>* sources = nullptr,
                      std::uint32_t begin = 0, std::uint32_t end = ~0u);

/// The set-ups of a point batch's points, in order (`sources` as above).
void setup_point_batch(const Scene& scene, const PrimitiveBatch& batch, const PrimitivePlan& plan,
                       std::vector<PointSetup>& out, std::vector<std::uint32_t>* sources = nullptr,
                       std::uint32_t begin = 0, std::uint32_t end = ~0u);

/// A line fragment's colour at major coordinate m (line_raster.hpp): the
/// colour ramp, or under GL_PHONG_WIN the lighting equation at the pixel's
/// interpolated eye position and renormalized normal.
glm::vec4 line_fragment_color(const LineSetup& s, const PrimitivePlan& plan, int m);

}  // namespace glim::render
