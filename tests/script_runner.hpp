// Runs a glim script file the way `glim check` does (parse, then interpret into a
// throwaway Scene), capturing printf output and diagnostics, for the
// interpreter and diagnostics tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "grammar/diagnostics.hpp"
#include "grammar/parse.hpp"
#include "gl/gl_context.hpp"
#include "interpreter/build_scene.hpp"
#include "renderer/scene.hpp"

namespace glim::test {

struct ScriptResult {
    std::string output;       // what printf wrote
    DiagnosticSink sink;      // every diagnostic, parse and run
    bool parsed = false;
    interp::RunStatus status = interp::RunStatus::error;
    render::Scene scene;
};

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void run_script(const SourceFile& file, ScriptResult& r, interp::RunOptions options = {}) {
    std::ostringstream out;
    interp::SceneOptions scene_options;
    scene_options.run = options;
    scene_options.run.output = &out;
    interp::SceneBuild built = interp::build_scene(file, scene_options, r.sink);
    r.parsed = built.parsed;
    r.status = built.status;
    r.scene = std::move(built.scene);
    r.output = out.str();
}

}  // namespace glim::test
