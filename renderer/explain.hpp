// Teaching analysis of a render: which triangle drew a pixel and how the
// lighting equation produced its colour (glim explain), and the scene with
// only some lighting terms left (glim render --terms).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::render {

struct LightingContext;

// ---- lighting terms -------------------------------------------------------

/// The terms of GL's lighting equation, as bits.
enum Term : unsigned {
    term_emission = 1u << 0,  // e_cm
    term_ambient = 1u << 1,   // a_cm * a_cs + sum att spot a_cm * a_cl (global and light ambients)
    term_diffuse = 1u << 2,   // sum att spot (n.L) d_cm * d_cl
    term_specular = 1u << 3,  // sum att spot f (n.h)^s s_cm * s_cl
    term_all = (1u << 4) - 1,
};

/// "ambient", "diffuse", "specular", "emission" (nullptr for anything else).
inline const char* term_name(Term t) {
    switch (t) {
        case term_emission: return "emission";
        case term_ambient: return "ambient";
        case term_diffuse: return "diffuse";
        case term_specular: return "specular";
        default: return nullptr;
    }
}

/// The scene with every lighting term outside `keep` zeroed: light and
/// global ambient colours for ambient, light diffuse and specular colours,
/// material emission (and colour material in GL_EMISSION mode). Unlit
/// geometry (GL_LIGHTING off) shows its colour in the emission image only:
/// it emits it, no light reflects. Geometry, clears and depth are unchanged,
/// so every pixel is covered by the same fragments; before the final clamp
/// the terms of a pixel add up to its colour (up to float rounding).
Scene scene_with_terms(const Scene& scene, unsigned keep);

// ---- which triangle drew a pixel ------------------------------------------

/// What kind of primitive drew a pixel.
enum class SourceKind : std::uint8_t { triangle, line, point };

struct PixelSource {
    bool drawn = false;            // false: the pixel shows a clear (or GL's initial 0)
    SourceKind kind = SourceKind::triangle;
    std::uint32_t command = 0;     // index into Scene::commands of the draw
    std::uint32_t batch = 0;       // into Scene::batches, line_batches or point_batches
    std::uint32_t element = 0;     // the triangle, line or point within the batch
};

/// Which triangle each pixel shows, for a whole frame.
struct PixelSources {
    int width = 0, height = 0;
    std::vector<std::uint32_t> ids;  // per pixel, row 0 at the bottom; no_triangle_id for none
    struct Range {
        std::uint32_t first_id, command, batch;
        SourceKind kind;
    };
    std::vector<Range> ranges;  // one per draw command, by first id
    PixelSource at(int x, int y) const;
};
inline constexpr std::uint32_t no_triangle_id = 0xffffffffu;

/// Finds the fragment that is visible at every pixel by rendering the
/// scene's geometry with each primitive's number as its flat colour: same
/// positions, states, depth and culling, so the same fragments win the depth
/// test. One render, whatever the scene's shading.
PixelSources find_pixel_sources(const Scene& scene, const RenderOptions& options);

// ---- the lighting equation, term by term ----------------------------------

struct LightExplanation {
    int gl_light = 0;            // GL_LIGHT0 + gl_light
    bool positional = false;
    bool spot = false;
    bool outside_cone = false;   // the spot cone removes this light entirely
    glm::vec3 to_light{0};       // L: unit vector to the light
    glm::vec3 half_or_reflect{0};// H (Blinn) or R (Phong's reflection model)
    float n_dot_l = 0;           // clamped dot products as GL uses them
    float n_dot_h = 0;           // n.H, or R.V in the reflection model
    float distance = 0;
    float attenuation = 1;       // 1 / (kc + kl d + kq d^2), 1 for directional lights
    float spot_cos = 0;          // -L.s (cos of the angle to the spot axis)
    float spot_cos_cutoff = -1;
    float spot_factor = 1;       // (-L.s)^exponent inside the cone
    float specular_factor = 0;   // (n.H)^shininess, 0 where n.L <= 0
    glm::vec3 ambient{0}, diffuse{0}, specular{0};  // this light's contributions
};

struct LightingExplanation {
    bool lit = true;                // GL_LIGHTING on
    int face = 0;                   // 0 front, 1 back (two-sided lighting)
    glm::vec3 position_eye{0};
    glm::vec3 normal_eye{0};        // the (renormalized, for Phong) normal used
    glm::vec4 input_color{1};       // the vertex colour (colour material, unlit colour)
    glm::vec4 ambient_cm{0}, diffuse_cm{0}, specular_cm{0}, emission_cm{0};  // after colour material
    float shininess = 0;
    glm::vec3 global_ambient_light{0};  // a_cs
    glm::vec3 global_ambient{0};        // a_cm * a_cs
    bool reflection_model = false;
    bool separate_specular = false;
    bool local_viewer = false;
    std::vector<LightExplanation> lights;
    glm::vec3 sum{0};               // e + a_cm a_cs + sum of the lights, before clamping
    glm::vec4 color{0};             // the renderer's result of the equation (clamped)
};

struct VertexExplanation {
    std::uint32_t index = 0;        // into Scene::vertices
    glm::vec4 position_eye{0};
    glm::vec3 window{0};            // window position (x, y, depth)
    LightingExplanation lighting;   // its lit colour (flat and Gouraud)
};

/// How the per-fragment operations (fragment_ops.hpp) turned the fragment's
/// shaded colour into the pixel, for the operations that change a colour.
struct FragmentOpsExplanation {
    bool fog = false;
    FogMode fog_mode = FogMode::exp;
    float fog_coordinate = 0;       // |z_eye|, interpolated perspective-correctly
    float fog_factor = 1;           // f: the share of the fragment's colour
    glm::vec4 fog_color{0};
    glm::vec4 before_fog{0}, after_fog{0};
    RGBA8 source;                   // the fragment as 8 bits, after fog
    bool reads_destination = false; // blending, logic op or a colour mask
    RGBA8 destination;              // the pixel before this fragment
    bool blend = false, logic_op = false;
    std::uint32_t source_factor[4] = {}, destination_factor[4] = {};  // 8-bit blend factors
    std::uint8_t color_mask = 0xF;
};

/// One glAccum that touched the pixel, replayed on it (GL 1.x section 4.2.4).
struct AccumStep {
    std::uint32_t command = 0;  // into Scene::commands
    AccumOp op = AccumOp::accum;
    float value = 0;
    RGBA8 color;                // the colour buffer's pixel when it ran (LOAD, ACCUM, RETURN's result)
    std::int16_t accum[4] = {}; // the accumulation buffer's pixel after it, x 32767
};

struct PixelExplanation {
    int x = 0, y = 0;               // window coordinates, row 0 at the bottom
    PixelSource source;
    ShadeModel shading = ShadeModel::smooth;
    bool clipped = false;           // the triangle was clipped (pieces rasterized)
    bool back_facing = false;
    int vertex_count = 3;           // 2 for a line, 1 for a point
    int unfilled_edge = -1;         // glPolygonMode: the triangle's edge (from vertex k) or vertex that drew it
    VertexExplanation vertices[3];
    int provoking = 2;              // which of the three flat shading takes
    std::uint32_t provoking_index = 0;
    glm::vec3 barycentric{0};       // perspective-correct weights of the three vertices
    float depth = 0;                // the fragment's window depth
    LightingExplanation fragment;   // Phong: the equation at the pixel
    glm::vec4 interpolated{0};      // Gouraud: the interpolated colour
    glm::vec4 final_color{0};       // the fragment's shaded colour, in [0,1]
    float fog_coordinate = 0;       // the fragment's fog coordinate, as the rasterizer interpolated it
    bool textured = false;          // drawn with a texture, which the explanation does not show yet
    FragmentOpsExplanation ops;     // fog, blending, logic op and colour mask, where they apply
    /// The accumulation buffer's history at the pixel when a glAccum(GL_RETURN)
    /// wrote it after the fragment (or the clear) explained above; empty otherwise.
    std::vector<AccumStep> accum_steps;
    int masked_clears = 0;          // colour clears under a colour mask that wrote the pixel later
    RGBA8 rgba8;                    // ... as 8 bits: the explanation's answer
    RGBA8 rendered;                 // the pixel as render() draws it
    glm::vec4 clear_color{0};       // when not drawn: the last clear (or GL's 0)
    bool cleared = false;
};

/// Every term of the lighting equation at eye point p with normal n (negated
/// already for a two-sided back face); `color` is light_face's result.
LightingExplanation explain_lighting(const RenderState& st, const LightingContext& lc, int face, glm::vec3 p,
                                     glm::vec3 n, const glm::vec4& vertex_color);
/// Lighting disabled: the vertex colour, clamped.
LightingExplanation explain_unlit(const glm::vec4& vertex_color);

/// Explains window pixel (x, y) (row 0 at the bottom); nullopt when (x, y)
/// is outside the image. Renders the scene twice (sources and the image).
std::optional<PixelExplanation> explain_pixel(const Scene& scene, const RenderOptions& options, int x, int y);

/// The part of explain_pixel for a pixel a point or line drew (e.source says
/// which): its vertices, the colour along the line and the fragment.
void explain_primitive_pixel(const Scene& scene, const RenderOptions& options, PixelExplanation& e);

struct BatchPlan;
/// For a triangle of a batch under glPolygonMode GL_LINE or GL_POINT: when
/// one of its edges or vertices drew the pixel, explains it as that line or
/// point and returns true.
bool explain_unfilled_pixel(const Scene& scene, const RenderOptions& options, const BatchPlan& tri_plan,
                            PixelExplanation& e);

/// Applies the batch's fog, blending, logic op and colour mask to the
/// explained fragment (e.final_color, e.fog_coordinate), as the renderer
/// does, reading the destination colour from a render of everything drawn
/// before the fragment; updates e.rgba8 and fills e.ops.
void explain_fragment_ops(const Scene& scene, const RenderOptions& options, const RenderState& state,
                          PixelExplanation& e);

/// What the commands after the explained fragment (or, for a background
/// pixel, every command) did to its colour: clears under a colour mask or
/// the scissor, and glAccum(GL_RETURN), replayed on the pixel with the
/// accumulation buffer's history. Sets e.rgba8 (and the background's clear).
void explain_later_writes(const Scene& scene, const RenderOptions& options, PixelExplanation& e);

/// The same with the frame's sources and render already at hand (for many
/// pixels of one frame); (x, y) must be inside the image.
PixelExplanation explain_pixel(const Scene& scene, const RenderOptions& options, const PixelSources& sources,
                               const Framebuffer& rendered, int x, int y);

}  // namespace glim::render
