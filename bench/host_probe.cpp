#include "bench/host_probe.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace glim::bench {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Where each chain starts and leaves its result, so that none is left out.
volatile std::uint64_t chain_result = 1;

/// Nanoseconds per step of a chain in which every step waits on the one
/// before (a 64-bit multiply and an add: the core's arithmetic latency).
double alu_chain_ns() {
    constexpr long steps = 2'000'000;
    std::uint64_t a = chain_result | 1, b = 0x9e3779b97f4a7c15u;
    const auto t0 = Clock::now();
    for (long i = 0; i < steps; ++i) {
        a = a * 6364136223846793005u + b;
        b ^= a >> 29;
    }
    const double s = seconds_since(t0);
    chain_result = a ^ b;
    return s * 1e9 / steps;
}

#if defined(__x86_64__)
/// Nanoseconds per 16-pixel group of the deferred walk's memory pattern:
/// load 16 depths, compare, store the passing depths and ids under the mask.
/// n depths and n ids (8 KB each, so that every access hits L1), the ids a
/// multiple of 4 KB from the depths, as the frame's planes are (each starts
/// on a huge page): a pixel's id and depth then share their low 12 address
/// bits, and no load of the next group seems to the CPU to wait on a store.
[[gnu::target("avx512f")]] double store_loop_ns(float* depth, std::uint32_t* ids, std::size_t n) {
    constexpr int passes = 400;
    __m512 z = _mm512_set1_ps(0.75f);
    const auto t0 = Clock::now();
    for (int p = 0; p < passes; ++p) {
        // Each pass a little nearer, so that every lane passes and stores.
        z = _mm512_sub_ps(z, _mm512_set1_ps(1.0f / 4096.0f));
        const __m512i id = _mm512_set1_epi32(p);
        for (std::size_t i = 0; i < n; i += 16) {
            const __m512 stored = _mm512_loadu_ps(depth + i);
            const __mmask16 pass = _mm512_cmp_ps_mask(z, stored, _CMP_LT_OQ);
            _mm512_mask_storeu_ps(depth + i, pass, z);
            _mm512_mask_storeu_epi32(ids + i, pass, id);
        }
    }
    const double s = seconds_since(t0);
    return s * 1e9 / (static_cast<double>(passes) * static_cast<double>(n / 16));
}
#endif

}  // namespace

HostProbe probe_host() {
    HostProbe probe;
    double alu = 1e30;
    for (int k = 0; k < 7; ++k) alu = std::min(alu, alu_chain_ns());
    probe.alu_ns = alu;
#if defined(__x86_64__)
    if (__builtin_cpu_supports("avx512f")) {
        constexpr std::size_t n = 2048;
        std::vector<float> depth(n, 1.0f);
        std::vector<std::uint32_t> id_storage(n + 1024, 0);
        // The first id 0 mod 4 KB from the first depth (both 4-byte aligned).
        const auto gap = (reinterpret_cast<std::uintptr_t>(depth.data()) -
                          reinterpret_cast<std::uintptr_t>(id_storage.data())) % 4096;
        std::uint32_t* ids = id_storage.data() + gap / sizeof(std::uint32_t);
        double store = 1e30;
        for (int k = 0; k < 7; ++k) {
            std::fill(depth.begin(), depth.end(), 1.0f);
            store = std::min(store, store_loop_ns(depth.data(), ids, n));
        }
        probe.store_ns = store;
        probe.available = true;
    }
#endif
    return probe;
}

}  // namespace glim::bench
