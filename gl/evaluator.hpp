// Evaluators (GL 1.x section 5.1): the one- and two-dimensional Bézier maps, the grids
// of glMapGrid, and the evaluation of a map at a parameter, in Mesa's arithmetic
// (math/m_eval.c): Horner's scheme for a value, de Casteljau's for a surface point
// with its partial derivatives (GL_AUTO_NORMAL), every step in float.
#pragma once

#include <cstdint>
#include <vector>

namespace glim::gl {

/// GL_MAX_EVAL_ORDER, Mesa's.
inline constexpr int max_eval_order = 30;
/// The nine targets of each dimension, in GL's enum order from GL_MAP1_COLOR_4 (or GL_MAP2_COLOR_4).
inline constexpr int eval_target_count = 9;

/// A map as glMap1 stores it: `order` points of `components` floats, packed.
struct Map1 {
    float u1 = 0, u2 = 1, du = 1;  // du = 1 / (u2 - u1), as Mesa keeps it
    int order = 1;
    std::vector<float> points;
};

/// A map as glMap2 stores it: uorder x vorder points, point (i, j) at (i vorder + j) components.
struct Map2 {
    float u1 = 0, u2 = 1, du = 1, v1 = 0, v2 = 1, dv = 1;
    int uorder = 1, vorder = 1;
    std::vector<float> points;
};

/// glMapGrid1 and glMapGrid2 (part of GL_EVAL_BIT).
struct EvalGrids {
    int un = 1;
    float u1 = 0, u2 = 1, du = 1;  // du = (u2 - u1) / un
    int un2 = 1, vn2 = 1;
    float u21 = 0, u22 = 1, du2 = 1, v21 = 0, v22 = 1, dv2 = 1;
};

/// Components of a map target (GL_MAP1_* or GL_MAP2_*), or 0 for another name.
int evaluator_components(std::uint32_t target);
/// 0 ... 8 for GL_MAP1_* (or GL_MAP2_* when `two`), else -1.
int evaluator_index(std::uint32_t target, bool two);

/// Every map, with GL's initial ones (order 1, the attribute's initial value).
struct Evaluators {
    Map1 map1[eval_target_count];
    Map2 map2[eval_target_count];
    EvalGrids grids;
    Evaluators();
};

/// The point of a Bézier curve of `order` control points (`dim` floats each, `stride`
/// floats apart) at t in [0, 1], by Horner's scheme.
void horner_curve(const float* cp, int stride, float* out, float t, int dim, int order);
/// The point of a tensor-product Bézier surface at (u, v), by Horner's scheme in the
/// direction of the lower order first.
void horner_surface(const Map2& m, float* out, float u, float v, int dim);
/// The point of a surface and its partial derivative directions at (u, v), by de
/// Casteljau's algorithm (the derivatives are unscaled; only their directions matter).
/// A map of order 1 in a direction has no derivative there: it is 0.
void de_casteljau_surface(const Map2& m, float* out, float* du, float* dv, float u, float v, int dim);

}  // namespace glim::gl
