// Scanline rasterization (llvmpipe's "rast" role): walks the edges that setup
// computed, row by row, and shades each span. The shader is a template
// parameter: no virtual call per pixel.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>

#include "renderer/framebuffer.hpp"
#include "renderer/scene.hpp"
#include "renderer/setup.hpp"
#include "renderer/simd.hpp"

namespace glim::render {

/// Rows are grouped in bands of 2^band_shift scanlines; band k belongs to
/// worker k % workers, which clears, draws and resolves it. The worker walks
/// the triangles of a band in order and touches only the band's rows, so
/// each pixel sees the same operations in the same order for any worker
/// count: the image is bit-identical.
/// 32-row bands: most small triangles fall in one band (set up once), a band
/// of a 1920-pixel row (colour, depth, deferred ids) stays in a core's L2
/// cache, and 1080 rows still give 34 bands to balance.
inline constexpr int band_shift = 5;

/// The rows [begin, end) one pass of a stage works on: a band, or every row.
struct RowBand {
    int begin = 0, end = 1 << 30;

    static RowBand of(int band) { return {band << band_shift, (band + 1) << band_shift}; }
    /// Whether rows [lo, hi] include one of the band's.
    bool touches(int lo, int hi) const { return lo <= hi && lo < end && hi >= begin; }
};

/// Deferred Phong shading: a Phong fragment that passes the depth test only
/// records which triangle it belongs to; the lighting runs once per pixel at
/// resolve time, for the fragment that is still visible. The triangle's
/// record gives the planes needed to re-interpolate its varyings at any
/// pixel, with the same arithmetic as immediate shading.
inline constexpr std::uint32_t no_deferred = 0xffffffffu;

/// Resolve walks each row in spans of deferred_group pixels (the widest
/// lighting's lanes). A span's deferred ids are read straight from the id
/// plane, so its lanes are consecutive pixels and need no gathering (a
/// partial span at a row's end is copied and padded with no_deferred, since
/// the next row may belong to another worker).
inline constexpr int deferred_group = 16;
/// Shades the span's pixels x + k (bit k of `lanes`, ids[k] their records in
/// `records`) whose triangles light like the first one's: the same shade
/// function, lighting context and face. Writes color[k] for them and returns
/// the lanes left for another call.
/// The shade function may complete records it reads (see DeferredVertices).
using DeferredShadeFn = unsigned (*)(std::byte* records, const std::uint32_t* ids, unsigned lanes, int x, int y,
                                     RGBA8* color);

/// What every deferred record starts with; the shader's planes follow.
struct DeferredHeader {
    DeferredShadeFn shade;
    const void* shader_data;  // the batch's plan
    float x0, y0;             // plane reference
    std::uint16_t face;
    std::uint16_t planes_pending;  // 1: the record holds DeferredVertices, not yet oow and its planes
    Plane oow;
};
/// A triangle's record with its N varying planes. Sized by the shader (a
/// Phong triangle without colour material takes 112 bytes, not the 160 of
/// the widest), since most triangles of a frame write one and resolve reads
/// it back: a tenth of the frame's memory traffic.
template <int N>
struct DeferredRecord {
    DeferredHeader header;
    Plane var[N > 0 ? N : 1];
};

/// What the record of a triangle that needed no clipping holds where its
/// planes go, until resolve first reads it: its scene vertices and their
/// window positions and 1 / w. The varyings' planes cost more to set up
/// than the triangle's coverage and depth, and under overdraw most
/// records are never read (the 8 layers of the overdraw benchmark read
/// one in eight), so they are computed only for records still visible.
/// Records are per worker and per band, and the worker that rasterizes a
/// band also resolves it, so completing a record in place needs no lock.
struct DeferredVertices {
    std::uint32_t index[3];
    float x[3], y[3], oow[3];
};

/// Objects that each worker writes (its draw context, its records, its bins)
/// start a cache line apart: two workers writing one line slowed frames by
/// up to 40%, depending on where the heap happened to put them.
inline constexpr std::size_t cache_line = 64;

/// Writes at `record` (a DeferredRecord of any N) the header of a
/// triangle that needed no clipping, as PhongShader::defer writes it: the
/// shading of `prototype` (its shade, shader_data and face), the plane
/// reference x0, y0, and that its vertices (DeferredVertices, where the
/// planes go) wait for resolve to complete them. Fields are stored straight
/// into the record: a header built aside and copied is read back wider
/// than it was written, which stalls each record on a failed store
/// forwarding.
inline void write_vertices_header(std::byte* record, const DeferredHeader& prototype, float x0, float y0) {
    static_assert(offsetof(DeferredRecord<1>, var) == sizeof(DeferredHeader) &&
                  offsetof(DeferredRecord<10>, var) == sizeof(DeferredHeader));
    const std::uint16_t pending = 1;
    std::memcpy(record, &prototype, sizeof prototype);
    std::memcpy(record + offsetof(DeferredHeader, x0), &x0, sizeof x0);
    std::memcpy(record + offsetof(DeferredHeader, y0), &y0, sizeof y0);
    std::memcpy(record + offsetof(DeferredHeader, planes_pending), &pending, sizeof pending);
}

/// One worker's deferred records, back to back. A record's id is its offset
/// in 8-byte units, so records of different sizes share the arena and the
/// id plane.
class alignas(cache_line) DeferredArena {
public:
    static constexpr std::size_t unit = 8;

    bool empty() const { return size_ == 0; }
    std::size_t bytes() const { return size_; }
    void clear() { size_ = 0; }
    const std::byte* data() const { return data_.get(); }
    std::byte* data() { return data_.get(); }
    /// The id the next record will get.
    std::uint32_t next_id() const { return static_cast<std::uint32_t>(size_ / unit); }
    /// Drops the records from id on (the last ones pushed).
    void truncate(std::uint32_t id) { size_ = static_cast<std::size_t>(id) * unit; }

    /// A new record, left unset for the caller to fill; `id` receives its id.
    template <class Record>
    Record& push(std::uint32_t& id) {
        static_assert(sizeof(Record) % unit == 0 && alignof(Record) <= unit && std::is_trivially_copyable_v<Record>);
        if (size_ + sizeof(Record) > capacity_) grow(sizeof(Record));
        id = static_cast<std::uint32_t>(size_ / unit);
        Record* r = ::new (static_cast<void*>(data_.get() + size_)) Record;
        size_ += sizeof(Record);
        return *r;
    }

    /// push() for a record whose type the caller does not name: `size`
    /// bytes (a multiple of unit), left unset.
    std::byte* push_bytes(std::size_t size, std::uint32_t& id) {
        if (size_ + size > capacity_) grow(size);
        id = static_cast<std::uint32_t>(size_ / unit);
        std::byte* r = data_.get() + size_;
        size_ += size;
        return r;
    }

private:
    void grow(std::size_t more) {
        const std::size_t capacity = std::max<std::size_t>({capacity_ * 2, size_ + more, 1 << 16});
        // Ids are 32-bit offsets in units (no_deferred excluded): at most 32 GB.
        if (capacity / unit >= no_deferred) throw std::length_error("glim: too many deferred triangles in a frame");
        std::unique_ptr<std::byte[]> bigger(new std::byte[capacity]);
        if (size_ > 0) std::memcpy(bigger.get(), data_.get(), size_);
        data_ = std::move(bigger);
        capacity_ = capacity;
    }

    std::unique_ptr<std::byte[]> data_;
    std::size_t size_ = 0, capacity_ = 0;
};

/// The record with id `id` in an arena's data.
template <class Record>
inline const Record& deferred_record(const std::byte* records, std::uint32_t id) {
    return *std::launder(reinterpret_cast<const Record*>(records + static_cast<std::size_t>(id) * DeferredArena::unit));
}
template <class Record>
inline Record& deferred_record(std::byte* records, std::uint32_t id) {
    return *std::launder(reinterpret_cast<Record*>(records + static_cast<std::size_t>(id) * DeferredArena::unit));
}

/// Appends the deferred record of triangle `t` (Shader::defer fills it in
/// place: most triangles of a frame get one, and building a zeroed temporary
/// first, then copying it, was a tenth of Phong's rasterization time).
template <class Shader, class Setup>
inline std::uint32_t push_deferred(DeferredArena& arena, const Shader& shader, const Setup& t) {
    std::uint32_t id;
    shader.defer(t, arena.push<typename Shader::Record>(id));
    return id;
}

/// Depth state of a batch and the framebuffer planes.
struct RasterTarget {
    RGBA8* color = nullptr;
    float* depth = nullptr;
    int width = 0;
    int pitch = 0;  // elements from one row to the next, in every plane (Framebuffer::pitch)
    DepthFunc depth_func = DepthFunc::less;
    bool depth_write = true;
    // Per-pixel index into `deferred` (no_deferred when the colour buffer
    // holds the final colour); null when the frame draws no Phong batch.
    std::uint32_t* deferred_ids = nullptr;
    DeferredArena* deferred = nullptr;  // this worker's records
};

/// The set bits of a span's 16-bit lane mask. Resolve's loop is baseline
/// x86-64 code, which has no popcnt instruction: std::popcount there is a
/// call into libgcc for every span (half a per cent of a Phong frame).
inline std::uint64_t lane_count(unsigned m) {
    static_assert(deferred_group <= 16);
    m = m - ((m >> 1) & 0x5555u);
    m = (m & 0x3333u) + ((m >> 2) & 0x3333u);
    m = (m + (m >> 4)) & 0x0f0fu;
    return (m + (m >> 8)) & 0x1fu;
}

/// Shades the deferred pixels of the band's rows and forgets them (the
/// caller clears the worker's records after its last band); returns how
/// many. The pixels of a span whose triangles light alike go to one shade
/// call (a sphere's span is one call), which lights them as lanes.
inline std::uint64_t resolve_deferred(const RasterTarget& target, const RowBand& band, int height) {
    if (target.deferred_ids == nullptr || target.deferred->empty()) return 0;
    std::uint64_t shaded = 0;
    std::byte* records = target.deferred->data();
    const int width = target.width;
    for (int row = band.begin, end = std::min(height, band.end); row < end; ++row) {
        const std::size_t offset = static_cast<std::size_t>(row) * target.pitch;
        std::uint32_t* ids = target.deferred_ids + offset;
        RGBA8* color = target.color + offset;
        for (int x = 0; x < width; x += deferred_group) {
            const int n = std::min(deferred_group, width - x);
            std::uint32_t tail[deferred_group];
            const std::uint32_t* span = ids + x;
            if (n < deferred_group) {
                std::fill(tail, tail + deferred_group, no_deferred);
                std::copy(ids + x, ids + x + n, tail);
                span = tail;
            }
            unsigned lanes = 0;
            for (int k = 0; k < deferred_group; k += 4) {
                simd::U<4> quad;
                std::memcpy(&quad, span + k, sizeof quad);
                lanes |= simd::sign_bits<4>(quad != no_deferred) << k;
            }
            if (lanes == 0) continue;
            shaded += lane_count(lanes);
            while (lanes != 0) {
                const auto& lead = deferred_record<DeferredHeader>(records, span[std::countr_zero(lanes)]);
                lanes = lead.shade(records, span, lanes, x, row, color + x);
            }
            std::fill(ids + x, ids + x + n, no_deferred);
        }
    }
    return shaded;
}

/// Per-worker counters, summed after the frame.
struct RasterCounters {
    std::uint64_t fragments = 0;  // covered pixels
    std::uint64_t shaded = 0;     // fragments that passed the depth test
    std::uint64_t deferred_shaded = 0;  // Phong lighting evaluations at resolve
};

/// f(std::integral_constant<DepthFunc, func>{}): a loop that takes the depth
/// function as a template parameter, chosen once per triangle or span.
template <class F>
inline decltype(auto) with_depth_func(DepthFunc func, F&& f) {
    using D = DepthFunc;
    switch (func) {
        case D::never: return f(std::integral_constant<D, D::never>{});
        case D::less: return f(std::integral_constant<D, D::less>{});
        case D::equal: return f(std::integral_constant<D, D::equal>{});
        case D::lequal: return f(std::integral_constant<D, D::lequal>{});
        case D::greater: return f(std::integral_constant<D, D::greater>{});
        case D::notequal: return f(std::integral_constant<D, D::notequal>{});
        case D::gequal: return f(std::integral_constant<D, D::gequal>{});
        case D::always: break;
    }
    return f(std::integral_constant<D, D::always>{});
}

inline bool depth_passes(DepthFunc f, float z, float stored) {
    switch (f) {
        case DepthFunc::never: return false;
        case DepthFunc::less: return z < stored;
        case DepthFunc::equal: return z == stored;
        case DepthFunc::lequal: return z <= stored;
        case DepthFunc::greater: return z > stored;
        case DepthFunc::notequal: return z != stored;
        case DepthFunc::gequal: return z >= stored;
        case DepthFunc::always: return true;
    }
    return false;
}

/// A row of a set-up triangle as both rasterizers start it: the planes at
/// the row (z, oow, varyings; x still to add) and the row's buffers.
template <int N>
struct RowStart {
    float z, oow;
    float var[N > 0 ? N : 1];
    RGBA8* color;
    float* depth;
    std::uint32_t* ids;  // null without deferred shading
};
/// Without `varyings` (deferred shading interpolates at resolve), only z.
template <int N, bool varyings = true>
inline RowStart<N> start_row(const TriSetup<N>& t, const RasterTarget& target, int row) {
    RowStart<N> rs;
    const float yr = static_cast<float>(row) - t.y0;
    rs.z = t.z.base + t.z.dy * yr;
    rs.oow = 0.0f;
    if constexpr (varyings) {
        if constexpr (N > 0) rs.oow = t.oow.base + t.oow.dy * yr;
        for (int k = 0; k < N; ++k) rs.var[k] = t.var[k].base + t.var[k].dy * yr;
    }
    const std::size_t row_offset = static_cast<std::size_t>(row) * target.pitch;
    rs.color = target.color + row_offset;
    rs.depth = target.depth + row_offset;
    rs.ids = target.deferred_ids ? target.deferred_ids + row_offset : nullptr;
    return rs;
}

/// Calls span(row, x_lo, x_hi) for each row of `t` in `band` that has
/// pixels: the exact covered columns, from a DDA of the edges (no division
/// per row; the band's first row starts it from scratch, so a row's span
/// does not depend on where the walk began).
template <int N, class SpanFn>
inline void for_each_span(const TriSetup<N>& t, const RowBand& band, SpanFn&& span) {
    // Setup leaves the DDA steps of small triangles to this walk.
    std::int64_t step_q[3], step_r[3];
    for (int k = 0; k < t.edge_count; ++k) {
        const EdgeWalk& e = t.edges[k];
        step_q[k] = t.small ? floor_div(e.b, e.d) : e.step_q;
        step_r[k] = t.small ? e.b - step_q[k] * e.d : e.step_r;
    }
    int row = std::max(t.row_begin, band.begin);
    const int row_end = std::min(t.row_end, band.end);
    if (row >= row_end) return;
    // Start each edge's DDA exactly at this row.
    std::int64_t q[3], r[3];
    for (int k = 0; k < t.edge_count; ++k) {
        const EdgeWalk& e = t.edges[k];
        const std::int64_t n = e.b * row + e.c;
        q[k] = floor_div(n, e.d);
        r[k] = n - q[k] * e.d;
    }
    for (; row < row_end; ++row) {
        std::int64_t lo = t.x_min, hi = t.x_max;
        for (int k = 0; k < t.edge_count; ++k) {
            const EdgeWalk& e = t.edges[k];
            if (e.left) lo = std::max(lo, -q[k]);
            else hi = std::min(hi, q[k]);
            // Step to the next row: q += step_q, r += step_r, and carry
            // once if r reached d. The carry comes without a branch (the
            // pattern of an edge's carries is irregular): over is -1 when
            // r >= d (r < 2d, so d - 1 - r is negative), else 0.
            q[k] += step_q[k];
            r[k] += step_r[k];
            const std::int64_t over = (e.d - 1 - r[k]) >> 63;
            q[k] -= over;
            r[k] -= over & e.d;
        }
        if (lo <= hi) span(row, static_cast<int>(lo), static_cast<int>(hi));
    }
}

/// Rasterizes the rows of `t` in `band`, one pixel at a time: the
/// reference for the lane rasterizers (raster_lanes.hpp), and what
/// explanations probe. Shader provides
///   static constexpr int varyings;
///   static constexpr bool deferred;
///   RGBA8 shade(const float* varyings) const;   // perspective-corrected values
///   using Record; void defer(const TriSetup&, Record&) const;  // when deferred
/// DepthTest false means GL_DEPTH_TEST disabled: no test, no depth write.
template <class Shader, bool DepthTest>
void raster_triangle(const TriSetup<Shader::varyings>& t, const Shader& shader, const RasterTarget& target,
                     const RowBand& band, RasterCounters& counters) {
    constexpr int N = Shader::varyings;
    std::uint32_t deferred_index = no_deferred;
    for_each_span(t, band, [&](int row, int x_lo, int x_hi) {
        counters.fragments += static_cast<std::uint64_t>(x_hi - x_lo + 1);
        const RowStart<N> rs = start_row(t, target, row);
        // The span loop works on locals only: colour stores are byte
        // stores, which may alias anything, so every value read through
        // a reference would otherwise be reloaded per pixel.
        const DepthFunc depth_func = target.depth_func;
        const bool depth_write = target.depth_write;
        const float z_dx = t.z.dx, x0 = t.x0;
        const float oow_dx = N > 0 ? t.oow.dx : 0.0f;
        float var_dx[N > 0 ? N : 1];
        for (int k = 0; k < N; ++k) var_dx[k] = t.var[k].dx;
        std::uint64_t shaded = 0;
        for (int x = x_lo; x <= x_hi; ++x) {
            const float xr = static_cast<float>(x) - x0;
            if constexpr (DepthTest) {
                float z = rs.z + z_dx * xr;
                z = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
                if (!depth_passes(depth_func, z, rs.depth[x])) continue;
                if (depth_write) rs.depth[x] = z;
            }
            ++shaded;
            if constexpr (Shader::deferred) {
                if (deferred_index == no_deferred) {
                    deferred_index = push_deferred(*target.deferred, shader, t);
                }
                rs.ids[x] = deferred_index;
                continue;
            } else {
                if (rs.ids) rs.ids[x] = no_deferred;
            }
            if constexpr (N == 0) {
                rs.color[x] = shader.shade(nullptr);
            } else {
                // Perspective-correct: interpolate var/w and 1/w linearly
                // in window space, then divide.
                const float oow = rs.oow + oow_dx * xr;
                const float w = oow > 0.0f ? 1.0f / oow : 0.0f;
                float v[N];
                for (int k = 0; k < N; ++k) v[k] = (rs.var[k] + var_dx[k] * xr) * w;
                rs.color[x] = shader.shade(v);
            }
        }
        counters.shaded += shaded;
    });
}

}  // namespace glim::render
