#include "renderer/wireframe.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/batch_plan.hpp"
#include "renderer/primitive_assembly.hpp"

namespace glim::render {

namespace {

/// Clips segment a-b against the plan's clip planes; false when nothing is left.
bool clip_segment(const ClipPlanes& planes, glm::vec4& a, glm::vec4& b) {
    float t0, t1;
    if (!segment_inside(planes.plane, planes.count, a, b, t0, t1)) return false;
    const glm::vec4 a0 = a;
    a = a0 + t0 * (b - a0);
    b = a0 + t1 * (b - a0);
    return true;
}

struct WindowPoint {
    float x, y, z;
};

bool window_point(const glm::vec4& clip, const ViewportTransform& xf, WindowPoint& w) {
    if (!(clip.w > 0.0f)) return false;
    const float oow = 1.0f / clip.w;
    w.x = clip.x * oow * xf.sx + xf.tx;
    w.y = clip.y * oow * xf.sy + xf.ty;
    w.z = clip.z * oow * xf.sz + xf.tz;
    return std::isfinite(w.x) && std::isfinite(w.y) && std::isfinite(w.z);
}

/// One-pixel line from a to b (window coordinates), one step per pixel
/// along the major axis, inside the scissor; depth interpolated linearly in
/// window space (exact for the plane of a triangle).
void draw_line(Framebuffer& fb, const Scissor& sc, const WindowPoint& a, const WindowPoint& b, bool depth_test,
               float depth_tolerance, const RGBA8& color) {
    const float dx = b.x - a.x, dy = b.y - a.y;
    const float len = std::max(std::fabs(dx), std::fabs(dy));
    const int steps = static_cast<int>(std::min(std::ceil(len), 65536.0f));
    for (int i = 0; i <= steps; ++i) {
        const float t = steps > 0 ? static_cast<float>(i) / static_cast<float>(steps) : 0.0f;
        const int x = static_cast<int>(std::floor(a.x + t * dx));
        const int y = static_cast<int>(std::floor(a.y + t * dy));
        if (x < sc.x0 || x > sc.x1 || y < sc.y0 || y > sc.y1) continue;
        if (depth_test) {
            const float z = std::clamp(a.z + t * (b.z - a.z), 0.0f, 1.0f);
            if (z > fb.depth_at(x, y) + depth_tolerance) continue;
        }
        fb.at(x, y) = color;
    }
}

}  // namespace

void draw_clip_segment(const BatchPlan& plan, Framebuffer& fb, glm::vec4 a, glm::vec4 b, bool depth_test,
                       float depth_tolerance, const RGBA8& color) {
    if (!clip_segment(plan.planes, a, b)) return;
    WindowPoint wa, wb;
    if (!window_point(a, plan.viewport, wa) || !window_point(b, plan.viewport, wb)) return;
    draw_line(fb, plan.scissor, wa, wb, depth_test, depth_tolerance, color);
}

void draw_wireframe(const Scene& scene, const RenderOptions& options, Framebuffer& fb, const WireframeOptions& wire) {
    if (fb.width != scene.width || fb.height != scene.height) return;
    const std::size_t vcount = scene.vertices.size();
    if (scene.vertices.normal_eye.size() != vcount || scene.vertices.color.size() != vcount) return;
    for_each_drawn_batch(scene, options, [&](const BatchPlan& plan) {
        const bool depth_test = wire.honour_depth && plan.depth_test;
        for_each_drawn_triangle(scene, plan, [&](const std::uint32_t*, const glm::vec4* clip) {
            for (int k = 0; k < 3; ++k)
                draw_clip_segment(plan, fb, clip[k], clip[(k + 1) % 3], depth_test, wireframe_depth_tolerance,
                                  wire.color);
        });
    });
}

}  // namespace glim::render
