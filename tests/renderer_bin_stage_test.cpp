// bin_stage's two classifications against each other: sixteen triangles at
// a time in AVX-512 lanes and one at a time must fill the same bins (the
// same entries, in the same order), mark the same vertices and count the
// same clipped triangles, for triangles that are culled, clipped, off the
// scissor, degenerate, far outside the guard band or not finite, and for
// any range of a batch's triangles.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/batch_plan.hpp"
#include "renderer/render.hpp"
#include "tests/skip.hpp"

using namespace glim::render;

namespace {

struct Binned {
    std::vector<std::vector<BinnedTriangle>> bins;
    std::vector<std::uint8_t> needed;
    std::uint64_t clipped = 0;
};

/// bin_stage over [begin, end) pieces of the batch (as workers split it),
/// with the plan's kernels.
Binned bin_all(const BatchPlan& plan, const Scene& scene, FrameArrays& arrays, int band_count,
               const std::vector<std::uint32_t>& cuts) {
    arrays.bins.assign(static_cast<std::size_t>(band_count), Bin{});
    for (std::size_t v = 0; v < scene.vertices.size(); ++v) arrays.needed[v].store(0);
    Binned out;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
        bin_stage(plan, scene, arrays, 0, band_count, 7, cuts[k], cuts[k + 1], true, out.clipped);
    for (const Bin& b : arrays.bins) out.bins.push_back(b.triangles);
    for (std::size_t v = 0; v < scene.vertices.size(); ++v) out.needed.push_back(arrays.needed[v].load());
    return out;
}

}  // namespace

TEST_CASE("bin_stage bins 16 triangles at a time as it bins one at a time", "[renderer][bin]") {
    if (usable_kernels(SimdKernels::best) != SimdKernels::avx512) {
        GLIM_SKIP("the 16-lane binning needs AVX-512, which this CPU lacks");
    }
    std::mt19937 rng(20261218);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_int_distribution<int> pick(0, 63);

    Scene scene;
    scene.width = 230;
    scene.height = 170;
    RenderState st;
    st.viewport = {0, 0, 230, 170};
    st.clip_from_eye = glm::perspective(0.9f, 230.0f / 170.0f, 0.5f, 40.0f);
    // Vertices in and around the view volume, some behind the eye, with
    // neighbours close together (small triangles) and horizontal edges.
    const std::size_t vertex_count = 4000;
    for (std::size_t v = 0; v < vertex_count; ++v) {
        glm::vec4 p(unit(rng) * 3.0f, unit(rng) * 2.5f, -3.0f + unit(rng) * 2.9f, 1.0f);
        if (v > 0 && pick(rng) < 40) {
            const glm::vec4& q = scene.vertices.position_eye[v - 1];
            p = q + glm::vec4(unit(rng), unit(rng), unit(rng), 0.0f) * 0.08f;
            if (pick(rng) < 6) p.y = q.y;
        }
        if (pick(rng) == 0) p.z = 2.0f;  // behind the eye: clipped
        scene.vertices.position_eye.push_back(p);
        scene.vertices.normal_eye.push_back(glm::vec3(0, 0, 1));
        scene.vertices.color.push_back(glm::vec4(1));
    }
    std::uniform_int_distribution<std::uint32_t> any(0, vertex_count - 1);
    std::uniform_int_distribution<int> near(-5, 5);
    const std::uint32_t triangles = 20000;
    for (std::uint32_t t = 0; t < triangles; ++t) {
        const std::uint32_t i0 = any(rng);
        for (int j = 0; j < 3; ++j) {
            std::uint32_t i = j == 0 ? i0 : static_cast<std::uint32_t>(std::clamp<long>(long{i0} + near(rng), 0, vertex_count - 1));
            if (pick(rng) < 8) i = any(rng);
            if (pick(rng) == 0) i = vertex_count + static_cast<std::uint32_t>(pick(rng));  // past the arrays
            scene.indices.push_back(i);
        }
        scene.provoking.push_back(pick(rng) == 0 ? vertex_count + 3 : any(rng));
    }

    RenderOptions options;
    int checked = 0;
    for (int variant = 0; variant < 6; ++variant) {
        RenderState s = st;
        s.cull = variant >= 2 && variant <= 4;
        s.cull_mode = variant == 2 ? CullMode::back : variant == 3 ? CullMode::front : CullMode::front_and_back;
        s.front_face = variant % 2 == 0 ? FrontFace::ccw : FrontFace::cw;
        if (variant == 5) s.viewport = {-40, 25, 200, 120};  // a viewport that the framebuffer clips
        scene.states.assign(1, s);
        scene.batches.assign(1, DrawBatch{0, 3, static_cast<std::uint32_t>(scene.indices.size() - 3), 1, 1});
        BatchPlan lanes_plan;
        REQUIRE(plan_batch(scene, scene.batches[0], options, lanes_plan));
        REQUIRE(lanes_plan.kernels == SimdKernels::avx512);

        FrameArrays arrays;
        arrays.post.resize(vertex_count);
        arrays.lit[0].resize(vertex_count);
        arrays.lit[1].resize(vertex_count);
        arrays.needed = std::make_unique<std::atomic<std::uint8_t>[]>(vertex_count);
        arrays.needed_size = vertex_count;
        lanes_plan.vertex_stage(lanes_plan, scene, arrays, 0, static_cast<std::uint32_t>(vertex_count));
        // Window positions no vertex stage makes, that the lanes must leave
        // to the one-at-a-time classification: far beyond the guard band,
        // snapped to the ends of int, not finite.
        int odd = 0;
        for (std::size_t v = 0; v < vertex_count; ++v) {
            PostVertex& pv = arrays.post[v];
            if (pv.outcode != 0 || pick(rng) >= 2) continue;
            ++odd;
            if (pick(rng) < 16) pv.X = std::numeric_limits<std::int32_t>::min();
            else if (pick(rng) < 32) pv.Y = (1 << 29) + pick(rng);
            else if (pick(rng) < 48) pv.x = std::numeric_limits<float>::quiet_NaN();
            else pv.X = -(1 << 29) - 1;
        }

        BatchPlan one_plan = lanes_plan;
        one_plan.kernels = SimdKernels::sse2;
        const int band_count = (scene.height + (1 << band_shift) - 1) >> band_shift;
        const std::uint32_t count = scene.batches[0].index_count / 3;
        std::vector<std::uint32_t> cuts{0};
        std::uniform_int_distribution<std::uint32_t> piece(1, 40);
        while (cuts.back() < count) cuts.push_back(std::min(count, cuts.back() + piece(rng)));

        const Binned one = bin_all(one_plan, scene, arrays, band_count, cuts);
        const Binned lanes = bin_all(lanes_plan, scene, arrays, band_count, cuts);
        REQUIRE(one.bins.size() == lanes.bins.size());
        std::size_t entries = 0, clipped_entries = 0, back_entries = 0;
        for (std::size_t b = 0; b < one.bins.size(); ++b) {
            REQUIRE(one.bins[b].size() == lanes.bins[b].size());
            // (An empty bin's data() may be null, which memcmp must not get.)
            if (!one.bins[b].empty())
                CHECK(std::memcmp(one.bins[b].data(), lanes.bins[b].data(),
                                  one.bins[b].size() * sizeof(BinnedTriangle)) == 0);
            entries += one.bins[b].size();
            for (const BinnedTriangle& bt : one.bins[b]) {
                clipped_entries += (bt.flags & BinnedTriangle::clipped) != 0;
                back_entries += (bt.flags & BinnedTriangle::back) != 0;
            }
        }
        CHECK(one.needed == lanes.needed);
        CHECK(one.clipped == lanes.clipped);
        std::printf("[bin_stage] variant %d: %zu entries (%zu clipped, %zu back-facing) of %u triangles, "
                    "%llu to clip, %d odd vertices\n",
                    variant, entries, clipped_entries, back_entries, count,
                    static_cast<unsigned long long>(one.clipped), odd);
        // The case must exercise what it claims: bins with entries (none
        // when both faces are culled), both faces, clipping, odd vertices.
        CHECK(odd > 20);
        if (variant == 4) {
            CHECK(entries == 0);
        } else {
            CHECK(entries > 1000);
            CHECK(clipped_entries > 50);
            if (variant != 2) CHECK(back_entries > 100);  // variant 2 culls the back faces
        }
        ++checked;
    }
    CHECK(checked == 6);
}
