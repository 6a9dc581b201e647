// GLUT solids and wire shapes with freeglut 3.4's geometry: the same vertex
// positions, normals, texture coordinates, winding, primitive order and
// line direction, bit for bit (tests/glut_test.cpp compares against libglut
// itself).
//
// freeglut draws its solids from client vertex arrays (glDrawArrays /
// glDrawElements with GL_TRIANGLES or GL_TRIANGLE_STRIP, and GL_LINES,
// GL_LINE_STRIP or GL_LINE_LOOP for the wire shapes). glim emits the
// equivalent immediate-mode stream: one glBegin/glEnd per draw call and, for
// each array element in order, tex_coord (teapot only), normal, vertex.
// One difference remains for the caller: drawing from arrays leaves GL's
// current normal and texture coordinate as they were before the call (Mesa
// 22.3 does so; checked with OSMesa: glNormal3f(1,2,3), glDrawArrays with a
// normal array, then GL_CURRENT_NORMAL is still (1,2,3)), while the
// immediate-mode stream sets them. The caller must therefore save the
// current normal and texture coordinate before a GLUT solid and restore
// them after it. (GLU quadrics draw in immediate mode: nothing to restore.)
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/gl_sink.hpp"

namespace glim::geometry {

/// glim refuses counts for which freeglut reads or allocates nonsense
/// (negative slices and the like) with invalid_value and emits nothing.
/// Counts freeglut itself ignores (e.g. stacks < 2 for the sphere) return ok
/// and emit nothing, as freeglut.
enum class GlutStatus : std::uint8_t { ok, invalid_value };

GlutStatus glut_solid_sphere(GlSink& gl, double radius, int slices, int stacks);
GlutStatus glut_solid_cone(GlSink& gl, double base, double height, int slices, int stacks);
GlutStatus glut_solid_cylinder(GlSink& gl, double radius, double height, int slices, int stacks);
GlutStatus glut_solid_torus(GlSink& gl, double inner_radius, double outer_radius, int sides, int rings);

/// The wire round shapes take the solids' counts and vertices: the sphere
/// draws meridians as strips then rings as loops, the cone and cylinder one
/// segment per slice then the side rings as loops (the cone's tip ring is
/// left out), the torus the rings around the tube then the lines along it.
GlutStatus glut_wire_sphere(GlSink& gl, double radius, int slices, int stacks);
GlutStatus glut_wire_cone(GlSink& gl, double base, double height, int slices, int stacks);
GlutStatus glut_wire_cylinder(GlSink& gl, double radius, double height, int slices, int stacks);
GlutStatus glut_wire_torus(GlSink& gl, double inner_radius, double outer_radius, int sides, int rings);

void glut_solid_cube(GlSink& gl, double size);
void glut_solid_tetrahedron(GlSink& gl);
void glut_solid_octahedron(GlSink& gl);
void glut_solid_dodecahedron(GlSink& gl);
void glut_solid_icosahedron(GlSink& gl);
void glut_solid_rhombic_dodecahedron(GlSink& gl);

// One GL_LINE_LOOP per face, through its corners in face order.
void glut_wire_cube(GlSink& gl, double size);
void glut_wire_tetrahedron(GlSink& gl);
void glut_wire_octahedron(GlSink& gl);
void glut_wire_dodecahedron(GlSink& gl);
void glut_wire_icosahedron(GlSink& gl);
void glut_wire_rhombic_dodecahedron(GlSink& gl);

/// freeglut's Sierpinski sponge: 4^levels tetrahedra of circumradius
/// scale / 2^levels. Negative levels draw nothing; more than 4194304
/// vertices (levels > 9) are refused.
GlutStatus glut_solid_sierpinski_sponge(GlSink& gl, int levels, const double offset[3], double scale);
GlutStatus glut_wire_sierpinski_sponge(GlSink& gl, int levels, const double offset[3], double scale);

/// freeglut computes the teapot's normals once, at the first
/// glutSolidTeapot call of the process, from that call's size, and reuses
/// them for every later size; the wire teapot keeps its own, from the first
/// glutWireTeapot call. One cache per rendered program reproduces that.
struct GlutTeapotCache {
    bool has_normals = false;
    std::vector<float> normals;
    bool has_wire_normals = false;
    std::vector<float> wire_normals;
};

/// glutSolidTeapot: the Utah teapot, 32 bicubic Bezier patches each
/// evaluated on an 8x8 grid and drawn as 2 x 7 x 7 triangles.
void glut_solid_teapot(GlSink& gl, GlutTeapotCache& cache, double size);

/// glutWireTeapot: the same patches on a 10x10 grid, drawn as line strips:
/// the 10 along u of every patch, then the 10 along v of every patch.
void glut_wire_teapot(GlSink& gl, GlutTeapotCache& cache, double size);

} // namespace glim::geometry
