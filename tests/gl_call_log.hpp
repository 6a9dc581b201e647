// A log of GL calls for comparing glim's GLU/GLUT geometry with the real
// libGLU/freeglut bit for bit: the tests record the libraries' calls through
// interposed GL entry points and glim's through a recording GlSink, then
// compare the two logs value by value (bit patterns, so -0 != +0).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/gl_sink.hpp"

namespace glim::test {

struct GlCall {
    enum class Kind : std::uint8_t { begin, end, normal, vertex, tex_coord, mult_matrix_d, mult_matrix_f, translate_d, ortho };
    Kind kind = Kind::end;
    std::uint32_t mode = 0;
    bool is_float = false;     // arguments were floats (compare as float bits)
    int count = 0;             // number of arguments in `values`
    std::array<double, 16> values{};
};

inline const char* kind_name(GlCall::Kind k)
{
    switch (k) {
    case GlCall::Kind::begin: return "glBegin";
    case GlCall::Kind::end: return "glEnd";
    case GlCall::Kind::normal: return "glNormal3f";
    case GlCall::Kind::vertex: return "glVertex3f";
    case GlCall::Kind::tex_coord: return "glTexCoord2f";
    case GlCall::Kind::mult_matrix_d: return "glMultMatrixd";
    case GlCall::Kind::mult_matrix_f: return "glMultMatrixf";
    case GlCall::Kind::translate_d: return "glTranslated";
    case GlCall::Kind::ortho: return "glOrtho";
    }
    return "?";
}

class GlCallLog {
  public:
    std::vector<GlCall> calls;

    void begin(std::uint32_t mode) { calls.push_back({GlCall::Kind::begin, mode, false, 0, {}}); }
    void end() { calls.push_back({GlCall::Kind::end, 0, false, 0, {}}); }
    void floats(GlCall::Kind k, std::initializer_list<float> v)
    {
        GlCall c{k, 0, true, static_cast<int>(v.size()), {}};
        int i = 0;
        for (float x : v) c.values[i++] = x;
        calls.push_back(c);
    }
    void doubles(GlCall::Kind k, const double* v, int n)
    {
        GlCall c{k, 0, false, n, {}};
        for (int i = 0; i < n; ++i) c.values[i] = v[i];
        calls.push_back(c);
    }
    void floats_n(GlCall::Kind k, const float* v, int n)
    {
        GlCall c{k, 0, true, n, {}};
        for (int i = 0; i < n; ++i) c.values[i] = v[i];
        calls.push_back(c);
    }
    void clear() { calls.clear(); }
};

/// A GlSink that appends to a GlCallLog.
class RecordingSink final : public geometry::GlSink {
  public:
    explicit RecordingSink(GlCallLog& log) : log_(log) {}
    void begin(GLenum mode) override { log_.begin(mode); }
    void end() override { log_.end(); }
    void normal(float x, float y, float z) override { log_.floats(GlCall::Kind::normal, {x, y, z}); }
    void vertex(float x, float y, float z) override { log_.floats(GlCall::Kind::vertex, {x, y, z}); }
    void tex_coord(float s, float t) override { log_.floats(GlCall::Kind::tex_coord, {s, t}); }
    void mult_matrix(const double m[16]) override { log_.doubles(GlCall::Kind::mult_matrix_d, m, 16); }
    void mult_matrix_f(const float m[16]) override { log_.floats_n(GlCall::Kind::mult_matrix_f, m, 16); }
    void translate(double x, double y, double z) override
    {
        const double v[3] = {x, y, z};
        log_.doubles(GlCall::Kind::translate_d, v, 3);
    }
    void ortho(double l, double r, double b, double t, double n, double f) override
    {
        const double v[6] = {l, r, b, t, n, f};
        log_.doubles(GlCall::Kind::ortho, v, 6);
    }

  private:
    GlCallLog& log_;
};

/// Distance in units in the last place between two floats (or doubles);
/// 0 means bit-identical. Signed zeros count as one unit apart.
inline std::uint64_t ulp_distance(double a, double b, bool as_float)
{
    auto ordered = [](auto bits, auto sign_bit) {
        using U = decltype(bits);
        return (bits & sign_bit) ? static_cast<U>(sign_bit - (bits & ~sign_bit)) : static_cast<U>(bits + sign_bit);
    };
    if (as_float) {
        const auto x = ordered(std::bit_cast<std::uint32_t>(static_cast<float>(a)), std::uint32_t{0x80000000u});
        const auto y = ordered(std::bit_cast<std::uint32_t>(static_cast<float>(b)), std::uint32_t{0x80000000u});
        const std::uint32_t d = x > y ? x - y : y - x;
        return d + ((std::signbit(a) != std::signbit(b) && a == 0 && b == 0) ? 1 : 0);
    }
    const auto x = ordered(std::bit_cast<std::uint64_t>(a), std::uint64_t{0x8000000000000000ull});
    const auto y = ordered(std::bit_cast<std::uint64_t>(b), std::uint64_t{0x8000000000000000ull});
    return (x > y ? x - y : y - x) + ((std::signbit(a) != std::signbit(b) && a == 0 && b == 0) ? 1 : 0);
}

struct Comparison {
    std::size_t calls_compared = 0;
    std::size_t values_compared = 0;
    std::size_t values_differing = 0;
    std::uint64_t max_ulp = 0;
    bool structure_equal = true; // same calls, kinds and modes in the same order
    std::string first_difference;
};

/// Compares `ours` against `reference`. `skip_value(call_index, value_index)`
/// exempts single values the reference computes from undefined data.
template <class Skip>
Comparison compare_logs(const GlCallLog& reference, const GlCallLog& ours, Skip skip_value)
{
    Comparison r;
    const auto& a = reference.calls;
    const auto& b = ours.calls;
    if (a.size() != b.size()) {
        r.structure_equal = false;
        std::ostringstream os;
        os << "call count: reference " << a.size() << ", glim " << b.size();
        r.first_difference = os.str();
    }
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
        ++r.calls_compared;
        if (a[i].kind != b[i].kind || a[i].mode != b[i].mode || a[i].count != b[i].count ||
            a[i].is_float != b[i].is_float) {
            r.structure_equal = false;
            if (r.first_difference.empty()) {
                std::ostringstream os;
                os << "call " << i << ": reference " << kind_name(a[i].kind) << "(" << a[i].mode << "), glim "
                   << kind_name(b[i].kind) << "(" << b[i].mode << ")";
                r.first_difference = os.str();
            }
            break;
        }
        for (int k = 0; k < a[i].count; ++k) {
            if (skip_value(i, k)) continue;
            ++r.values_compared;
            const std::uint64_t d = ulp_distance(a[i].values[k], b[i].values[k], a[i].is_float);
            if (d != 0) {
                ++r.values_differing;
                if (d > r.max_ulp) r.max_ulp = d;
                if (r.first_difference.empty()) {
                    std::ostringstream os;
                    os.precision(9);
                    os << "call " << i << " " << kind_name(a[i].kind) << " value " << k << ": reference "
                       << a[i].values[k] << ", glim " << b[i].values[k] << " (" << d << " ulp)";
                    r.first_difference = os.str();
                }
            }
        }
    }
    return r;
}

inline Comparison compare_logs(const GlCallLog& reference, const GlCallLog& ours)
{
    return compare_logs(reference, ours, [](std::size_t, int) { return false; });
}

/// A triangle as GL assembles it from a call log: positions, the current
/// normal at each vertex, in GL's winding (strips alternate, quad strips
/// split (0,1,3)(0,3,2)).
struct AssembledTriangle {
    std::array<std::array<float, 3>, 3> p;
    std::array<std::array<float, 3>, 3> n;
    int provoking = 2; // the vertex whose normal GL_FLAT shading uses
};

inline std::vector<AssembledTriangle> assemble_triangles(const GlCallLog& log)
{
    std::vector<AssembledTriangle> out;
    std::array<float, 3> normal{0, 0, 1};
    std::vector<std::array<std::array<float, 3>, 2>> prim; // (position, normal)
    std::uint32_t mode = 0;
    auto tri = [&](std::size_t a, std::size_t b, std::size_t c, int provoking = 2) {
        out.push_back({{prim[a][0], prim[b][0], prim[c][0]}, {prim[a][1], prim[b][1], prim[c][1]}, provoking});
    };
    for (const GlCall& c : log.calls) {
        switch (c.kind) {
        case GlCall::Kind::begin:
            mode = c.mode;
            prim.clear();
            break;
        case GlCall::Kind::normal:
            normal = {static_cast<float>(c.values[0]), static_cast<float>(c.values[1]), static_cast<float>(c.values[2])};
            break;
        case GlCall::Kind::vertex:
            prim.push_back({{{static_cast<float>(c.values[0]), static_cast<float>(c.values[1]),
                              static_cast<float>(c.values[2])},
                             normal}});
            break;
        case GlCall::Kind::end: {
            const std::size_t n = prim.size();
            if (mode == geometry::gl_triangles)
                for (std::size_t i = 0; i + 2 < n; i += 3) tri(i, i + 1, i + 2);
            else if (mode == geometry::gl_triangle_strip)
                for (std::size_t i = 0; i + 2 < n; ++i) i % 2 == 0 ? tri(i, i + 1, i + 2) : tri(i + 1, i, i + 2);
            else if (mode == geometry::gl_triangle_fan)
                for (std::size_t i = 1; i + 1 < n; ++i) tri(0, i, i + 1);
            else if (mode == geometry::gl_quad_strip)
                for (std::size_t i = 0; i + 3 < n; i += 2) {
                    tri(i, i + 1, i + 3, 2);
                    tri(i, i + 3, i + 2, 1);
                }
            prim.clear();
            break;
        }
        default: break;
        }
    }
    return out;
}

/// Geometric facts about an assembled mesh.
struct MeshFacts {
    std::size_t triangles = 0;          // non-degenerate ones
    std::size_t against_normals = 0;    // wound clockwise with respect to their provoking vertex's normal
    std::size_t unmatched_edges = 0;    // directed edges without their reverse (0: closed and consistently oriented)
    float max_unmatched_axis_distance = 0; // the farthest an unmatched edge's end gets from the z axis
};

inline MeshFacts mesh_facts(const std::vector<AssembledTriangle>& tris)
{
    MeshFacts f;
    std::vector<std::array<float, 6>> edges;
    for (const auto& t : tris) {
        const auto& a = t.p[0];
        const auto& b = t.p[1];
        const auto& c = t.p[2];
        const double u[3] = {double(b[0]) - a[0], double(b[1]) - a[1], double(b[2]) - a[2]};
        const double v[3] = {double(c[0]) - a[0], double(c[1]) - a[1], double(c[2]) - a[2]};
        const double g[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
        const double area2 = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        if (area2 <= 1e-12) continue;
        ++f.triangles;
        const auto& n = t.n[t.provoking];
        if (g[0] * n[0] + g[1] * n[1] + g[2] * n[2] <= 0) ++f.against_normals;
        for (int k = 0; k < 3; ++k) {
            const auto& p = t.p[k];
            const auto& q = t.p[(k + 1) % 3];
            edges.push_back({p[0], p[1], p[2], q[0], q[1], q[2]});
        }
    }
    std::vector<std::array<float, 6>> sorted = edges;
    std::sort(sorted.begin(), sorted.end());
    for (const auto& e : edges) {
        const std::array<float, 6> r = {e[3], e[4], e[5], e[0], e[1], e[2]};
        if (std::binary_search(sorted.begin(), sorted.end(), r)) continue;
        ++f.unmatched_edges;
        f.max_unmatched_axis_distance = std::max(
            {f.max_unmatched_axis_distance, std::hypot(e[0], e[1]), std::hypot(e[3], e[4])});
    }
    return f;
}

} // namespace glim::test
