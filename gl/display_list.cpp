#include "gl/display_list.hpp"

#include <bit>
#include <limits>

#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

/// The storage a list occupies, in words, as charged against the limit.
std::size_t list_words(const DisplayList& l) {
    return DisplayLists::words_per_name + l.words.size() + 3 * l.positions.size();
}

/// Reads a command's arguments in the order DisplayLists::put wrote them.
class Reader {
  public:
    explicit Reader(const std::uint32_t* p) : p_(p) {}
    std::uint32_t u() { return *p_++; }
    std::int32_t i() { return static_cast<std::int32_t>(*p_++); }
    bool b() { return *p_++ != 0; }
    float f() { return std::bit_cast<float>(*p_++); }
    double d() {
        const std::uint64_t lo = *p_++, hi = *p_++;
        return std::bit_cast<double>(lo | hi << 32);
    }
    glm::mat4 m() {
        float v[16];
        for (float& x : v) x = f();
        return glm::make_mat4(v);
    }
    /// A ListFloats: at most 16 values (GL's vector forms take at most 4).
    int floats(float* out) {
        const int n = i();
        for (int k = 0; k < n; ++k) out[k] = f();
        return n;
    }
    std::vector<float> float_array() {
        const std::uint32_t n = u();
        std::vector<float> v(n);
        for (float& x : v) x = f();
        return v;
    }
    std::span<const std::int32_t> ids() {
        const std::uint32_t n = u();
        // Signed and unsigned variants of one type may alias.
        std::span<const std::int32_t> s(reinterpret_cast<const std::int32_t*>(p_), n);
        p_ += n;
        return s;
    }

  private:
    const std::uint32_t* p_;
};

GlStatus run_command(GlContext& gl, ListOp op, Reader& r) {
    switch (op) {
        case ListOp::enable: return gl.enable(r.u(), true);
        case ListOp::disable: return gl.enable(r.u(), false);
        case ListOp::shade_model: return gl.shade_model(r.u());
        case ListOp::light:
        case ListOp::light_model:
        case ListOp::material: {
            const GLenum a = r.u();
            const GLenum b = op == ListOp::light_model ? 0 : r.u();
            float v[16];
            const int n = r.floats(v);
            if (op == ListOp::light) return gl.light(a, b, v, n);
            if (op == ListOp::material) return gl.material(a, b, v, n);
            return gl.light_model(a, v, n);
        }
        case ListOp::color_material: {
            const GLenum face = r.u();
            return gl.color_material(face, r.u());
        }
        case ListOp::color: {
            const float x = r.f(), y = r.f(), z = r.f();
            return gl.color(x, y, z, r.f());
        }
        case ListOp::normal: {
            const float x = r.f(), y = r.f();
            return gl.normal(x, y, r.f());
        }
        case ListOp::vertex: {
            const float x = r.f(), y = r.f(), z = r.f();
            return gl.vertex(x, y, z, r.f());
        }
        case ListOp::begin: return gl.begin(r.u());
        case ListOp::end: return gl.end();
        case ListOp::rect: {
            const float x1 = r.f(), y1 = r.f(), x2 = r.f();
            return gl.rect(x1, y1, x2, r.f());
        }
        case ListOp::matrix_mode: return gl.matrix_mode(r.u());
        case ListOp::load_identity: return gl.load_identity();
        case ListOp::push_matrix: return gl.push_matrix();
        case ListOp::pop_matrix: return gl.pop_matrix();
        case ListOp::load_matrix: return gl.load_matrix(r.m());
        case ListOp::mult_matrix: return gl.mult_matrix(r.m());
        case ListOp::translate:
        case ListOp::scale: {
            const float x = r.f(), y = r.f(), z = r.f();
            return op == ListOp::translate ? gl.translate(x, y, z) : gl.scale(x, y, z);
        }
        case ListOp::rotate: {
            const float a = r.f(), x = r.f(), y = r.f();
            return gl.rotate(a, x, y, r.f());
        }
        case ListOp::frustum:
        case ListOp::ortho: {
            double v[6];
            for (double& x : v) x = r.d();
            return op == ListOp::frustum ? gl.frustum(v[0], v[1], v[2], v[3], v[4], v[5])
                                         : gl.ortho(v[0], v[1], v[2], v[3], v[4], v[5]);
        }
        case ListOp::viewport: {
            const int x = r.i(), y = r.i(), w = r.i();
            return gl.viewport(x, y, w, r.i());
        }
        case ListOp::clear_color: {
            const float x = r.f(), y = r.f(), z = r.f();
            return gl.clear_color(x, y, z, r.f());
        }
        case ListOp::clear_depth: return gl.clear_depth(r.d());
        case ListOp::clear: return gl.clear(r.u());
        case ListOp::depth_func: return gl.depth_func(r.u());
        case ListOp::depth_mask: return gl.depth_mask(r.b());
        case ListOp::depth_range: {
            const double n = r.d();
            return gl.depth_range(n, r.d());
        }
        case ListOp::cull_face: return gl.cull_face(r.u());
        case ListOp::front_face: return gl.front_face(r.u());
        case ListOp::hint: {
            const GLenum target = r.u();
            return gl.hint(target, r.u());
        }
        case ListOp::call_list: return gl.call_list(r.u());
        case ListOp::call_lists: {
            const int n = r.i();
            const GLenum type = r.u();
            return gl.call_lists(n, type, r.ids());
        }
        case ListOp::list_base: return gl.list_base(r.u());
        case ListOp::normal_group_begin: return gl.begin_normal_group(static_cast<geometry::NormalWeight>(r.u()));
        case ListOp::normal_group_end: return gl.end_normal_group();
        case ListOp::crease_angle: return gl.set_crease_angle(r.f());
        case ListOp::vertex_array_draw_begin: return gl.begin_vertex_array_draw();
        case ListOp::vertex_array_draw_end: return gl.end_vertex_array_draw();
        case ListOp::push_attrib: return gl.push_attrib(r.u());
        case ListOp::pop_attrib: return gl.pop_attrib();
        case ListOp::point_size: return gl.point_size(r.f());
        case ListOp::line_width: return gl.line_width(r.f());
        case ListOp::line_stipple: {
            const std::int32_t factor = r.i();
            return gl.line_stipple(factor, static_cast<std::uint16_t>(r.u()));
        }
        case ListOp::polygon_mode: {
            const GLenum face = r.u();
            return gl.polygon_mode(face, r.u());
        }
        case ListOp::edge_flag: return gl.edge_flag(r.b());
        case ListOp::scissor: {
            const int x = r.i(), y = r.i(), w = r.i();
            return gl.scissor(x, y, w, r.i());
        }
        case ListOp::color_mask: {
            const bool cr = r.b(), cg = r.b(), cb = r.b();
            return gl.color_mask(cr, cg, cb, r.b());
        }
        case ListOp::alpha_func: {
            const GLenum func = r.u();
            return gl.alpha_func(func, r.f());
        }
        case ListOp::stencil_func: {
            const GLenum func = r.u();
            const std::int32_t ref = r.i();
            return gl.stencil_func(func, ref, r.u());
        }
        case ListOp::stencil_op: {
            const GLenum a = r.u(), b = r.u();
            return gl.stencil_op(a, b, r.u());
        }
        case ListOp::stencil_mask: return gl.stencil_mask(r.u());
        case ListOp::clear_stencil: return gl.clear_stencil(r.i());
        case ListOp::blend_func: {
            const GLenum a = r.u(), b = r.u(), c = r.u();
            return gl.blend_func_separate(a, b, c, r.u());
        }
        case ListOp::blend_equation: return gl.blend_equation(r.u());
        case ListOp::blend_color:
        case ListOp::clear_accum: {
            const float x = r.f(), y = r.f(), z = r.f(), w = r.f();
            return op == ListOp::blend_color ? gl.blend_color(x, y, z, w) : gl.clear_accum(x, y, z, w);
        }
        case ListOp::logic_op: return gl.logic_op(r.u());
        case ListOp::fog: {
            const GLenum pname = r.u();
            float v[16];
            const int n = r.floats(v);
            return gl.fog(pname, v, n);
        }
        case ListOp::polygon_offset: {
            const float factor = r.f();
            return gl.polygon_offset(factor, r.f());
        }
        case ListOp::accum: {
            const GLenum a = r.u();
            return gl.accum(a, r.f());
        }
        case ListOp::map1: {
            const GLenum target = r.u();
            const float u1 = r.f(), u2 = r.f();
            const int stride = r.i(), order = r.i();
            const std::vector<float> points = r.float_array();
            return gl.map1(target, u1, u2, stride, order, points);
        }
        case ListOp::map2: {
            const GLenum target = r.u();
            const float u1 = r.f(), u2 = r.f();
            const int ustride = r.i(), uorder = r.i();
            const float v1 = r.f(), v2 = r.f();
            const int vstride = r.i(), vorder = r.i();
            const std::vector<float> points = r.float_array();
            return gl.map2(target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points);
        }
        case ListOp::map_grid1: {
            const int un = r.i();
            const float u1 = r.f();
            return gl.map_grid1(un, u1, r.f());
        }
        case ListOp::map_grid2: {
            const int un = r.i();
            const float u1 = r.f(), u2 = r.f();
            const int vn = r.i();
            const float v1 = r.f();
            return gl.map_grid2(un, u1, u2, vn, v1, r.f());
        }
        case ListOp::eval_coord1: return gl.eval_coord1(r.f());
        case ListOp::eval_coord2: {
            const float u = r.f();
            return gl.eval_coord2(u, r.f());
        }
        case ListOp::eval_point1: return gl.eval_point1(r.i());
        case ListOp::eval_point2: {
            const std::int32_t i = r.i();
            return gl.eval_point2(i, r.i());
        }
        case ListOp::eval_mesh1: {
            const GLenum mode = r.u();
            const std::int32_t i1 = r.i();
            return gl.eval_mesh1(mode, i1, r.i());
        }
        case ListOp::eval_mesh2: {
            const GLenum mode = r.u();
            const std::int32_t i1 = r.i(), i2 = r.i(), j1 = r.i();
            return gl.eval_mesh2(mode, i1, i2, j1, r.i());
        }
        case ListOp::clip_plane: {
            const GLenum plane = r.u();
            double eq[4];
            for (double& x : eq) x = r.d();
            return gl.clip_plane(plane, eq);
        }
        case ListOp::bind_texture: {
            const GLenum target = r.u();
            return gl.bind_texture(target, r.u());
        }
        case ListOp::tex_image: {
            const GLenum target = r.u();
            const int level = r.i();
            const std::int32_t internal = r.i();
            const int w = r.i(), h = r.i(), border = r.i();
            const GLenum format = r.u(), type = r.u();
            const auto px = r.ids();
            return gl.tex_image(target, level, internal, w, h, border, format, type,
                                {reinterpret_cast<const std::uint32_t*>(px.data()), px.size()});
        }
        case ListOp::tex_sub_image: {
            const GLenum target = r.u();
            const int level = r.i();
            const int x = r.i(), y = r.i(), w = r.i(), h = r.i();
            const GLenum format = r.u(), type = r.u();
            const auto px = r.ids();
            return gl.tex_sub_image(target, level, x, y, w, h, format, type,
                                    {reinterpret_cast<const std::uint32_t*>(px.data()), px.size()});
        }
        case ListOp::tex_parameter:
        case ListOp::tex_env:
        case ListOp::tex_gen: {
            const GLenum a = r.u(), b = r.u();
            float v[16];
            const int n = r.floats(v);
            if (op == ListOp::tex_parameter) return gl.tex_parameter(a, b, v, n);
            if (op == ListOp::tex_env) return gl.tex_env(a, b, v, n);
            return gl.tex_gen(a, b, v, n);
        }
        case ListOp::tex_coord: {
            const float s = r.f(), t = r.f(), rr = r.f();
            return gl.tex_coord(s, t, rr, r.f());
        }
    }
    return gl_ok;
}

}  // namespace

std::string_view list_op_name(ListOp op) {
    switch (op) {
        case ListOp::bind_texture: return "glBindTexture";
        case ListOp::tex_image: return "glTexImage";
        case ListOp::tex_sub_image: return "glTexSubImage";
        case ListOp::tex_parameter: return "glTexParameter";
        case ListOp::tex_env: return "glTexEnv";
        case ListOp::tex_gen: return "glTexGen";
        case ListOp::tex_coord: return "glTexCoord";
        case ListOp::enable: return "glEnable";
        case ListOp::disable: return "glDisable";
        case ListOp::shade_model: return "glShadeModel";
        case ListOp::light: return "glLight";
        case ListOp::light_model: return "glLightModel";
        case ListOp::material: return "glMaterial";
        case ListOp::color_material: return "glColorMaterial";
        case ListOp::color: return "glColor";
        case ListOp::normal: return "glNormal";
        case ListOp::vertex: return "glVertex";
        case ListOp::begin: return "glBegin";
        case ListOp::end: return "glEnd";
        case ListOp::rect: return "glRect";
        case ListOp::matrix_mode: return "glMatrixMode";
        case ListOp::load_identity: return "glLoadIdentity";
        case ListOp::push_matrix: return "glPushMatrix";
        case ListOp::pop_matrix: return "glPopMatrix";
        case ListOp::load_matrix: return "glLoadMatrix";
        case ListOp::mult_matrix: return "glMultMatrix";
        case ListOp::translate: return "glTranslate";
        case ListOp::rotate: return "glRotate";
        case ListOp::scale: return "glScale";
        case ListOp::frustum: return "glFrustum";
        case ListOp::ortho: return "glOrtho";
        case ListOp::viewport: return "glViewport";
        case ListOp::clear_color: return "glClearColor";
        case ListOp::clear_depth: return "glClearDepth";
        case ListOp::clear: return "glClear";
        case ListOp::depth_func: return "glDepthFunc";
        case ListOp::depth_mask: return "glDepthMask";
        case ListOp::depth_range: return "glDepthRange";
        case ListOp::cull_face: return "glCullFace";
        case ListOp::front_face: return "glFrontFace";
        case ListOp::hint: return "glHint";
        case ListOp::call_list: return "glCallList";
        case ListOp::call_lists: return "glCallLists";
        case ListOp::list_base: return "glListBase";
        case ListOp::normal_group_begin: return "glimVertexNormals";
        case ListOp::normal_group_end: return "glimVertexNormals";
        case ListOp::crease_angle: return "glimCreaseAngle";
        case ListOp::vertex_array_draw_begin:
        case ListOp::vertex_array_draw_end: return "a GLUT solid";
        case ListOp::push_attrib: return "glPushAttrib";
        case ListOp::pop_attrib: return "glPopAttrib";
        case ListOp::point_size: return "glPointSize";
        case ListOp::line_width: return "glLineWidth";
        case ListOp::line_stipple: return "glLineStipple";
        case ListOp::polygon_mode: return "glPolygonMode";
        case ListOp::edge_flag: return "glEdgeFlag";
        case ListOp::scissor: return "glScissor";
        case ListOp::color_mask: return "glColorMask";
        case ListOp::alpha_func: return "glAlphaFunc";
        case ListOp::stencil_func: return "glStencilFunc";
        case ListOp::stencil_op: return "glStencilOp";
        case ListOp::stencil_mask: return "glStencilMask";
        case ListOp::clear_stencil: return "glClearStencil";
        case ListOp::blend_func: return "glBlendFunc";
        case ListOp::blend_equation: return "glBlendEquation";
        case ListOp::blend_color: return "glBlendColor";
        case ListOp::logic_op: return "glLogicOp";
        case ListOp::fog: return "glFog";
        case ListOp::polygon_offset: return "glPolygonOffset";
        case ListOp::accum: return "glAccum";
        case ListOp::clear_accum: return "glClearAccum";
        case ListOp::map1: return "glMap1";
        case ListOp::map2: return "glMap2";
        case ListOp::map_grid1: return "glMapGrid1";
        case ListOp::map_grid2: return "glMapGrid2";
        case ListOp::eval_coord1: return "glEvalCoord1";
        case ListOp::eval_coord2: return "glEvalCoord2";
        case ListOp::eval_point1: return "glEvalPoint1";
        case ListOp::eval_point2: return "glEvalPoint2";
        case ListOp::eval_mesh1: return "glEvalMesh1";
        case ListOp::eval_mesh2: return "glEvalMesh2";
        case ListOp::clip_plane: return "glClipPlane";
    }
    return "a GL command";
}

// ---------------------------------------------------------------- recording

void DisplayLists::begin_command(ListOp op, std::uint32_t line, std::uint32_t column) {
    DisplayList& l = *current_;
    command_start_ = l.words.size();
    if (l.positions.empty() || l.positions.back().line != line || l.positions.back().column != column)
        l.positions.push_back({static_cast<std::uint32_t>(command_start_), line, column});
    l.words.push_back(static_cast<std::uint32_t>(op));
}

void DisplayLists::put(float f) { put(std::bit_cast<std::uint32_t>(f)); }

void DisplayLists::put(double d) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(d);
    put(static_cast<std::uint32_t>(bits));
    put(static_cast<std::uint32_t>(bits >> 32));
}

void DisplayLists::put(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) put(m[c][r]);
}

void DisplayLists::put(ListFloats v) {
    const int n = v.count < 0 ? 0 : v.count > 16 ? 16 : v.count;
    put(static_cast<std::int32_t>(n));
    for (int k = 0; k < n; ++k) put(v.values[k]);
}

void DisplayLists::put(std::span<const float> v) {
    put(static_cast<std::uint32_t>(v.size()));
    for (float x : v) put(x);
}

void DisplayLists::put(std::span<const std::int32_t> v) {
    put(static_cast<std::uint32_t>(v.size()));
    for (std::int32_t x : v) put(x);
}

GlStatus DisplayLists::end_command() {
    DisplayList& l = *current_;
    const std::size_t args = l.words.size() - command_start_ - 1;
    if (used_words() > max_words_ || args > (std::numeric_limits<std::uint32_t>::max() >> 8)) {
        l.words.resize(command_start_);
        if (!l.positions.empty() && l.positions.back().word >= command_start_) l.positions.pop_back();
        return fail(GlError::out_of_memory, "the display lists exceed glim's storage limit (GlLimits::max_list_words)");
    }
    l.words[command_start_] |= static_cast<std::uint32_t>(args) << 8;
    return gl_ok;
}

// ---------------------------------------------------------------- list commands

GlStatus DisplayLists::gen_lists(int range, std::uint32_t& first) {
    first = 0;
    if (range < 0) return fail(GlError::invalid_value, "glGenLists takes a range >= 0");
    if (range == 0) return gl_ok;
    const auto n = static_cast<std::uint32_t>(range);
    if (used_words() + static_cast<std::size_t>(n) * words_per_name > max_words_)
        return fail(GlError::out_of_memory, "the display lists exceed glim's storage limit (GlLimits::max_list_words)");
    // Mesa continues after the highest name ever used; only when that would pass
    // the largest name does it look for the first gap of `range` free names.
    constexpr std::uint32_t last = std::numeric_limits<std::uint32_t>::max() - 1;
    if (last - n > max_name_) {
        first = max_name_ + 1;
    } else {
        std::uint32_t start = 1;
        for (auto it = lists_.begin(); it != lists_.end() && it->first - start < n; ++it) start = it->first + 1;
        if (start == 0 || last - start + 1 < n) return gl_ok;  // no room: 0, as Mesa
        first = start;
    }
    for (std::uint32_t k = 0; k < n; ++k) lists_.emplace(first + k, nullptr);
    stored_words_ += static_cast<std::size_t>(n) * words_per_name;
    max_name_ = std::max(max_name_, first + n - 1);
    return gl_ok;
}

GlStatus DisplayLists::new_list(std::uint32_t name, std::uint32_t mode) {
    if (name == 0) return fail(GlError::invalid_value, "display list 0 is not a list name");
    if (mode != GL_COMPILE && mode != GL_COMPILE_AND_EXECUTE)
        return fail(GlError::invalid_enum, "glNewList takes GL_COMPILE or GL_COMPILE_AND_EXECUTE");
    if (current_) return fail(GlError::invalid_operation, "glNewList while a display list is being compiled (missing glEndList)");
    current_ = std::make_shared<DisplayList>();
    current_name_ = name;
    current_mode_ = mode;
    execute_ = mode == GL_COMPILE_AND_EXECUTE;
    return gl_ok;
}

GlStatus DisplayLists::end_list() {
    if (!current_) return fail(GlError::invalid_operation, "glEndList without glNewList");
    current_->words.shrink_to_fit();
    current_->positions.shrink_to_fit();
    // The old list (if any) is replaced only now: a list may call its old self while compiled.
    auto [slot, inserted] = lists_.try_emplace(current_name_);
    if (!inserted) stored_words_ -= slot->second ? list_words(*slot->second) : words_per_name;
    stored_words_ += list_words(*current_);
    slot->second = std::move(current_);
    max_name_ = std::max(max_name_, current_name_);
    current_.reset();
    current_name_ = 0;
    current_mode_ = 0;
    execute_ = false;
    return gl_ok;
}

GlStatus DisplayLists::delete_lists(std::uint32_t first, int range) {
    if (range < 0) return fail(GlError::invalid_value, "glDeleteLists takes a range >= 0");
    // GL's loop runs over [first, first + range) in unsigned arithmetic: a range that wraps deletes nothing.
    const std::uint32_t end = first + static_cast<std::uint32_t>(range);
    if (end <= first) return gl_ok;
    auto it = lists_.lower_bound(first);
    while (it != lists_.end() && it->first < end) {
        stored_words_ -= it->second ? list_words(*it->second) : words_per_name;
        it = lists_.erase(it);
    }
    return gl_ok;
}

std::size_t DisplayLists::used_words() const { return stored_words_ + (current_ ? list_words(*current_) : 0); }

bool DisplayLists::is_list(std::uint32_t name) const { return lists_.count(name) != 0; }

std::shared_ptr<const DisplayList> DisplayLists::find(std::uint32_t name) const {
    auto it = lists_.find(name);
    return it == lists_.end() ? nullptr : it->second;
}

bool DisplayLists::get(std::uint32_t pname, float* out, int& count) const {
    count = 1;
    switch (pname) {
        case GL_LIST_INDEX: out[0] = static_cast<float>(current_ ? current_name_ : 0); return true;
        case GL_LIST_MODE: out[0] = static_cast<float>(current_ ? current_mode_ : 0); return true;
        case GL_LIST_BASE: out[0] = static_cast<float>(base_); return true;
        case GL_MAX_LIST_NESTING: out[0] = static_cast<float>(max_nesting); return true;
        default: count = 0; return false;
    }
}

// ---------------------------------------------------------------- execution

void DisplayLists::begin_top_level_call() {
    faulted_ = false;
    fault_ = {};
    nesting_overflowed_ = false;
}

GlStatus DisplayLists::execute(GlContext& gl, std::uint32_t name) {
    auto it = lists_.find(name);
    if (name == 0 || it == lists_.end() || !it->second) return gl_ok;
    if (depth_ >= max_nesting) {
        nesting_overflowed_ = true;
        return gl_ok;
    }
    // Held here, so the list outlives its execution whatever the commands do to the table.
    const std::shared_ptr<const DisplayList> list = it->second;
    const std::vector<std::uint32_t>& w = list->words;
    ++depth_;
    ListQuiet quiet(*this);
    GlStatus first = gl_ok;
    std::size_t run = 0;
    for (std::size_t i = 0; i < w.size() && !budget_exhausted_;) {
        if (budget_ == 0) {
            budget_exhausted_ = true;
            break;
        }
        --budget_;
        while (run + 1 < list->positions.size() && list->positions[run + 1].word <= i) ++run;
        const DisplayList::Position& at = list->positions[run];
        gl.set_source_position(at.line, at.column);
        const auto op = static_cast<ListOp>(w[i] & 0xFFu);
        Reader r(w.data() + i + 1);
        GlStatus s = run_command(gl, op, r);
        if (!s && first) {
            first = s;
            if (!faulted_) {
                faulted_ = true;
                fault_ = {op, name, at.line, at.column};
            }
        }
        i += 1 + (w[i] >> 8);
    }
    --depth_;
    return first;
}

}  // namespace glim::gl
