// Runs a glim script file the way `glim check` does (parse, then interpret into a
// throwaway Scene), capturing printf output and diagnostics, for the
// interpreter and diagnostics tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "grammar/diagnostics.hpp"
#include "grammar/parse.hpp"
#include "interpreter/gl_context.hpp"
#include "interpreter/run.hpp"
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
    std::optional<ast::Program> program = parse_program(file, r.sink);
    r.parsed = program.has_value();
    if (program) {
        interp::GlContext gl(r.scene);
        options.output = &out;
        r.status = interp::run_program(*program, file, gl, options, r.sink);
    }
    r.output = out.str();
}

}  // namespace glim::test
