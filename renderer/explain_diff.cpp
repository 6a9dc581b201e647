// glim diff's pixel comparison: the quantities of the lighting equation at
// one pixel of two scenes, from explain_pixel's explanations, in the order
// in which the first one that differs explains the others.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/explain_diff.hpp"
#include "renderer/lighting.hpp"

namespace glim::render {

namespace {

glm::vec3 point_of(const glm::vec4& p) { return p.w != 0.0f ? glm::vec3(p) / p.w : glm::vec3(p); }

/// The state that drew the pixel, or null for the background.
const RenderState* pixel_state(const Scene& scene, const PixelExplanation& e) {
    if (!e.source.drawn) return nullptr;
    std::uint32_t state = 0;
    switch (e.source.kind) {
        case SourceKind::triangle:
            if (e.source.batch >= scene.batches.size()) return nullptr;
            state = scene.batches[e.source.batch].state;
            break;
        case SourceKind::line:
            if (e.source.batch >= scene.line_batches.size()) return nullptr;
            state = scene.line_batches[e.source.batch].state;
            break;
        case SourceKind::point:
            if (e.source.batch >= scene.point_batches.size()) return nullptr;
            state = scene.point_batches[e.source.batch].state;
            break;
    }
    return state < scene.states.size() ? &scene.states[state] : nullptr;
}

}  // namespace

SurfaceSample surface_sample(const Scene& scene, const PixelExplanation& e) {
    SurfaceSample s;
    s.state = pixel_state(scene, e);
    if (!s.state) return s;
    s.shading = e.shading;
    const bool filled = e.source.kind == SourceKind::triangle && e.unfilled_edge < 0;
    if (e.shading == ShadeModel::phong && s.state->lighting) {
        s.lighting = e.fragment;
    } else if (!filled) {
        // A point, a line or an unfilled polygon's edge: the provoking vertex's lighting.
        const int k = std::clamp(e.provoking, 0, std::max(0, e.vertex_count - 1));
        s.lighting = e.vertices[k].lighting;
    } else {
        const std::uint32_t vcount = static_cast<std::uint32_t>(scene.vertices.size());
        glm::vec3 p(0), n(0);
        glm::vec4 c(0);
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = e.vertices[k].index;
            if (v >= vcount) return s;
            p += e.barycentric[k] * point_of(scene.vertices.position_eye[v]);
            n += e.barycentric[k] * scene.vertices.normal_eye[v];
            c += e.barycentric[k] * scene.vertices.color[v];
        }
        if (e.shading == ShadeModel::flat) {
            const std::uint32_t pv = e.provoking_index;
            if (pv >= vcount) return s;
            n = scene.vertices.normal_eye[pv];
            c = scene.vertices.color[pv];
        }
        if (s.state->lighting) {
            const LightingContext lc = prepare_lighting(*s.state);
            const int face = lc.two_side && e.back_facing ? 1 : 0;
            s.lighting = explain_lighting(*s.state, lc, face, p, face == 1 ? -n : n, c);
        } else {
            s.lighting = explain_unlit(c);
            s.lighting.position_eye = p;
            s.lighting.normal_eye = n;
        }
    }
    s.position = s.lighting.position_eye;
    s.normal = s.lighting.normal_eye;
    s.valid = true;
    return s;
}

namespace {

bool same(float a, float b) {
    if (a == b) return true;
    if (!std::isfinite(a) || !std::isfinite(b)) return false;
    return std::fabs(a - b) <= 1e-4f * std::max({1.0f, std::fabs(a), std::fabs(b)});
}
bool same(const glm::vec4& a, const glm::vec4& b) {
    return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z) && same(a.w, b.w);
}

/// A light position as the equation uses it: the unit direction for w = 0 (its scale does
/// not matter), the point for w != 0 (w itself neither), with the fourth component 0 or 1.
glm::vec4 light_position(const glm::vec4& p) {
    if (p.w == 0.0f) return glm::vec4(safe_normalize(glm::vec3(p)), 0.0f);
    return glm::vec4(glm::vec3(p) / p.w, 1.0f);
}

struct Collector {
    std::vector<PixelDifference> out;
    void check(DiffQuantity q, const glm::vec4& a, const glm::vec4& b, int light = -1) {
        if (!same(a, b)) out.push_back({q, light, a, b});
    }
    void check(DiffQuantity q, float a, float b, int light = -1) { check(q, glm::vec4(a, 0, 0, 0), glm::vec4(b, 0, 0, 0), light); }
};

glm::vec4 rgb(const glm::vec3& v) { return glm::vec4(v, 0.0f); }
glm::vec4 rgb(const glm::vec4& v) { return glm::vec4(glm::vec3(v), 0.0f); }

/// Whether GL_LIGHTi contributes at this pixel's state.
bool light_on(const RenderState* st, int i) { return st && st->lighting && st->lights[i].enabled; }

void compare_lights(const RenderState& a, const RenderState& b, Collector& c) {
    for (int i = 0; i < max_lights; ++i) {
        const bool on_a = light_on(&a, i), on_b = light_on(&b, i);
        if (on_a != on_b) c.check(DiffQuantity::light_enabled, on_a ? 1.0f : 0.0f, on_b ? 1.0f : 0.0f, i);
    }
    for (int i = 0; i < max_lights; ++i) {
        if (!light_on(&a, i) || !light_on(&b, i)) continue;
        const Light& la = a.lights[i];
        const Light& lb = b.lights[i];
        c.check(DiffQuantity::light_position, light_position(la.position_eye), light_position(lb.position_eye), i);
        const bool spot_a = la.spot_cutoff != 180.0f, spot_b = lb.spot_cutoff != 180.0f;
        if (spot_a || spot_b)
            c.check(DiffQuantity::light_spot_direction, glm::vec4(safe_normalize(la.spot_direction_eye), 0.0f),
                    glm::vec4(safe_normalize(lb.spot_direction_eye), 0.0f), i);
        c.check(DiffQuantity::light_ambient, la.ambient, lb.ambient, i);
        c.check(DiffQuantity::light_diffuse, la.diffuse, lb.diffuse, i);
        c.check(DiffQuantity::light_specular, la.specular, lb.specular, i);
        // Attenuation applies to positional lights only.
        if (la.position_eye.w != 0.0f || lb.position_eye.w != 0.0f)
            c.check(DiffQuantity::light_attenuation,
                    glm::vec4(la.constant_attenuation, la.linear_attenuation, la.quadratic_attenuation, 0),
                    glm::vec4(lb.constant_attenuation, lb.linear_attenuation, lb.quadratic_attenuation, 0), i);
        if (spot_a || spot_b)
            c.check(DiffQuantity::light_spot, glm::vec4(la.spot_exponent, la.spot_cutoff, 0, 0),
                    glm::vec4(lb.spot_exponent, lb.spot_cutoff, 0, 0), i);
    }
}

void compare_material(const LightingExplanation& a, const LightingExplanation& b, Collector& c) {
    c.check(DiffQuantity::material_ambient, a.ambient_cm, b.ambient_cm);
    c.check(DiffQuantity::material_diffuse, a.diffuse_cm, b.diffuse_cm);
    c.check(DiffQuantity::material_specular, a.specular_cm, b.specular_cm);
    c.check(DiffQuantity::material_emission, a.emission_cm, b.emission_cm);
    // The shininess matters only where there is a highlight to shape.
    const bool has_specular = a.specular_cm != glm::vec4(0, 0, 0, a.specular_cm.a) ||
                              b.specular_cm != glm::vec4(0, 0, 0, b.specular_cm.a);
    if (has_specular) c.check(DiffQuantity::material_shininess, a.shininess, b.shininess);
}

void compare_light_model(const RenderState& sa, const RenderState& sb, Collector& c) {
    const LightModel& a = sa.light_model;
    const LightModel& b = sb.light_model;
    c.check(DiffQuantity::global_ambient, rgb(a.ambient), rgb(b.ambient));
    c.check(DiffQuantity::local_viewer, a.local_viewer ? 1.0f : 0.0f, b.local_viewer ? 1.0f : 0.0f);
    c.check(DiffQuantity::two_side, a.two_side ? 1.0f : 0.0f, b.two_side ? 1.0f : 0.0f);
    c.check(DiffQuantity::separate_specular, a.separate_specular ? 1.0f : 0.0f, b.separate_specular ? 1.0f : 0.0f);
    c.check(DiffQuantity::specular_model, a.specular_model == SpecularModel::reflection ? 1.0f : 0.0f,
            b.specular_model == SpecularModel::reflection ? 1.0f : 0.0f);
}

const LightExplanation* find_light(const LightingExplanation& l, int gl_light) {
    for (const LightExplanation& le : l.lights)
        if (le.gl_light == gl_light) return &le;
    return nullptr;
}

void compare_terms(const LightingExplanation& a, const LightingExplanation& b, Collector& c) {
    c.check(DiffQuantity::term_emission, rgb(a.emission_cm), rgb(b.emission_cm));
    c.check(DiffQuantity::term_global_ambient, rgb(a.global_ambient), rgb(b.global_ambient));
    for (int i = 0; i < max_lights; ++i) {
        const LightExplanation* la = find_light(a, i);
        const LightExplanation* lb = find_light(b, i);
        if (!la || !lb) continue;
        c.check(DiffQuantity::term_ambient, rgb(la->ambient), rgb(lb->ambient), i);
        c.check(DiffQuantity::term_diffuse, rgb(la->diffuse), rgb(lb->diffuse), i);
        c.check(DiffQuantity::term_specular, rgb(la->specular), rgb(lb->specular), i);
    }
}

glm::vec4 rgba8(const RGBA8& c) { return {float(c.r), float(c.g), float(c.b), float(c.a)}; }

}  // namespace

std::vector<PixelDifference> compare_pixels(const Scene& sa, const PixelExplanation& ea, const Scene& sb,
                                            const PixelExplanation& eb) {
    Collector c;
    auto kind = [](const PixelExplanation& e) {
        return !e.source.drawn ? 0.0f : 1.0f + static_cast<float>(e.source.kind);
    };
    if (kind(ea) != kind(eb)) {
        c.check(DiffQuantity::coverage, kind(ea), kind(eb));
        return c.out;
    }
    if (!ea.source.drawn) {
        c.check(DiffQuantity::clear_color, ea.clear_color, eb.clear_color);
        if (c.out.empty()) c.check(DiffQuantity::color, rgba8(ea.rgba8), rgba8(eb.rgba8));
        return c.out;
    }
    const SurfaceSample a = surface_sample(sa, ea), b = surface_sample(sb, eb);
    if (!a.valid || !b.valid) {
        c.check(DiffQuantity::color, rgba8(ea.rgba8), rgba8(eb.rgba8));
        return c.out;
    }
    // A different surface point (the geometry or the camera) changes everything in eye space
    // after it, lights given after gluLookAt included: it comes first.
    c.check(DiffQuantity::point, glm::vec4(a.position, 0), glm::vec4(b.position, 0));
    c.check(DiffQuantity::shading, static_cast<float>(ea.shading), static_cast<float>(eb.shading));
    const bool lit_a = a.state->lighting, lit_b = b.state->lighting;
    if (lit_a != lit_b) {
        c.check(DiffQuantity::lighting, lit_a ? 1.0f : 0.0f, lit_b ? 1.0f : 0.0f);
        return c.out;
    }
    if (lit_a) compare_lights(*a.state, *b.state, c);
    if (lit_a) {
        c.check(DiffQuantity::face, static_cast<float>(a.lighting.face), static_cast<float>(b.lighting.face));
        c.check(DiffQuantity::normal, glm::vec4(safe_normalize(a.normal), glm::length(a.normal)),
                glm::vec4(safe_normalize(b.normal), glm::length(b.normal)));
        compare_material(a.lighting, b.lighting, c);
        compare_light_model(*a.state, *b.state, c);
        compare_terms(a.lighting, b.lighting, c);
    } else {
        c.check(DiffQuantity::unlit_color, a.lighting.input_color, b.lighting.input_color);
    }
    c.check(DiffQuantity::color, rgba8(ea.rgba8), rgba8(eb.rgba8));
    return c.out;
}

}  // namespace glim::render
