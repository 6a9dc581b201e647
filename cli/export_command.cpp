#include "cli/export_command.hpp"

#include <cstdio>
#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "cli/file_io.hpp"
#include "gltf/gltf_export.hpp"

namespace glim::cli {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

int run_export(const Options& o) {
    render::Scene scene;
    Timings timings;
    if (int status = build_scene(o, scene, timings); status != exit_ok) return status;
    std::string error;
    std::optional<gltf::ExportResult> result = gltf::export_gltf(scene, ends_with(o.output_path, ".glb"), error);
    if (!result) {
        std::fprintf(stderr, "glim: error: %s\n", error.c_str());
        return exit_io;
    }
    for (const std::string& note : result->notes) std::fprintf(stderr, "glim: note: %s\n", note.c_str());
    if (!write_atomically(o.output_path, result->bytes, o.scene_path, error)) {
        std::fprintf(stderr, "glim: error: %s\n", error.c_str());
        return exit_io;
    }
    return exit_ok;
}

}  // namespace glim::cli
