#include "fuzz/fuzz_entry.hpp"

#include <cmath>
#include <filesystem>
#include <optional>

#include "grammar/diagnostics.hpp"
#include "interpreter/build_scene.hpp"
#include "renderer/render.hpp"

namespace glim::fuzz {

namespace {

// Small enough that one input runs in milliseconds, large enough that every
// feature (loops, recursion, quadrics, several batches) is reachable.
constexpr int image_side = 32;
constexpr std::uint64_t max_steps = 200'000;
constexpr std::size_t max_vertices = 20'000;

std::string check_diagnostics(const DiagnosticSink& sink, const SourceFile& file) {
    for (const Diagnostic& d : sink.diagnostics())
        if (d.message.empty()) return "a diagnostic without a message";
    // The formatter walks the source at every reported range: it must cope
    // with whatever range the parser or interpreter produced.
    std::string text = format_diagnostics(sink, file);
    if (sink.error_count() > 0 && text.empty()) return "errors reported but nothing formatted";
    return {};
}

std::string check_framebuffer(const render::Framebuffer& fb) {
    if (fb.width != image_side || fb.height != image_side) return "framebuffer size differs from the locked window size";
    if (fb.color.size() != fb.depth.size()) return "colour and depth planes differ in size";
    for (float z : fb.depth)
        if (!(z >= 0.0f && z <= 1.0f)) return "depth outside [0, 1] or NaN";
    return {};
}

}  // namespace

Outcome run_script_input(const std::uint8_t* data, std::size_t size) {
    Outcome out;
    SourceFile file("fuzz.glim", std::string(reinterpret_cast<const char*>(data), size));
    // An #include "x.h" must not depend on the folder the fuzzer runs in: headers come from a
    // folder that does not exist, so every one is "not found".
    file.set_folder((std::filesystem::temp_directory_path() / "glim-fuzz-has-no-headers").string());
    DiagnosticSink sink;
    interp::SceneOptions options;
    options.window = interp::WindowSize{image_side, image_side};
    options.gl_limits.max_vertices = max_vertices;
    options.gl_limits.max_image_dimension = 4096;
    options.run.max_steps = max_steps;
    options.run.max_call_depth = 64;
    options.run.max_array_elements = 100'000;
    options.run.max_memory_cells = 200'000;
    options.run.max_output_bytes = 4096;
    options.run.gl_errors = size % 2 ? interp::GlErrorMode::warn : interp::GlErrorMode::error;
    interp::SceneBuild built = interp::build_scene(file, options, sink);
    out.parsed = built.parsed;
    if (!built.parsed) {
        if (sink.error_count() == 0) out.violation = "parse failed without an error";
        else out.violation = check_diagnostics(sink, file);
        return out;
    }
    const render::Scene& scene = built.scene;
    out.ran = built.ok();
    if (std::string v = check_diagnostics(sink, file); !v.empty()) {
        out.violation = v;
        return out;
    }
    if (!out.ran) {
        if (sink.error_count() == 0) out.violation = "run failed without an error";
        return out;
    }
    if (scene.vertices.size() > max_vertices) {
        out.violation = "the Scene holds more vertices than the limit";
        return out;
    }
    for (std::uint32_t i : scene.indices)
        if (i >= scene.vertices.size()) {
            out.violation = "a Scene index is out of range";
            return out;
        }

    render::RenderOptions ro;
    ro.threads = 1;
    render::Framebuffer fb = render::render(scene, ro);
    out.rendered = true;
    out.violation = check_framebuffer(fb);
    return out;
}

}  // namespace glim::fuzz
