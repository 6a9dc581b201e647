#include "renderer/lighting.hpp"

#include <glm/trigonometric.hpp>

namespace glim::render {

namespace {
bool is_zero_rgb(const glm::vec4& c) { return c.r == 0.0f && c.g == 0.0f && c.b == 0.0f; }
}  // namespace

LightingContext prepare_lighting(const RenderState& state) {
    LightingContext lc;
    const LightModel& model = state.light_model;
    lc.global_ambient = glm::vec3(model.ambient);
    lc.separate_specular = model.separate_specular;
    lc.reflection_model = model.specular_model == SpecularModel::reflection;
    lc.two_side = model.two_side;
    lc.local_viewer = model.local_viewer;
    lc.color_material = state.color_material;
    lc.color_material_face[0] = state.color_material_front;
    lc.color_material_face[1] = state.color_material_back;
    lc.color_material_mode = state.color_material_mode;
    for (int f = 0; f < 2; ++f) {
        const Material& src = f == 0 ? state.front : state.back;
        lc.face[f] = FaceMaterial{src.ambient, src.diffuse, src.specular, src.emission, src.shininess};
    }

    // Specular can appear if a face in use has a non-zero specular colour, or
    // the specular colour follows the vertex colour.
    const bool tracks_specular = state.color_material && state.color_material_mode == ColorMaterialMode::specular;
    bool material_specular = tracks_specular || !is_zero_rgb(state.front.specular);
    if (model.two_side) material_specular = material_specular || !is_zero_rgb(state.back.specular);

    unsigned features = 0;
    if (model.local_viewer) features |= lf_local_viewer;
    for (const Light& src : state.lights) {
        if (!src.enabled) continue;
        PreparedLight& l = lc.lights[lc.light_count];
        l = PreparedLight{};
        l.ambient = glm::vec3(src.ambient);
        l.diffuse = glm::vec3(src.diffuse);
        l.specular = glm::vec3(src.specular);
        l.positional = src.position_eye.w != 0.0f;
        if (l.positional) {
            l.position = glm::vec3(src.position_eye) / src.position_eye.w;
            features |= lf_positional;
            l.kc = src.constant_attenuation;
            l.kl = src.linear_attenuation;
            l.kq = src.quadratic_attenuation;
            l.attenuated = !(l.kc == 1.0f && l.kl == 0.0f && l.kq == 0.0f);
            if (src.spot_cutoff != 180.0f) {
                l.spot = true;
                features |= lf_spot;
                l.spot_direction = safe_normalize(src.spot_direction_eye);
                l.spot_exponent = src.spot_exponent;
                l.cos_cutoff = std::max(0.0f, std::cos(glm::radians(src.spot_cutoff)));
            }
        } else {
            l.position = safe_normalize(glm::vec3(src.position_eye));
            l.half_infinite = safe_normalize(l.position + glm::vec3(0, 0, 1));
            if (src.spot_cutoff != 180.0f) {
                // A directional spotlight (GL and Mesa apply the cone to it too):
                // the light-to-vertex direction is the same everywhere, so the
                // spot factor is a constant that scales the light's colours,
                // or removes the light, ambient included, outside the cone.
                const float spot_dot = -glm::dot(l.position, safe_normalize(src.spot_direction_eye));
                const float cos_cutoff = std::max(0.0f, std::cos(glm::radians(src.spot_cutoff)));
                if (!(spot_dot >= cos_cutoff)) continue;
                const float factor = src.spot_exponent != 0.0f ? fast_pow(spot_dot, src.spot_exponent) : 1.0f;
                l.ambient *= factor;
                l.diffuse *= factor;
                l.specular *= factor;
            }
        }
        ++lc.light_count;
        l.has_specular = material_specular && !is_zero_rgb(src.specular);
        if (l.has_specular) features |= lf_specular;
    }
    lc.features = features;
    return lc;
}

}  // namespace glim::render
