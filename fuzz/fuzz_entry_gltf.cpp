#include "fuzz/fuzz_entry.hpp"

#include <optional>

#include "gltf/gltf_load.hpp"

namespace glim::fuzz {

Outcome run_gltf_input(const std::uint8_t* data, std::size_t size) {
    Outcome out;
    gltf::LoadLimits limits;
    limits.max_file_bytes = 1 << 20;
    limits.max_vertices = 100'000;
    limits.max_instances = 10'000;
    limits.max_node_depth = 64;
    std::string error;
    // A base directory that does not exist: external buffers fail to load
    // instead of reading whatever files the fuzzer names.
    std::optional<gltf::Model> model = gltf::load_gltf_bytes(
        "fuzz.gltf", std::string(reinterpret_cast<const char*>(data), size), "/nonexistent-glim-fuzz", error, limits);
    out.parsed = model.has_value();
    if (!model) {
        if (error.empty()) out.violation = "load failed without an error message";
        return out;
    }
    out.ran = true;
    std::size_t vertices = 0;
    for (const gltf::Mesh& mesh : model->meshes)
        for (const gltf::Primitive& p : mesh.primitives) {
            vertices += p.positions.size();
            if (!p.normals.empty() && p.normals.size() != p.positions.size()) {
                out.violation = "normal count differs from the position count";
                return out;
            }
            if (p.triangles.size() % 3 != 0) {
                out.violation = "a triangle list whose length is not a multiple of 3";
                return out;
            }
            for (std::uint32_t i : p.triangles)
                if (i >= p.positions.size()) {
                    out.violation = "a triangle index out of range";
                    return out;
                }
            if (p.material >= static_cast<int>(model->materials.size())) {
                out.violation = "a material index out of range";
                return out;
            }
        }
    if (vertices > limits.max_vertices) out.violation = "more vertices than the limit";
    for (const gltf::Instance& inst : model->instances)
        if (inst.mesh >= model->meshes.size()) out.violation = "an instance names a missing mesh";
    if (model->instances.size() > limits.max_instances) out.violation = "more instances than the limit";
    return out;
}

}  // namespace glim::fuzz
