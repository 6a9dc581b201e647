// Display lists (GL 1.x section 5.4): what a list records, the lists by name, and the
// state of compiling and calling them. GlContext records each command it compiles
// here at its own boundary, so whatever reaches the context (the interpreter's
// builtins, the GLU/GLUT geometry, glTF drawing) is recorded in one place, as the
// GL calls it makes; executing a list replays them through the same entry points.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include <glm/mat4x4.hpp>

namespace glim::gl {

struct GlStatus;
class GlContext;

/// The commands a list holds: one per GlContext entry point that GL compiles
/// (the ones it executes at once, glGet, glGenLists, glIsList, ..., have none).
enum class ListOp : std::uint8_t {
    enable, disable, shade_model, light, light_model, material, color_material,
    color, normal, vertex, begin, end, rect,
    matrix_mode, load_identity, push_matrix, pop_matrix, load_matrix, mult_matrix,
    translate, rotate, scale, frustum, ortho,
    viewport, clear_color, clear_depth, clear, depth_func, depth_mask, depth_range, cull_face, front_face, hint,
    call_list, call_lists, list_base,
    normal_group_begin, normal_group_end, crease_angle,
    vertex_array_draw_begin, vertex_array_draw_end,
    push_attrib, pop_attrib,
    point_size, line_width, line_stipple, polygon_mode, edge_flag,
    scissor, color_mask, alpha_func, stencil_func, stencil_op, stencil_mask, clear_stencil,
    blend_func, blend_equation, blend_color, logic_op, fog, polygon_offset, accum, clear_accum,
    map1, map2, map_grid1, map_grid2, eval_coord1, eval_coord2, eval_point1, eval_point2, eval_mesh1, eval_mesh2,
    clip_plane,
    bind_texture, tex_image, tex_sub_image, tex_parameter, tex_env, tex_gen, tex_coord,
};

/// The GL function a command came from, for messages ("glEnable").
std::string_view list_op_name(ListOp op);

/// A compiled list. Each command is a header word (the op in the low 8 bits, the
/// number of argument words above) and its arguments as 32-bit words: floats and
/// enums by their bits, doubles as two words, arrays as a count and the values, as
/// GL copies them when the command is compiled. A list is stored once, however
/// often it is called (the table shares it), so a caller can tell its calls apart
/// from copies of its geometry.
struct DisplayList {
    std::vector<std::uint32_t> words;
    /// The source position of the commands from `word` on (the call that compiled them).
    struct Position {
        std::uint32_t word, line, column;
    };
    std::vector<Position> positions;
};

/// The float values of a vector-form call (glLightfv, glMaterialfv): copied into the list.
struct ListFloats {
    const float* values;
    int count;
};

/// The first error a list's execution raised: the command and where it was compiled.
struct ListFault {
    ListOp op = ListOp::enable;
    std::uint32_t list = 0, line = 0, column = 0;
};

/// The display-list state of a context.
class DisplayLists {
  public:
    /// GL_MAX_LIST_NESTING (Mesa's value): deeper calls are skipped, without an error.
    static constexpr int max_nesting = 64;
    /// Storage charged for a list name that holds no commands (its table entry).
    static constexpr std::size_t words_per_name = 16;

    explicit DisplayLists(std::size_t max_words) : max_words_(max_words) {}

    /// A list is being compiled and the current call is not itself part of the
    /// execution of a compiled command, so it is recorded.
    bool recording() const { return current_ != nullptr && quiet_ == 0; }
    bool compiling() const { return current_ != nullptr; }
    /// GL_COMPILE_AND_EXECUTE: the compiled command also runs.
    bool execute_while_compiling() const { return execute_; }

    // Recording one command: begin, the arguments in order, end (which fails with
    // GL_OUT_OF_MEMORY when the lists would exceed their storage limit, and then
    // drops the command).
    void begin_command(ListOp op, std::uint32_t line, std::uint32_t column);
    void put(std::uint32_t u) { current_->words.push_back(u); }
    void put(std::int32_t i) { put(static_cast<std::uint32_t>(i)); }
    void put(bool b) { put(static_cast<std::uint32_t>(b)); }
    void put(float f);
    void put(double d);
    void put(const glm::mat4& m);
    void put(ListFloats v);
    void put(std::span<const std::int32_t> v);
    /// Any number of floats (glMap's control points), as a count and the values.
    void put(std::span<const float> v);
    GlStatus end_command();

    // The list commands (names and modes validated as GL does).
    GlStatus gen_lists(int range, std::uint32_t& first);
    GlStatus new_list(std::uint32_t name, std::uint32_t mode);
    GlStatus end_list();
    GlStatus delete_lists(std::uint32_t first, int range);
    bool is_list(std::uint32_t name) const;
    void set_base(std::uint32_t base) { base_ = base; }
    std::uint32_t base() const { return base_; }
    /// The list called `name`, or null (an unused name, or one glGenLists reserved).
    std::shared_ptr<const DisplayList> find(std::uint32_t name) const;

    /// glGet of GL_LIST_INDEX, GL_LIST_MODE, GL_LIST_BASE, GL_MAX_LIST_NESTING; false for other names.
    bool get(std::uint32_t pname, float* out, int& count) const;

    // Calls: their nesting, the commands they may still execute (the interpreter's
    // step budget), the first fault and whether the nesting limit skipped a call.
    int depth() const { return depth_; }
    void set_budget(std::uint64_t commands) { budget_ = commands; budget_exhausted_ = false; }
    std::uint64_t budget() const { return budget_; }
    bool budget_exhausted() const { return budget_exhausted_; }
    /// Starts a call from outside any list: clears the fault and the nesting note.
    void begin_top_level_call();
    bool nesting_overflowed() const { return nesting_overflowed_; }
    const ListFault& fault() const { return fault_; }

    /// Executes the list `name` on `gl` (GL's execute_list): nothing for an unused name
    /// or beyond the nesting limit; every command runs even after one fails, as in GL,
    /// and the first failure is returned (and kept as the fault).
    GlStatus execute(GlContext& gl, std::uint32_t name);

  private:
    friend class ListQuiet;

    std::size_t used_words() const;

    std::map<std::uint32_t, std::shared_ptr<const DisplayList>> lists_;  // ordered: glGenLists finds gaps
    std::uint32_t max_name_ = 0;  // the highest name ever used, where Mesa's glGenLists continues
    std::size_t stored_words_ = 0, max_words_;

    std::shared_ptr<DisplayList> current_;  // the list being compiled
    std::uint32_t current_name_ = 0, current_mode_ = 0;
    bool execute_ = false;
    std::size_t command_start_ = 0;  // word index of the command being recorded

    std::uint32_t base_ = 0;
    int quiet_ = 0;  // > 0 while a compiled command executes (its own calls are not recorded)
    int depth_ = 0;
    std::uint64_t budget_ = ~std::uint64_t{0};
    bool budget_exhausted_ = false;
    bool nesting_overflowed_ = false;
    bool faulted_ = false;
    ListFault fault_;
};

/// While alive, the calls a compiled command makes as it executes are not recorded
/// (glRect's glBegin/glVertex/glEnd, glFrustum's glMultMatrix, a called list's commands).
class ListQuiet {
  public:
    explicit ListQuiet(DisplayLists& lists) : lists_(lists) { ++lists_.quiet_; }
    ~ListQuiet() { --lists_.quiet_; }
    ListQuiet(const ListQuiet&) = delete;
    ListQuiet& operator=(const ListQuiet&) = delete;

  private:
    DisplayLists& lists_;
};

}  // namespace glim::gl
