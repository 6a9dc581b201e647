// glim render --wireframe: the edges of every drawn triangle over a rendered
// image, to show the tessellation next to the shading it causes.
#pragma once

#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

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

}  // namespace glim::render
