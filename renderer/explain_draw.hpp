// glim explain X Y --draw: the lecture's vector figure made from any scene.
// At the surface point of an explained pixel, the vectors of the lighting
// equation — N, V and, per enabled light, L, R and H — drawn as labelled
// arrows over the render, and over a side view of the same lit surface.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/explain.hpp"
#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

/// The default arrow length is this fraction of the scene's bounding radius
/// in eye space (half the diagonal of the box around the drawn vertices).
inline constexpr float default_vector_length_fraction = 0.5f;

/// One vector of the figure, in eye space, unit length.
struct FigureVector {
    std::string label;   // "N", "V", "L", "R", "H"; with the light's number when several lights are on ("L1")
    glm::vec3 direction{0};
    RGBA8 color;
};

/// The vectors at the pixel's surface point (surface_sample): N as lit, V
/// (0, 0, 1) or towards the eye under GL_LIGHT_MODEL_LOCAL_VIEWER, and for
/// each enabled light that reaches the point (not outside a spot cone) L,
/// R = 2 (N.L) N - L and H = (L + V) / |L + V|. Empty when the pixel shows
/// no lit surface.
std::vector<FigureVector> figure_vectors(const Scene& scene, const PixelExplanation& e);

struct VectorFigure {
    bool ok = false;        // false: no lit surface at the pixel (nothing drawn)
    Framebuffer image;      // the panels side by side, labelled
    std::vector<FigureVector> vectors;
    glm::vec3 point{0};     // the surface point, eye space
    float length = 0;       // the arrows' eye-space length
};

/// The render of `scene` with the vectors drawn at the pixel of `e` (its
/// explanation under `options`) as arrows of `length` eye units (0: the
/// default), beside a side view: the same scene, lit as the camera sees it,
/// seen from the point's side along N x L (the first light's plane of
/// incidence, which holds N, L and R; N points up), where V and every angle
/// show undistorted. Both panels are cropped to the viewport that drew the
/// pixel. Arrows are drawn over the image without a depth test, each with a
/// dark rim and its label at its tip.
VectorFigure draw_vector_figure(const Scene& scene, const RenderOptions& options, const PixelExplanation& e,
                                float length = 0.0f);

}  // namespace glim::render
