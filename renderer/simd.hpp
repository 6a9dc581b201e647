// Lanes of floats for code written once and run on 1, 4, 8 or 16 values at
// a time (GCC vector extensions: 4 lanes fill an SSE2 register of baseline
// x86-64, 8 an AVX register inside functions compiled for AVX2, 16 a ZMM
// register inside functions compiled for AVX-512; wider than the target's
// registers, GCC would split comparisons into scalar code). Every operation is the IEEE operation of
// the scalar code, lane by lane: + - * / and sqrt are correctly rounded and
// nothing is fused or reordered, so 8 lanes give bit for bit what 1 lane
// gives. A branch of scalar code becomes a select on a mask.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

/// Kernel entry points inline their whole call tree (flatten), so that an
/// AVX2 entry point compiles all of it for AVX2 with 8-lane registers and no
/// vector crosses a call between AVX2 and baseline code (their ABIs differ).
/// Sanitizer builds (GLIM_NO_FLATTEN) leave inlining to the compiler, since
/// with both GCC spent over 25 minutes on renderer/stages.cpp, and so compile
/// the 8-lane entry points for the baseline too: the same code and memory
/// accesses, the same bits, only slower.
/// Off x86 there is no AVX2: the 8-lane entry points are baseline code that
/// cpu_has_avx2() never selects.
#if defined(GLIM_NO_FLATTEN)
#define GLIM_FLATTEN
#else
#define GLIM_FLATTEN gnu::flatten
#endif
/// AVX-512 entry points run the latency-bound lighting with 16 lanes: a
/// chain of square roots and divisions takes as long on 16 lanes as on 8.
#if defined(GLIM_NO_FLATTEN) || !(defined(__x86_64__) || defined(__i386__))
#define GLIM_TARGET_AVX2
#define GLIM_TARGET_AVX512
#else
#define GLIM_TARGET_AVX2 gnu::target("avx2")
#define GLIM_TARGET_AVX512 gnu::target("avx512f,avx512dq,avx512bw,avx512vl")
#endif
/// Code written with AVX-512 intrinsics (the deferred walk and its set-up)
/// needs their target in every build, sanitizer builds included, and is run
/// only where usable_kernels() found AVX-512.
#if defined(__x86_64__) || defined(__i386__)
#define GLIM_AVX512_INTRINSICS gnu::target("avx512f,avx512dq,avx512bw,avx512vl")
#endif

namespace glim::render::simd {

/// W lanes of 4-byte floats, signed and unsigned integers (W = 1, 4, 8, 16).
template <int W>
struct Lanes {
    typedef float F __attribute__((vector_size(4 * W)));
    typedef std::int32_t I __attribute__((vector_size(4 * W)));
    typedef std::uint32_t U __attribute__((vector_size(4 * W)));
};

template <int W>
using F = typename Lanes<W>::F;
template <int W>
using I = typename Lanes<W>::I;  // masks: all bits set (true) or clear (false)
template <int W>
using U = typename Lanes<W>::U;

template <int W>
inline F<W> splat(float v) {
    return F<W>{} + v;
}

/// m ? a : b, lane by lane, on the bits.
template <int W>
inline F<W> select(I<W> m, F<W> a, F<W> b) {
    return reinterpret_cast<F<W>>((reinterpret_cast<I<W>>(a) & m) | (reinterpret_cast<I<W>>(b) & ~m));
}

template <int W>
inline U<W> select(I<W> m, U<W> a, U<W> b) {
    const U<W> um = reinterpret_cast<U<W>>(m);
    return (a & um) | (b & ~um);
}

/// 0, 1, ..., W - 1.
template <int W>
inline I<W> lane_index() {
    I<W> r;
    for (int k = 0; k < W; ++k) r[k] = k;
    return r;
}

/// Sign bits of the lanes (movmskps per 4 lanes), bit k for lane k.
template <int W>
inline unsigned sign_bits(I<W> m) {
#if defined(__SSE2__)
    if constexpr (W % 4 == 0) {
        unsigned bits = 0;
        for (int k = 0; k < W; k += 4) {
            __m128 q;
            std::memcpy(&q, reinterpret_cast<const std::int32_t*>(&m) + k, sizeof q);
            bits |= static_cast<unsigned>(_mm_movemask_ps(q)) << k;
        }
        return bits;
    }
#endif
    unsigned bits = 0;
    for (int k = 0; k < W; ++k) bits |= (m[k] < 0 ? 1u : 0u) << k;
    return bits;
}

template <int W>
inline bool any(I<W> m) {
    if constexpr (W == 16) {
        // One movemask of the OR of the four quarters instead of four.
        I<4> q[4];
        std::memcpy(&q, &m, sizeof q);
        return sign_bits<4>((q[0] | q[1]) | (q[2] | q[3])) != 0;
    }
    return sign_bits<W>(m) != 0;
}

/// Lanes set in a mask.
template <int W>
inline int count(I<W> m) {
    return __builtin_popcount(sign_bits<W>(m));
}

/// sqrtps on each group of 4 lanes: SSE2 is baseline x86-64, and inlined
/// into an AVX2 function it still is the same correctly rounded sqrt. 16
/// lanes are only compiled for AVX-512 (or for the baseline without
/// flatten), where the per-lane loop below becomes one vsqrtps (the renderer
/// builds with -fno-math-errno, so sqrtf has no side effect to keep).
template <int W>
inline F<W> sqrt(F<W> v) {
    F<W> r;
#if defined(__SSE2__)
    if constexpr (W % 4 == 0 && W <= 8) {
        for (int k = 0; k < W; k += 4) {
            __m128 q;
            std::memcpy(&q, reinterpret_cast<const float*>(&v) + k, sizeof q);
            q = _mm_sqrt_ps(q);
            std::memcpy(reinterpret_cast<float*>(&r) + k, &q, sizeof q);
        }
        return r;
    }
#endif
    for (int k = 0; k < W; ++k) r[k] = __builtin_sqrtf(v[k]);
    return r;
}

/// 1 / v where v > 0, else 0: perspective correction's w from 1/w, never inf
/// or NaN (the division only sees positive lanes).
template <int W>
inline F<W> reciprocal_or_zero(F<W> v) {
    const I<W> positive = v > 0.0f;
    return select<W>(positive, 1.0f / select<W>(positive, v, splat<W>(1.0f)), splat<W>(0.0f));
}

/// Float to int, truncating toward zero (cvttps2dq).
template <int W>
inline I<W> to_int(F<W> v) {
    return __builtin_convertvector(v, I<W>);
}
template <int W>
inline F<W> to_float(I<W> v) {
    return __builtin_convertvector(v, F<W>);
}


/// Three lanes-wide components (a point, a normal, an rgb colour).
template <int W>
struct Vec3 {
    F<W> x, y, z;
};

template <int W>
inline Vec3<W> splat3(float x, float y, float z) {
    return {splat<W>(x), splat<W>(y), splat<W>(z)};
}
template <int W>
inline Vec3<W> operator+(const Vec3<W>& a, const Vec3<W>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <int W>
inline Vec3<W> operator-(const Vec3<W>& a, const Vec3<W>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <int W>
inline Vec3<W> operator-(const Vec3<W>& a) {
    return {-a.x, -a.y, -a.z};
}
template <int W>
inline Vec3<W> operator*(const Vec3<W>& a, const Vec3<W>& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
template <int W>
inline Vec3<W> operator*(F<W> s, const Vec3<W>& a) {
    return {s * a.x, s * a.y, s * a.z};
}
template <int W>
inline Vec3<W> operator*(const Vec3<W>& a, F<W> s) {
    return {a.x * s, a.y * s, a.z * s};
}
/// GLM's dot: (x + y) + z of the products.
template <int W>
inline F<W> dot(const Vec3<W>& a, const Vec3<W>& b) {
    return (a.x * b.x + a.y * b.y) + a.z * b.z;
}
template <int W>
inline Vec3<W> select(I<W> m, const Vec3<W>& a, const Vec3<W>& b) {
    return {select<W>(m, a.x, b.x), select<W>(m, a.y, b.y), select<W>(m, a.z, b.z)};
}

}  // namespace glim::render::simd
