// Deferred Phong shading's data: the per-triangle records a deferred
// fragment's id names, and the per-worker arena that holds them. The draw
// pass writes them (raster.hpp's push_deferred, deferred/small_walk for small
// triangles), resolve.hpp reads them back once per visible pixel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>

#include "renderer/cpu.hpp"
#include "renderer/setup.hpp"

namespace glim::render {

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
/// records are never read (only the front layer's are), so they are
/// computed only for records still visible.
/// Records are per worker and per band, and the worker that rasterizes a
/// band also resolves it, so completing a record in place needs no lock.
struct DeferredVertices {
    std::uint32_t index[3];
    float x[3], y[3], oow[3];
};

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
/// place: most triangles of a frame get a record, so a zeroed temporary and
/// a copy would be paid for each one).
template <class Shader, class Setup>
inline std::uint32_t push_deferred(DeferredArena& arena, const Shader& shader, const Setup& t) {
    std::uint32_t id;
    shader.defer(t, arena.push<typename Shader::Record>(id));
    return id;
}

}  // namespace glim::render
