/* glim's computed vertex normals (glimVertexNormals, glimCreaseAngle) for the
 * Mesa reference, written from glim's documented rule, independently of
 * glim's code (geometry/vertex_normals.hpp states the rule):
 *
 *   glimVertexNormals(weight) opens a group (ending an open one); 0 ends it,
 *   and so does the end of the frame. Corners whose eye-space positions lie
 *   within 1e-5 of the group's bounding-box diagonal weld into one vertex.
 *   Each corner's normal is the normalised sum of the unit normals of the
 *   faces around its welded vertex, weighted by 1, the face's area or the
 *   face's angle at that vertex; with a crease angle below 180 only faces
 *   within that angle of the corner's own face count. Degenerate faces (two
 *   corners welded, zero area) count for nothing; a zero sum falls back to the
 *   corner's own face normal, then to (0,0,1).
 *
 * While a group is open the scene's glBegin/glVertex/glEnd are recorded, not
 * drawn (the current colour is read from GL at each vertex, which is legal
 * because the real glBegin has not been called); at its end every primitive
 * is drawn with eye-space positions under an identity modelview and the
 * computed eye-space normals, with the projection and viewport it was issued
 * under. Faces are the triangles GL (Mesa) rasterises: strips and fans as
 * usual, quads and quad strips split along their first-to-third diagonal,
 * polygons as fans from the first vertex. Other state changes inside a group,
 * and GLU or GLUT geometry there, are reported as unsupported. */
#define _DEFAULT_SOURCE 1 /* M_PI */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define GLIM_REF_NO_WRAP 1
#include "ref_prelude.h"

#include "ref_harness.h"

typedef struct Corner {
    GLfloat position[4]; /* eye space */
    GLfloat color[4];
} Corner;

typedef struct Primitive {
    GLenum mode;
    int first, count; /* into corners */
    GLfloat projection[16];
    GLint viewport[4];
} Primitive;

static int group_open;
static int weight_mode; /* GLIM_WEIGHT_* */
static double crease_degrees = 180.0;
static Corner *corners;
static int corner_count, corner_capacity;
static Primitive *primitives;
static int primitive_count, primitive_capacity;
static int inside_primitive;
static GLfloat primitive_modelview[16];

int glim_ref_normal_group_open(void) { return group_open; }

static void *grow(void *data, int *capacity, int needed, size_t element)
{
    if (needed <= *capacity) return data;
    int n = *capacity ? *capacity * 2 : 256;
    while (n < needed) n *= 2;
    void *p = realloc(data, (size_t)n * element);
    if (!p) {
        glim_ref_unsupported("glimVertexNormals (out of memory)");
        return data;
    }
    *capacity = n;
    return p;
}

/* ---- recording ---- */

void glim_ref_begin(GLenum mode)
{
    if (!group_open) {
        glBegin(mode);
        return;
    }
    primitives = grow(primitives, &primitive_capacity, primitive_count + 1, sizeof(Primitive));
    if (primitive_count >= primitive_capacity) return;
    Primitive *p = &primitives[primitive_count++];
    p->mode = mode;
    p->first = corner_count;
    p->count = 0;
    glGetFloatv(GL_PROJECTION_MATRIX, p->projection);
    glGetIntegerv(GL_VIEWPORT, p->viewport);
    glGetFloatv(GL_MODELVIEW_MATRIX, primitive_modelview);
    inside_primitive = 1;
}

void glim_ref_end(void)
{
    if (!group_open || !inside_primitive) {
        glEnd();
        return;
    }
    inside_primitive = 0;
}

void glim_ref_vertex4f(GLfloat x, GLfloat y, GLfloat z, GLfloat w)
{
    if (!group_open || !inside_primitive) {
        glVertex4f(x, y, z, w);
        return;
    }
    corners = grow(corners, &corner_capacity, corner_count + 1, sizeof(Corner));
    if (corner_count >= corner_capacity) return;
    Corner *c = &corners[corner_count++];
    const GLfloat *m = primitive_modelview; /* column-major */
    GLfloat v[4] = {x, y, z, w};
    for (int r = 0; r < 4; ++r) c->position[r] = m[r] * v[0] + m[4 + r] * v[1] + m[8 + r] * v[2] + m[12 + r] * v[3];
    glGetFloatv(GL_CURRENT_COLOR, c->color);
    ++primitives[primitive_count - 1].count;
}

void glim_ref_state_change(const char *call)
{
    if (group_open && primitive_count > 0) glim_ref_unsupported(call);
}

/* ---- faces of the recorded primitives ---- */

typedef struct Face {
    int corner[3]; /* indices into corners */
} Face;

/* Appends the triangles GL rasterises for one primitive, in GL's winding. */
static int faces_of(const Primitive *p, Face *out)
{
    int n = 0, f = p->first, c = p->count;
#define FACE(a, b, d) (out[n].corner[0] = f + (a), out[n].corner[1] = f + (b), out[n].corner[2] = f + (d), ++n)
    switch (p->mode) {
        case GL_TRIANGLES:
            for (int i = 0; i + 2 < c; i += 3) FACE(i, i + 1, i + 2);
            break;
        case GL_TRIANGLE_STRIP:
            for (int i = 0; i + 2 < c; ++i) {
                if (i % 2 == 0) FACE(i, i + 1, i + 2);
                else FACE(i + 1, i, i + 2);
            }
            break;
        case GL_TRIANGLE_FAN:
        case GL_POLYGON:
            for (int i = 1; i + 1 < c; ++i) FACE(0, i, i + 1);
            break;
        case GL_QUADS:
            for (int i = 0; i + 3 < c; i += 4) {
                FACE(i, i + 1, i + 2);
                FACE(i, i + 2, i + 3);
            }
            break;
        case GL_QUAD_STRIP: /* quad (2k, 2k+1, 2k+3, 2k+2) */
            for (int i = 0; i + 3 < c; i += 2) {
                FACE(i, i + 1, i + 3);
                FACE(i, i + 3, i + 2);
            }
            break;
        default:
            break; /* points and lines have no faces */
    }
#undef FACE
    return n;
}

static void affine(const GLfloat *p, double out[3])
{
    double w = (p[3] != 0.0f && isfinite(p[3])) ? p[3] : 1.0;
    for (int k = 0; k < 3; ++k) out[k] = p[k] / w;
}

/* Weld groups in order of first appearance: a position joins the first
 * earlier group whose founding position is within `tolerance`. Quadratic,
 * which is fine for teaching-sized meshes. */
static int *weld(const double (*pos)[3], int n, double tolerance)
{
    size_t size = n > 0 ? (size_t)n : 1;
    int *group = malloc(sizeof(int) * size);
    int *founder = malloc(sizeof(int) * size);
    if (!group || !founder) {
        free(group);
        free(founder);
        return NULL;
    }
    int groups = 0;
    double tol2 = tolerance * tolerance;
    for (int i = 0; i < n; ++i) {
        group[i] = -1;
        for (int g = 0; g < groups && group[i] < 0; ++g) {
            const double *q = pos[founder[g]];
            double dx = pos[i][0] - q[0], dy = pos[i][1] - q[1], dz = pos[i][2] - q[2];
            double d2 = dx * dx + dy * dy + dz * dz;
            if (tolerance > 0 ? d2 <= tol2 : d2 == 0.0) group[i] = g;
        }
        if (group[i] < 0) {
            founder[groups] = i;
            group[i] = groups++;
        }
    }
    free(founder);
    return group;
}

typedef struct FaceGeometry {
    double unit[3];
    double area;
    double angle[3];
    int degenerate;
} FaceGeometry;

static FaceGeometry geometry_of(const Face *f, const double (*pos)[3], const int *group)
{
    FaceGeometry g;
    memset(&g, 0, sizeof g);
    g.degenerate = 1;
    int a = f->corner[0], b = f->corner[1], c = f->corner[2];
    if (group[a] == group[b] || group[b] == group[c] || group[a] == group[c]) return g;
    double e1[3], e2[3], x[3];
    for (int k = 0; k < 3; ++k) {
        e1[k] = pos[b][k] - pos[a][k];
        e2[k] = pos[c][k] - pos[a][k];
    }
    x[0] = e1[1] * e2[2] - e1[2] * e2[1];
    x[1] = e1[2] * e2[0] - e1[0] * e2[2];
    x[2] = e1[0] * e2[1] - e1[1] * e2[0];
    double len = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    double scale = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2] + e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
    if (!(len > 1e-12 * scale) || !isfinite(len)) return g;
    for (int k = 0; k < 3; ++k) g.unit[k] = x[k] / len;
    g.area = 0.5 * len;
    /* Interior angle at each corner, atan2(|u x v|, u.v); |u x v| = len at every corner. */
    for (int k = 0; k < 3; ++k) {
        int p0 = f->corner[k], p1 = f->corner[(k + 1) % 3], p2 = f->corner[(k + 2) % 3];
        double dot = 0;
        for (int j = 0; j < 3; ++j) dot += (pos[p1][j] - pos[p0][j]) * (pos[p2][j] - pos[p0][j]);
        g.angle[k] = atan2(len, dot);
    }
    g.degenerate = 0;
    return g;
}

static double weight(const FaceGeometry *g, int k)
{
    if (weight_mode == GLIM_WEIGHT_AREA) return g->area;
    if (weight_mode == GLIM_WEIGHT_ANGLE) return g->angle[k];
    return 1.0;
}

/* ---- the end of a group: compute and draw ---- */

static void draw_primitive(const Primitive *p, const GLfloat (*normal)[3])
{
    glBegin(p->mode);
    for (int i = p->first; i < p->first + p->count; ++i) {
        glColor4fv(corners[i].color);
        glNormal3fv(normal[i]);
        glVertex4fv(corners[i].position);
    }
    glEnd();
}

static void replay(const GLfloat (*vertex_normal)[3])
{
    GLint matrix_mode, viewport[4];
    GLfloat projection[16], color[4], normal[3];
    glGetIntegerv(GL_MATRIX_MODE, &matrix_mode);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetFloatv(GL_PROJECTION_MATRIX, projection);
    glGetFloatv(GL_CURRENT_COLOR, color);
    glGetFloatv(GL_CURRENT_NORMAL, normal);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity(); /* positions and normals are already in eye space */
    for (int i = 0; i < primitive_count; ++i) {
        const Primitive *p = &primitives[i];
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(p->projection);
        glMatrixMode(GL_MODELVIEW);
        glViewport(p->viewport[0], p->viewport[1], p->viewport[2], p->viewport[3]);
        draw_primitive(p, vertex_normal);
    }
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(projection);
    glMatrixMode((GLenum)matrix_mode);
    glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
    glColor4fv(color);
    glNormal3fv(normal);
}

static void finish_group(void)
{
    int n = corner_count;
    double (*pos)[3] = malloc(sizeof(double[3]) * (size_t)(n ? n : 1));
    GLfloat (*vertex_normal)[3] = malloc(sizeof(GLfloat[3]) * (size_t)(n ? n : 1));
    int face_capacity = 2 * n + 2;
    Face *faces = malloc(sizeof(Face) * (size_t)face_capacity);
    if (!pos || !vertex_normal || !faces) {
        glim_ref_unsupported("glimVertexNormals (out of memory)");
        goto done;
    }
    double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (int i = 0; i < n; ++i) {
        affine(corners[i].position, pos[i]);
        for (int k = 0; k < 3; ++k) {
            if (pos[i][k] < lo[k]) lo[k] = pos[i][k];
            if (pos[i][k] > hi[k]) hi[k] = pos[i][k];
        }
    }
    double diagonal = 0;
    if (n > 0)
        diagonal = sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                        (hi[2] - lo[2]) * (hi[2] - lo[2]));
    int *group = weld((const double(*)[3])pos, n, 1e-5 * diagonal);
    if (!group) {
        glim_ref_unsupported("glimVertexNormals (out of memory)");
        goto done;
    }

    int face_count = 0;
    for (int i = 0; i < primitive_count; ++i) face_count += faces_of(&primitives[i], faces + face_count);
    FaceGeometry *geo = malloc(sizeof(FaceGeometry) * (size_t)(face_count ? face_count : 1));
    for (int f = 0; f < face_count; ++f) geo[f] = geometry_of(&faces[f], (const double(*)[3])pos, group);

    /* The normal of every corner of every face; a recorded vertex takes the
     * normal of its first corner. With the default crease angle all corners of
     * a welded vertex agree; if some vertex's corners disagree it would need
     * per-triangle copies, which this replay does not make. */
    int *assigned = calloc((size_t)(n ? n : 1), sizeof(int));
    double cos_crease = cos(crease_degrees * M_PI / 180.0);
    for (int f = 0; f < face_count; ++f) {
        for (int k = 0; k < 3; ++k) {
            int v = faces[f].corner[k];
            double sum[3] = {0, 0, 0};
            for (int h = 0; h < face_count; ++h) {
                if (geo[h].degenerate) continue;
                int at = -1;
                for (int j = 0; j < 3; ++j)
                    if (group[faces[h].corner[j]] == group[v]) at = j;
                if (at < 0) continue;
                if (crease_degrees < 180.0 && !geo[f].degenerate) {
                    double c = geo[f].unit[0] * geo[h].unit[0] + geo[f].unit[1] * geo[h].unit[1] +
                               geo[f].unit[2] * geo[h].unit[2];
                    if (c < cos_crease) continue;
                }
                double w = weight(&geo[h], at);
                for (int j = 0; j < 3; ++j) sum[j] += w * geo[h].unit[j];
            }
            double len = sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
            GLfloat nrm[3];
            if (len > 1e-300 && isfinite(len)) {
                for (int j = 0; j < 3; ++j) nrm[j] = (GLfloat)(sum[j] / len);
            } else if (!geo[f].degenerate) {
                for (int j = 0; j < 3; ++j) nrm[j] = (GLfloat)geo[f].unit[j];
            } else {
                nrm[0] = 0, nrm[1] = 0, nrm[2] = 1;
            }
            if (!assigned[v]) {
                memcpy(vertex_normal[v], nrm, sizeof nrm);
                assigned[v] = 1;
            } else if (fabsf(vertex_normal[v][0] - nrm[0]) > 1e-6f || fabsf(vertex_normal[v][1] - nrm[1]) > 1e-6f ||
                       fabsf(vertex_normal[v][2] - nrm[2]) > 1e-6f) {
                glim_ref_unsupported("glimCreaseAngle splitting a vertex of a strip, fan or quad");
            }
        }
    }
    /* Vertices in no face (incomplete primitives) are never drawn by GL anyway. */
    for (int i = 0; i < n; ++i)
        if (!assigned[i]) vertex_normal[i][0] = 0, vertex_normal[i][1] = 0, vertex_normal[i][2] = 1;
    replay((const GLfloat(*)[3])vertex_normal);
    free(assigned);
    free(geo);
    free(group);
done:
    free(pos);
    free(vertex_normal);
    free(faces);
    corner_count = 0;
    primitive_count = 0;
}

void glim_ref_end_normal_group(void)
{
    if (!group_open) return;
    group_open = 0;
    inside_primitive = 0;
    finish_group();
}

void glimVertexNormals(GLenum weighting)
{
    glim_ref_end_normal_group();
    if (weighting == 0) return;
    if (weighting != GLIM_WEIGHT_UNIFORM && weighting != GLIM_WEIGHT_AREA && weighting != GLIM_WEIGHT_ANGLE) {
        glim_ref_unsupported("glimVertexNormals with an unknown weighting");
        return;
    }
    weight_mode = (int)weighting;
    group_open = 1;
}

void glimCreaseAngle(GLfloat degrees)
{
    if (degrees >= 0.0f && degrees <= 180.0f) crease_degrees = degrees;
    else glim_ref_unsupported("glimCreaseAngle outside [0, 180]");
}
