// GlContext's evaluators (GL 1.x section 5.1) as Mesa runs them (vbo/vbo_exec_eval.c,
// vbo_exec_api.c): an evaluation sets the current normal and colour from their enabled
// maps and then issues the vertex, through the immediate-mode entry points, so the
// values land in the Scene as glNormal/glColor/glVertex would put them. Texture
// coordinate and colour index maps are stored and queryable; the Scene carries neither,
// so evaluating them changes nothing. Every command here is compiled into lists.
#include <algorithm>
#include <cmath>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

constexpr std::string_view in_begin_end = "not allowed between glBegin and glEnd";
constexpr std::string_view non_finite = "glim rejects NaN and infinite values in GL calls";

constexpr int map_color = 0, map_normal = 2, map_texcoord1 = 3, map_vertex3 = 7, map_vertex4 = 8;

bool finite(std::initializer_list<float> v) {
    return std::all_of(v.begin(), v.end(), [](float x) { return std::isfinite(x); });
}

}  // namespace

bool GlContext::evaluator_enabled(GLenum cap) const {
    bool on = false;
    return is_enabled(cap, on) && on;
}

GlStatus GlContext::map1(GLenum target, float u1, float u2, int stride, int order, std::span<const float> points) {
    if (GlStatus s; compiled_only(s, ListOp::map1, target, u1, u2, stride, order, points)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    // Mesa's order of checks (main/eval.c map1).
    if (u1 == u2) return fail(GlError::invalid_value, "glMap1 needs u1 != u2");
    if (order < 1 || order > max_eval_order) return fail(GlError::invalid_value, "the order must be 1 ... GL_MAX_EVAL_ORDER (30)");
    const int k = evaluator_components(target);
    const int index = evaluator_index(target, false);
    if (index < 0) return fail(GlError::invalid_enum, "glMap1 takes GL_MAP1_VERTEX_3 ... GL_MAP1_TEXTURE_COORD_4");
    if (stride < k) return fail(GlError::invalid_value, "the stride must be at least the map's component count");
    if (!finite({u1, u2})) return fail(GlError::invalid_value, non_finite);
    if (points.size() != static_cast<std::size_t>(order * k))
        return fail(GlError::invalid_value, "glMap1 was given fewer control points than its order");
    if (!std::all_of(points.begin(), points.end(), [](float x) { return std::isfinite(x); }))
        return fail(GlError::invalid_value, non_finite);
    Map1& m = eval_.map1[index];
    m.u1 = u1;
    m.u2 = u2;
    m.du = 1.0f / (u2 - u1);
    m.order = order;
    m.points.assign(points.begin(), points.end());
    return gl_ok;
}

GlStatus GlContext::map2(GLenum target, float u1, float u2, int ustride, int uorder, float v1, float v2, int vstride,
                         int vorder, std::span<const float> points) {
    if (GlStatus s; compiled_only(s, ListOp::map2, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points))
        return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (u1 == u2) return fail(GlError::invalid_value, "glMap2 needs u1 != u2");
    if (v1 == v2) return fail(GlError::invalid_value, "glMap2 needs v1 != v2");
    if (uorder < 1 || uorder > max_eval_order || vorder < 1 || vorder > max_eval_order)
        return fail(GlError::invalid_value, "the orders must be 1 ... GL_MAX_EVAL_ORDER (30)");
    const int k = evaluator_components(target);
    const int index = evaluator_index(target, true);
    if (index < 0) return fail(GlError::invalid_enum, "glMap2 takes GL_MAP2_VERTEX_3 ... GL_MAP2_TEXTURE_COORD_4");
    if (ustride < k || vstride < k) return fail(GlError::invalid_value, "the strides must be at least the map's component count");
    if (!finite({u1, u2, v1, v2})) return fail(GlError::invalid_value, non_finite);
    if (points.size() != static_cast<std::size_t>(uorder * vorder * k))
        return fail(GlError::invalid_value, "glMap2 was given fewer control points than its orders");
    if (!std::all_of(points.begin(), points.end(), [](float x) { return std::isfinite(x); }))
        return fail(GlError::invalid_value, non_finite);
    Map2& m = eval_.map2[index];
    m.u1 = u1;
    m.u2 = u2;
    m.du = 1.0f / (u2 - u1);
    m.v1 = v1;
    m.v2 = v2;
    m.dv = 1.0f / (v2 - v1);
    m.uorder = uorder;
    m.vorder = vorder;
    m.points.assign(points.begin(), points.end());
    return gl_ok;
}

GlStatus GlContext::map_grid1(int un, float u1, float u2) {
    if (GlStatus s; compiled_only(s, ListOp::map_grid1, un, u1, u2)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (un < 1) return fail(GlError::invalid_value, "glMapGrid1 takes un >= 1");
    if (!finite({u1, u2})) return fail(GlError::invalid_value, non_finite);
    EvalGrids& g = eval_.grids;
    g.un = un;
    g.u1 = u1;
    g.u2 = u2;
    g.du = (u2 - u1) / static_cast<float>(un);
    return gl_ok;
}

GlStatus GlContext::map_grid2(int un, float u1, float u2, int vn, float v1, float v2) {
    if (GlStatus s; compiled_only(s, ListOp::map_grid2, un, u1, u2, vn, v1, v2)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (un < 1 || vn < 1) return fail(GlError::invalid_value, "glMapGrid2 takes un >= 1 and vn >= 1");
    if (!finite({u1, u2, v1, v2})) return fail(GlError::invalid_value, non_finite);
    EvalGrids& g = eval_.grids;
    g.un2 = un;
    g.u21 = u1;
    g.u22 = u2;
    g.du2 = (u2 - u1) / static_cast<float>(un);
    g.vn2 = vn;
    g.v21 = v1;
    g.v22 = v2;
    g.dv2 = (v2 - v1) / static_cast<float>(vn);
    return gl_ok;
}

// ---------------------------------------------------------------- evaluation

GlStatus GlContext::evaluate1(float u) {
    ListQuiet quiet(lists_);  // the evaluation is what was compiled, not the calls it makes
    float out[4];
    const auto eval = [&](int index, int dim) {
        const Map1& m = eval_.map1[index];
        out[0] = out[1] = out[2] = 0.0f;
        out[3] = 1.0f;
        horner_curve(m.points.data(), dim, out, (u - m.u1) * m.du, dim, m.order);
    };
    if (evaluator_enabled(GL_MAP1_NORMAL)) {
        eval(map_normal, 3);
        if (GlStatus s = normal(out[0], out[1], out[2]); !s) return s;
    }
    if (evaluator_enabled(GL_MAP1_COLOR_4)) {
        eval(map_color, 4);
        if (GlStatus s = color(out[0], out[1], out[2], out[3]); !s) return s;
    }
    // The texture-coordinate map of most components wins; the others keep (s, 0, 0, 1)'s defaults.
    for (int n = 4; n >= 1; --n) {
        if (!evaluator_enabled(GL_MAP1_TEXTURE_COORD_1 + static_cast<GLenum>(n - 1))) continue;
        eval(map_texcoord1 + n - 1, n);
        if (GlStatus s = tex_coord(out[0], out[1], out[2], out[3]); !s) return s;
        break;
    }
    // Without a vertex map an evaluation only sets the other attributes.
    if (evaluator_enabled(GL_MAP1_VERTEX_4)) eval(map_vertex4, 4);
    else if (evaluator_enabled(GL_MAP1_VERTEX_3)) eval(map_vertex3, 3);
    else return gl_ok;
    return vertex(out[0], out[1], out[2], out[3]);
}

GlStatus GlContext::evaluate2(float u, float v) {
    ListQuiet quiet(lists_);
    float out[4];
    const auto eval = [&](int index, int dim) {
        const Map2& m = eval_.map2[index];
        out[0] = out[1] = out[2] = 0.0f;
        out[3] = 1.0f;
        horner_surface(m, out, (u - m.u1) * m.du, (v - m.v1) * m.dv, dim);
    };
    if (evaluator_enabled(GL_MAP2_NORMAL)) {
        eval(map_normal, 3);
        if (GlStatus s = normal(out[0], out[1], out[2]); !s) return s;
    }
    if (evaluator_enabled(GL_MAP2_COLOR_4)) {
        eval(map_color, 4);
        if (GlStatus s = color(out[0], out[1], out[2], out[3]); !s) return s;
    }
    // The texture-coordinate map of most components wins; the others keep (s, 0, 0, 1)'s defaults.
    for (int n = 4; n >= 1; --n) {
        if (!evaluator_enabled(GL_MAP2_TEXTURE_COORD_1 + static_cast<GLenum>(n - 1))) continue;
        eval(map_texcoord1 + n - 1, n);
        if (GlStatus s = tex_coord(out[0], out[1], out[2], out[3]); !s) return s;
        break;
    }
    int index, dim;
    if (evaluator_enabled(GL_MAP2_VERTEX_4)) index = map_vertex4, dim = 4;
    else if (evaluator_enabled(GL_MAP2_VERTEX_3)) index = map_vertex3, dim = 3;
    else return gl_ok;
    if (!evaluator_enabled(GL_AUTO_NORMAL)) {
        eval(index, dim);
        return vertex(out[0], out[1], out[2], out[3]);
    }
    // GL_AUTO_NORMAL: the normal is the cross product of the partial derivatives
    // (of the projected surface for a 4-D map), normalized; it replaces a normal map's.
    const Map2& m = eval_.map2[index];
    float p[4] = {0, 0, 0, 1}, du[4] = {}, dv[4] = {};
    de_casteljau_surface(m, p, du, dv, (u - m.u1) * m.du, (v - m.v1) * m.dv, dim);
    if (dim == 4) {
        for (int k = 0; k < 3; ++k) du[k] = du[k] * p[3] - du[3] * p[k];
        for (int k = 0; k < 3; ++k) dv[k] = dv[k] * p[3] - dv[3] * p[k];
    }
    float n[3] = {du[1] * dv[2] - du[2] * dv[1], du[2] * dv[0] - du[0] * dv[2], du[0] * dv[1] - du[1] * dv[0]};
    const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    if (len2 > 0.0f) {
        const float inv = 1.0f / std::sqrt(len2);
        for (float& c : n) c *= inv;
    }
    if (GlStatus s = normal(n[0], n[1], n[2]); !s) return s;
    return vertex(p[0], p[1], p[2], p[3]);
}

GlStatus GlContext::eval_coord1(float u) {
    if (GlStatus s; compiled_only(s, ListOp::eval_coord1, u)) return s;
    if (!std::isfinite(u)) return fail(GlError::invalid_value, non_finite);
    return evaluate1(u);
}

GlStatus GlContext::eval_coord2(float u, float v) {
    if (GlStatus s; compiled_only(s, ListOp::eval_coord2, u, v)) return s;
    if (!finite({u, v})) return fail(GlError::invalid_value, non_finite);
    return evaluate2(u, v);
}

// glEvalPoint computes its parameter from the grid each time: u1 + i (u2 - u1) / n.
GlStatus GlContext::eval_point1(std::int32_t i) {
    if (GlStatus s; compiled_only(s, ListOp::eval_point1, i)) return s;
    const EvalGrids& g = eval_.grids;
    const float du = (g.u2 - g.u1) / static_cast<float>(g.un);
    return evaluate1(static_cast<float>(i) * du + g.u1);
}

GlStatus GlContext::eval_point2(std::int32_t i, std::int32_t j) {
    if (GlStatus s; compiled_only(s, ListOp::eval_point2, i, j)) return s;
    const EvalGrids& g = eval_.grids;
    const float du = (g.u22 - g.u21) / static_cast<float>(g.un2);
    const float dv = (g.v22 - g.v21) / static_cast<float>(g.vn2);
    return evaluate2(static_cast<float>(i) * du + g.u21, static_cast<float>(j) * dv + g.v21);
}

// glEvalMesh steps its parameters by adding the grid's step in float (Mesa's), where
// the specification computes u1 + i du; the result differs in the last bits.
GlStatus GlContext::eval_mesh1(GLenum mode, std::int32_t i1, std::int32_t i2) {
    if (GlStatus s; compiled_only(s, ListOp::eval_mesh1, mode, i1, i2)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    GLenum primitive;
    if (mode == GL_POINT) primitive = GL_POINTS;
    else if (mode == GL_LINE) primitive = GL_LINE_STRIP;
    else return fail(GlError::invalid_enum, "glEvalMesh1 takes GL_POINT or GL_LINE");
    if (!evaluator_enabled(GL_MAP1_VERTEX_4) && !evaluator_enabled(GL_MAP1_VERTEX_3)) return gl_ok;
    ListQuiet quiet(lists_);
    const float du = eval_.grids.du;
    float u = eval_.grids.u1 + static_cast<float>(i1) * du;
    if (GlStatus s = begin(primitive); !s) return s;
    GlStatus first = gl_ok;
    // 64-bit counters: i2 may be INT_MAX. A failed evaluation (the vertex limit) stops the mesh.
    for (std::int64_t i = i1; i <= i2 && first; ++i, u += du) first = evaluate1(u);
    if (GlStatus s = end(); first) first = s;
    return first;
}

GlStatus GlContext::eval_mesh2(GLenum mode, std::int32_t i1, std::int32_t i2, std::int32_t j1, std::int32_t j2) {
    if (GlStatus s; compiled_only(s, ListOp::eval_mesh2, mode, i1, i2, j1, j2)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (mode != GL_POINT && mode != GL_LINE && mode != GL_FILL)
        return fail(GlError::invalid_enum, "glEvalMesh2 takes GL_POINT, GL_LINE or GL_FILL");
    if (!evaluator_enabled(GL_MAP2_VERTEX_4) && !evaluator_enabled(GL_MAP2_VERTEX_3)) return gl_ok;
    ListQuiet quiet(lists_);
    const EvalGrids& g = eval_.grids;
    const float du = g.du2, dv = g.dv2;
    const float v1 = g.v21 + static_cast<float>(j1) * dv;
    const float u1 = g.u21 + static_cast<float>(i1) * du;
    GlStatus first = gl_ok;
    const auto strip = [&](GLenum primitive, auto&& body) {
        if (!first) return;
        if (GlStatus s = begin(primitive); !s) {
            first = s;
            return;
        }
        body();
        if (GlStatus s = end(); first) first = s;
    };
    const auto eval = [&](float u, float v) {
        if (first) first = evaluate2(u, v);
    };
    switch (mode) {
        case GL_POINT:
            strip(GL_POINTS, [&] {
                float v = v1;
                for (std::int64_t j = j1; j <= j2 && first; ++j, v += dv) {
                    float u = u1;
                    for (std::int64_t i = i1; i <= i2 && first; ++i, u += du) eval(u, v);
                }
            });
            break;
        case GL_LINE: {
            // Every row, then every column, each a line strip.
            float v = v1;
            for (std::int64_t j = j1; j <= j2 && first; ++j, v += dv)
                strip(GL_LINE_STRIP, [&] {
                    float u = u1;
                    for (std::int64_t i = i1; i <= i2 && first; ++i, u += du) eval(u, v);
                });
            float u = u1;
            for (std::int64_t i = i1; i <= i2 && first; ++i, u += du)
                strip(GL_LINE_STRIP, [&] {
                    float vv = v1;
                    for (std::int64_t j = j1; j <= j2 && first; ++j, vv += dv) eval(u, vv);
                });
            break;
        }
        default: {
            // One triangle strip per row, through (u, v) and (u, v + dv) (the
            // specification's quad strip has the other diagonal).
            float v = v1;
            for (std::int64_t j = j1; j < j2 && first; ++j, v += dv)
                strip(GL_TRIANGLE_STRIP, [&] {
                    float u = u1;
                    for (std::int64_t i = i1; i <= i2 && first; ++i, u += du) {
                        eval(u, v);
                        eval(u, v + dv);
                    }
                });
            break;
        }
    }
    return first;
}

GlStatus GlContext::get_map(GLenum target, GLenum query, std::vector<float>& out) const {
    out.clear();
    const int i1 = evaluator_index(target, false), i2 = evaluator_index(target, true);
    if (i1 < 0 && i2 < 0) return fail(GlError::invalid_enum, "glGetMap takes a GL_MAP1_* or GL_MAP2_* target");
    switch (query) {
        case GL_COEFF:
            if (i1 >= 0) out = eval_.map1[i1].points;
            else out = eval_.map2[i2].points;
            return gl_ok;
        case GL_ORDER:
            if (i1 >= 0) out = {static_cast<float>(eval_.map1[i1].order)};
            else out = {static_cast<float>(eval_.map2[i2].uorder), static_cast<float>(eval_.map2[i2].vorder)};
            return gl_ok;
        case GL_DOMAIN:
            if (i1 >= 0) out = {eval_.map1[i1].u1, eval_.map1[i1].u2};
            else out = {eval_.map2[i2].u1, eval_.map2[i2].u2, eval_.map2[i2].v1, eval_.map2[i2].v2};
            return gl_ok;
        default: return fail(GlError::invalid_enum, "glGetMap takes GL_COEFF, GL_ORDER or GL_DOMAIN");
    }
}

}  // namespace glim::gl
