// Helpers of the numerical stress suite (tests/stress_*_test.cpp): run a script
// into a Scene, render it with glim and with Mesa (the same Scene replayed
// through OSMesa by renderer_mesa_reference.hpp), and check the buffers.
#pragma once

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "grammar/diagnostics.hpp"
#include "grammar/parse.hpp"
#include "gl/gl_context.hpp"
#include "interpreter/build_scene.hpp"
#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"
#include "renderer/scene.hpp"

namespace glim::stress {

struct ScriptRun {
    bool ok = false;
    std::string diagnostics;  // formatted, clang style
    render::Scene scene;
};

/// Parses and runs `text` as `name` at a fixed image size (as `--size WxH`).
inline ScriptRun run_script(const std::string& text, int w, int h, const std::string& name = "stress.glim",
                            interp::RunOptions options = {}) {
    ScriptRun r;
    SourceFile file(name, text);
    DiagnosticSink sink;
    interp::SceneOptions scene_options;
    scene_options.window = interp::WindowSize{w, h};
    scene_options.run = options;
    interp::SceneBuild built = interp::build_scene(file, scene_options, sink);
    r.ok = built.ok();
    r.scene = std::move(built.scene);
    r.diagnostics = format_diagnostics(sink, file);
    return r;
}

/// Every depth value a finite number in [0, 1] (the colour plane is unorm8
/// and cannot hold a NaN; a NaN colour shows as a Mesa mismatch instead).
inline bool depth_is_sane(const render::Framebuffer& fb) {
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x)
            if (!(fb.depth_at(x, y) >= 0.0f && fb.depth_at(x, y) <= 1.0f)) return false;
    return true;
}

/// Pixels that differ from `background`.
inline long long covered_pixels(const render::Framebuffer& fb, render::RGBA8 background = {}) {
    long long n = 0;
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) n += !(fb.at(x, y) == background);
    return n;
}

/// Lighting inputs of every state are finite (what the renderer divides by).
inline bool scene_is_finite(const render::Scene& s) {
    auto finite4 = [](const glm::vec4& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
    };
    for (const glm::vec4& p : s.vertices.position_eye)
        if (!finite4(p)) return false;
    for (const glm::vec3& n : s.vertices.normal_eye)
        if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) return false;
    for (const glm::vec4& c : s.vertices.color)
        if (!finite4(c)) return false;
    return true;
}

}  // namespace glim::stress
