#include "renderer/explain_draw.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "renderer/compose.hpp"
#include "renderer/explain_diff.hpp"
#include "renderer/lighting.hpp"
#include "renderer/normals_overlay.hpp"
#include "renderer/batch_plan.hpp"

namespace glim::render {

namespace {

const RGBA8 rim_color{0, 0, 0, 255};
constexpr int rim_radius = 2;    // pixels around the line's centre, dark
constexpr int line_radius = 1;   // coloured
constexpr int label_scale = 2;   // stb_easy_font pixels per font pixel

/// A segment in window coordinates (pixel centres at +0.5).
struct WindowSegment {
    glm::vec2 a, b;
};

/// How eye space maps to one panel's window: projection (and view) and the viewport.
struct Projection {
    glm::mat4 clip_from_eye{1.0f};
    ViewportTransform xf;
    Scissor rect;
};

glm::vec2 to_window(const glm::vec4& c, const ViewportTransform& xf) {
    return {c.x / c.w * xf.sx + xf.tx, c.y / c.w * xf.sy + xf.ty};
}

/// Eye segment p -> q projected, clipped at the near plane (z >= -w, w > 0); false when nothing is left.
bool project(const Projection& pr, const glm::vec3& p, const glm::vec3& q, WindowSegment& out) {
    glm::vec4 a = pr.clip_from_eye * glm::vec4(p, 1.0f), b = pr.clip_from_eye * glm::vec4(q, 1.0f);
    const float da = a.z + a.w, db = b.z + b.w;
    if (!(da >= 0.0f) && !(db >= 0.0f)) return false;
    if (da < 0.0f || db < 0.0f) {
        const float t = da / (da - db);
        const glm::vec4 m = a + t * (b - a);
        (da < 0.0f ? a : b) = m;
    }
    if (!(a.w > 1e-12f) || !(b.w > 1e-12f)) return false;
    out = {to_window(a, pr.xf), to_window(b, pr.xf)};
    return std::isfinite(out.a.x) && std::isfinite(out.a.y) && std::isfinite(out.b.x) && std::isfinite(out.b.y);
}

/// Liang-Barsky: the part of s inside [x0, x1] x [y0, y1]; false when none.
bool clip_to_rect(WindowSegment& s, float x0, float y0, float x1, float y1) {
    float t0 = 0.0f, t1 = 1.0f;
    const glm::vec2 d = s.b - s.a;
    const float p[4] = {-d.x, d.x, -d.y, d.y};
    const float q[4] = {s.a.x - x0, x1 - s.a.x, s.a.y - y0, y1 - s.a.y};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0.0f) {
            if (q[k] < 0.0f) return false;
            continue;
        }
        const float t = q[k] / p[k];
        if (p[k] < 0.0f) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const glm::vec2 a = s.a;
    s = {a + t0 * d, a + t1 * d};
    return true;
}

void plot(Framebuffer& fb, const Scissor& r, int x, int y, int radius, const RGBA8& c) {
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int px = x + dx, py = y + dy;
            if (px >= r.x0 && px <= r.x1 && py >= r.y0 && py <= r.y1) fb.at(px, py) = c;
        }
}

void stroke(Framebuffer& fb, const Scissor& r, WindowSegment s, int radius, const RGBA8& c) {
    const float m = static_cast<float>(radius + 1);
    if (!clip_to_rect(s, static_cast<float>(r.x0) - m, static_cast<float>(r.y0) - m, static_cast<float>(r.x1 + 1) + m,
                      static_cast<float>(r.y1 + 1) + m))
        return;
    const glm::vec2 d = s.b - s.a;
    const int steps = static_cast<int>(std::ceil(std::max(std::fabs(d.x), std::fabs(d.y)))) + 1;
    for (int i = 0; i <= steps; ++i) {
        const glm::vec2 p = s.a + (static_cast<float>(i) / static_cast<float>(steps)) * d;
        plot(fb, r, static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)), radius, c);
    }
}

/// The arrow's shaft and, when it is long enough on screen, two barbs at its tip.
std::vector<WindowSegment> arrow(const WindowSegment& s) {
    std::vector<WindowSegment> parts{s};
    const glm::vec2 d = s.b - s.a;
    const float len = glm::length(d);
    if (!(len > 6.0f)) return parts;
    const glm::vec2 u = d / len, n(-u.y, u.x);
    const float barb = std::min(12.0f, 0.35f * len);
    parts.push_back({s.b, s.b - barb * (0.88f * u + 0.47f * n)});  // about 28 degrees off the shaft
    parts.push_back({s.b, s.b - barb * (0.88f * u - 0.47f * n)});
    return parts;
}

void label(Framebuffer& fb, const Scissor& r, glm::vec2 at, const std::string& text, const RGBA8& c) {
    const int w = text_width(text, label_scale), h = text_height(text, label_scale);
    int x = static_cast<int>(std::lround(at.x)) - w / 2;
    int top = fb.height - 1 - static_cast<int>(std::lround(at.y)) - h / 2;
    // Keep the label inside the panel.
    x = std::clamp(x, r.x0, std::max(r.x0, r.x1 + 1 - w));
    top = std::clamp(top, fb.height - 1 - r.y1, std::max(fb.height - 1 - r.y1, fb.height - r.y0 - h));
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            if (dx != 0 || dy != 0) draw_text(fb, x + dx, top + dy, text, label_scale, rim_color);
    draw_text(fb, x, top, text, label_scale, c);
}

void draw_vectors(Framebuffer& fb, const Projection& pr, const glm::vec3& p, const std::vector<FigureVector>& vs,
                  float length) {
    struct Drawn {
        std::vector<WindowSegment> parts;
        const FigureVector* v;
    };
    std::vector<Drawn> drawn;
    for (const FigureVector& v : vs) {
        WindowSegment s;
        if (project(pr, p, p + length * v.direction, s)) drawn.push_back({arrow(s), &v});
    }
    for (const Drawn& d : drawn)
        for (const WindowSegment& s : d.parts) stroke(fb, pr.rect, s, rim_radius, rim_color);
    for (const Drawn& d : drawn)
        for (const WindowSegment& s : d.parts) stroke(fb, pr.rect, s, line_radius, d.v->color);
    WindowSegment dot;
    if (project(pr, p, p, dot)) {
        plot(fb, pr.rect, static_cast<int>(std::floor(dot.a.x)), static_cast<int>(std::floor(dot.a.y)), 3, rim_color);
        plot(fb, pr.rect, static_cast<int>(std::floor(dot.a.x)), static_cast<int>(std::floor(dot.a.y)), 2,
             RGBA8{255, 255, 255, 255});
    }
    for (const Drawn& d : drawn) {
        const WindowSegment& s = d.parts[0];
        const glm::vec2 dir = s.b - s.a;
        const float len = glm::length(dir);
        const glm::vec2 at = len > 1e-3f ? s.b + (12.0f / len) * dir : s.b + glm::vec2(10.0f, 10.0f);
        label(fb, pr.rect, at, d.v->label, d.v->color);
    }
}

/// eye' = m * eye: a camera at `eye` looking at `target` with `up` (gluLookAt's matrix).
glm::mat4 look_at(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    const glm::vec3 f = safe_normalize(target - eye);
    const glm::vec3 s = safe_normalize(glm::cross(f, up));
    const glm::vec3 u = glm::cross(s, f);
    glm::mat4 m(1.0f);
    for (int k = 0; k < 3; ++k) {
        m[k][0] = s[k];
        m[k][1] = u[k];
        m[k][2] = -f[k];
    }
    m[3][0] = -glm::dot(s, eye);
    m[3][1] = -glm::dot(u, eye);
    m[3][2] = glm::dot(f, eye);
    return m;
}

/// The side view's camera: perpendicular to N and the first light's L (else V), N up.
glm::mat4 side_view(const glm::vec3& p, const std::vector<FigureVector>& vs, float length) {
    glm::vec3 n(0, 0, 1), other(0, 0, 1);
    for (const FigureVector& v : vs) {
        if (v.label == "N") n = v.direction;
        if (v.label == "L" || v.label.rfind("L", 0) == 0) {
            other = v.direction;
            break;
        }
    }
    glm::vec3 w = glm::cross(n, other);
    if (glm::length(w) < 1e-3f) w = glm::cross(n, glm::vec3(0, 0, 1));
    if (glm::length(w) < 1e-3f) w = glm::cross(n, glm::vec3(1, 0, 0));
    w = safe_normalize(w);
    const float distance = std::max(glm::length(p), 4.0f * length);
    return look_at(p + distance * w, p, n);
}

Framebuffer crop(const Framebuffer& fb, const Scissor& r) {
    Framebuffer out(r.x1 - r.x0 + 1, r.y1 - r.y0 + 1);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x) out.at(x, y) = fb.at(r.x0 + x, r.y0 + y);
    return out;
}

}  // namespace

std::vector<FigureVector> figure_vectors(const Scene& scene, const PixelExplanation& e) {
    std::vector<FigureVector> out;
    const SurfaceSample s = surface_sample(scene, e);
    if (!s.valid || !s.lighting.lit) return out;
    const glm::vec3 n = safe_normalize(s.normal);
    if (n == glm::vec3(0)) return out;
    const glm::vec3 v = s.lighting.local_viewer ? safe_normalize(-s.position) : glm::vec3(0, 0, 1);
    out.push_back({"N", n, {90, 170, 255, 255}});
    out.push_back({"V", v, {40, 230, 120, 255}});
    int reaching = 0;
    for (const LightExplanation& le : s.lighting.lights) reaching += !le.outside_cone;
    for (const LightExplanation& le : s.lighting.lights) {
        if (le.outside_cone) continue;
        const glm::vec3 l = safe_normalize(le.to_light);
        if (l == glm::vec3(0)) continue;
        const std::string suffix = reaching > 1 ? std::to_string(le.gl_light) : "";
        out.push_back({"L" + suffix, l, {255, 215, 0, 255}});
        out.push_back({"R" + suffix, safe_normalize(2.0f * glm::dot(n, l) * n - l), {255, 70, 60, 255}});
        const glm::vec3 h = safe_normalize(l + v);
        if (h != glm::vec3(0)) out.push_back({"H" + suffix, h, {235, 100, 255, 255}});
    }
    return out;
}

VectorFigure draw_vector_figure(const Scene& scene, const RenderOptions& options, const PixelExplanation& e,
                                float length) {
    VectorFigure fig;
    const SurfaceSample s = surface_sample(scene, e);
    fig.vectors = figure_vectors(scene, e);
    if (fig.vectors.empty()) return fig;
    fig.point = s.position;
    if (!(length > 0.0f) || !std::isfinite(length))
        length = default_normal_length(scene) / default_normal_length_fraction * default_vector_length_fraction;
    if (!(length > 0.0f) || !std::isfinite(length)) length = 1.0f;
    fig.length = length;

    Projection camera;
    camera.clip_from_eye = s.state->clip_from_eye;
    if (!plan_window(scene, *s.state, camera.rect, camera.xf)) return fig;
    Framebuffer front = render(scene, options);
    draw_vectors(front, camera, s.position, fig.vectors, length);

    // The side view: every state's projection after the side camera's view; eye-space
    // positions, normals and lights stay, so the surface is lit as the camera sees it.
    const glm::mat4 view = side_view(s.position, fig.vectors, length);
    Scene side_scene = scene;
    for (RenderState& st : side_scene.states) st.clip_from_eye = st.clip_from_eye * view;
    Projection side = camera;
    side.clip_from_eye = s.state->clip_from_eye * view;
    Framebuffer side_fb = render(side_scene, options);
    draw_vectors(side_fb, side, s.position, fig.vectors, length);

    fig.image = compose_side_by_side({crop(front, camera.rect), crop(side_fb, camera.rect)},
                                     {"pixel (" + std::to_string(e.x) + ", " + std::to_string(e.y) + ")",
                                      "side view, N up"});
    fig.ok = true;
    return fig;
}

}  // namespace glim::render
