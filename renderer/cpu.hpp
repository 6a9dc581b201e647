// What the renderer asks of the CPU it runs on: which kernel instances it
// can run (render.hpp's usable_kernels picks among them) and its cache line.
#pragma once

#include <cstddef>

namespace glim::render {

/// Whether this CPU (and its OS) runs AVX2, or AVX-512 F/DQ/BW/VL (checked once).
bool cpu_has_avx2();
bool cpu_has_avx512();
/// Whether this CPU's AVX-512 runs 512-bit vectors at least as fast per lane
/// as 256-bit ones: AMD's. Zen 5 executes them at full width and Zen 4 as
/// two halves at the same rate per lane, so 16 lanes halve the groups a row
/// needs; Intel's cores may lower their clock for 512-bit work, so they keep 256.
bool cpu_prefers_512bit_vectors();

/// Objects that each worker writes (its draw context, its records, its bins)
/// start a cache line apart, so that two workers never write the same line,
/// wherever the heap puts them.
inline constexpr std::size_t cache_line = 64;

}  // namespace glim::render
