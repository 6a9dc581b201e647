// Internal to the GLUT solids: freeglut's vertex arrays and what its
// glDrawArrays / glDrawElements calls amount to in immediate mode.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/gl_sink.hpp"

namespace glim::geometry::glut_detail {

/// More vertices than this would be a script exhausting memory, not a shape.
inline constexpr long long max_vertices = 1LL << 22;

/// Interleaving-free arrays as freeglut builds them: xyz per vertex.
struct VertexArrays {
    std::vector<float> positions;
    std::vector<float> normals;
    std::vector<float> tex_coords; // st per vertex, empty if none

    void add(float x, float y, float z, float nx, float ny, float nz)
    {
        positions.insert(positions.end(), {x, y, z});
        normals.insert(normals.end(), {nx, ny, nz});
    }
};

/// glDrawElements(mode, count, GL_UNSIGNED_SHORT, indices): array element
/// i sets the texture coordinate (if any) and the normal, then the vertex.
inline void draw_elements(GlSink& gl, GLenum mode, const VertexArrays& a, const std::uint16_t* indices,
                          std::size_t count)
{
    gl.begin(mode);
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t i = indices[k];
        if (!a.tex_coords.empty()) gl.tex_coord(a.tex_coords[2 * i], a.tex_coords[2 * i + 1]);
        gl.normal(a.normals[3 * i], a.normals[3 * i + 1], a.normals[3 * i + 2]);
        gl.vertex(a.positions[3 * i], a.positions[3 * i + 1], a.positions[3 * i + 2]);
    }
    gl.end();
}

/// glDrawArrays(mode, 0, n) over all elements.
inline void draw_arrays(GlSink& gl, GLenum mode, const VertexArrays& a)
{
    gl.begin(mode);
    const std::size_t n = a.positions.size() / 3;
    for (std::size_t i = 0; i < n; ++i) {
        gl.normal(a.normals[3 * i], a.normals[3 * i + 1], a.normals[3 * i + 2]);
        gl.vertex(a.positions[3 * i], a.positions[3 * i + 1], a.positions[3 * i + 2]);
    }
    gl.end();
}

/// freeglut keeps vertex indices in GLushort: larger values wrap, and glim
/// wraps them the same way.
inline std::uint16_t index16(long long i) { return static_cast<std::uint16_t>(i); }

} // namespace glim::geometry::glut_detail
