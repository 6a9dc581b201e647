// The vertex stage's positions 16 vertices at a time, in AVX-512 lanes.
#pragma once

#include <cstdint>

namespace glim::render {

struct BatchPlan;
struct Scene;
struct FrameArrays;

/// What position_stage computes for vertices [begin, end) (their clip
/// position, outcode and, where the outcode is 0 and w > 0, window
/// position), with the same IEEE float operations in the same order, and
/// nothing else. Only where usable_kernels() gave SimdKernels::avx512
/// (elsewhere it does nothing and returns false).
bool position_lanes(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, std::uint32_t begin,
                    std::uint32_t end);

}  // namespace glim::render
