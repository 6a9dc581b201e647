// Scenes for the teaching tests: every script of examples/, tests/scenes/ and
// tests/stress/, interpreted at a fixed size as glim render --size does.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "grammar/diagnostics.hpp"
#include "grammar/parse.hpp"
#include "gl/gl_context.hpp"
#include "interpreter/build_scene.hpp"
#include "renderer/scene.hpp"

namespace glim::test {

/// Every .glim file under examples/, tests/scenes/ and tests/stress/, sorted.
inline std::vector<std::string> teaching_scene_paths() {
    std::vector<std::string> paths;
    for (const char* dir : {"examples", "tests/scenes", "tests/stress"}) {
        const std::filesystem::path root = std::filesystem::path(GLIM_SOURCE_DIR) / dir;
        for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
            if (entry.is_regular_file() && entry.path().extension() == ".glim") paths.push_back(entry.path().string());
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

/// The scene a script draws at w x h; nullopt if it does not run cleanly.
inline std::optional<render::Scene> load_scene(const std::string& path, int w, int h) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    SourceFile file(path, text.str());
    DiagnosticSink sink;
    interp::SceneOptions options;
    options.window = interp::WindowSize{w, h};
    std::ostringstream out;
    options.run.output = &out;
    interp::SceneBuild built = interp::build_scene(file, options, sink);
    if (!built.ok()) return std::nullopt;
    return std::move(built.scene);
}

inline std::string short_name(const std::string& path) {
    const std::string root = std::string(GLIM_SOURCE_DIR) + "/";
    return path.rfind(root, 0) == 0 ? path.substr(root.size()) : path;
}

}  // namespace glim::test
