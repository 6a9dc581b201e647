// Loading a glTF 2.0 file (.gltf with its buffers, or .glb) through tinygltf
// into a validated gltf::Model. Nothing here trusts the file: sizes, indices,
// accessor and buffer-view ranges are checked before any byte is read.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "gltf/gltf_model.hpp"

namespace glim::gltf {

struct LoadLimits {
    std::size_t max_file_bytes = std::size_t{512} << 20;  // the file and each external buffer
    std::size_t max_vertices = 20'000'000;   // summed over every primitive of the file
    std::size_t max_instances = 1'000'000;   // meshes placed by the node hierarchy
    int max_node_depth = 256;
    int max_json_depth = 128;  // arrays and objects inside each other, `extras` included
};

/// The default scene of the file at `path` (scene 0 if the file names none; every
/// root node if it has no scenes), or scene `scene` when it is 0 or more (an
/// error if the file has no such scene). On failure returns nothing and sets
/// `error` to "<path>: <reason>".
std::optional<Model> load_gltf(const std::string& path, std::string& error, const LoadLimits& limits = {},
                               int scene = -1);

/// The same from bytes already in memory; `name` is used in messages and
/// `base_dir` resolves external buffer URIs.
std::optional<Model> load_gltf_bytes(const std::string& name, const std::string& bytes, const std::string& base_dir,
                                     std::string& error, const LoadLimits& limits = {}, int scene = -1);

}  // namespace glim::gltf
