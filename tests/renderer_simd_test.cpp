// The renderer's kernels exist for 4-lane SSE2 (baseline x86-64), 8-lane
// AVX2 and (the lighting) 16-lane AVX-512, picked at run time
// (renderer/stages.cpp). All must give the same bits, and so must any thread count: every scene of examples/,
// tests/scenes/, tests/stress/ and the benchmark, under flat, Gouraud and
// Phong shading, rendered every way and compared pixel for pixel (colour and
// depth), at 161x121 so that rows end mid-span.
#include <cstdio>
#include <cstring>

#include <catch2/catch.hpp>

#include "renderer/batch_plan.hpp"
#include "renderer/render.hpp"
#include "tests/teaching_scenes.hpp"

using namespace glim;

namespace {

bool same_frame(const render::Framebuffer& a, const render::Framebuffer& b) {
    return a.width == b.width && a.height == b.height && a.color == b.color &&
           std::memcmp(a.depth.data(), b.depth.data(), a.depth.size() * sizeof(float)) == 0;
}

std::size_t differing_pixels(const render::Framebuffer& a, const render::Framebuffer& b) {
    std::size_t n = 0;
    for (int y = 0; y < std::min(a.height, b.height); ++y)
        for (int x = 0; x < std::min(a.width, b.width); ++x) n += !(a.at(x, y) == b.at(x, y));
    return n;
}

}  // namespace

TEST_CASE("the SSE2, AVX2 and AVX-512 kernels and every thread count render the same bits", "[renderer][simd]") {
    std::vector<std::string> paths = test::teaching_scene_paths();
    paths.push_back(std::string(GLIM_SOURCE_DIR) + "/bench/scenes/heavy_grid.glim");
    paths.push_back(std::string(GLIM_SOURCE_DIR) + "/bench/scenes/heavy_grid_fog.glim");
    paths.push_back(std::string(GLIM_SOURCE_DIR) + "/bench/scenes/heavy_grid_blend.glim");
    using render::SimdKernels;
    std::vector<SimdKernels> kernels{SimdKernels::sse2};
    if (render::cpu_has_avx2()) kernels.push_back(SimdKernels::avx2);
    if (render::cpu_has_avx512()) kernels.push_back(SimdKernels::avx512);
    if (kernels.size() < 3) WARN("this CPU lacks AVX2 or AVX-512: only " << kernels.size() << " kernel sets are compared");
    const char* names[] = {"SSE2", "AVX2", "AVX-512"};
    int scenes = 0, frames = 0;
    for (const std::string& path : paths) {
        const std::optional<render::Scene> scene = test::load_scene(path, 161, 121);
        if (!scene) continue;
        ++scenes;
        for (render::ShadeModel shading : {render::ShadeModel::flat, render::ShadeModel::smooth, render::ShadeModel::phong}) {
            INFO(test::short_name(path) << " shading " << static_cast<int>(shading));
            render::RenderOptions reference;
            reference.threads = 1;
            reference.kernels = SimdKernels::sse2;
            reference.shading_override = shading;
            const render::Framebuffer want = render::render(*scene, reference);
            for (int threads : {1, 2, 3}) {
                for (SimdKernels k : kernels) {
                    if (threads == 1 && k == SimdKernels::sse2) continue;  // the reference itself
                    render::RenderOptions o = reference;
                    o.threads = threads;
                    o.kernels = k;
                    REQUIRE(render::usable_kernels(k) == k);
                    const render::Framebuffer got = render::render(*scene, o);
                    INFO("threads " << threads << " " << names[static_cast<int>(k)] << ": "
                                    << differing_pixels(want, got) << " pixels differ");
                    CHECK(same_frame(want, got));
                    ++frames;
                }
            }
        }
    }
    std::printf("renderer_simd_test: %d scenes x 3 shading modes, %d frames compared bit for bit with the 1-thread "
                "SSE2 render (%zu kernel sets)\n",
                scenes, frames, kernels.size());
    CHECK(scenes >= 70);
}
