// Shading W pixels of a row at once, for the two lane rasterizers: the
// bounding-box one for small triangles (raster_small.hpp) and the span one
// below for larger triangles. Each lane computes exactly what
// raster_triangle computes for its pixel, so the image is the same.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "renderer/raster.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

/// W consecutive 4-byte values (floats, ids, RGBA8) of a row at `p`; `fits` says all W lie in the
/// row, otherwise only lanes set in `mask` are read (the rest are 0) and
/// written, so nothing outside the framebuffer row is touched.
template <class V, class T>
inline V load_lanes(const T* p, bool fits, decltype(V{} == V{}) mask) {
    V v{};
    if (fits) {
        std::memcpy(&v, static_cast<const void*>(p), sizeof v);
    } else {
        for (int k = 0; k < static_cast<int>(sizeof(V) / 4); ++k)
            if (mask[k]) std::memcpy(reinterpret_cast<char*>(&v) + 4 * k, static_cast<const void*>(p + k), 4);
    }
    return v;
}
template <class V, class T>
inline void store_lanes(T* p, V v, bool fits, decltype(V{} == V{}) mask) {
    if (fits) {
        std::memcpy(static_cast<void*>(p), &v, sizeof v);
    } else {
        for (int k = 0; k < static_cast<int>(sizeof(V) / 4); ++k)
            if (mask[k]) std::memcpy(static_cast<void*>(p + k), reinterpret_cast<const char*>(&v) + 4 * k, 4);
    }
}

/// The per-triangle constants of lane shading and the group step: depth
/// test, then the colour (or, deferred, the triangle's id) of W pixels.
/// Shader provides, besides what raster_triangle needs,
///   template <int W> simd::U<W> shade_lanes(const simd::F<W>* varyings) const;  // packed RGBA8
template <class Shader, bool DepthTest, int W>
class LaneShading {
public:
    static constexpr int N = Shader::varyings;
    using F = simd::F<W>;
    using I = simd::I<W>;
    using U = simd::U<W>;

    LaneShading(const TriSetup<N>& t, const Shader& shader, const RasterTarget& target)
        : t_(t), shader_(shader), target_(target), depth_func_(target.ops.depth_func),
          depth_write_(target.ops.depth_write), z_dx_(t.z.dx), x0_(t.x0), oow_dx_(N > 0 ? t.oow.dx : 0.0f) {
        static_assert(sizeof(RGBA8) == 4 && std::endian::native == std::endian::little);  // packed as r | g << 8 | ...
        for (int k = 0; k < N; ++k) var_dx_[k] = t.var[k].dx;
    }

    /// Pixels gx + k of the row for the lanes set in `pass` (covered).
    void group(const RowStart<N>& rs, int gx, I pass) {
        if constexpr (requires { Shader::per_fragment; }) {
            group_fragments(rs, gx, pass);
            return;
        }
        constexpr unsigned all_lanes = (1u << W) - 1;
        const I x = simd::lane_index<W>() + gx;
        unsigned lanes = simd::sign_bits<W>(pass);
        fragments += static_cast<std::uint64_t>(std::popcount(lanes));
        const bool fits = gx + W <= target_.width;
        const F xr = simd::to_float<W>(x) - x0_;
        if constexpr (DepthTest) {
            const F z = depth_at(rs, xr);
            const F stored = load_lanes<F>(rs.depth + gx, fits, pass);
            pass &= depth_passes_lanes<W>(depth_func_, z, stored);
            lanes = simd::sign_bits<W>(pass);
            if (lanes == 0) return;
            if (depth_write_) store_lanes<F>(rs.depth + gx, simd::select<W>(pass, z, stored), fits, pass);
        }
        shaded += static_cast<std::uint64_t>(std::popcount(lanes));
        // Inside a triangle every lane passes: the stores need no blend with
        // what the buffer held.
        const bool whole = fits && lanes == all_lanes;
        if constexpr (Shader::deferred) {
            if (deferred_index_ == no_deferred) deferred_index_ = push_deferred(*target_.deferred, shader_, t_);
            store_passing(rs.ids + gx, U{} + deferred_index_, pass, whole, fits);
        } else {
            if (rs.ids) store_passing(rs.ids + gx, U{} + no_deferred, pass, whole, fits);
            U rgba;
            if constexpr (N == 0) {
                rgba = shader_.template shade_lanes<W>(nullptr);
            } else {
                // Perspective-correct, as raster_triangle: var/w and 1/w
                // linear in window space, then divided.
                const F w = simd::reciprocal_or_zero<W>(rs.oow + oow_dx_ * xr);
                F v[N];
                for (int k = 0; k < N; ++k) v[k] = (rs.var[k] + var_dx_[k] * xr) * w;
                rgba = shader_.template shade_lanes<W>(v);
            }
            store_passing(rs.color + gx, rgba, pass, whole, fits);
        }
    }

    /// group() for the fragment path's shaders (fragment_raster.hpp): the
    /// colour first, as the alpha test reads it, then the depth test, then
    /// blending and the colour mask with what the buffer holds
    /// (fragment_ops.hpp's order; lanes_serve says which batches may).
    void group_fragments(const RowStart<N>& rs, int gx, I pass) {
        const FragmentProgram& p = target_.ops.program;
        const I x = simd::lane_index<W>() + gx;
        fragments += static_cast<std::uint64_t>(std::popcount(simd::sign_bits<W>(pass)));
        const bool fits = gx + W <= target_.width;
        const F xr = simd::to_float<W>(x) - x0_;
        const auto shade = [&] {
            const F w = simd::reciprocal_or_zero<W>(rs.oow + oow_dx_ * xr);
            F v[N];
            for (int k = 0; k < N; ++k) v[k] = (rs.var[k] + var_dx_[k] * xr) * w;
            return shader_.template shade_lanes<W>(v);
        };
        // Without the alpha test, fragments the depth test rejects need no colour.
        U rgba{};
        if (p.alpha_test) {
            rgba = shade();
            const I all = simd::lane_index<W>() == simd::lane_index<W>();
            pass &= depth_compare<U, I>(p.alpha_func, rgba >> 24, U{} + p.alpha_ref, all, ~all);
        }
        if constexpr (DepthTest) {
            const F z = depth_at(rs, xr);
            const F stored = load_lanes<F>(rs.depth + gx, fits, pass);
            pass &= depth_passes_lanes<W>(depth_func_, z, stored);
            if (depth_write_) store_lanes<F>(rs.depth + gx, simd::select<W>(pass, z, stored), fits, pass);
        }
        const unsigned lanes = simd::sign_bits<W>(pass);
        if (lanes == 0) return;
        if (!p.alpha_test) rgba = shade();
        shaded += static_cast<std::uint64_t>(std::popcount(lanes));
        const bool whole = fits && lanes == (1u << W) - 1;
        if (rs.ids) store_passing(rs.ids + gx, U{} + no_deferred, pass, whole, fits);
        if (p.reads_color()) {
            const U dst = load_lanes<U>(rs.color + gx, fits, pass);
            if (p.blend) rgba = blend_lanes<W>(p, rgba, dst);
            const std::uint32_t keep = color_mask_bits(p.color_mask);
            rgba = (rgba & keep) | (dst & ~keep);
        }
        store_passing(rs.color + gx, rgba, pass, whole, fits);
    }

    /// Deferred shading of the span x_lo .. x_hi of a row: W pixels at a
    /// time with no branch per group (what a layer of overdraw costs is this
    /// loop). A group that reaches past the span but not past the row
    /// rewrites its outside pixels with what they held: rows belong to one
    /// worker. Groups past the row's end go through group().
    void deferred_span(const RowStart<N>& rs, int x_lo, int x_hi) {
        static_assert(Shader::deferred);
        // The record is made before a fragment is known to pass; finish()
        // drops it again if none did.
        if (deferred_index_ == no_deferred) deferred_index_ = push_deferred(*target_.deferred, shader_, t_);
        const int last = std::min(x_hi, target_.width - W);  // last group start inside the row
        int gx = x_lo;
        if (gx <= last) {
            if constexpr (!DepthTest) {
                gx = blend_groups<DepthFunc::always>(rs, gx, last, x_hi);
            } else {
                gx = with_depth_func(depth_func_, [&](auto func) {
                    return blend_groups<decltype(func)::value>(rs, gx, last, x_hi);
                });
            }
            fragments += static_cast<std::uint64_t>(std::min(gx, x_hi + 1) - x_lo);
        }
        const I lane = simd::lane_index<W>();
        for (; gx <= x_hi; gx += W) group(rs, gx, lane <= x_hi - gx);
    }

    /// Adds the triangle's counts and drops a deferred record no fragment uses.
    void finish(RasterCounters& counters) {
        for (int k = 0; k < W; ++k) shaded += static_cast<std::uint64_t>(-static_cast<std::int64_t>(passed_[k]));
        counters.fragments += fragments;
        counters.shaded += shaded;
        if constexpr (Shader::deferred) {
            if (deferred_index_ != no_deferred && shaded == 0) target_.deferred->truncate(deferred_index_);
        }
    }

    std::uint64_t fragments = 0, shaded = 0;

private:
    /// The window depth at offsets xr from the plane's reference, clamped
    /// to [0, 1] as raster_triangle clamps it (NaN becomes 0).
    F depth_at(const RowStart<N>& rs, F xr) const {
        const F z = rs.z + z_dx_ * xr;
        return simd::select<W>(z > 0.0f, simd::select<W>(z < 1.0f, z, simd::splat<W>(1.0f)), simd::splat<W>(0.0f));
    }

    /// v into the W values at p for the lanes set in `pass`: a plain store
    /// when every lane passes inside the row (`whole`), else blended with
    /// what p holds.
    template <class V, class T>
    static void store_passing(T* p, V v, I pass, bool whole, bool fits) {
        if (whole) std::memcpy(static_cast<void*>(p), &v, sizeof v);
        else store_lanes<V>(p, simd::select<W>(pass, v, load_lanes<V>(p, fits, pass)), fits, pass);
    }

    template <DepthFunc Func>
    int blend_groups(const RowStart<N>& rs, int gx, int last, int x_hi) {
        const U id = U{} + deferred_index_;
        const I lane = simd::lane_index<W>();
        for (; gx <= last; gx += W) {
            I pass = lane <= x_hi - gx;
            if constexpr (DepthTest) {
                const F z = depth_at(rs, simd::to_float<W>(lane + gx) - x0_);
                F stored;
                std::memcpy(&stored, rs.depth + gx, sizeof stored);
                pass &= depth_passes_lanes<Func, W>(z, stored);
                if (depth_write_) {
                    const F written = simd::select<W>(pass, z, stored);
                    std::memcpy(rs.depth + gx, &written, sizeof written);
                }
            }
            U ids;
            std::memcpy(&ids, rs.ids + gx, sizeof ids);
            ids = simd::select<W>(pass, id, ids);
            std::memcpy(rs.ids + gx, &ids, sizeof ids);
            passed_ += pass;
        }
        return gx;
    }

    const TriSetup<N>& t_;
    const Shader& shader_;
    const RasterTarget& target_;
    // Copies, not references: colour stores are byte stores, which may
    // alias anything, so values read through a reference would be reloaded
    // per group.
    DepthFunc depth_func_;
    bool depth_write_;
    float z_dx_, x0_, oow_dx_;
    float var_dx_[N > 0 ? N : 1];
    std::uint32_t deferred_index_ = no_deferred;
    I passed_{};  // -1 per fragment blend_groups passed
};

/// Rasterizes the rows of `t` in `band`: the exact spans of
/// raster_triangle's edge walk, shaded W pixels at a time. Wider triangles
/// take this path: a span has no uncovered pixels to test, while the
/// bounding box of a triangle is at least half empty.
template <class Shader, bool DepthTest, int W>
void raster_span_triangle(const TriSetup<Shader::varyings>& t, const Shader& shader, const RasterTarget& target,
                          const RowBand& band, RasterCounters& counters) {
    LaneShading<Shader, DepthTest, W> lanes(t, shader, target);
    const simd::I<W> lane = simd::lane_index<W>();
    for_each_span(t, band, [&](int row, int x_lo, int x_hi) {
        const RowStart<Shader::varyings> rs = start_row<Shader::varyings, !Shader::deferred>(t, target, row);
        if constexpr (Shader::deferred) {
            lanes.deferred_span(rs, x_lo, x_hi);
        } else {
            for (int gx = x_lo; gx <= x_hi; gx += W) lanes.group(rs, gx, lane <= x_hi - gx);
        }
    });
    lanes.finish(counters);
}

}  // namespace glim::render
