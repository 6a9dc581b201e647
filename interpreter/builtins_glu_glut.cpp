// GLU (matrix helpers and quadrics) and GLUT (window set-up, callbacks, menus, state, solids).
// The geometry comes from glu_*/glut_* through a geometry::GlSink onto the gl::GlContext; GL
// errors raised inside it are reported at the GLU/GLUT call.
#include <string>
#include <utility>

#include "interpreter/builtins.hpp"
#include "gl/gl_constants.hpp"
#include "gl/gl_sink_adapter.hpp"
#include "interpreter/run.hpp"
#include "geometry/glu_matrix.hpp"
#include "geometry/glu_quadric.hpp"
#include "geometry/glut_shapes.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

constexpr std::size_t max_quadrics = 100'000;

void finish(Machine& m, Call c, const gl::GlContextSink& sink) {
    if (!sink.status()) m.gl_failed(sink.status(), c.name, c.range);
}

QuadricSlot& quadric(Machine& m, Call c, Value h) {
    if (h.u == 0 || h.u > m.quadrics.size())
        throw_error(c.args[0]->range, std::string(c.name) + ": not a GLUquadric made by gluNewQuadric");
    QuadricSlot& q = m.quadrics[h.u - 1];
    if (!q.alive) throw_error(c.args[0]->range, std::string(c.name) + ": the GLUquadric was deleted by gluDeleteQuadric");
    return q;
}

const char* glu_error_name(geometry::GluStatus s) {
    switch (s) {
        case geometry::GluStatus::invalid_enum: return "GLU_INVALID_ENUM";
        case geometry::GluStatus::invalid_value: return "GLU_INVALID_VALUE";
        default: return "GLU error";
    }
}

/// The GLU error code libGLU reports for a status.
std::uint32_t glu_error_code(geometry::GluStatus s) {
    return s == geometry::GluStatus::invalid_enum ? 100900u : 100901u;  // GLU_INVALID_ENUM, GLU_INVALID_VALUE
}

void check_glu(Machine& m, Call c, geometry::GluStatus s, const char* what, const QuadricSlot* q = nullptr) {
    if (s == geometry::GluStatus::ok) return;
    if (q && q->error_callback && s != geometry::GluStatus::unsupported_draw_style) {
        // libGLU calls the quadric's error callback with the code instead of failing.
        Value code{};
        code.u = glu_error_code(s);
        call_function(m, *q->error_callback, &code, 1, c.range);
        return;
    }
    if (s == geometry::GluStatus::unsupported_draw_style) {
        m.glu_failed(std::string(c.name) + ": glim draws only filled quadrics (GLU_FILL); GLU_POINT, GLU_LINE and "
                                           "GLU_SILHOUETTE are not supported",
                     c.range);
        return;
    }
    m.glu_failed(std::string(glu_error_name(s)) + " in " + c.name + ": " + what, c.range);
}

// --- GLU matrices ---
Value perspective(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    double v[4] = {a[0].d, a[1].d, a[2].d, a[3].d};
    if (!check_finite(m, c, v, 4)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::glu_perspective(sink, a[0].d, a[1].d, a[2].d, a[3].d);
    finish(m, c, sink);
    return {};
}
Value look_at(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    double v[9];
    for (int i = 0; i < 9; ++i) v[i] = a[i].d;
    if (!check_finite(m, c, v, 9)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::glu_look_at(sink, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    finish(m, c, sink);
    return {};
}
Value ortho_2d(Machine& m, Args a, Call c) {
    m.set_call_position(c.loc);
    double v[4] = {a[0].d, a[1].d, a[2].d, a[3].d};
    if (!check_finite(m, c, v, 4)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::glu_ortho_2d(sink, v[0], v[1], v[2], v[3]);
    finish(m, c, sink);
    return {};
}

// --- GLU quadrics ---
Value new_quadric(Machine& m, Args, Call c) {
    if (m.quadrics.size() >= max_quadrics)
        throw_error(c.range, "too many GLUquadric objects (the limit is " + std::to_string(max_quadrics) + ")");
    m.quadrics.emplace_back();
    Value v{};
    v.u = static_cast<std::uint32_t>(m.quadrics.size());
    return v;
}
Value delete_quadric(Machine& m, Args a, Call c) {
    quadric(m, c, a[0]).alive = false;
    return {};
}
Value quadric_normals(Machine& m, Args a, Call c) {
    QuadricSlot& q = quadric(m, c, a[0]);
    check_glu(m, c, geometry::glu_quadric_normals(q.state, a[1].u), "normals must be GLU_NONE, GLU_FLAT or GLU_SMOOTH", &q);
    return {};
}
Value quadric_orientation(Machine& m, Args a, Call c) {
    QuadricSlot& q = quadric(m, c, a[0]);
    check_glu(m, c, geometry::glu_quadric_orientation(q.state, a[1].u), "orientation must be GLU_OUTSIDE or GLU_INSIDE", &q);
    return {};
}
Value quadric_draw_style(Machine& m, Args a, Call c) {
    QuadricSlot& q = quadric(m, c, a[0]);
    check_glu(m, c, geometry::glu_quadric_draw_style(q.state, a[1].u),
              "draw style must be GLU_FILL, GLU_LINE, GLU_POINT or GLU_SILHOUETTE", &q);
    return {};
}
Value quadric_callback(Machine& m, Args a, Call c) {
    QuadricSlot& q = quadric(m, c, a[0]);
    // GLU_ERROR is the only callback a quadric has; libGLU ignores any other `which`.
    if (a[1].u != 100103u) return {};
    q.error_callback = c.function_arg >= 0 ? (*m.functions)[static_cast<std::size_t>(c.function_arg)].get() : nullptr;
    return {};
}
Value error_string(Machine& m, Args a, Call c) {
    for (const auto& [code, p] : m.glu_error_strings)
        if (code == a[0].u) {
            Value v{};
            v.p = p;
            return v;
        }
    throw_error(c.args[0]->range, "gluErrorString(" + std::to_string(a[0].u) + "): glim knows the strings of the GL and GLU errors only",
                "NURBS and tessellator error codes are not supported yet");
}
Value quadric_texture(Machine& m, Args a, Call c) {
    quadric(m, c, a[0]).state.texture = a[1].i != 0;
    return {};
}
Value sphere(Machine& m, Args a, Call c) {
    const QuadricSlot& slot = quadric(m, c, a[0]);
    const geometry::QuadricState q = slot.state;
    m.set_call_position(c.loc);
    if (!check_finite(m, c, &a[1].d, 1)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_sphere(sink, q, a[1].d, a[2].i, a[3].i);
    finish(m, c, sink);
    check_glu(m, c, s, "radius must be >= 0 and slices >= 2, stacks >= 1", &slot);
    return {};
}
Value cylinder(Machine& m, Args a, Call c) {
    const QuadricSlot& slot = quadric(m, c, a[0]);
    const geometry::QuadricState q = slot.state;
    m.set_call_position(c.loc);
    double v[3] = {a[1].d, a[2].d, a[3].d};
    if (!check_finite(m, c, v, 3)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_cylinder(sink, q, v[0], v[1], v[2], a[4].i, a[5].i);
    finish(m, c, sink);
    check_glu(m, c, s, "radii and height must be >= 0, slices >= 2 and stacks >= 1", &slot);
    return {};
}
Value disk(Machine& m, Args a, Call c) {
    const QuadricSlot& slot = quadric(m, c, a[0]);
    const geometry::QuadricState q = slot.state;
    m.set_call_position(c.loc);
    double v[2] = {a[1].d, a[2].d};
    if (!check_finite(m, c, v, 2)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_disk(sink, q, v[0], v[1], a[3].i, a[4].i);
    finish(m, c, sink);
    check_glu(m, c, s, "radii must be >= 0 with inner <= outer, slices >= 2 and loops >= 1", &slot);
    return {};
}
Value partial_disk(Machine& m, Args a, Call c) {
    const QuadricSlot& slot = quadric(m, c, a[0]);
    const geometry::QuadricState q = slot.state;
    m.set_call_position(c.loc);
    double v[4] = {a[1].d, a[2].d, a[5].d, a[6].d};
    if (!check_finite(m, c, v, 4)) return {};
    gl::GlContextSink sink(m.gl);
    geometry::GluStatus s = geometry::glu_partial_disk(sink, q, v[0], v[1], a[3].i, a[4].i, v[2], v[3]);
    finish(m, c, sink);
    check_glu(m, c, s, "radii must be >= 0 with inner <= outer, slices >= 2 and loops >= 1", &slot);
    return {};
}

// --- GLUT program functions ---
// glim renders the first frame of a GLUT program: the calls record what a later event loop
// needs (callbacks, timers, menus, window state) and glutMainLoop runs the callbacks GLUT
// runs before the first frame is shown.

// freeglut's values (GL/freeglut_std.h), which the glut_enum_list.def names also carry.
constexpr std::uint32_t glut_fully_retained = 1;
constexpr int glut_visible = 1;
constexpr int glut_cursor_inherit = 0x64;
// A virtual screen (a 1920x1080 monitor at 96 dpi), so glutGet is the same on every machine.
constexpr int screen_width = 1920, screen_height = 1080, screen_width_mm = 508, screen_height_mm = 286;

const Function* callback_of(Machine& m, Call c) {
    return c.function_arg < 0 ? nullptr : (*m.functions)[c.function_arg].get();
}

/// GLUT keeps window callbacks and state on the current window; before glutCreateWindow
/// freeglut drops them without a word, which glim reports instead.
void require_window(Machine& m, Call c) {
    if (m.glut.current_window == 0)
        throw_error(c.range, std::string(c.name) + " needs a window, but none has been created",
                    "call glutCreateWindow first: GLUT applies this call to the current window");
}

GlutMenu& menu_at(Machine& m, Call c, int arg, int id) {
    if (id < 1 || id > static_cast<int>(m.glut.menus.size()) || !m.glut.menus[id - 1].alive)
        throw_error(c.args[arg]->range, std::string(c.name) + ": there is no menu with id " + std::to_string(id),
                    "menu ids are the values glutCreateMenu returns");
    return m.glut.menus[id - 1];
}

GlutMenu& current_menu(Machine& m, Call c) {
    if (m.glut.current_menu == 0)
        throw_error(c.range, std::string(c.name) + " needs a current menu, but there is none",
                    "call glutCreateMenu (or glutSetMenu) first");
    return m.glut.menus[m.glut.current_menu - 1];
}

GlutMenuItem& menu_item(Machine& m, Call c, GlutMenu& menu, int item) {
    if (item < 1 || item > static_cast<int>(menu.items.size()))
        throw_error(c.args[0]->range, std::string(c.name) + ": the menu has no item " + std::to_string(item),
                    "items are numbered from 1 to " + std::to_string(menu.items.size()));
    return menu.items[item - 1];
}

int mouse_button(Call c, Value v) {
    if (v.i < 0 || v.i > 2)
        throw_error(c.args[0]->range, std::string(c.name) + ": " + std::to_string(v.i) + " is not a mouse button",
                    "use GLUT_LEFT_BUTTON, GLUT_MIDDLE_BUTTON or GLUT_RIGHT_BUTTON");
    return v.i;
}

Value nothing(Machine&, Args, Call) { return {}; }
Value glut_init(Machine& m, Args, Call c) {
    if (m.glut.initialized)
        throw_error(c.range, "glutInit called a second time", "GLUT allows one glutInit per program");
    m.glut.initialized = true;
    return {};
}
Value init_display_mode(Machine& m, Args a, Call) {
    m.glut.display_mode = a[0].u;
    return {};
}
Value init_window_position(Machine& m, Args a, Call) {
    m.glut.init_x = a[0].i;
    m.glut.init_y = a[1].i;
    return {};
}
Value init_window_size(Machine& m, Args a, Call c) {
    m.glut.init_width = a[0].i;
    m.glut.init_height = a[1].i;
    if (m.options.ignore_window_size) return {};
    m.set_call_position(c.loc);
    gl::GlStatus s = m.gl.set_window_size(a[0].i, a[1].i);
    if (!s) m.gl_failed(s, c.name, c.range);
    return {};
}
/// The buffers freeglut's window gets under Mesa for a display mode: it asks
/// for exactly the named buffers and takes the first matching visual, which
/// has 32 depth bits for GLUT_DEPTH alone and 24 beside a stencil buffer.
render::SurfaceBuffers glut_surface_buffers(std::uint32_t mode) {
    constexpr std::uint32_t accum = 4, alpha = 8, depth = 16, stencil = 32;
    render::SurfaceBuffers b;
    b.stencil_bits = (mode & stencil) ? 8 : 0;
    b.depth_bits = (mode & depth) ? (b.stencil_bits ? 24 : 32) : 0;
    b.accum_bits = (mode & accum) ? 16 : 0;
    b.alpha = (mode & alpha) != 0;
    return b;
}

Value create_window(Machine& m, Args a, Call c) {
    if (m.glut.window != 0)
        throw_error(c.range, "glim renders one window, and this program creates a second one",
                    "several windows and subwindows are not supported yet");
    m.glut.window = m.glut.current_window = 1;
    m.glut.title = m.glut.icon_title = c.text(m, a, 0);
    const bool placed = m.glut.init_x >= 0 && m.glut.init_y >= 0;
    m.glut.window_x = placed ? m.glut.init_x : 0;
    m.glut.window_y = placed ? m.glut.init_y : 0;
    m.glut.cursor = glut_cursor_inherit;
    m.gl.set_surface_buffers(glut_surface_buffers(m.glut.display_mode));
    return make_int(1);
}

// Window callbacks: each builtin stores its function (or NULL) in one slot.
template <const Function* GlutState::*Slot>
Value window_callback(Machine& m, Args, Call c) {
    require_window(m, c);
    m.glut.*Slot = callback_of(m, c);
    return {};
}
template <const Function* GlutState::*Slot>
Value global_callback(Machine& m, Args, Call c) {
    m.glut.*Slot = callback_of(m, c);
    return {};
}
Value display_func(Machine& m, Args, Call c) {
    require_window(m, c);
    if (c.function_arg < 0)
        throw_error(c.range, "glutDisplayFunc(NULL) is not allowed", "GLUT 3 and freeglut stop the program here");
    m.glut.display = callback_of(m, c);
    return {};
}
Value visibility_func(Machine& m, Args, Call c) {
    require_window(m, c);
    m.glut.visibility = callback_of(m, c);
    m.glut.window_status = nullptr;
    return {};
}
Value window_status_func(Machine& m, Args, Call c) {
    require_window(m, c);
    m.glut.window_status = callback_of(m, c);
    m.glut.visibility = nullptr;
    return {};
}
Value timer_func(Machine& m, Args a, Call c) {
    const Function* f = callback_of(m, c);
    if (!f) throw_error(c.args[1]->range, "glutTimerFunc needs a function, not NULL");
    if (m.glut.timers.size() >= 1'000'000) throw_error(c.range, "more than 1000000 pending GLUT timers");
    m.glut.timers.push_back(GlutTimer{m.glut.elapsed_ms + a[0].u, f, a[2].i});
    return {};
}

// Menus.
Value create_menu(Machine& m, Args, Call c) {
    const Function* f = callback_of(m, c);
    if (!f) throw_error(c.args[0]->range, "glutCreateMenu needs a function, not NULL");
    if (m.glut.menus.size() >= 100'000) throw_error(c.range, "more than 100000 GLUT menus");
    m.glut.menus.push_back(GlutMenu{f, {}, true});
    m.glut.current_menu = static_cast<int>(m.glut.menus.size());
    return make_int(m.glut.current_menu);
}
Value add_menu_entry(Machine& m, Args a, Call c) {
    GlutMenu& menu = current_menu(m, c);
    if (menu.items.size() >= 10'000) throw_error(c.range, "more than 10000 entries in one GLUT menu");
    menu.items.push_back(GlutMenuItem{c.text(m, a, 0), a[1].i, false});
    return {};
}
Value add_sub_menu(Machine& m, Args a, Call c) {
    GlutMenu& menu = current_menu(m, c);
    menu_at(m, c, 1, a[1].i);
    if (a[1].i == m.glut.current_menu) throw_error(c.args[1]->range, "glutAddSubMenu: a menu cannot contain itself");
    if (menu.items.size() >= 10'000) throw_error(c.range, "more than 10000 entries in one GLUT menu");
    menu.items.push_back(GlutMenuItem{c.text(m, a, 0), a[1].i, true});
    return {};
}
Value change_to_menu_entry(Machine& m, Args a, Call c) {
    GlutMenu& menu = current_menu(m, c);
    menu_item(m, c, menu, a[0].i) = GlutMenuItem{c.text(m, a, 1), a[2].i, false};
    return {};
}
Value change_to_sub_menu(Machine& m, Args a, Call c) {
    GlutMenu& menu = current_menu(m, c);
    GlutMenuItem& item = menu_item(m, c, menu, a[0].i);
    menu_at(m, c, 2, a[2].i);
    item = GlutMenuItem{c.text(m, a, 1), a[2].i, true};
    return {};
}
Value remove_menu_item(Machine& m, Args a, Call c) {
    GlutMenu& menu = current_menu(m, c);
    menu_item(m, c, menu, a[0].i);
    menu.items.erase(menu.items.begin() + (a[0].i - 1));
    return {};
}
Value attach_menu(Machine& m, Args a, Call c) {
    require_window(m, c);
    current_menu(m, c);
    m.glut.attached_menu[mouse_button(c, a[0])] = m.glut.current_menu;
    return {};
}
Value detach_menu(Machine& m, Args a, Call c) {
    require_window(m, c);
    m.glut.attached_menu[mouse_button(c, a[0])] = 0;
    return {};
}
Value set_menu(Machine& m, Args a, Call c) {
    menu_at(m, c, 0, a[0].i);
    m.glut.current_menu = a[0].i;
    return {};
}
Value get_menu(Machine& m, Args, Call) { return make_int(m.glut.current_menu); }
Value destroy_menu(Machine& m, Args a, Call c) {
    menu_at(m, c, 0, a[0].i).alive = false;
    if (m.glut.current_menu == a[0].i) m.glut.current_menu = 0;
    for (int& attached : m.glut.attached_menu)
        if (attached == a[0].i) attached = 0;
    return {};
}

// The window.
Value set_window(Machine& m, Args a, Call c) {
    if (a[0].i != m.glut.window || m.glut.window == 0)
        throw_error(c.args[0]->range, std::string(c.name) + ": there is no window with id " + std::to_string(a[0].i),
                    "window ids are the values glutCreateWindow returns");
    m.glut.current_window = a[0].i;
    return {};
}
Value get_window(Machine& m, Args, Call) { return make_int(m.glut.current_window); }
Value post_window_redisplay(Machine& m, Args a, Call c) {
    set_window(m, a, c);
    m.glut.redisplay = true;
    return {};
}
Value post_redisplay(Machine& m, Args, Call) {
    m.glut.redisplay = true;
    return {};
}
Value set_window_title(Machine& m, Args a, Call c) {
    require_window(m, c);
    m.glut.title = c.text(m, a, 0);
    return {};
}
Value set_icon_title(Machine& m, Args a, Call c) {
    require_window(m, c);
    m.glut.icon_title = c.text(m, a, 0);
    return {};
}
Value position_window(Machine& m, Args a, Call c) {
    require_window(m, c);
    m.glut.window_x = a[0].i;
    m.glut.window_y = a[1].i;
    m.glut.full_screen = false;
    return {};
}
Value reshape_window(Machine& m, Args a, Call c) {
    require_window(m, c);
    m.glut.full_screen = false;
    if (m.in_main_loop) {
        // GLUT resizes after the current callback returns: the next frame has the new size.
        m.glut.pending_width = a[0].i;
        m.glut.pending_height = a[1].i;
        return {};
    }
    // Before glutMainLoop the window is not shown yet, so the first frame has this size.
    if (m.options.ignore_window_size) return {};
    m.set_call_position(c.loc);
    gl::GlStatus s = m.gl.set_window_size(a[0].i, a[1].i);
    if (!s) m.gl_failed(s, c.name, c.range);
    return {};
}
template <bool On>
Value full_screen(Machine& m, Args, Call c) {
    require_window(m, c);
    m.glut.full_screen = On;
    return {};
}
Value full_screen_toggle(Machine& m, Args, Call c) {
    require_window(m, c);
    m.glut.full_screen = !m.glut.full_screen;
    return {};
}
template <bool Shown>
Value show_window(Machine& m, Args, Call c) {
    require_window(m, c);
    m.glut.shown = Shown;
    return {};
}
Value window_only(Machine& m, Args, Call c) {
    require_window(m, c);
    return {};
}
Value set_cursor(Machine& m, Args a, Call c) {
    require_window(m, c);
    // freeglut stops the program on a cursor it does not know.
    if (!((a[0].i >= 0 && a[0].i <= 0x13) || (a[0].i >= 0x64 && a[0].i <= 0x66)))
        throw_error(c.args[0]->range, "glutSetCursor: " + std::to_string(a[0].i) + " is not a GLUT cursor",
                    "use one of the GLUT_CURSOR_* constants");
    m.glut.cursor = a[0].i;
    return {};
}
Value ignore_key_repeat(Machine& m, Args a, Call c) {
    require_window(m, c);
    m.glut.ignore_key_repeat = a[0].i != 0;
    return {};
}
Value set_key_repeat(Machine& m, Args a, Call c) {
    if (a[0].i < 0 || a[0].i > 2)
        throw_error(c.args[0]->range, "glutSetKeyRepeat: " + std::to_string(a[0].i) + " is not a key repeat mode",
                    "use GLUT_KEY_REPEAT_OFF, GLUT_KEY_REPEAT_ON or GLUT_KEY_REPEAT_DEFAULT");
    m.glut.key_repeat = a[0].i;
    return {};
}
Value leave_main_loop(Machine& m, Args, Call) {
    m.glut.leave_main_loop = true;
    return {};
}

// State queries.
Value glut_get(Machine& m, Args a, Call c) {
    const GlutState& g = m.glut;
    const bool win = g.current_window != 0;
    const int width = win ? m.gl.scene().width : 0, height = win ? m.gl.scene().height : 0;
    const bool placed = g.init_x >= 0 && g.init_y >= 0;
    const bool sized = g.init_width > 0 && g.init_height > 0;
    switch (a[0].u) {
        case 0x02BC: return make_int(static_cast<std::int32_t>(g.elapsed_ms & 0x7FFFFFFF));  // GLUT_ELAPSED_TIME
        case 0x007C: return make_int(g.initialized);                                          // GLUT_INIT_STATE
        case 0x0064: return make_int(win ? g.window_x : 0);                                   // GLUT_WINDOW_X
        case 0x0065: return make_int(win ? g.window_y : 0);                                   // GLUT_WINDOW_Y
        case 0x0066: return make_int(width);                                                  // GLUT_WINDOW_WIDTH
        case 0x0067: return make_int(height);                                                 // GLUT_WINDOW_HEIGHT
        case 0x006B: case 0x006C: case 0x006D: return make_int(win ? 8 : 0);  // GLUT_WINDOW_RED/GREEN/BLUE_SIZE
        case 0x0073: return make_int(win && (g.display_mode & 2) ? 1 : 0);    // GLUT_WINDOW_DOUBLEBUFFER
        case 0x0074: return make_int(win && !(g.display_mode & 1) ? 1 : 0);   // GLUT_WINDOW_RGBA
        case 0x0075: case 0x0076: return make_int(0);                         // GLUT_WINDOW_PARENT, _NUM_CHILDREN
        case 0x0078: case 0x0079: return make_int(0);                         // GLUT_WINDOW_NUM_SAMPLES, _STEREO
        case 0x007A: return make_int(win ? g.cursor : 0);                     // GLUT_WINDOW_CURSOR
        case 0x01FA: case 0x01FB: return make_int(0);  // GLUT_WINDOW_BORDER_WIDTH, _HEADER_HEIGHT: no frame
        case 0x01FF: return make_int(win && g.full_screen);                   // GLUT_FULL_SCREEN
        case 0x00C8: return make_int(screen_width);                           // GLUT_SCREEN_WIDTH
        case 0x00C9: return make_int(screen_height);                          // GLUT_SCREEN_HEIGHT
        case 0x00CA: return make_int(screen_width_mm);                        // GLUT_SCREEN_WIDTH_MM
        case 0x00CB: return make_int(screen_height_mm);                       // GLUT_SCREEN_HEIGHT_MM
        case 0x012C: return make_int(g.current_menu ? static_cast<int>(g.menus[g.current_menu - 1].items.size()) : 0);
        case 0x0190: return make_int(1);                                      // GLUT_DISPLAY_MODE_POSSIBLE
        case 0x01F4: return make_int(placed ? g.init_x : -1);                 // GLUT_INIT_WINDOW_X
        case 0x01F5: return make_int(placed ? g.init_y : -1);                 // GLUT_INIT_WINDOW_Y
        case 0x01F6: return make_int(sized ? g.init_width : -1);              // GLUT_INIT_WINDOW_WIDTH
        case 0x01F7: return make_int(sized ? g.init_height : -1);             // GLUT_INIT_WINDOW_HEIGHT
        case 0x01F8: return make_int(static_cast<std::int32_t>(g.display_mode));  // GLUT_INIT_DISPLAY_MODE
        default: break;
    }
    // Queries GLUT has but glim does not answer yet (buffer sizes, context settings, options).
    static constexpr std::pair<std::uint32_t, const char*> unanswered[] = {
        {0x0068, "GLUT_WINDOW_BUFFER_SIZE"}, {0x0069, "GLUT_WINDOW_STENCIL_SIZE"},
        {0x006A, "GLUT_WINDOW_DEPTH_SIZE"}, {0x006E, "GLUT_WINDOW_ALPHA_SIZE"},
        {0x006F, "GLUT_WINDOW_ACCUM_RED_SIZE"}, {0x0070, "GLUT_WINDOW_ACCUM_GREEN_SIZE"},
        {0x0071, "GLUT_WINDOW_ACCUM_BLUE_SIZE"}, {0x0072, "GLUT_WINDOW_ACCUM_ALPHA_SIZE"},
        {0x0077, "GLUT_WINDOW_COLORMAP_SIZE"}, {0x007B, "GLUT_WINDOW_FORMAT_ID"}, {0x007D, "GLUT_WINDOW_SRGB"},
        {0x0080, "GLUT_MULTISAMPLE"}, {0x01F9, "GLUT_ACTION_ON_WINDOW_CLOSE"}, {0x01FC, "GLUT_VERSION"},
        {0x01FD, "GLUT_RENDERING_CONTEXT"}, {0x01FE, "GLUT_DIRECT_RENDERING"},
        {0x0200, "GLUT_INIT_MAJOR_VERSION"}, {0x0201, "GLUT_INIT_MINOR_VERSION"}, {0x0202, "GLUT_INIT_FLAGS"},
        {0x0203, "GLUT_INIT_PROFILE"}, {0x0204, "GLUT_SKIP_STALE_MOTION_EVENTS"},
        {0x0205, "GLUT_GEOMETRY_VISUALIZE_NORMALS"}, {0x0206, "GLUT_STROKE_FONT_DRAW_JOIN_DOTS"},
        {0x0207, "GLUT_ALLOW_NEGATIVE_WINDOW_POSITION"}, {0x1000, "GLUT_AUX"},
    };
    for (const auto& [value, name] : unanswered)
        if (a[0].u == value)
            throw_error(c.args[0]->range, std::string("glutGet(") + name + ") is not supported by glim yet",
                        "glim answers the window's position and size, the screen, the init values, the time and "
                        "the cursor");
    throw_error(c.args[0]->range, "glutGet: " + std::to_string(a[0].u) + " is not a GLUT state",
                "pass one of the GLUT_WINDOW_*, GLUT_SCREEN_*, GLUT_INIT_* constants or GLUT_ELAPSED_TIME");
}
Value get_modifiers(Machine& m, Args, Call c) {
    // Only an input callback has modifiers; outside one freeglut warns and answers 0.
    if (!m.glut.warned_modifiers) {
        m.glut.warned_modifiers = true;
        m.sink.warning(c.range, "glutGetModifiers called outside a keyboard, special or mouse callback returns 0",
                       "GLUT knows the modifier keys only while it delivers an input event");
    }
    return make_int(0);
}

Value main_loop(Machine& m, Args, Call c) {
    if (m.in_main_loop) throw_error(c.range, "glutMainLoop called again from inside its own callbacks");
    m.in_main_loop = true;
    // The first frame as freeglut on X11 runs it: the window's creation reports its size
    // (reshape), mapping it makes it visible (window status or visibility), then it is exposed (display).
    if (m.glut.reshape) {
        Value args[2] = {make_int(m.gl.scene().width), make_int(m.gl.scene().height)};
        call_function(m, *m.glut.reshape, args, 2, c.range);
    }
    if (!m.glut.display)
        throw_error(c.range, "glutMainLoop without a display callback", "register one with glutDisplayFunc(display)");
    if (m.glut.window_status) {
        Value status = make_int(static_cast<std::int32_t>(glut_fully_retained));
        call_function(m, *m.glut.window_status, &status, 1, c.range);
    } else if (m.glut.visibility) {
        Value status = make_int(glut_visible);
        call_function(m, *m.glut.visibility, &status, 1, c.range);
    }
    m.glut.redisplay = false;
    call_function(m, *m.glut.display, nullptr, 0, c.range);
    m.in_main_loop = false;
    // glutMainLoop never returns: whatever follows it in main() does not run.
    throw ProgramExit{};
}

// --- GLUT solids ---
/// freeglut draws its solids and wire shapes from vertex arrays, which leave GL's
/// current normal unchanged; the immediate-mode stream sets it, so the context puts
/// it back afterwards (when the shape runs, also from a display list).
class ShapeScope {
  public:
    ShapeScope(Machine& m, Call c) : m_(m), c_(c), sink_(m.gl) {
        m.set_call_position(c.loc);
        m.gl.begin_vertex_array_draw();
    }
    geometry::GlSink& sink() { return sink_; }
    void done() {
        finish(m_, c_, sink_);
        m_.gl.end_vertex_array_draw();
    }

  private:
    Machine& m_;
    Call c_;
    gl::GlContextSink sink_;
};

void check_glut(Machine& m, Call c, geometry::GlutStatus s) {
    if (s != geometry::GlutStatus::ok) m.glu_failed(std::string("invalid value in ") + c.name +
                                               ": counts must be positive and the shape at most 4194304 vertices",
                                           c.range);
}

template <geometry::GlutStatus (*F)(geometry::GlSink&, double, int, int)>
Value round_shape(Machine& m, Args a, Call c) {  // sphere(radius, slices, stacks)
    ShapeScope s(m, c);
    geometry::GlutStatus st = F(s.sink(), a[0].d, a[1].i, a[2].i);
    s.done();
    check_glut(m, c, st);
    return {};
}
template <geometry::GlutStatus (*F)(geometry::GlSink&, double, double, int, int)>
Value round_shape2(Machine& m, Args a, Call c) {  // cone, cylinder, torus: two sizes, two counts
    ShapeScope s(m, c);
    geometry::GlutStatus st = F(s.sink(), a[0].d, a[1].d, a[2].i, a[3].i);
    s.done();
    check_glut(m, c, st);
    return {};
}
template <void (*F)(geometry::GlSink&, double)>
Value cube(Machine& m, Args a, Call c) {
    ShapeScope s(m, c);
    F(s.sink(), a[0].d);
    s.done();
    return {};
}
template <void (*F)(geometry::GlSink&, geometry::GlutTeapotCache&, double)>
Value teapot(Machine& m, Args a, Call c) {
    ShapeScope s(m, c);
    F(s.sink(), m.teapot, a[0].d);
    s.done();
    return {};
}
template <void (*F)(geometry::GlSink&)>
Value polyhedron(Machine& m, Args, Call c) {
    ShapeScope s(m, c);
    F(s.sink());
    s.done();
    return {};
}
template <geometry::GlutStatus (*F)(geometry::GlSink&, int, const double*, double)>
Value sponge(Machine& m, Args a, Call c) {
    double offset[3];
    read_doubles(m, c, 1, a[1].p, 3, offset);
    ShapeScope s(m, c);
    geometry::GlutStatus st = F(s.sink(), a[0].i, offset, a[2].d);
    s.done();
    if (st != geometry::GlutStatus::ok)
        m.glu_failed(std::string("invalid value in ") + c.name +
                         ": at most 9 levels (4^levels tetrahedra, at most 4194304 vertices)",
                     c.range);
    return {};
}

const BuiltinInfo table[] = {
    {"gluPerspective", 'v', "dddd", &perspective},
    {"gluLookAt", 'v', "ddddddddd", &look_at},
    {"gluOrtho2D", 'v', "dddd", &ortho_2d},
    {"gluNewQuadric", 'q', "", &new_quadric},
    {"gluDeleteQuadric", 'v', "q", &delete_quadric},
    {"gluQuadricNormals", 'v', "qe", &quadric_normals},
    {"gluQuadricOrientation", 'v', "qe", &quadric_orientation},
    {"gluQuadricDrawStyle", 'v', "qe", &quadric_draw_style},
    {"gluQuadricTexture", 'v', "qb", &quadric_texture},
    {"gluQuadricCallback", 'v', "qe6", &quadric_callback},
    {"gluErrorString", 'B', "e", &error_string},
    {"gluSphere", 'v', "qdii", &sphere},
    {"gluCylinder", 'v', "qdddii", &cylinder},
    {"gluDisk", 'v', "qddii", &disk},
    {"gluPartialDisk", 'v', "qddiidd", &partial_disk},
    {"glutInit", 'v', "Iv", &glut_init},
    {"glutInitDisplayMode", 'v', "u", &init_display_mode},
    {"glutInitWindowSize", 'v', "ii", &init_window_size},
    {"glutInitWindowPosition", 'v', "ii", &init_window_position},
    {"glutCreateWindow", 'i', "s", &create_window},
    {"glutDisplayFunc", 'v', "0", &display_func},
    {"glutReshapeFunc", 'v', "2", &window_callback<&GlutState::reshape>},
    {"glutKeyboardFunc", 'v', "3", &window_callback<&GlutState::keyboard>},
    {"glutKeyboardUpFunc", 'v', "3", &window_callback<&GlutState::keyboard_up>},
    {"glutSpecialFunc", 'v', "5", &window_callback<&GlutState::special>},
    {"glutSpecialUpFunc", 'v', "5", &window_callback<&GlutState::special_up>},
    {"glutMouseFunc", 'v', "4", &window_callback<&GlutState::mouse>},
    {"glutMouseWheelFunc", 'v', "4", &window_callback<&GlutState::mouse_wheel>},
    {"glutMotionFunc", 'v', "2", &window_callback<&GlutState::motion>},
    {"glutPassiveMotionFunc", 'v', "2", &window_callback<&GlutState::passive_motion>},
    {"glutEntryFunc", 'v', "1", &window_callback<&GlutState::entry>},
    {"glutVisibilityFunc", 'v', "1", &visibility_func},
    {"glutWindowStatusFunc", 'v', "1", &window_status_func},
    {"glutPositionFunc", 'v', "2", &window_callback<&GlutState::position>},
    {"glutCloseFunc", 'v', "0", &window_callback<&GlutState::close>},
    {"glutWMCloseFunc", 'v', "0", &window_callback<&GlutState::close>},
    {"glutIdleFunc", 'v', "0", &global_callback<&GlutState::idle>},
    {"glutMenuStateFunc", 'v', "1", &global_callback<&GlutState::menu_state>},
    {"glutMenuStatusFunc", 'v', "5", &global_callback<&GlutState::menu_status>},
    {"glutTimerFunc", 'v', "u1i", &timer_func},
    {"glutCreateMenu", 'i', "1", &create_menu},
    {"glutAddMenuEntry", 'v', "si", &add_menu_entry},
    {"glutAddSubMenu", 'v', "si", &add_sub_menu},
    {"glutChangeToMenuEntry", 'v', "isi", &change_to_menu_entry},
    {"glutChangeToSubMenu", 'v', "isi", &change_to_sub_menu},
    {"glutRemoveMenuItem", 'v', "i", &remove_menu_item},
    {"glutAttachMenu", 'v', "i", &attach_menu},
    {"glutDetachMenu", 'v', "i", &detach_menu},
    {"glutSetMenu", 'v', "i", &set_menu},
    {"glutGetMenu", 'i', "", &get_menu},
    {"glutDestroyMenu", 'v', "i", &destroy_menu},
    {"glutSetWindow", 'v', "i", &set_window},
    {"glutGetWindow", 'i', "", &get_window},
    {"glutSetWindowTitle", 'v', "s", &set_window_title},
    {"glutSetIconTitle", 'v', "s", &set_icon_title},
    {"glutPositionWindow", 'v', "ii", &position_window},
    {"glutReshapeWindow", 'v', "ii", &reshape_window},
    {"glutFullScreen", 'v', "", &full_screen<true>},
    {"glutLeaveFullScreen", 'v', "", &full_screen<false>},
    {"glutFullScreenToggle", 'v', "", &full_screen_toggle},
    {"glutShowWindow", 'v', "", &show_window<true>},
    {"glutHideWindow", 'v', "", &show_window<false>},
    {"glutIconifyWindow", 'v', "", &show_window<false>},
    {"glutPopWindow", 'v', "", &window_only},
    {"glutPushWindow", 'v', "", &window_only},
    {"glutSetCursor", 'v', "i", &set_cursor},
    {"glutIgnoreKeyRepeat", 'v', "i", &ignore_key_repeat},
    {"glutSetKeyRepeat", 'v', "i", &set_key_repeat},
    {"glutGet", 'i', "e", &glut_get},
    {"glutGetModifiers", 'i', "", &get_modifiers},
    {"glutMainLoop", 'v', "", &main_loop},
    {"glutLeaveMainLoop", 'v', "", &leave_main_loop},
    {"glutSwapBuffers", 'v', "", &nothing},
    {"glutPostRedisplay", 'v', "", &post_redisplay},
    {"glutPostWindowRedisplay", 'v', "i", &post_window_redisplay},
    {"glutSolidSphere", 'v', "dii", &round_shape<geometry::glut_solid_sphere>},
    {"glutWireSphere", 'v', "dii", &round_shape<geometry::glut_wire_sphere>},
    {"glutSolidCone", 'v', "ddii", &round_shape2<geometry::glut_solid_cone>},
    {"glutWireCone", 'v', "ddii", &round_shape2<geometry::glut_wire_cone>},
    {"glutSolidCylinder", 'v', "ddii", &round_shape2<geometry::glut_solid_cylinder>},
    {"glutWireCylinder", 'v', "ddii", &round_shape2<geometry::glut_wire_cylinder>},
    {"glutSolidTorus", 'v', "ddii", &round_shape2<geometry::glut_solid_torus>},
    {"glutWireTorus", 'v', "ddii", &round_shape2<geometry::glut_wire_torus>},
    {"glutSolidCube", 'v', "d", &cube<geometry::glut_solid_cube>},
    {"glutWireCube", 'v', "d", &cube<geometry::glut_wire_cube>},
    {"glutSolidTeapot", 'v', "d", &teapot<geometry::glut_solid_teapot>},
    {"glutWireTeapot", 'v', "d", &teapot<geometry::glut_wire_teapot>},
    {"glutSolidTetrahedron", 'v', "", &polyhedron<geometry::glut_solid_tetrahedron>},
    {"glutWireTetrahedron", 'v', "", &polyhedron<geometry::glut_wire_tetrahedron>},
    {"glutSolidOctahedron", 'v', "", &polyhedron<geometry::glut_solid_octahedron>},
    {"glutWireOctahedron", 'v', "", &polyhedron<geometry::glut_wire_octahedron>},
    {"glutSolidDodecahedron", 'v', "", &polyhedron<geometry::glut_solid_dodecahedron>},
    {"glutWireDodecahedron", 'v', "", &polyhedron<geometry::glut_wire_dodecahedron>},
    {"glutSolidIcosahedron", 'v', "", &polyhedron<geometry::glut_solid_icosahedron>},
    {"glutWireIcosahedron", 'v', "", &polyhedron<geometry::glut_wire_icosahedron>},
    {"glutSolidRhombicDodecahedron", 'v', "", &polyhedron<geometry::glut_solid_rhombic_dodecahedron>},
    {"glutWireRhombicDodecahedron", 'v', "", &polyhedron<geometry::glut_wire_rhombic_dodecahedron>},
    {"glutSolidSierpinskiSponge", 'v', "iDd", &sponge<geometry::glut_solid_sierpinski_sponge>},
    {"glutWireSierpinskiSponge", 'v', "iDd", &sponge<geometry::glut_wire_sierpinski_sponge>},
};

}  // namespace

std::span<const BuiltinInfo> glu_glut_builtins() { return table; }

}  // namespace glim::interp
