// Welds bit-identical vertices within one draw batch. GLU quadrics and GLUT
// shapes draw each ring of a surface twice (as the bottom of one quad strip
// and the top of the next), with the very same position, normal and colour;
// sharing one Scene vertex between them halves the renderer's transform and
// lighting work. Equal bits give equal results in every stage, so no image
// changes. A pair the table misses (a collision evicted the first) just
// stays two vertices.
#pragma once

#include <array>
#include <cstdint>
#include <cstring>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "renderer/scene.hpp"

namespace glim::gl {

class VertexCache {
  public:
    static constexpr std::uint32_t none = 0xffffffffu;

    /// Forgets every vertex (a new batch starts: its vertices must not be shared with another).
    void clear() {
        ++epoch_;
        if (epoch_ == 0) {  // wrapped: stale entries could look current
            slots_.fill(Slot{});
            epoch_ = 1;
        }
    }

    /// The index of a vertex of `va` with exactly these attributes, or `none`.
    /// On a miss the caller appends the vertex and calls remember().
    /// `texcoord` is null while the scene stores no texture coordinates.
    std::uint32_t find(const render::VertexArrays& va, const glm::vec4& position, const glm::vec3& normal,
                       const glm::vec4& color, const glm::vec4* texcoord = nullptr) {
        set_ = (hash(position, normal, color) & (table_size - 1)) & ~1u;
        for (std::uint32_t way = 0; way < 2; ++way) {
            const Slot& s = slots_[set_ + way];
            if (s.epoch != epoch_ || s.index >= va.size()) continue;
            if (same_bits(va.position_eye[s.index], position) && same_bits(va.normal_eye[s.index], normal) &&
                same_bits(va.color[s.index], color) &&
                (texcoord == nullptr || same_bits(va.texcoord[s.index], *texcoord)))
                return s.index;
        }
        return none;
    }

    /// Records that vertex `index` has the attributes of the last find(),
    /// replacing the older (or a stale) entry of its set.
    void remember(std::uint32_t index) {
        Slot* a = &slots_[set_];
        Slot* b = a + 1;
        Slot* victim = a->epoch != epoch_ ? a : b->epoch != epoch_ ? b : (a->index < b->index ? a : b);
        *victim = Slot{epoch_, index};
    }

  private:
    // A ring of a 64-slice sphere meets its copy 130 vertices later; 2048
    // sets of two ways keep the rings of quadrics and GLUT shapes far larger
    // than that, with few collisions (32 KB).
    static constexpr std::uint32_t table_size = 4096;
    struct Slot {
        std::uint32_t epoch = 0, index = 0;
    };

    template <class V>
    static bool same_bits(const V& a, const V& b) {
        return std::memcmp(&a, &b, sizeof(V)) == 0;
    }

    static std::uint32_t hash(const glm::vec4& p, const glm::vec3& n, const glm::vec4& c) {
        float f[11] = {p.x, p.y, p.z, p.w, n.x, n.y, n.z, c.r, c.g, c.b, c.a};
        std::uint32_t bits[11];
        std::memcpy(bits, f, sizeof bits);
        std::uint64_t h = 0x9e3779b97f4a7c15ull;
        for (std::uint32_t b : bits) h = (h ^ b) * 0xff51afd7ed558ccdull;
        return static_cast<std::uint32_t>(h >> 40);
    }

    std::array<Slot, table_size> slots_{};
    std::uint32_t epoch_ = 1;
    std::uint32_t set_ = 0;  // first slot of the last find()'s set
};

}  // namespace glim::gl
