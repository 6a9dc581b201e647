#include "cli/export_command.hpp"

#include <cctype>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string_view>

#include "cli/commands.hpp"
#include "cli/file_io.hpp"
#include "gltf/gltf_export.hpp"

namespace glim::cli {

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The identifier starting at 1-based `line` and `column` of `text` (the call
/// that drew a batch), or "" when none starts there.
std::string identifier_at(std::string_view text, std::uint32_t line, std::uint32_t column) {
    std::size_t at = 0;
    for (std::uint32_t l = 1; l < line; ++l) {
        at = text.find('\n', at);
        if (at == std::string_view::npos) return {};
        ++at;
    }
    if (column == 0) return {};
    at += column - 1;
    std::size_t end = at;
    auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    while (end < text.size() && word(text[end]) && text[end] != '\n') ++end;
    if (end == at || std::isdigit(static_cast<unsigned char>(text[at]))) return {};
    return std::string(text.substr(at, end - at));
}

}  // namespace

int run_export(const Options& o) {
    render::Scene scene;
    Timings timings;
    if (int status = build_scene(o, scene, timings); status != exit_ok) return status;
    std::string error;
    // Nodes are named after the call at each batch's position in the script.
    gltf::ExportOptions options;
    std::string source;
    if (o.scene_path != "-") {
        std::string ignored;
        if (std::optional<std::string> text = read_text(o.scene_path, ignored)) source = std::move(*text);
    }
    options.call_name = [&source](std::uint32_t line, std::uint32_t column) {
        return identifier_at(source, line, column);
    };
    std::optional<gltf::ExportResult> result =
        gltf::export_gltf(scene, ends_with(o.output_path, ".glb"), error, options);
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
