#include "cli/commands.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

#include "cli/file_io.hpp"
#include "cli/teach_outputs.hpp"
#include "grammar/diagnostics.hpp"
#include "interpreter/build_scene.hpp"
#include "renderer/framebuffer.hpp"
#include "renderer/render.hpp"

namespace glim::cli {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void print_diagnostics(const DiagnosticSink& sink, const SourceFile& file) {
    std::string text = format_diagnostics(sink, file);
    std::fwrite(text.data(), 1, text.size(), stderr);
}

}  // namespace

int build_scene(const Options& o, render::Scene& scene, Timings& t) {
    std::string error;
    std::optional<std::string> text = read_text(o.scene_path, error);
    if (!text) {
        std::fprintf(stderr, "glim: error: %s\n", error.c_str());
        return exit_io;
    }
    SourceFile file(o.scene_path == "-" ? "<stdin>" : o.scene_path, std::move(*text));
    interp::SceneOptions options;
    if (o.width) options.window = interp::WindowSize{*o.width, *o.height};
    options.run.gl_errors = o.gl_errors == GlErrorMode::warn ? interp::GlErrorMode::warn : interp::GlErrorMode::error;
    options.run.output = &std::cout;  // the script's printf
    if (o.max_steps) options.run.max_steps = o.max_steps;
    DiagnosticSink sink;
    interp::SceneBuild built = interp::build_scene(file, options, sink);
    t.parse_ms = built.parse_ms;
    t.interpret_ms = built.interpret_ms;
    print_diagnostics(sink, file);
    scene = std::move(built.scene);
    return built.ok() ? exit_ok : exit_script_error;
}

int run_check(const Options& o) {
    render::Scene scene;
    Timings t;
    return build_scene(o, scene, t);
}

int run_render(const Options& o) {
    render::Scene scene;
    Timings t;
    if (int status = build_scene(o, scene, t); status != exit_ok) return status;

    render::RenderOptions ro;
    ro.threads = o.threads;
    ro.shading_override = o.shading;
    render::RenderStats stats;
    render::Framebuffer fb;
    std::vector<double> times;
    for (int i = 0; i < o.repeat; ++i) {
        stats = {};
        auto t0 = Clock::now();
        render::render_into(scene, fb, ro, &stats);  // repeats reuse the framebuffer: steady-state frames
        times.push_back(ms_since(t0));
    }
    std::sort(times.begin(), times.end());
    t.render_ms = times[times.size() / 2];

    // --compare, --wireframe and --terms (cli/teach_outputs.cpp).
    if (int status = apply_teaching_outputs(o, scene, ro, fb); status != exit_ok) return status;

    auto t0 = Clock::now();
    std::vector<unsigned char> png = render::encode_png(fb);
    std::string error;
    bool written = !png.empty() && write_atomically(o.output_path, png, o.scene_path, error);
    t.write_ms = ms_since(t0);
    if (!written) {
        std::fprintf(stderr, "glim: error: %s\n", png.empty() ? "cannot encode the PNG" : error.c_str());
        return exit_io;
    }
    if (o.stats) {
        std::fprintf(stderr,
                     "{\"parse_ms\": %.3f, \"interpret_ms\": %.3f, \"render_ms\": %.3f, \"write_ms\": %.3f, "
                     "\"triangles\": %llu, \"fragments\": %llu, \"width\": %d, \"height\": %d, \"repeat\": %d}\n",
                     t.parse_ms, t.interpret_ms, t.render_ms, t.write_ms,
                     static_cast<unsigned long long>(stats.triangles), static_cast<unsigned long long>(stats.fragments),
                     fb.width, fb.height, o.repeat);
    }
    return exit_ok;
}

}  // namespace glim::cli
