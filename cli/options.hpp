// Command-line parsing for the glim tool: argv in, a validated Options out,
// or a usage error message (exit status 2).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "renderer/scene.hpp"

namespace glim::cli {

enum class Command { help, version, render, check, export_gltf, explain, diff };
enum class GlErrorMode { stop, warn };

struct Options {
    Command command = Command::help;
    std::string scene_path;   // "-" is standard input
    std::string output_path;  // render (.png) and export (.gltf or .glb)
    std::optional<int> width, height;
    std::optional<render::ShadeModel> shading;
    bool stats = false;
    int repeat = 1;
    int threads = 0;  // 0: all cores
    GlErrorMode gl_errors = GlErrorMode::stop;
    unsigned long long max_steps = 0;  // 0: the interpreter's default

    // Teaching outputs of render and the explain command (cli/teach_options.cpp).
    unsigned terms = 0;                       // --terms: render::Term bits
    std::vector<render::ShadeModel> compare;  // --compare
    bool wireframe = false;                   // --wireframe
    bool wireframe_all = false;               // --wireframe=all: ignore depth
    unsigned normals = 0;                     // --normals: render::NormalKind bits
    float normal_length = 0;                  // --normal-length L (0: render::default_normal_length)
    std::vector<std::string> labels;          // --labels "A|B|...": one per panel (viewport), under it
    bool watch = false;                       // --watch
    int watch_iterations = 0;                 // --watch-iterations N (hidden, for tests): stop after N renders
    std::optional<int> explain_x, explain_y;  // glim explain SCENE X Y
    bool y_down = false;                      // --y-down: Y counts image rows from the top
    std::string draw_path;                    // explain --draw OUT.png: the vectors at the pixel
    float vector_length = 0;                  // explain --vector-length L (0: the default)

    // glim diff A B (cli/teach_diff.cpp): A is scene_path, B other_scene_path; output_path the heat map.
    std::string other_scene_path;
    int diff_tolerance = 2;                   // --tolerance T: channel units a pixel may differ by
    double diff_max_share = 0.1;              // --max-share P: percent of pixels allowed to differ
};

struct ParseResult {
    std::optional<Options> options;
    std::string error;  // set when options is empty
};

ParseResult parse_options(const std::vector<std::string>& args);

/// The text `glim --help` prints.
const char* usage_text();

}  // namespace glim::cli
