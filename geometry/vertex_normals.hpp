// Vertex normals as the lecture computes them: the normalized, weighted sum of
// the adjacent faces' unit normals, with weight 1 (uniform), the face's area, or
// the face's angle at the vertex. One implementation serves glimVertexNormals
// (glBegin/glEnd geometry, in eye space) and glTF meshes without normals.
//
// Vertices are welded by position first: corners whose positions lie within
// the weld tolerance count as one vertex, so a mesh drawn one triangle at a time
// (every corner its own vertex) still gets smooth normals. An optional crease
// angle keeps hard edges hard: a face contributes to a corner's normal only if
// its normal is within the crease angle of the corner's own face, which is why
// the result is one normal per triangle corner, not per vertex.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace glim::geometry {

enum class NormalWeight : std::uint8_t { uniform, area, angle };

struct VertexNormalOptions {
    NormalWeight weight = NormalWeight::area;
    /// Positions closer than this fraction of the mesh's bounding-box diagonal
    /// weld into one vertex (relative, so it does not depend on the units).
    /// 0 welds exactly equal positions only.
    float weld_tolerance = 1e-5f;
    /// Degrees; a face contributes to a corner only if the angle between the two
    /// faces' normals is at most this. 180 (or more) smooths across every edge.
    float crease_angle_degrees = 180.0f;
};

/// The weld group of every position: equal numbers mean one welded vertex.
/// Groups are numbered 0, 1, ... in order of first appearance. Positions with a
/// non-finite coordinate are never welded. A spatial hash on cells of the
/// side twice the tolerance makes this O(n) for meshes of bounded density.
std::vector<std::uint32_t> weld_positions(std::span<const glm::vec3> positions, float tolerance);

/// One unit normal per triangle corner: result[3 t + k] belongs to corner k of
/// triangle t (`triangles` holds 3 indices into `positions` per triangle, in
/// GL's counter-clockwise front-face winding). Degenerate faces (zero area, a
/// non-finite corner, or two corners welded together) contribute nothing. A
/// corner whose weighted sum is zero (only degenerate faces, or faces that cancel
/// like the two sides of a sheet) falls back to its own face's normal, and to
/// (0, 0, 1) if its face is degenerate too. Never NaN. Indices must be < positions.size().
std::vector<glm::vec3> compute_corner_normals(std::span<const glm::vec3> positions,
                                              std::span<const std::uint32_t> triangles,
                                              const VertexNormalOptions& options = {});

}  // namespace glim::geometry
