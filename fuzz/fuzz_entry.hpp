// The code paths the fuzzers drive, shared by the libFuzzer targets (fuzz/,
// clang only) and the regression replay test (tests/stress_fuzz_regressions_test.cpp,
// any compiler), so a found input is replayed through exactly what found it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace glim::fuzz {

/// What one input did; `violation` is non-empty when an invariant broke
/// (the fuzzer then aborts, the replay test fails).
struct Outcome {
    bool parsed = false;
    bool ran = false;       // interpreted without an error
    bool rendered = false;
    std::string violation;
};

/// Script bytes -> parse -> interpret under small limits (steps, vertices,
/// memory, a 32x32 image) -> render -> check the framebuffer: no NaN depth,
/// depth within [0, 1], error diagnostics carry a message and a location.
Outcome run_script_input(const std::uint8_t* data, std::size_t size);

/// glTF or GLB bytes -> the loader under small limits -> check the model:
/// every triangle index in range, normals absent or one per position,
/// instances naming existing meshes.
Outcome run_gltf_input(const std::uint8_t* data, std::size_t size);

}  // namespace glim::fuzz
