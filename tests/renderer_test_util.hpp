// Helpers for the renderer tests: build Scenes by hand (no grammar or
// interpreter involved) and inspect framebuffers.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::render::test {

/// glOrtho(l, r, b, t, n, f) as a matrix (column-major, like GL).
inline glm::mat4 ortho(float l, float r, float b, float t, float n, float f) {
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / (r - l);
    m[1][1] = 2.0f / (t - b);
    m[2][2] = -2.0f / (f - n);
    m[3][0] = -(r + l) / (r - l);
    m[3][1] = -(t + b) / (t - b);
    m[3][2] = -(f + n) / (f - n);
    return m;
}

/// glFrustum(l, r, b, t, n, f).
inline glm::mat4 frustum(float l, float r, float b, float t, float n, float f) {
    glm::mat4 m(0.0f);
    m[0][0] = 2.0f * n / (r - l);
    m[1][1] = 2.0f * n / (t - b);
    m[2][0] = (r + l) / (r - l);
    m[2][1] = (t + b) / (t - b);
    m[2][2] = -(f + n) / (f - n);
    m[2][3] = -1.0f;
    m[3][2] = -2.0f * f * n / (f - n);
    return m;
}

/// A scene of the given size whose first state maps window pixels 1:1
/// (glOrtho(0, w, 0, h, -1, 1), full viewport), unlit and white.
inline Scene window_scene(int w, int h) {
    Scene s;
    s.width = w;
    s.height = h;
    RenderState st;
    st.clip_from_eye = ortho(0, static_cast<float>(w), 0, static_cast<float>(h), -1, 1);
    st.viewport = Viewport{0, 0, w, h};
    s.states.push_back(st);
    return s;
}

inline std::uint32_t add_vertex(Scene& s, glm::vec4 p, glm::vec4 color = glm::vec4(1), glm::vec3 n = {0, 0, 1}) {
    s.vertices.position_eye.push_back(p);
    s.vertices.normal_eye.push_back(n);
    s.vertices.color.push_back(color);
    return static_cast<std::uint32_t>(s.vertices.size() - 1);
}

/// Starts a batch with state `state` (an index into s.states).
inline void begin_batch(Scene& s, std::uint32_t state) {
    DrawBatch b;
    b.state = state;
    b.first_index = static_cast<std::uint32_t>(s.indices.size());
    s.batches.push_back(b);
    s.commands.push_back(Command{Command::Kind::draw, static_cast<std::uint32_t>(s.batches.size() - 1)});
}

inline void add_triangle(Scene& s, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    s.indices.insert(s.indices.end(), {a, b, c});
    s.batches.back().index_count += 3;
}

/// Triangle from 2-D window positions (z = 0) with one colour, in a new batch of state `state`.
inline void add_window_triangle(Scene& s, glm::vec2 a, glm::vec2 b, glm::vec2 c, glm::vec4 color = glm::vec4(1),
                                std::uint32_t state = 0) {
    if (s.batches.empty() || s.batches.back().state != state ||
        s.commands.back().kind != Command::Kind::draw)
        begin_batch(s, state);
    const auto ia = add_vertex(s, {a, 0, 1}, color), ib = add_vertex(s, {b, 0, 1}, color),
               ic = add_vertex(s, {c, 0, 1}, color);
    add_triangle(s, ia, ib, ic);
}

inline void add_clear(Scene& s, glm::vec4 color, float depth = 1.0f, bool clear_color = true, bool clear_depth = true) {
    ClearOp c;
    c.color = clear_color;
    c.depth = clear_depth;
    c.clear_color = color;
    c.clear_depth = depth;
    s.clears.push_back(c);
    s.commands.push_back(Command{Command::Kind::clear, static_cast<std::uint32_t>(s.clears.size() - 1)});
}

inline RenderOptions single_thread() {
    RenderOptions o;
    o.threads = 1;
    return o;
}

}  // namespace glim::render::test

#ifdef CATCH_VERSION_MAJOR
namespace Catch {
template <>
struct StringMaker<glim::render::RGBA8> {
    static std::string convert(const glim::render::RGBA8& c) {
        return "(" + std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b) + "," +
               std::to_string(c.a) + ")";
    }
};
}  // namespace Catch
#endif
