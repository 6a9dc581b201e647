// glPushAttrib/glPopAttrib (GL 1.x section 6.1.14, table 6.x "attribute" column): a push
// saves the context's state, a pop restores the groups the push named, in the order Mesa's
// _mesa_PopAttrib restores them. Groups glim has no state for (hints) save nothing, which is
// exact: nothing in them can change. GL_TEXTURE_BIT restores the bindings, the environment and
// texture generation, not the bound objects' parameters. glPushClientAttrib saves the vertex
// arrays (GL_CLIENT_VERTEX_ARRAY_BIT), not yet the pixel-store modes.
#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

constexpr std::string_view in_begin_end = "not allowed between glBegin and glEnd";

}  // namespace

GlStatus GlContext::push_attrib(std::uint32_t mask) {
    if (GlStatus s; compiled_only(s, ListOp::push_attrib, mask)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (static_cast<int>(attrib_stack_.size()) >= attrib_stack_depth)
        return fail(GlError::stack_overflow, "the attribute stack is full (16 glPushAttrib without glPopAttrib)");
    AttribFrame f;
    f.mask = mask;
    f.state = state_;
    f.color = current_color_;
    f.normal = current_normal_;
    f.edge_flag = current_edge_flag_;
    f.normalize = normalize_;
    f.rescale_normal = rescale_normal_;
    f.viewport_explicit = viewport_explicit_;
    f.evaluator_enables = evaluator_enables_;
    f.grids = eval_.grids;
    f.color_material_face = color_material_face_;
    f.color_material_mode = color_material_mode_;
    f.matrix_mode = matrix_mode_;
    for (int i = 0; i < 4; ++i) f.clear_color[i] = clear_color_[i];
    f.clear_depth = clear_depth_;
    f.clear_stencil = clear_stencil_;
    f.clear_accum = clear_accum_;
    f.list_base = lists_.base();
    f.texture_1d = textures_.enabled_1d;
    f.texture_2d = textures_.enabled_2d;
    f.bound_1d = textures_.bound_1d;
    f.bound_2d = textures_.bound_2d;
    for (int i = 0; i < 4; ++i) f.tex_gen[i] = textures_.gen[i];
    f.texcoord = textures_.current_texcoord;
    attrib_stack_.push_back(f);
    return gl_ok;
}

GlStatus GlContext::pop_attrib() {
    if (GlStatus s; compiled_only(s, ListOp::pop_attrib)) return s;
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (attrib_stack_.empty()) return fail(GlError::stack_underflow, "glPopAttrib without a matching glPushAttrib");
    const AttribFrame f = attrib_stack_.back();
    attrib_stack_.pop_back();
    restore_attrib(f);
    return gl_ok;
}

void GlContext::restore_attrib(const AttribFrame& f) {
    const std::uint32_t m = f.mask;
    const render::RenderState& s = f.state;
    const bool tracking_before = state_.color_material;
    render::FragmentState& fs = state_.fragment;
    const render::FragmentState& saved = s.fragment;
    if (m & GL_COLOR_BUFFER_BIT) {
        for (int i = 0; i < 4; ++i) clear_color_[i] = f.clear_color[i];
        fs.alpha_test = saved.alpha_test;
        fs.alpha_func = saved.alpha_func;
        fs.alpha_ref = saved.alpha_ref;
        fs.blend = saved.blend;
        fs.blend_src_rgb = saved.blend_src_rgb;
        fs.blend_dst_rgb = saved.blend_dst_rgb;
        fs.blend_src_alpha = saved.blend_src_alpha;
        fs.blend_dst_alpha = saved.blend_dst_alpha;
        fs.blend_equation_rgb = saved.blend_equation_rgb;
        fs.blend_equation_alpha = saved.blend_equation_alpha;
        fs.blend_color = saved.blend_color;
        fs.logic_op = saved.logic_op;
        fs.logic_op_mode = saved.logic_op_mode;
        fs.color_mask = saved.color_mask;
    }
    if (m & GL_ACCUM_BUFFER_BIT) clear_accum_ = f.clear_accum;
    if (m & GL_FOG_BIT) {
        fs.fog = saved.fog;
        fs.fog_mode = saved.fog_mode;
        fs.fog_density = saved.fog_density;
        fs.fog_start = saved.fog_start;
        fs.fog_end = saved.fog_end;
        fs.fog_color = saved.fog_color;
    }
    if (m & GL_SCISSOR_BIT) {
        fs.scissor_test = saved.scissor_test;
        fs.scissor_box = saved.scissor_box;
    }
    if (m & GL_STENCIL_BUFFER_BIT) {
        fs.stencil_test = saved.stencil_test;
        fs.stencil_func = saved.stencil_func;
        fs.stencil_ref = saved.stencil_ref;
        fs.stencil_value_mask = saved.stencil_value_mask;
        fs.stencil_write_mask = saved.stencil_write_mask;
        fs.stencil_fail = saved.stencil_fail;
        fs.stencil_depth_fail = saved.stencil_depth_fail;
        fs.stencil_depth_pass = saved.stencil_depth_pass;
        clear_stencil_ = f.clear_stencil;
    }
    if (m & GL_CURRENT_BIT) {
        // Mesa restores the current values without passing them through colour material.
        current_color_ = f.color;
        current_normal_ = f.normal;
        current_edge_flag_ = f.edge_flag;
        textures_.current_texcoord = f.texcoord;
        n_eye_valid_ = false;
    }
    if (m & GL_TEXTURE_BIT) {
        // A binding whose texture was deleted since falls back to the default texture.
        const auto exists = [&](std::uint32_t name) { return name == 0 || textures_.objects.count(name) != 0; };
        textures_.bound_1d = exists(f.bound_1d) ? f.bound_1d : 0;
        textures_.bound_2d = exists(f.bound_2d) ? f.bound_2d : 0;
        for (int i = 0; i < 4; ++i) textures_.gen[i] = f.tex_gen[i];
        state_.texture_unit.env_mode = s.texture_unit.env_mode;
        state_.texture_unit.env_color = s.texture_unit.env_color;
    }
    if (m & GL_DEPTH_BUFFER_BIT) {
        state_.depth_test = s.depth_test;
        state_.depth_func = s.depth_func;
        state_.depth_write = s.depth_write;
        clear_depth_ = f.clear_depth;
    }
    if (m & GL_ENABLE_BIT) {
        state_.lighting = s.lighting;
        for (int i = 0; i < render::max_lights; ++i) state_.lights[i].enabled = s.lights[i].enabled;
        state_.depth_test = s.depth_test;
        state_.cull = s.cull;
        state_.color_material = s.color_material;
        state_.line_stipple = s.line_stipple;
        normalize_ = f.normalize;
        rescale_normal_ = f.rescale_normal;
        evaluator_enables_ = f.evaluator_enables;
        state_.clip_plane_mask = s.clip_plane_mask;
        n_eye_valid_ = false;
        textures_.enabled_1d = f.texture_1d;
        textures_.enabled_2d = f.texture_2d;
        for (int i = 0; i < 4; ++i) textures_.gen[i].enabled = f.tex_gen[i].enabled;
        render::FragmentState enables = saved;
        for (GLenum cap : {GL_SCISSOR_TEST, GL_ALPHA_TEST, GL_STENCIL_TEST, GL_BLEND, GL_FOG, GL_COLOR_LOGIC_OP,
                           GL_POLYGON_OFFSET_FILL})
            *fragment_capability(fs, cap) = *fragment_capability(enables, cap);
    }
    if (m & GL_EVAL_BIT) {
        evaluator_enables_ = f.evaluator_enables;
        eval_.grids = f.grids;
    }
    if (m & GL_LIGHTING_BIT) {
        state_.lighting = s.lighting;
        for (int i = 0; i < render::max_lights; ++i) state_.lights[i] = s.lights[i];  // eye space, as stored
        state_.light_model = s.light_model;
        state_.shade_model = s.shade_model;
        state_.color_material = s.color_material;
        state_.color_material_mode = s.color_material_mode;
        state_.color_material_front = s.color_material_front;
        state_.color_material_back = s.color_material_back;
        color_material_face_ = f.color_material_face;
        color_material_mode_ = f.color_material_mode;
    }
    // Turning colour material on applies the current colour, as glEnable does; Mesa restores
    // the saved material after that, so a restored material wins.
    if (state_.color_material && !tracking_before) apply_color_material();
    if (m & GL_LIGHTING_BIT) {
        state_.front = s.front;
        state_.back = s.back;
    }
    if (m & GL_LINE_BIT) {
        state_.line_width = s.line_width;
        state_.line_stipple = s.line_stipple;
        state_.line_stipple_factor = s.line_stipple_factor;
        state_.line_stipple_pattern = s.line_stipple_pattern;
    }
    if (m & GL_LIST_BIT) lists_.set_base(f.list_base);
    if (m & GL_POINT_BIT) state_.point_size = s.point_size;
    if (m & GL_POLYGON_BIT) {
        state_.cull = s.cull;
        state_.cull_mode = s.cull_mode;
        state_.front_face = s.front_face;
        state_.polygon_mode_front = s.polygon_mode_front;
        state_.polygon_mode_back = s.polygon_mode_back;
        fs.offset_fill = saved.offset_fill;
        fs.offset_factor = saved.offset_factor;
        fs.offset_units = saved.offset_units;
    }
    if (m & GL_TRANSFORM_BIT) {
        matrix_mode_ = f.matrix_mode;
        state_.clip_plane_mask = s.clip_plane_mask;
        for (int i = 0; i < render::max_clip_planes; ++i) state_.clip_plane_eye[i] = s.clip_plane_eye[i];
        normalize_ = f.normalize;
        rescale_normal_ = f.rescale_normal;
        n_eye_valid_ = false;
    }
    if (m & GL_VIEWPORT_BIT) {
        state_.viewport = s.viewport;
        viewport_explicit_ = f.viewport_explicit;
        state_.depth_near = s.depth_near;
        state_.depth_far = s.depth_far;
    }
    state_changed();
}

GlStatus GlContext::push_client_attrib(std::uint32_t mask) {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (static_cast<int>(client_attrib_stack_.size()) >= attrib_stack_depth)
        return fail(GlError::stack_overflow, "the client attribute stack is full (16 glPushClientAttrib without glPopClientAttrib)");
    client_attrib_stack_.push_back({mask, arrays_});
    return gl_ok;
}

GlStatus GlContext::pop_client_attrib() {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (client_attrib_stack_.empty())
        return fail(GlError::stack_underflow, "glPopClientAttrib without a matching glPushClientAttrib");
    const ClientAttribFrame f = client_attrib_stack_.back();
    client_attrib_stack_.pop_back();
    if (f.mask & GL_CLIENT_VERTEX_ARRAY_BIT) arrays_ = f.arrays;
    return gl_ok;
}

bool GlContext::get_attrib_stack(GLenum pname, float* out, int& count) const {
    count = 1;
    switch (pname) {
        case GL_ATTRIB_STACK_DEPTH: out[0] = static_cast<float>(attrib_stack_.size()); return true;
        case GL_MAX_ATTRIB_STACK_DEPTH: out[0] = static_cast<float>(attrib_stack_depth); return true;
        case GL_CLIENT_ATTRIB_STACK_DEPTH: out[0] = static_cast<float>(client_attrib_stack_.size()); return true;
        case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: out[0] = static_cast<float>(attrib_stack_depth); return true;
        default: count = 0; return false;
    }
}

}  // namespace glim::gl
