// glim render --wireframe: the edges of every drawn triangle over a rendered
// image, to show the tessellation next to the shading it causes.
#pragma once

#include <glm/vec4.hpp>

#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

struct BatchPlan;

/// Window-space depth tolerance of --wireframe: a line at exactly a
/// triangle's own depth must pass, and rounding along an edge varies in the
/// last bits.
inline constexpr float wireframe_depth_tolerance = 1e-3f;

struct WireframeOptions {
    /// Honour the depth buffer: an edge pixel is drawn only where it is not
    /// behind what the render left in the depth buffer (with a small
    /// tolerance), for batches drawn with GL_DEPTH_TEST. Otherwise every
    /// edge of every front-or-back-facing, non-culled triangle is drawn.
    bool honour_depth = true;
    RGBA8 color{255, 220, 0, 255};
};

/// Draws the projected edges of every triangle `render(scene, options)`
/// rasterizes (same viewport, clipping and culling) into `fb`, which holds
/// that render. Edges are clipped in clip space, so triangles crossing the
/// near plane show their visible part.
void draw_wireframe(const Scene& scene, const RenderOptions& options, Framebuffer& fb,
                    const WireframeOptions& wire = {});

/// Draws the segment between clip positions `a` and `b` as --wireframe draws
/// an edge: clipped against the plan's clip planes, mapped by its viewport,
/// one pixel per step along the major axis inside its scissor. With
/// `depth_test`, a pixel is drawn only where the segment's window depth is
/// at most the depth buffer's plus `depth_tolerance`. Shared with the normal
/// overlay (renderer/normals_overlay.hpp) so both project and hide alike.
void draw_clip_segment(const BatchPlan& plan, Framebuffer& fb, glm::vec4 a, glm::vec4 b, bool depth_test,
                       float depth_tolerance, const RGBA8& color);

}  // namespace glim::render
