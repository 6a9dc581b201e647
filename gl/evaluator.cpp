#include "gl/evaluator.hpp"

#include <algorithm>
#include <array>

#include "gl/gl_constants.hpp"

namespace glim::gl {

namespace {

constexpr int components[eval_target_count] = {4, 1, 3, 1, 2, 3, 4, 3, 4};

// GL's initial value of each map's attribute (GL 1.x table 5.2 order: colour, index,
// normal, texture coordinates 1-4, vertex 3, vertex 4).
constexpr float initial[eval_target_count][4] = {
    {1, 1, 1, 1}, {1, 0, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 0}, {0, 0, 0, 0},
    {0, 0, 0, 0}, {0, 0, 0, 1}, {0, 0, 0, 0}, {0, 0, 0, 1},
};

/// 1 / i in float, the factor Mesa's Horner step multiplies by (its inv_tab).
float reciprocal(int i) { return 1.0f / static_cast<float>(i); }

}  // namespace

int evaluator_index(std::uint32_t target, bool two) {
    const std::uint32_t first = two ? GL_MAP2_COLOR_4 : GL_MAP1_COLOR_4;
    if (target < first || target >= first + eval_target_count) return -1;
    return static_cast<int>(target - first);
}

int evaluator_components(std::uint32_t target) {
    int i = evaluator_index(target, false);
    if (i < 0) i = evaluator_index(target, true);
    return i < 0 ? 0 : components[i];
}

Evaluators::Evaluators() {
    for (int t = 0; t < eval_target_count; ++t) {
        map1[t].points.assign(initial[t], initial[t] + components[t]);
        map2[t].points.assign(initial[t], initial[t] + components[t]);
    }
}

void horner_curve(const float* cp, int stride, float* out, float t, int dim, int order) {
    if (order < 2) {
        for (int k = 0; k < dim; ++k) out[k] = cp[k];
        return;
    }
    // c(t) = sum over i of C(n, i) t^i s^(n-i) b_i, with s = 1 - t, as nested
    // multiplications by s; C(n, i) grows from C(n, i - 1) by (n - i + 1) / i.
    const float s = 1.0f - t;
    float binomial = static_cast<float>(order - 1);
    for (int k = 0; k < dim; ++k) out[k] = s * cp[k] + binomial * t * cp[stride + k];
    float power = t * t;
    for (int i = 2; i < order; ++i) {
        binomial *= static_cast<float>(order - i);
        binomial *= reciprocal(i);
        const float* p = cp + static_cast<std::ptrdiff_t>(i) * stride;
        for (int k = 0; k < dim; ++k) out[k] = s * out[k] + binomial * power * p[k];
        power *= t;
    }
}

void horner_surface(const Map2& m, float* out, float u, float v, int dim) {
    const int U = m.uorder, V = m.vorder;
    const float* cn = m.points.data();
    std::array<float, max_eval_order * 4> curve{};  // the control points of the curve in the other direction
    if (V > U) {
        if (U < 2) return horner_curve(cn, dim, out, v, dim, V);
        for (int j = 0; j < V; ++j) horner_curve(cn + j * dim, V * dim, &curve[j * dim], u, dim, U);
        horner_curve(curve.data(), dim, out, v, dim, V);
    } else {
        if (V < 2) return horner_curve(cn, dim, out, u, dim, U);
        for (int i = 0; i < U; ++i) horner_curve(cn + i * V * dim, dim, &curve[i * dim], v, dim, V);
        horner_curve(curve.data(), dim, out, u, dim, U);
    }
}

void de_casteljau_surface(const Map2& m, float* out, float* du, float* dv, float u, float v, int dim) {
    const int U = m.uorder, V = m.vorder;
    if (U < 2 || V < 2) {
        horner_surface(m, out, u, v, dim);
        for (int k = 0; k < dim; ++k) du[k] = dv[k] = 0.0f;
        return;
    }
    const float us = 1.0f - u, vs = 1.0f - v;
    const int reductions = std::min(U, V) - 2;
    std::array<float, max_eval_order * max_eval_order> grid;
    std::array<float, max_eval_order> diff, lerp;
    for (int k = 0; k < dim; ++k) {
        const auto at = [&](int i, int j) -> float& { return grid[i * V + j]; };
        for (int i = 0; i < U; ++i)
            for (int j = 0; j < V; ++j) at(i, j) = m.points[(i * V + j) * dim + k];
        // Bilinear steps while both directions have more than two points; in place,
        // each new point from the old ones below and right of it.
        int rows = U, cols = V;
        for (int step = 0; step < reductions; ++step, --rows, --cols)
            for (int i = 0; i < rows - 1; ++i)
                for (int j = 0; j < cols - 1; ++j)
                    at(i, j) = vs * (us * at(i, j) + u * at(i + 1, j)) + v * (us * at(i, j + 1) + u * at(i + 1, j + 1));
        if (rows == cols) {  // 2 x 2 left: one bilinear step gives the point and both directions
            du[k] = vs * (at(1, 0) - at(0, 0)) + v * (at(1, 1) - at(0, 1));
            dv[k] = us * (at(0, 1) - at(0, 0)) + u * (at(1, 1) - at(1, 0));
            out[k] = us * (vs * at(0, 0) + v * at(0, 1)) + u * (vs * at(1, 0) + v * at(1, 1));
            continue;
        }
        // One direction has two points left: its difference (a derivative) and its
        // linear step (a curve) are reduced along the other direction to two points.
        const bool long_v = cols > rows;
        const int n = long_v ? cols : rows;
        const float s = long_v ? vs : us, t = long_v ? v : u;
        for (int x = 0; x < n; ++x) {
            const float a = long_v ? at(0, x) : at(x, 0), b = long_v ? at(1, x) : at(x, 1);
            diff[x] = b - a;
            lerp[x] = long_v ? us * a + u * b : vs * a + v * b;
        }
        for (int left = n; left > 2; --left)
            for (int x = 0; x < left - 1; ++x) {
                diff[x] = s * diff[x] + t * diff[x + 1];
                lerp[x] = s * lerp[x] + t * lerp[x + 1];
            }
        float& across = long_v ? du[k] : dv[k];
        float& along = long_v ? dv[k] : du[k];
        across = s * diff[0] + t * diff[1];
        along = lerp[1] - lerp[0];
        out[k] = s * lerp[0] + t * lerp[1];
    }
}

}  // namespace glim::gl
