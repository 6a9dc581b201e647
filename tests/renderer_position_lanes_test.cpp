// The vertex stage's positions 16 at a time (position_lanes) against one at
// a time: every byte of every PostVertex the same, for positions inside and
// outside the view volume, on the eye plane, with w tiny, zero or negative,
// huge, infinite or NaN, and for ranges of any length and start.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "renderer/batch_plan.hpp"
#include "renderer/position_lanes.hpp"
#include "renderer/render.hpp"
#include "tests/skip.hpp"

using namespace glim::render;

TEST_CASE("position_lanes computes the vertex stage's positions bit for bit", "[renderer][vertex]") {
    if (usable_kernels(SimdKernels::best) != SimdKernels::avx512) {
        GLIM_SKIP("the 16-lane vertex positions need AVX-512, which this CPU lacks");
    }
    std::mt19937 rng(20261218);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    std::uniform_int_distribution<int> pick(0, 99);
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();

    Scene scene;
    scene.width = 301;
    scene.height = 203;
    const std::size_t vertex_count = 5000;
    for (std::size_t v = 0; v < vertex_count; ++v) {
        glm::vec4 p(unit(rng) * 4.0f, unit(rng) * 3.0f, -4.0f + unit(rng) * 4.5f, 1.0f);
        const int odd = pick(rng);
        if (odd == 0) p.x = inf;
        if (odd == 1) p.y = -inf;
        if (odd == 2) p.z = nan;
        if (odd == 3) p.w = 0.0f;
        if (odd == 4) p.w = -0.5f;
        if (odd == 5) p = glm::vec4(0.0f, 0.0f, 0.0f, 1e-40f);  // w denormal: 1/w is infinite
        if (odd == 6) p.x = 1e30f;
        if (odd == 7) p.z = 0.0f;  // on the eye plane
        if (odd == 8) p = glm::vec4(unit(rng) * 1e-3f, unit(rng) * 1e-3f, -0.5f, 1.0f);  // at the near plane
        scene.vertices.position_eye.push_back(p);
        scene.vertices.normal_eye.push_back(glm::vec3(0, 0, 1));
        scene.vertices.color.push_back(glm::vec4(unit(rng), 0.5f, 2.0f, 1.0f));
    }
    for (std::uint32_t v = 0; v + 2 < vertex_count; v += 3)
        for (std::uint32_t j = 0; j < 3; ++j) scene.indices.push_back(v + j);
    scene.batches.push_back(DrawBatch{0, 0, static_cast<std::uint32_t>(scene.indices.size()), 1, 1});

    // Projections as GL makes them, and a dense matrix (glLoadMatrix may
    // give any), whose products all round: their order must be GLM's.
    glm::mat4 dense;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) dense[c][r] = unit(rng) * (r == 3 ? 0.3f : 1.0f) + (c == r ? 1.3f : 0.0f);
    const glm::mat4 projections[4] = {
        glm::perspective(0.9f, 301.0f / 203.0f, 0.5f, 40.0f), glm::ortho(-3.0f, 3.0f, -2.0f, 2.0f, -1.0f, 6.0f),
        glm::frustum(-0.3f, 0.5f, -0.2f, 0.4f, 0.25f, 9.0f) * glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0.27f, 0.53f, 0.8f)),
        dense};
    int inside = 0, clipped = 0, eye_plane = 0, compared = 0;
    for (const glm::mat4& projection : projections) {
        RenderState st;
        st.viewport = {-7, 11, 290, 180};
        st.depth_near = 0.2f;
        st.depth_far = 0.9f;
        st.clip_from_eye = projection;
        scene.states.assign(1, st);
        BatchPlan plan;
        REQUIRE(plan_batch(scene, scene.batches[0], RenderOptions{}, plan));
        REQUIRE(plan.kernels == SimdKernels::avx512);
        BatchPlan one_plan = plan;
        one_plan.kernels = SimdKernels::sse2;

        // Both start from the same bytes: fields the stage leaves alone must stay so.
        auto run = [&](const BatchPlan& p, const std::vector<std::uint32_t>& cuts) {
            FrameArrays arrays;
            arrays.post.resize(vertex_count);
            std::memset(static_cast<void*>(arrays.post.data()), 0x5a, vertex_count * sizeof(PostVertex));
            arrays.lit[0].resize(vertex_count);
            arrays.lit[1].resize(vertex_count);
            for (std::size_t k = 0; k + 1 < cuts.size(); ++k) p.vertex_stage(p, scene, arrays, cuts[k], cuts[k + 1]);
            return std::vector<PostVertex>(arrays.post.begin(), arrays.post.end());
        };
        std::vector<std::uint32_t> cuts{0};
        std::uniform_int_distribution<std::uint32_t> piece(1, 37);
        while (cuts.back() < vertex_count)
            cuts.push_back(std::min<std::uint32_t>(static_cast<std::uint32_t>(vertex_count), cuts.back() + piece(rng)));
        const std::vector<PostVertex> one = run(one_plan, cuts), lanes = run(plan, cuts);
        for (std::size_t v = 0; v < vertex_count; ++v) {
            INFO("vertex " << v);
            CHECK(std::memcmp(&one[v], &lanes[v], sizeof(PostVertex)) == 0);
            inside += one[v].outcode == 0;
            clipped += one[v].outcode != 0;
            eye_plane += (one[v].outcode & (1u << 6)) != 0;
            ++compared;
        }
    }
    std::printf("[position_lanes] %d vertices: %d inside the guard band, %d outside a plane (%d with w <= 0)\n",
                compared, inside, clipped, eye_plane);
    CHECK(inside > 3000);
    CHECK(clipped > 1000);
    CHECK(eye_plane > 100);
}
