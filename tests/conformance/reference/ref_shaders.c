/* GLSL 1.20 programs (compatibility profile) that evaluate the OpenGL 1.x
 * fixed-function lighting equation (spec 2.14.1) from Mesa's own built-in
 * light and material state:
 *   - per fragment, for GL_PHONG_WIN, which Mesa does not have: eye position
 *     and normal are interpolated (perspective-correct, as every GLSL
 *     varying) and the normal renormalised in each fragment;
 *   - per vertex, for Gouraud and flat shading with glim's reflection-vector
 *     specular (GLIM_SPECULAR_MODEL = GLIM_REFLECTION), which GL lacks too.
 * Both share one lighting function. Enables and light-model flags that GLSL
 * 1.20 cannot query arrive as uniforms (glim_ref_update_uniforms). */
#include <stdio.h>

#include "ref_harness.h"

static const char lighting_glsl[] =
    "#version 120\n"
    "uniform bool u_lighting;\n"
    "uniform bool u_light_enabled[8];\n"
    "uniform bool u_two_side;\n"
    "uniform bool u_local_viewer;\n"
    "uniform bool u_separate_specular;\n"
    "uniform bool u_reflection;\n"
    "uniform bool u_color_material;\n"
    "uniform bool u_cm_front;\n"
    "uniform bool u_cm_back;\n"
    /* 0 ambient, 1 diffuse, 2 specular, 3 emission, 4 ambient and diffuse */
    "uniform int u_cm_mode;\n"
    "uniform bool u_normalize;\n"
    "uniform bool u_rescale;\n"
    "uniform bool u_fog;\n"
    "uniform int u_fog_mode;\n" /* 0 linear, 1 exp, 2 exp2 */
    /* Fog as GL 1.x section 3.10 defines it, from the fog coordinate the vertex shader passes. */
    "vec4 apply_fog(vec4 c) {\n"
    "  if (!u_fog) return c;\n"
    "  float z = gl_FogFragCoord, f;\n"
    "  if (u_fog_mode == 0) f = (gl_Fog.end - z) * gl_Fog.scale;\n"
    "  else if (u_fog_mode == 1) f = exp(-gl_Fog.density * z);\n"
    "  else f = exp(-(gl_Fog.density * z) * (gl_Fog.density * z));\n"
    "  return vec4(mix(gl_Fog.color.rgb, c.rgb, clamp(f, 0.0, 1.0)), c.a);\n"
    "}\n"
    "struct Surface { vec4 emission; vec4 ambient; vec4 diffuse; vec4 specular; float shininess; };\n"
    "vec3 safe_normalize(vec3 v) { float l = length(v); return l > 0.0 ? v / l : v; }\n"
    /* The material of one face, with the colour-material parameters replaced
     * by the vertex colour. */
    "Surface surface(bool back, vec4 color) {\n"
    "  Surface m;\n"
    "  if (back) {\n"
    "    m.emission = gl_BackMaterial.emission; m.ambient = gl_BackMaterial.ambient;\n"
    "    m.diffuse = gl_BackMaterial.diffuse; m.specular = gl_BackMaterial.specular;\n"
    "    m.shininess = gl_BackMaterial.shininess;\n"
    "  } else {\n"
    "    m.emission = gl_FrontMaterial.emission; m.ambient = gl_FrontMaterial.ambient;\n"
    "    m.diffuse = gl_FrontMaterial.diffuse; m.specular = gl_FrontMaterial.specular;\n"
    "    m.shininess = gl_FrontMaterial.shininess;\n"
    "  }\n"
    "  if (u_color_material && (back ? u_cm_back : u_cm_front)) {\n"
    "    if (u_cm_mode == 0 || u_cm_mode == 4) m.ambient = color;\n"
    "    if (u_cm_mode == 1 || u_cm_mode == 4) m.diffuse = color;\n"
    "    if (u_cm_mode == 2) m.specular = color;\n"
    "    if (u_cm_mode == 3) m.emission = color;\n"
    "  }\n"
    "  return m;\n"
    "}\n"
    /* x^s for x >= 0 with 0^0 = 1 (GLSL's pow is undefined there). */
    "float power(float x, float s) { return s == 0.0 ? 1.0 : (x > 0.0 ? pow(x, s) : 0.0); }\n"
    /* c = e + a*a_cs + sum att*spot*(a*a_l + (n.L) d*d_l + f (n.h)^s s*s_l);
     * v: eye-space point, n: normal (already negated for back faces). */
    "void light(vec3 v, vec3 n, Surface m, out vec4 primary, out vec4 secondary) {\n"
    "  vec3 c = m.emission.rgb + m.ambient.rgb * gl_LightModel.ambient.rgb;\n"
    "  vec3 spec = vec3(0.0);\n"
    "  vec3 vp_e = u_local_viewer ? safe_normalize(-v) : vec3(0.0, 0.0, 1.0);\n"
    "  for (int i = 0; i < 8; ++i) {\n"
    "    if (!u_light_enabled[i]) continue;\n"
    "    vec4 p = gl_LightSource[i].position;\n"
    "    vec3 vp;\n"
    "    float att = 1.0;\n"
    "    if (p.w != 0.0) {\n"
    "      vec3 d = p.xyz / p.w - v;\n"
    "      float dist = length(d);\n"
    "      vp = dist > 0.0 ? d / dist : d;\n"
    "      float k = gl_LightSource[i].constantAttenuation\n"
    "              + dist * (gl_LightSource[i].linearAttenuation + dist * gl_LightSource[i].quadraticAttenuation);\n"
    "      att = k > 0.0 ? 1.0 / k : 0.0;\n"
    "    } else {\n"
    "      vp = safe_normalize(p.xyz);\n"
    "    }\n"
    "    float spot = 1.0;\n"
    "    if (gl_LightSource[i].spotCutoff != 180.0) {\n"
    "      float cos_angle = max(dot(-vp, safe_normalize(gl_LightSource[i].spotDirection)), 0.0);\n"
    /* Outside the cone the light contributes nothing, ambient included. */
    "      if (cos_angle < gl_LightSource[i].spotCosCutoff) continue;\n"
    "      spot = power(cos_angle, gl_LightSource[i].spotExponent);\n"
    "    }\n"
    "    float n_dot_l = max(dot(n, vp), 0.0);\n"
    "    vec3 term = m.ambient.rgb * gl_LightSource[i].ambient.rgb\n"
    "              + n_dot_l * m.diffuse.rgb * gl_LightSource[i].diffuse.rgb;\n"
    "    vec3 s = vec3(0.0);\n"
    "    if (n_dot_l > 0.0) {\n"
    "      float x;\n"
    "      if (u_reflection) {\n"
    "        vec3 r = 2.0 * dot(n, vp) * n - vp;\n"
    "        x = max(dot(r, vp_e), 0.0);\n"
    "      } else {\n"
    "        x = max(dot(n, safe_normalize(vp + vp_e)), 0.0);\n"
    "      }\n"
    "      s = power(x, m.shininess) * m.specular.rgb * gl_LightSource[i].specular.rgb;\n"
    "    }\n"
    "    c += att * spot * term;\n"
    "    spec += att * spot * s;\n"
    "  }\n"
    "  if (u_separate_specular) {\n"
    "    primary = vec4(clamp(c, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));\n"
    "    secondary = vec4(clamp(spec, 0.0, 1.0), 0.0);\n"
    "  } else {\n"
    "    primary = vec4(clamp(c + spec, 0.0, 1.0), clamp(m.diffuse.a, 0.0, 1.0));\n"
    "    secondary = vec4(0.0);\n"
    "  }\n"
    "}\n";

/* The normal as the fixed-function pipeline hands it to lighting. */
static const char vertex_common_glsl[] =
    "vec3 eye_normal() {\n"
    "  vec3 n = gl_NormalMatrix * gl_Normal;\n"
    "  if (u_normalize) return safe_normalize(n);\n"
    "  if (u_rescale) return n * gl_NormalScale;\n"
    "  return n;\n"
    "}\n";

static const char per_fragment_vs[] =
    "varying vec3 v_position_eye;\n"
    "varying vec3 v_normal_eye;\n"
    "varying vec4 v_color;\n"
    "void main() {\n"
    "  gl_Position = ftransform();\n" /* same positions as fixed function */
    "  gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;\n" /* user clip planes, in eye space */
    "  vec4 p = gl_ModelViewMatrix * gl_Vertex;\n"
    "  v_position_eye = p.xyz / p.w;\n"
    "  v_normal_eye = eye_normal();\n"
    "  v_color = gl_Color;\n"
    "  gl_FogFragCoord = abs(p.z);\n"
    "}\n";

static const char per_fragment_fs[] =
    "varying vec3 v_position_eye;\n"
    "varying vec3 v_normal_eye;\n"
    "varying vec4 v_color;\n"
    "void main() {\n"
    "  if (!u_lighting) { gl_FragColor = apply_fog(clamp(v_color, 0.0, 1.0)); return; }\n"
    /* Two-sided lighting: back faces take the back material and -n. */
    "  bool back = u_two_side && !gl_FrontFacing;\n"
    "  vec3 n = safe_normalize(v_normal_eye);\n"
    "  if (back) n = -n;\n"
    "  vec4 primary, secondary;\n"
    "  light(v_position_eye, n, surface(back, v_color), primary, secondary);\n"
    "  gl_FragColor = apply_fog(clamp(primary + secondary, 0.0, 1.0));\n"
    "}\n";

/* Front and back colours per vertex; GL_VERTEX_PROGRAM_TWO_SIDE makes Mesa
 * pick the back ones for back-facing polygons, and flat shading takes the
 * provoking vertex's, as in fixed function. */
static const char per_vertex_vs[] =
    "void main() {\n"
    "  gl_Position = ftransform();\n"
    "  gl_FogFragCoord = abs((gl_ModelViewMatrix * gl_Vertex).z);\n"
    "  gl_ClipVertex = gl_ModelViewMatrix * gl_Vertex;\n"
    "  if (!u_lighting) {\n"
    "    gl_FrontColor = gl_BackColor = clamp(gl_Color, 0.0, 1.0);\n"
    "    gl_FrontSecondaryColor = gl_BackSecondaryColor = vec4(0.0);\n"
    "    return;\n"
    "  }\n"
    "  vec4 p = gl_ModelViewMatrix * gl_Vertex;\n"
    "  vec3 v = p.xyz / p.w;\n"
    "  vec3 n = eye_normal();\n"
    "  vec4 primary, secondary;\n"
    "  light(v, n, surface(false, gl_Color), primary, secondary);\n"
    "  gl_FrontColor = primary; gl_FrontSecondaryColor = secondary;\n"
    "  if (u_two_side) light(v, -n, surface(true, gl_Color), primary, secondary);\n"
    "  gl_BackColor = primary; gl_BackSecondaryColor = secondary;\n"
    "}\n";

static const char per_vertex_fs[] =
    "void main() {\n"
    "  gl_FragColor = apply_fog(clamp(vec4(gl_Color.rgb + gl_SecondaryColor.rgb, gl_Color.a), 0.0, 1.0));\n"
    "}\n";

static GLuint programs[3];
static GlimRefProgram current = GLIM_REF_FIXED_FUNCTION;

static GLuint compile(GLenum type, const char *body, const char *what)
{
    const char *sources[3] = {lighting_glsl, type == GL_VERTEX_SHADER ? vertex_common_glsl : "", body};
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 3, sources, NULL);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetShaderInfoLog(shader, sizeof log, NULL, log);
        fprintf(stderr, "glim_ref: %s shader does not compile:\n%s\n", what, log);
        return 0;
    }
    return shader;
}

static GLuint link(const char *vs, const char *fs, const char *what)
{
    GLuint v = compile(GL_VERTEX_SHADER, vs, what);
    GLuint f = compile(GL_FRAGMENT_SHADER, fs, what);
    if (!v || !f) return 0;
    GLuint program = glCreateProgram();
    glAttachShader(program, v);
    glAttachShader(program, f);
    glLinkProgram(program);
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096];
        glGetProgramInfoLog(program, sizeof log, NULL, log);
        fprintf(stderr, "glim_ref: %s program does not link:\n%s\n", what, log);
        return 0;
    }
    return program;
}

int glim_ref_shaders_init(void)
{
    programs[GLIM_REF_PER_FRAGMENT] = link(per_fragment_vs, per_fragment_fs, "per-fragment");
    programs[GLIM_REF_PER_VERTEX] = link(per_vertex_vs, per_vertex_fs, "per-vertex");
    return programs[GLIM_REF_PER_FRAGMENT] && programs[GLIM_REF_PER_VERTEX];
}

void glim_ref_use_program(GlimRefProgram which)
{
    current = which;
    glUseProgram(programs[which]);
    if (which == GLIM_REF_PER_VERTEX) glEnable(GL_VERTEX_PROGRAM_TWO_SIDE);
    else glDisable(GL_VERTEX_PROGRAM_TWO_SIDE);
}

static void set_bool(GLuint program, const char *name, int value)
{
    glUniform1i(glGetUniformLocation(program, name), value ? 1 : 0);
}

static int get_int(GLenum pname)
{
    GLint v = 0;
    glGetIntegerv(pname, &v);
    return v;
}

void glim_ref_update_uniforms(int reflection_specular)
{
    GLuint program = programs[current];
    if (!program) return;
    GLint enabled[8];
    for (int i = 0; i < 8; ++i) enabled[i] = glIsEnabled(GL_LIGHT0 + i) ? 1 : 0;
    glUniform1iv(glGetUniformLocation(program, "u_light_enabled"), 8, enabled);
    set_bool(program, "u_lighting", glIsEnabled(GL_LIGHTING));
    set_bool(program, "u_two_side", get_int(GL_LIGHT_MODEL_TWO_SIDE));
    set_bool(program, "u_local_viewer", get_int(GL_LIGHT_MODEL_LOCAL_VIEWER));
    set_bool(program, "u_separate_specular", get_int(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SEPARATE_SPECULAR_COLOR);
    set_bool(program, "u_reflection", reflection_specular);
    set_bool(program, "u_color_material", glIsEnabled(GL_COLOR_MATERIAL));
    GLint face = get_int(GL_COLOR_MATERIAL_FACE);
    set_bool(program, "u_cm_front", face == GL_FRONT || face == GL_FRONT_AND_BACK);
    set_bool(program, "u_cm_back", face == GL_BACK || face == GL_FRONT_AND_BACK);
    GLint mode = get_int(GL_COLOR_MATERIAL_PARAMETER);
    GLint mode_index = mode == GL_AMBIENT ? 0
                     : mode == GL_DIFFUSE ? 1
                     : mode == GL_SPECULAR ? 2
                     : mode == GL_EMISSION ? 3
                                           : 4;
    glUniform1i(glGetUniformLocation(program, "u_cm_mode"), mode_index);
    set_bool(program, "u_normalize", glIsEnabled(GL_NORMALIZE));
    set_bool(program, "u_rescale", glIsEnabled(GL_RESCALE_NORMAL));
    set_bool(program, "u_fog", glIsEnabled(GL_FOG));
    GLint fog_mode = get_int(GL_FOG_MODE);
    glUniform1i(glGetUniformLocation(program, "u_fog_mode"), fog_mode == GL_LINEAR ? 0 : fog_mode == GL_EXP ? 1 : 2);
}
