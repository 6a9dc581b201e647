// GLU quadric tessellation. Bit-identical output needs libGLU's exact mix of
// precisions: angles are computed in double and stored in float, their sines
// are taken in double (libm) and stored in float, and products of two stored
// floats are float products. Each expression below spells out its precision
// with explicit casts; this file is compiled with -ffp-contract=off so no
// multiply-add is fused (libGLU's x86-64 build has no FMA either).
#include "geometry/glu_quadric.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace glim::geometry {
namespace {

// libGLU sizes its sine/cosine tables with 240 entries and clamps slices
// (and the sphere's stacks) to 239 before validating.
constexpr int cache_size = 240;
constexpr double pi = 3.14159265358979323846;

using Table = std::array<float, cache_size>;

float sin_f(float angle) { return static_cast<float>(std::sin(static_cast<double>(angle))); }
float cos_f(float angle) { return static_cast<float>(std::cos(static_cast<double>(angle))); }

// 1 - (float)i / n, and (float)i / n, as libGLU computes texture coordinates.
float ratio_f(int i, int n) { return static_cast<float>(i) / static_cast<float>(n); }
float one_minus_ratio_f(int i, int n) { return 1.0f - ratio_f(i, n); }

enum class Normals { none, flat, smooth };

Normals normals_of(const QuadricState& q)
{
    // libGLU's switches treat anything but GLU_FLAT / GLU_SMOOTH as GLU_NONE.
    if (q.normals == glu_smooth) return Normals::smooth;
    if (q.normals == glu_flat) return Normals::flat;
    return Normals::none;
}

} // namespace

GluStatus glu_quadric_normals(QuadricState& q, GLenum normals)
{
    if (normals != glu_smooth && normals != glu_flat && normals != glu_none) return GluStatus::invalid_enum;
    q.normals = normals;
    return GluStatus::ok;
}

GluStatus glu_quadric_orientation(QuadricState& q, GLenum orientation)
{
    if (orientation != glu_outside && orientation != glu_inside) return GluStatus::invalid_enum;
    q.orientation = orientation;
    return GluStatus::ok;
}

GluStatus glu_quadric_draw_style(QuadricState& q, GLenum draw_style)
{
    if (draw_style != glu_point && draw_style != glu_line && draw_style != glu_fill &&
        draw_style != glu_silhouette)
        return GluStatus::invalid_enum;
    q.draw_style = draw_style;
    return GluStatus::ok;
}

GluStatus glu_cylinder(GlSink& gl, const QuadricState& q, double base_radius, double top_radius,
                       double height, int slices, int stacks)
{
    slices = std::min(slices, cache_size - 1);
    if (slices < 2 || stacks < 1 || base_radius < 0.0 || top_radius < 0.0 || height < 0.0)
        return GluStatus::invalid_value;

    // The side's slope: float radius difference, its length via a double sqrt.
    const float delta_radius = static_cast<float>(base_radius - top_radius);
    const float length = static_cast<float>(
        std::sqrt(static_cast<double>(delta_radius * delta_radius) + height * height));
    if (length == 0.0f) return GluStatus::invalid_value;
    if (q.draw_style != glu_fill) return GluStatus::unsupported_draw_style;

    const Normals normals = normals_of(q);
    const bool outside = q.orientation == glu_outside;
    const float z_normal = delta_radius / length;
    const float xy_normal_ratio = static_cast<float>(height / static_cast<double>(length));
    // The side normal's xy part is xy_normal_ratio * (sin, cos), multiplied in
    // double (the float ratio times libm's double sine).
    const double xy_signed = outside ? static_cast<double>(xy_normal_ratio)
                                     : -static_cast<double>(xy_normal_ratio);

    Table sin_v{}, cos_v{}, sin_n{}, cos_n{};
    for (int i = 0; i < slices; ++i) {
        const float angle = static_cast<float>(2 * pi * i / slices);
        sin_v[i] = sin_f(angle);
        cos_v[i] = cos_f(angle);
        if (normals == Normals::smooth) {
            sin_n[i] = static_cast<float>(xy_signed * std::sin(static_cast<double>(angle)));
            cos_n[i] = static_cast<float>(xy_signed * std::cos(static_cast<double>(angle)));
        }
    }
    if (normals == Normals::flat) {
        // Flat normals face the middle of each slice, half a step back.
        for (int i = 0; i < slices; ++i) {
            const float angle = static_cast<float>(2 * pi * (i - 0.5) / slices);
            sin_n[i] = static_cast<float>(xy_signed * std::sin(static_cast<double>(angle)));
            cos_n[i] = static_cast<float>(xy_signed * std::cos(static_cast<double>(angle)));
        }
    }
    sin_v[slices] = sin_v[0];
    cos_v[slices] = cos_v[0];
    sin_n[slices] = sin_n[0];
    cos_n[slices] = cos_n[0];

    for (int j = 0; j < stacks; ++j) {
        const float z_low = static_cast<float>(j * height / stacks);
        const float z_high = static_cast<float>((j + 1) * height / stacks);
        const float radius_low =
            static_cast<float>(base_radius - static_cast<double>(delta_radius * ratio_f(j, stacks)));
        const float radius_high =
            static_cast<float>(base_radius - static_cast<double>(delta_radius * ratio_f(j + 1, stacks)));

        gl.begin(gl_quad_strip);
        for (int i = 0; i <= slices; ++i) {
            if (normals != Normals::none) gl.normal(sin_n[i], cos_n[i], z_normal);
            const float s = one_minus_ratio_f(i, slices);
            if (outside) {
                if (q.texture) gl.tex_coord(s, ratio_f(j, stacks));
                gl.vertex(radius_low * sin_v[i], radius_low * cos_v[i], z_low);
                if (q.texture) gl.tex_coord(s, ratio_f(j + 1, stacks));
                gl.vertex(radius_high * sin_v[i], radius_high * cos_v[i], z_high);
            } else {
                if (q.texture) gl.tex_coord(s, ratio_f(j + 1, stacks));
                gl.vertex(radius_high * sin_v[i], radius_high * cos_v[i], z_high);
                if (q.texture) gl.tex_coord(s, ratio_f(j, stacks));
                gl.vertex(radius_low * sin_v[i], radius_low * cos_v[i], z_low);
            }
        }
        gl.end();
    }
    return GluStatus::ok;
}

GluStatus glu_disk(GlSink& gl, const QuadricState& q, double inner_radius, double outer_radius,
                   int slices, int loops)
{
    return glu_partial_disk(gl, q, inner_radius, outer_radius, slices, loops, 0.0, 360.0);
}

GluStatus glu_partial_disk(GlSink& gl, const QuadricState& q, double inner_radius,
                           double outer_radius, int slices, int loops, double start_angle,
                           double sweep_angle)
{
    slices = std::min(slices, cache_size - 1);
    if (slices < 2 || loops < 1 || outer_radius <= 0.0 || inner_radius < 0.0 ||
        inner_radius > outer_radius)
        return GluStatus::invalid_value;
    if (q.draw_style != glu_fill) return GluStatus::unsupported_draw_style;

    // libGLU maps a sweep below -360 to +360 (not -360), and turns a negative
    // sweep into a positive one starting at the other end.
    if (sweep_angle < -360.0) sweep_angle = 360.0;
    if (sweep_angle > 360.0) sweep_angle = 360.0;
    if (sweep_angle < 0) {
        start_angle += sweep_angle;
        sweep_angle = -sweep_angle;
    }

    const bool outside = q.orientation == glu_outside;
    const float delta_radius = static_cast<float>(outer_radius - inner_radius);
    const float angle_offset = static_cast<float>(start_angle / 180.0 * pi);

    Table sin_v{}, cos_v{};
    for (int i = 0; i <= slices; ++i) {
        const float angle = static_cast<float>(static_cast<double>(angle_offset) +
                                               ((pi * sweep_angle) / 180.0) * i / slices);
        sin_v[i] = sin_f(angle);
        cos_v[i] = cos_f(angle);
    }
    if (sweep_angle == 360.0) {
        sin_v[slices] = sin_v[0];
        cos_v[slices] = cos_v[0];
    }

    if (normals_of(q) != Normals::none) gl.normal(0.0f, 0.0f, outside ? 1.0f : -1.0f);

    // Texture coordinates: the float product plus 0.5 in double, then float.
    auto tex = [&](float tex_radius, int i) {
        gl.tex_coord(static_cast<float>(static_cast<double>(tex_radius * sin_v[i]) + 0.5),
                     static_cast<float>(static_cast<double>(tex_radius * cos_v[i]) + 0.5));
    };
    auto ring_radius = [&](int j) {
        return static_cast<float>(outer_radius - static_cast<double>(delta_radius * ratio_f(j, loops)));
    };
    auto tex_radius_of = [&](float radius) {
        return static_cast<float>(static_cast<double>(radius) / outer_radius / 2);
    };

    int finish = loops;
    if (inner_radius == 0.0) {
        // The innermost loop is a fan around the centre.
        finish = loops - 1;
        gl.begin(gl_triangle_fan);
        if (q.texture) gl.tex_coord(0.5f, 0.5f);
        gl.vertex(0.0f, 0.0f, 0.0f);
        const float radius_low = ring_radius(loops - 1);
        const float tex_low = q.texture ? tex_radius_of(radius_low) : 0.0f;
        for (int k = 0; k <= slices; ++k) {
            const int i = outside ? slices - k : k;
            if (q.texture) tex(tex_low, i);
            gl.vertex(radius_low * sin_v[i], radius_low * cos_v[i], 0.0f);
        }
        gl.end();
    }
    for (int j = 0; j < finish; ++j) {
        const float radius_low = ring_radius(j);
        const float radius_high = ring_radius(j + 1);
        const float tex_low = q.texture ? tex_radius_of(radius_low) : 0.0f;
        const float tex_high = q.texture ? tex_radius_of(radius_high) : 0.0f;

        gl.begin(gl_quad_strip);
        for (int i = 0; i <= slices; ++i) {
            if (outside) {
                if (q.texture) tex(tex_low, i);
                gl.vertex(radius_low * sin_v[i], radius_low * cos_v[i], 0.0f);
                if (q.texture) tex(tex_high, i);
                gl.vertex(radius_high * sin_v[i], radius_high * cos_v[i], 0.0f);
            } else {
                if (q.texture) tex(tex_high, i);
                gl.vertex(radius_high * sin_v[i], radius_high * cos_v[i], 0.0f);
                if (q.texture) tex(tex_low, i);
                gl.vertex(radius_low * sin_v[i], radius_low * cos_v[i], 0.0f);
            }
        }
        gl.end();
    }
    return GluStatus::ok;
}

GluStatus glu_sphere(GlSink& gl, const QuadricState& q, double radius, int slices, int stacks)
{
    slices = std::min(slices, cache_size - 1);
    stacks = std::min(stacks, cache_size - 1);
    if (slices < 2 || stacks < 1 || radius < 0.0) return GluStatus::invalid_value;
    if (q.draw_style != glu_fill) return GluStatus::unsupported_draw_style;

    const Normals normals = normals_of(q);
    const bool outside = q.orientation == glu_outside;
    const bool smooth = normals == Normals::smooth;
    const bool flat = normals == Normals::flat;

    // Longitude tables (index i, "a") and latitude tables (index j, "b"):
    // positions (radius folded into the latitude table), smooth normals
    // (latitude negated inside), and flat normals at half-step angles.
    Table sin_lon{}, cos_lon{}, sin_lat{}, cos_lat{};
    Table sin_lat_n{}, cos_lat_n{};
    Table sin_lon_f{}, cos_lon_f{}, sin_lat_f{}, cos_lat_f{};
    const float orientation_sign = outside ? 1.0f : -1.0f;

    for (int i = 0; i < slices; ++i) {
        const float angle = static_cast<float>(2 * pi * i / slices);
        sin_lon[i] = sin_f(angle);
        cos_lon[i] = cos_f(angle);
    }
    for (int j = 0; j <= stacks; ++j) {
        const float angle = static_cast<float>(pi * j / stacks);
        if (smooth) {
            sin_lat_n[j] = orientation_sign * sin_f(angle);
            cos_lat_n[j] = orientation_sign * cos_f(angle);
        }
        sin_lat[j] = static_cast<float>(radius * std::sin(static_cast<double>(angle)));
        cos_lat[j] = static_cast<float>(radius * std::cos(static_cast<double>(angle)));
    }
    // The poles are exactly on the axis.
    sin_lat[0] = 0;
    sin_lat[stacks] = 0;
    if (flat) {
        for (int i = 0; i < slices; ++i) {
            const float angle = static_cast<float>(2 * pi * (i - 0.5) / slices);
            sin_lon_f[i] = sin_f(angle);
            cos_lon_f[i] = cos_f(angle);
        }
        for (int j = 0; j <= stacks; ++j) {
            const float angle = static_cast<float>(pi * (j - 0.5) / stacks);
            sin_lat_f[j] = orientation_sign * sin_f(angle);
            cos_lat_f[j] = orientation_sign * cos_f(angle);
        }
    }
    sin_lon[slices] = sin_lon[0];
    cos_lon[slices] = cos_lon[0];
    sin_lon_f[slices] = sin_lon_f[0];
    cos_lon_f[slices] = cos_lon_f[0];
    // Smooth normals use the position's longitude table.
    const Table& sin_lon_n = sin_lon;
    const Table& cos_lon_n = cos_lon;

    auto rim_vertex = [&](float ring_sin, float z, int i) {
        gl.vertex(ring_sin * sin_lon[i], ring_sin * cos_lon[i], z);
    };

    int start = 0;
    int finish = stacks;
    if (!q.texture) {
        // Without texture coordinates the two polar caps are triangle fans.
        start = 1;
        finish = stacks - 1;

        // North cap (around +z).
        float ring_sin = sin_lat[1];
        float z = cos_lat[1];
        float n_sin = 0.0f, n_cos = 0.0f;
        if (flat) {
            n_sin = sin_lat_f[1];
            n_cos = cos_lat_f[1];
        } else if (smooth) {
            n_sin = sin_lat_n[1];
            n_cos = cos_lat_n[1];
            gl.normal(sin_lon_n[0] * sin_lat_n[0], cos_lon_n[0] * sin_lat_n[0], cos_lat_n[0]);
        }
        gl.begin(gl_triangle_fan);
        gl.vertex(0.0f, 0.0f, static_cast<float>(radius));
        for (int k = 0; k <= slices; ++k) {
            // Outside the rim runs backwards, so the fan winds counter-clockwise seen from outside.
            const int i = outside ? slices - k : k;
            if (smooth) {
                gl.normal(sin_lon_n[i] * n_sin, cos_lon_n[i] * n_sin, n_cos);
            } else if (flat) {
                // The face between rim vertices i and i+1 takes the normal
                // given at its last vertex (GL's flat provoking vertex).
                if (!outside)
                    gl.normal(sin_lon_f[i] * n_sin, cos_lon_f[i] * n_sin, n_cos);
                else if (i != slices)
                    gl.normal(sin_lon_f[i + 1] * n_sin, cos_lon_f[i + 1] * n_sin, n_cos);
            }
            rim_vertex(ring_sin, z, i);
        }
        gl.end();

        // South cap (around -z).
        ring_sin = sin_lat[stacks - 1];
        z = cos_lat[stacks - 1];
        if (flat) {
            n_sin = sin_lat_f[stacks];
            n_cos = cos_lat_f[stacks];
        } else if (smooth) {
            n_sin = sin_lat_n[stacks - 1];
            n_cos = cos_lat_n[stacks - 1];
            // libGLU indexes its longitude table with `stacks` here; for
            // stacks > slices that reads entries it never filled (uninitialised
            // stack memory, scaled by sin(pi) ~ -9e-8). glim's tables are
            // zero-filled, so it emits +-0 there, which is what libGLU emits
            // whenever that memory happens to be zero (stacks <= 239 < 240
            // keeps the index inside the table).
            gl.normal(sin_lon_n[stacks] * sin_lat_n[stacks], cos_lon_n[stacks] * sin_lat_n[stacks],
                      cos_lat_n[stacks]);
        }
        gl.begin(gl_triangle_fan);
        gl.vertex(0.0f, 0.0f, static_cast<float>(-radius));
        for (int k = 0; k <= slices; ++k) {
            const int i = outside ? k : slices - k;
            if (smooth) {
                gl.normal(sin_lon_n[i] * n_sin, cos_lon_n[i] * n_sin, n_cos);
            } else if (flat) {
                if (outside)
                    gl.normal(sin_lon_f[i] * n_sin, cos_lon_f[i] * n_sin, n_cos);
                else if (i != slices)
                    gl.normal(sin_lon_f[i + 1] * n_sin, cos_lon_f[i + 1] * n_sin, n_cos);
            }
            rim_vertex(ring_sin, z, i);
        }
        gl.end();
    }

    for (int j = start; j < finish; ++j) {
        const float z_low = cos_lat[j];
        const float z_high = cos_lat[j + 1];
        const float sin_low = sin_lat[j];
        const float sin_high = sin_lat[j + 1];
        // Normals of the first and second vertex of each strip pair.
        float first_sin = 0.0f, first_cos = 0.0f, second_sin = 0.0f, second_cos = 0.0f;
        if (flat) {
            second_sin = sin_lat_f[j + 1];
            second_cos = cos_lat_f[j + 1];
        } else if (smooth) {
            const int first = outside ? j + 1 : j;
            const int second = outside ? j : j + 1;
            first_sin = sin_lat_n[first];
            first_cos = cos_lat_n[first];
            second_sin = sin_lat_n[second];
            second_cos = cos_lat_n[second];
        }

        gl.begin(gl_quad_strip);
        for (int i = 0; i <= slices; ++i) {
            const float s = one_minus_ratio_f(i, slices);
            if (smooth) gl.normal(sin_lon_n[i] * first_sin, cos_lon_n[i] * first_sin, first_cos);
            if (outside) {
                if (q.texture) gl.tex_coord(s, one_minus_ratio_f(j + 1, stacks));
                rim_vertex(sin_high, z_high, i);
            } else {
                if (q.texture) gl.tex_coord(s, one_minus_ratio_f(j, stacks));
                rim_vertex(sin_low, z_low, i);
            }
            if (smooth)
                gl.normal(sin_lon_n[i] * second_sin, cos_lon_n[i] * second_sin, second_cos);
            else if (flat)
                gl.normal(sin_lon_f[i] * second_sin, cos_lon_f[i] * second_sin, second_cos);
            if (outside) {
                if (q.texture) gl.tex_coord(s, one_minus_ratio_f(j, stacks));
                rim_vertex(sin_low, z_low, i);
            } else {
                if (q.texture) gl.tex_coord(s, one_minus_ratio_f(j + 1, stacks));
                rim_vertex(sin_high, z_high, i);
            }
        }
        gl.end();
    }
    return GluStatus::ok;
}

} // namespace glim::geometry
