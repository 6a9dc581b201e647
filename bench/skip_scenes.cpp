#include "bench/skip_scenes.hpp"

#include <sstream>

namespace glim::bench {

namespace {

// A 4x4 grid of gluSphere(0.9, 48, 24), 36,864 triangles, lit by the code in
// `lights`, with `material` and `extra` (more geometry drawn after the grid).
struct Grid {
    std::string lights = "    GLfloat dir[] = {0.3f, 0.5f, 1.0f, 0.0f};\n"
                         "    glLightfv(GL_LIGHT0, GL_POSITION, dir);\n"
                         "    glEnable(GL_LIGHT0);\n";
    std::string material = "    GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1.0f};\n"
                           "    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);\n"
                           "    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);\n";
    bool lighting = true;
    std::string shade = "GL_SMOOTH";
    std::string extra;

    std::string script() const {
        std::ostringstream o;
        o << "void spheres(void) {\n"
             "    GLUquadric *q = gluNewQuadric();\n"
             "    for (int i = 0; i < 4; i++)\n"
             "        for (int j = 0; j < 4; j++) {\n"
             "            glPushMatrix();\n"
             "            glTranslatef(-3.0f + 2.0f * i, -3.0f + 2.0f * j, 0.0f);\n"
             "            gluSphere(q, 0.9, 48, 24);\n"
             "            glPopMatrix();\n"
             "        }\n"
             "    gluDeleteQuadric(q);\n"
             "}\n"
             "void display(void) {\n"
             "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n"
             "    glEnable(GL_DEPTH_TEST);\n"
             "    glShadeModel("
          << shade
          << ");\n"
             "    glMatrixMode(GL_PROJECTION);\n"
             "    glLoadIdentity();\n"
             "    gluPerspective(45.0, 4.0 / 3.0, 1.0, 40.0);\n"
             "    glMatrixMode(GL_MODELVIEW);\n"
             "    glLoadIdentity();\n"
             "    gluLookAt(0.0, 0.0, 11.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);\n"
          << lights << material << (lighting ? "    glEnable(GL_LIGHTING);\n" : "")
          << "    spheres();\n"
          << extra << "}\n";
        return o.str();
    }
};

const char* point_light =
    "    GLfloat pos[] = {2.0f, 3.0f, 6.0f, 1.0f};\n"
    "    glLightfv(GL_LIGHT0, GL_POSITION, pos);\n"
    "    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.05f);\n"
    "    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01f);\n"
    "    glEnable(GL_LIGHT0);\n";

std::string spot_light(const char* cutoff) {
    return std::string("    GLfloat pos[] = {0.0f, 0.0f, 9.0f, 1.0f};\n"
                       "    GLfloat down[] = {0.0f, 0.0f, -1.0f};\n"
                       "    glLightfv(GL_LIGHT0, GL_POSITION, pos);\n"
                       "    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);\n"
                       "    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, ") +
           cutoff +
           ");\n"
           "    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);\n"
           "    glEnable(GL_LIGHT0);\n";
}

// Seven more lights, configured but left disabled.
std::string disabled_lights() {
    std::ostringstream o;
    for (int i = 1; i < 8; ++i)
        o << "    GLfloat p" << i << "[] = {" << i << ".0f, 1.0f, 4.0f, 1.0f};\n"
          << "    glLightfv(GL_LIGHT" << i << ", GL_POSITION, p" << i << ");\n"
          << "    glLightfv(GL_LIGHT" << i << ", GL_DIFFUSE, p" << i << ");\n"
          << "    glLightf(GL_LIGHT" << i << ", GL_SPOT_CUTOFF, 40.0f);\n"
          << "    glLightf(GL_LIGHT" << i << ", GL_QUADRATIC_ATTENUATION, 0.2f);\n";
    return o.str();
}

// The grid again, moved so that it is entirely culled, clipped or off screen.
std::string grid_again(const char* setup, const char* undo) {
    return std::string("    glPushMatrix();\n") + setup + "    spheres();\n    glPopMatrix();\n" + undo;
}

// `layers` screen-filling 32x32 quad grids at increasing depth, drawn back to
// front, so every layer overwrites the last: worst-case overdraw.
std::string overdraw(int layers) {
    std::ostringstream o;
    o << "void display(void) {\n"
         "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n"
         "    glEnable(GL_DEPTH_TEST);\n"
         "    glShadeModel(GL_PHONG_WIN);\n"
         "    glMatrixMode(GL_PROJECTION);\n"
         "    glLoadIdentity();\n"
         "    glOrtho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);\n"
         "    glMatrixMode(GL_MODELVIEW);\n"
         "    glLoadIdentity();\n"
         "    GLfloat pos[] = {0.2f, 0.3f, 2.0f, 1.0f};\n"
         "    glLightfv(GL_LIGHT0, GL_POSITION, pos);\n"
         "    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.2f);\n"
         "    glEnable(GL_LIGHT0);\n"
         "    glEnable(GL_LIGHTING);\n"
         "    GLfloat spec[] = {0.8f, 0.8f, 0.8f, 1.0f};\n"
         "    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);\n"
         "    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);\n"
         "    glNormal3f(0.0f, 0.0f, 1.0f);\n"
         "    for (int layer = 0; layer < "
      << layers
      << "; layer++) {\n"
         "        float z = -5.0f + layer * 0.5f;\n"
         "        for (int i = 0; i < 32; i++) {\n"
         "            glBegin(GL_QUAD_STRIP);\n"
         "            for (int j = 0; j <= 32; j++) {\n"
         "                float x = -1.0f + j / 16.0f;\n"
         "                glVertex3f(x, -1.0f + i / 16.0f, z);\n"
         "                glVertex3f(x, -1.0f + (i + 1) / 16.0f, z);\n"
         "            }\n"
         "            glEnd();\n"
         "        }\n"
         "    }\n"
         "}\n";
    return o.str();
}

}  // namespace

std::vector<SkipCase> skip_cases() {
    std::vector<SkipCase> cases;
    auto add = [&](std::string name, std::string what, const Grid& base, const Grid& variant, std::string expect) {
        cases.push_back({std::move(name), std::move(what), base.script(), variant.script(), std::move(expect)});
    };
    Grid base;

    // What the lighting skips, for a grid lit as `lit`; `prefix` names the shading.
    auto add_lighting_terms = [&](const Grid& lit, const std::string& name, const std::string& prefix) {
        Grid disabled = lit;
        disabled.lights += disabled_lights();
        add(name + "disabled_lights", prefix + "7 configured but disabled lights", lit, disabled,
            "~1.00 (cost nothing)");
        Grid no_spec = lit;
        no_spec.material = "";
        add(name + "zero_specular", prefix + "zero specular material (no specular term)", lit, no_spec, "< 1");
        Grid point = lit, directional = lit;
        point.lights = point_light;
        add(name + "directional", prefix + "directional instead of attenuated point light", point, directional,
            "< 1");
        Grid spot = lit, no_spot = lit;
        spot.lights = spot_light("60.0f");
        no_spot.lights = spot_light("180.0f");
        add(name + "cutoff_180", prefix + "spot cutoff 180 instead of 60 (no spot term)", spot, no_spot, "< 1");
    };
    add_lighting_terms(base, "", "");

    Grid unlit = base;
    unlit.lighting = false;
    add("lighting_off", "lighting disabled", base, unlit, "<< 1");

    Grid culled = base;
    culled.extra = grid_again("    glEnable(GL_CULL_FACE);\n    glCullFace(GL_FRONT_AND_BACK);\n", "    glDisable(GL_CULL_FACE);\n");
    add("culled", "the grid again, culled (GL_FRONT_AND_BACK)", base, culled, "~1 + rejection");

    Grid behind = base;
    behind.extra = grid_again("    glTranslatef(0.0f, 0.0f, 30.0f);\n", "");
    add("behind_eye", "the grid again, behind the eye (clipped away)", base, behind, "~1 + rejection");

    Grid off = base;
    off.extra = grid_again("    glTranslatef(40.0f, 0.0f, 0.0f);\n", "");
    add("off_screen", "the grid again, off screen to the side", base, off, "~1 + rejection");

    // The same under Phong, where the lighting runs once per visible pixel
    // instead of once per vertex, so that what it skips shows in the frame.
    Grid phong = base;
    phong.shade = "GL_PHONG_WIN";
    add_lighting_terms(phong, "phong_", "Phong: ");

    cases.push_back({"overdraw", "Phong: 8 layers of overdraw instead of 1", overdraw(1), overdraw(8), "<= 1.3"});
    return cases;
}

}  // namespace glim::bench
