// libFuzzer target: glTF / GLB bytes through the loader.
#include <cstdlib>
#include <cstdio>

#include "fuzz/fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    glim::fuzz::Outcome o = glim::fuzz::run_gltf_input(data, size);
    if (!o.violation.empty()) {
        std::fprintf(stderr, "glim fuzz_gltf: invariant broken: %s\n", o.violation.c_str());
        std::abort();
    }
    return 0;
}
