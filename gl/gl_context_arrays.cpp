// GlContext's vertex arrays (GL 1.1 section 2.8). The pointer commands keep where the
// program's arrays are; a draw reads them then, element by element, and sends each
// element through the immediate-mode entry points, as the specification defines
// ArrayElement. The draws check first that every element they will read lies inside
// its array, so a draw either happens whole or raises an error before drawing anything.
#include <algorithm>

#include "gl/gl_constants.hpp"
#include "gl/gl_context.hpp"

namespace glim::gl {

namespace {

GlStatus fail(GlError e, std::string_view reason) { return GlStatus{e, reason}; }

constexpr std::string_view in_begin_end = "not allowed between glBegin and glEnd";

bool is_primitive_mode(GLenum mode) { return mode <= GL_POLYGON; }

/// The types GL 1.1 accepts for each array (section 2.8, table 2.4).
bool type_allowed(GLenum array, GLenum type) {
    switch (array) {
        case GL_VERTEX_ARRAY:
        case GL_TEXTURE_COORD_ARRAY:
            return type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
        case GL_NORMAL_ARRAY:
            return type == GL_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
        case GL_COLOR_ARRAY: return gl_type_bytes(type) > 0;
        case GL_INDEX_ARRAY:
            return type == GL_UNSIGNED_BYTE || type == GL_SHORT || type == GL_INT || type == GL_FLOAT || type == GL_DOUBLE;
        case GL_EDGE_FLAG_ARRAY: return type == GL_UNSIGNED_BYTE;
        default: return false;
    }
}

bool size_allowed(GLenum array, int size) {
    switch (array) {
        case GL_VERTEX_ARRAY: return size >= 2 && size <= 4;
        case GL_COLOR_ARRAY: return size == 3 || size == 4;
        case GL_TEXTURE_COORD_ARRAY: return size >= 1 && size <= 4;
        case GL_NORMAL_ARRAY: return size == 3;
        default: return size == 1;
    }
}

/// One row of GL 1.x table 2.5 (glInterleavedArrays): which arrays a format enables,
/// their sizes, the colour's type, the offsets in floats (the colour of the C4UB
/// formats takes one float's room), and the stride in floats.
struct InterleavedFormat {
    GLenum format;
    int texcoord_size, color_size;
    bool normal;
    int vertex_size;
    GLenum color_type;
    int color_offset, normal_offset, vertex_offset, stride;
};

constexpr InterleavedFormat interleaved_formats[] = {
    {GL_V2F, 0, 0, false, 2, 0, 0, 0, 0, 2},
    {GL_V3F, 0, 0, false, 3, 0, 0, 0, 0, 3},
    {GL_C4UB_V2F, 0, 4, false, 2, GL_UNSIGNED_BYTE, 0, 0, 1, 3},
    {GL_C4UB_V3F, 0, 4, false, 3, GL_UNSIGNED_BYTE, 0, 0, 1, 4},
    {GL_C3F_V3F, 0, 3, false, 3, GL_FLOAT, 0, 0, 3, 6},
    {GL_N3F_V3F, 0, 0, true, 3, 0, 0, 0, 3, 6},
    {GL_C4F_N3F_V3F, 0, 4, true, 3, GL_FLOAT, 0, 4, 7, 10},
    {GL_T2F_V3F, 2, 0, false, 3, 0, 0, 0, 2, 5},
    {GL_T4F_V4F, 4, 0, false, 4, 0, 0, 0, 4, 8},
    {GL_T2F_C4UB_V3F, 2, 4, false, 3, GL_UNSIGNED_BYTE, 2, 0, 3, 6},
    {GL_T2F_C3F_V3F, 2, 3, false, 3, GL_FLOAT, 2, 0, 5, 8},
    {GL_T2F_N3F_V3F, 2, 0, true, 3, 0, 0, 2, 5, 8},
    {GL_T2F_C4F_N3F_V3F, 2, 4, true, 3, GL_FLOAT, 2, 6, 9, 12},
    {GL_T4F_C4F_N3F_V4F, 4, 4, true, 4, GL_FLOAT, 4, 8, 11, 15},
};

/// `ref` starting `bytes` further on (the interleaved arrays' offsets).
ArrayRef offset_ref(ArrayRef ref, int bytes) {
    ref.byte_offset += static_cast<std::uint32_t>(bytes);
    return ref;
}

}  // namespace

bool GlContext::is_index_type(GLenum type) {
    return type == GL_UNSIGNED_BYTE || type == GL_UNSIGNED_SHORT || type == GL_UNSIGNED_INT;
}

GlStatus GlContext::enable_client_state(GLenum array, bool on) {
    ClientArray* a = nullptr;
    switch (array) {
        case GL_VERTEX_ARRAY: a = &arrays_.vertex; break;
        case GL_NORMAL_ARRAY: a = &arrays_.normal; break;
        case GL_COLOR_ARRAY: a = &arrays_.color; break;
        case GL_INDEX_ARRAY: a = &arrays_.index; break;
        case GL_TEXTURE_COORD_ARRAY: a = &arrays_.texcoord; break;
        case GL_EDGE_FLAG_ARRAY: a = &arrays_.edge_flag; break;
        default:
            return fail(GlError::invalid_enum, "glEnableClientState/glDisableClientState take GL_VERTEX_ARRAY, "
                                               "GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_INDEX_ARRAY, "
                                               "GL_TEXTURE_COORD_ARRAY or GL_EDGE_FLAG_ARRAY");
    }
    a->enabled = on;
    return gl_ok;
}

GlStatus GlContext::array_pointer(GLenum array, int size, GLenum type, int stride, const ArrayRef& data) {
    ClientArray* a = nullptr;
    switch (array) {
        case GL_VERTEX_ARRAY: a = &arrays_.vertex; break;
        case GL_NORMAL_ARRAY: a = &arrays_.normal; break;
        case GL_COLOR_ARRAY: a = &arrays_.color; break;
        case GL_INDEX_ARRAY: a = &arrays_.index; break;
        case GL_TEXTURE_COORD_ARRAY: a = &arrays_.texcoord; break;
        case GL_EDGE_FLAG_ARRAY: a = &arrays_.edge_flag; break;
        default: return fail(GlError::invalid_enum, "not a vertex array");
    }
    // Mesa's order of checks: the stride, the type, then the size.
    if (stride < 0) return fail(GlError::invalid_value, "the stride must be >= 0");
    if (!type_allowed(array, type)) return fail(GlError::invalid_enum, "this array does not take this type (GL 1.1 table 2.4)");
    if (!size_allowed(array, size))
        return fail(GlError::invalid_value, "the size must be 2, 3 or 4 for glVertexPointer, 3 or 4 for glColorPointer, "
                                            "1 to 4 for glTexCoordPointer");
    a->size = size;
    a->type = type;
    a->stride = stride;
    a->data = data;
    return gl_ok;
}

GlStatus GlContext::interleaved_arrays(GLenum format, int stride, const ArrayRef& data) {
    const InterleavedFormat* f = nullptr;
    for (const InterleavedFormat& g : interleaved_formats)
        if (g.format == format) f = &g;
    if (stride < 0) return fail(GlError::invalid_value, "the stride must be >= 0");
    if (!f) return fail(GlError::invalid_enum, "not a glInterleavedArrays format (GL_V2F ... GL_T4F_C4F_N3F_V4F)");
    constexpr int fb = 4;  // sizeof(GLfloat)
    const int s = stride != 0 ? stride : f->stride * fb;
    arrays_.edge_flag.enabled = false;
    arrays_.index.enabled = false;
    auto set = [&](ClientArray& a, bool on, int size, GLenum type, int offset) {
        a.enabled = on;
        if (!on) return;
        a.size = size;
        a.type = type;
        a.stride = s;
        a.data = offset_ref(data, offset * fb);
    };
    set(arrays_.texcoord, f->texcoord_size > 0, f->texcoord_size, GL_FLOAT, 0);
    set(arrays_.color, f->color_size > 0, f->color_size, f->color_type, f->color_offset);
    set(arrays_.normal, f->normal, 3, GL_FLOAT, f->normal_offset);
    set(arrays_.vertex, true, f->vertex_size, GL_FLOAT, f->vertex_offset);
    return gl_ok;
}

// ---------------------------------------------------------------- drawing

GlStatus GlContext::check_arrays(std::uint32_t max_element) {
    if (!client_memory_) return fail(GlError::invalid_operation, "vertex arrays need the program's memory, which this context has none of");
    const std::pair<const ClientArray*, GLenum> used[] = {
        {&arrays_.vertex, GL_VERTEX_ARRAY}, {&arrays_.normal, GL_NORMAL_ARRAY},
        {&arrays_.color, GL_COLOR_ARRAY},   {&arrays_.edge_flag, GL_EDGE_FLAG_ARRAY},
    };
    for (const auto& [a, name] : used) {
        if (!a->enabled) continue;
        const std::uint64_t end = a->data.byte_offset + std::uint64_t{max_element} * static_cast<std::uint64_t>(a->effective_stride()) +
                                  static_cast<std::uint64_t>(a->element_bytes());
        if (a->data.null() || !client_memory_->covers(a->data, end, ArrayUse{name, max_element}))
            return fail(GlError::invalid_operation, "a vertex array is read past its end (or is a null pointer)");
    }
    return gl_ok;
}

GlStatus GlContext::emit_element(std::uint32_t i) {
    std::uint8_t bytes[4 * 8];
    float v[4];
    // Reads element i of `a` as floats into v (missing components from `fill`).
    auto fetch = [&](const ClientArray& a, GLenum name, bool normalized, glm::vec4 fill) -> bool {
        const int n = a.element_bytes(), cb = gl_type_bytes(a.type);
        const std::uint64_t at = a.data.byte_offset + std::uint64_t{i} * static_cast<std::uint64_t>(a.effective_stride());
        if (!client_memory_->read(a.data, at, static_cast<std::uint32_t>(n), bytes, ArrayUse{name, i})) return false;
        for (int k = 0; k < 4; ++k) v[k] = k < a.size ? component_to_float(a.type, bytes + k * cb, normalized) : fill[k];
        return true;
    };
    constexpr std::string_view unread = "a vertex array element was never written";
    // The order of GL 1.x section 2.8's ArrayElement: the vertex comes last.
    if (arrays_.edge_flag.enabled) {
        if (!fetch(arrays_.edge_flag, GL_EDGE_FLAG_ARRAY, false, {})) return fail(GlError::invalid_operation, unread);
        if (GlStatus s = edge_flag(bytes[0] != 0); !s) return s;
    }
    if (arrays_.texcoord.enabled) {
        if (!fetch(arrays_.texcoord, GL_TEXTURE_COORD_ARRAY, false, {0, 0, 0, 1}))
            return fail(GlError::invalid_operation, unread);
        if (GlStatus s = tex_coord(v[0], v[1], v[2], v[3]); !s) return s;
    }
    if (arrays_.color.enabled) {
        if (!fetch(arrays_.color, GL_COLOR_ARRAY, true, {0, 0, 0, 1})) return fail(GlError::invalid_operation, unread);
        if (GlStatus s = color(v[0], v[1], v[2], v[3]); !s) return s;
    }
    if (arrays_.normal.enabled) {
        if (!fetch(arrays_.normal, GL_NORMAL_ARRAY, true, {})) return fail(GlError::invalid_operation, unread);
        if (GlStatus s = normal(v[0], v[1], v[2]); !s) return s;
    }
    if (arrays_.vertex.enabled) {
        if (!fetch(arrays_.vertex, GL_VERTEX_ARRAY, false, {0, 0, 0, 1})) return fail(GlError::invalid_operation, unread);
        if (GlStatus s = vertex(v[0], v[1], v[2], v[3]); !s) return s;
    }
    return gl_ok;
}

GlStatus GlContext::array_element(std::int32_t i) {
    if (i < 0) return fail(GlError::invalid_value, "glArrayElement takes an index >= 0");
    if (GlStatus s = check_arrays(static_cast<std::uint32_t>(i)); !s) return s;
    return emit_element(static_cast<std::uint32_t>(i));
}

// The whole draw is one glBegin/glEnd. Mesa draws arrays without touching the
// current colour, normal, texture coordinates and edge flag, so they are put back afterwards; a list
// compiles the values read, and restores the last ones when it runs, as Mesa's
// list playback copies the last vertex's attributes to the current ones.
GlStatus GlContext::draw_indexed(GLenum mode, std::uint32_t count, const std::uint32_t* indices, std::uint32_t first) {
    const glm::vec4 color_before = current_color_;
    const glm::vec3 normal_before = current_normal_;
    const glm::vec4 texcoord_before = textures_.current_texcoord;
    const bool edge_before = current_edge_flag_;
    GlStatus s = begin(mode);
    if (!s) return s;
    for (std::uint32_t k = 0; s && k < count; ++k) s = emit_element(indices ? indices[k] : first + k);
    // After a failed element the primitive is still closed, so the context stays usable.
    indexed_draw_ = indices != nullptr;
    GlStatus e = end();
    indexed_draw_ = false;
    if (s) s = e;
    if (!lists_.recording() || lists_.execute_while_compiling()) {
        current_color_ = color_before;
        current_normal_ = normal_before;
        textures_.current_texcoord = texcoord_before;
        current_edge_flag_ = edge_before;
        n_eye_valid_ = false;
        if (state_.color_material) apply_color_material();
    }
    return s;
}

GlStatus GlContext::draw_arrays(GLenum mode, std::int32_t first, std::int32_t count) {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (first < 0 || count < 0) return fail(GlError::invalid_value, "glDrawArrays takes first >= 0 and count >= 0");
    if (!is_primitive_mode(mode)) return fail(GlError::invalid_enum, "not a primitive mode (GL_POINTS ... GL_POLYGON)");
    // Without a vertex array nothing is drawn (Mesa skips the draw).
    if (count == 0 || !arrays_.vertex.enabled) return gl_ok;
    const std::uint64_t last = static_cast<std::uint64_t>(first) + static_cast<std::uint64_t>(count) - 1;
    if (last > 0xFFFFFFFFu) return fail(GlError::invalid_value, "glDrawArrays reads past the largest element index");
    if (GlStatus s = check_arrays(static_cast<std::uint32_t>(last)); !s) return s;
    return draw_indexed(mode, static_cast<std::uint32_t>(count), nullptr, static_cast<std::uint32_t>(first));
}

GlStatus GlContext::draw_elements(GLenum mode, std::int32_t count, GLenum type, std::span<const std::uint32_t> indices) {
    if (inside_begin_end()) return fail(GlError::invalid_operation, in_begin_end);
    if (count < 0) return fail(GlError::invalid_value, "glDrawElements takes a count >= 0");
    if (!is_primitive_mode(mode)) return fail(GlError::invalid_enum, "not a primitive mode (GL_POINTS ... GL_POLYGON)");
    if (!is_index_type(type))
        return fail(GlError::invalid_enum, "glDrawElements takes GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_UNSIGNED_INT");
    if (count == 0 || !arrays_.vertex.enabled) return gl_ok;
    if (indices.size() != static_cast<std::size_t>(count))
        return fail(GlError::invalid_operation, "glDrawElements was given fewer indices than its count");
    const std::uint32_t max_index = *std::max_element(indices.begin(), indices.end());
    if (GlStatus s = check_arrays(max_index); !s) return s;
    return draw_indexed(mode, static_cast<std::uint32_t>(count), indices.data(), 0);
}

}  // namespace glim::gl
