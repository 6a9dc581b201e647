// Deferred Phong shading's resolve: the lighting runs once per pixel, for
// the fragment still visible, from the record its id names.
#pragma once

#include <bit>
#include <cstdint>

#include "renderer/raster.hpp"

namespace glim::render {

/// The set bits of a span's 16-bit lane mask. Resolve's loop is baseline
/// x86-64 code, which has no popcnt instruction: std::popcount there is a
/// call into libgcc for every span.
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

}  // namespace glim::render
