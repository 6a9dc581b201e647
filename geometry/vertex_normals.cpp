#include "geometry/vertex_normals.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace glim::geometry {

namespace {

constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

bool finite(const glm::vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

struct CellKey {
    std::int64_t x, y, z;
    friend bool operator==(const CellKey&, const CellKey&) = default;
};

struct CellHash {
    std::size_t operator()(const CellKey& k) const {
        // Combine, then mix every bit into the low ones (MurmurHash3's
        // finalizer): CellMap indexes by the low bits.
        std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full;
        h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull;
        h ^= h >> 33;
        h *= 0xFF51AFD7ED558CCDull;
        h ^= h >> 33;
        h *= 0xC4CEB9FE1A85EC53ull;
        h ^= h >> 33;
        return static_cast<std::size_t>(h);
    }
};

/// Cell -> a founder in it: open addressing with linear probing in one flat
/// array that doubles when half full (std::unordered_map allocates a node per
/// cell, which dominated the welding time).
class CellMap {
  public:
    CellMap() : slots_(64), mask_(63) {}
    std::uint32_t find(const CellKey& key) const {
        for (std::size_t i = CellHash{}(key) & mask_;; i = (i + 1) & mask_) {
            const Slot& s = slots_[i];
            if (s.value == none) return none;
            if (s.key == key) return s.value;
        }
    }
    std::uint32_t exchange(const CellKey& key, std::uint32_t value) {
        if (2 * (count_ + 1) > slots_.size()) grow();
        Slot& s = slot_for(key);
        if (s.value == none) {
            s.key = key;
            ++count_;
        }
        return std::exchange(s.value, value);
    }

  private:
    struct Slot {
        CellKey key{0, 0, 0};
        std::uint32_t value = none;
    };
    Slot& slot_for(const CellKey& key) {
        for (std::size_t i = CellHash{}(key) & mask_;; i = (i + 1) & mask_)
            if (slots_[i].value == none || slots_[i].key == key) return slots_[i];
    }
    void grow() {
        std::vector<Slot> old(2 * slots_.size());
        old.swap(slots_);
        mask_ = slots_.size() - 1;
        for (const Slot& s : old)
            if (s.value != none) slot_for(s.key) = s;
    }
    std::vector<Slot> slots_;
    std::size_t mask_;
    std::size_t count_ = 0;
};

// Exact welding: the key is the coordinates' bit patterns, with -0 read as +0.
CellKey exact_key(const glm::vec3& p) {
    auto bits = [](float v) { return static_cast<std::int64_t>(std::bit_cast<std::uint32_t>(v == 0.0f ? 0.0f : v)); };
    return {bits(p.x), bits(p.y), bits(p.z)};
}

/// The length of the bounding-box diagonal of the finite positions.
double bounding_diagonal(std::span<const glm::vec3> positions) {
    glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
    bool any = false;
    for (const glm::vec3& p : positions) {
        if (!finite(p)) continue;
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
        any = true;
    }
    return any ? glm::length(hi - lo) : 0.0;
}

struct Face {
    glm::dvec3 unit{0.0};     // zero for a degenerate face
    double area = 0;
    double angle[3] = {0, 0, 0};  // interior angle at each corner
    bool degenerate = true;
};

Face face_of(std::span<const glm::vec3> positions, const std::uint32_t* idx, const std::vector<std::uint32_t>& group) {
    Face f;
    const std::size_t n = positions.size();
    if (idx[0] >= n || idx[1] >= n || idx[2] >= n) return f;
    if (group[idx[0]] == group[idx[1]] || group[idx[1]] == group[idx[2]] || group[idx[0]] == group[idx[2]]) return f;
    const glm::dvec3 p[3] = {positions[idx[0]], positions[idx[1]], positions[idx[2]]};
    for (const glm::dvec3& q : p)
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return f;
    const glm::dvec3 e1 = p[1] - p[0], e2 = p[2] - p[0];
    const glm::dvec3 c = glm::cross(e1, e2);
    const double len = glm::length(c);
    // Zero area, up to rounding of the inputs: a face this thin has no direction.
    const double scale = glm::dot(e1, e1) + glm::dot(e2, e2);
    if (!(len > 1e-12 * scale) || !std::isfinite(len)) return f;
    f.unit = c / len;
    f.area = 0.5 * len;
    // The angle at corner k between its two edges: atan2(|a x b|, a . b) is
    // accurate for every angle, unlike acos of the normalized dot product.
    // |a x b| is twice the area at every corner.
    for (int k = 0; k < 3; ++k) {
        const glm::dvec3 a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
        f.angle[k] = std::atan2(len, glm::dot(a, b));
    }
    f.degenerate = false;
    return f;
}

double weight_of(const Face& f, int corner, NormalWeight w) {
    switch (w) {
        case NormalWeight::uniform: return 1.0;
        case NormalWeight::area: return f.area;
        case NormalWeight::angle: return f.angle[corner];
    }
    return 1.0;
}

/// sum / |sum|, or the fallback when the sum has no direction.
glm::vec3 normalized_or(const glm::dvec3& sum, const glm::dvec3& fallback) {
    const double len = glm::length(sum);
    if (len > 1e-300 && std::isfinite(len)) return glm::vec3(sum / len);
    return glm::vec3(fallback);
}

}  // namespace

std::vector<std::uint32_t> weld_positions(std::span<const glm::vec3> positions, float tolerance) {
    std::vector<std::uint32_t> group(positions.size(), none);
    std::uint32_t group_count = 0;
    std::vector<std::uint32_t> next_rep(positions.size(), none);  // chains the founders sharing a cell
    CellMap cells;
    CellMap exact_cells;

    const bool exact = !(tolerance > 0) || !std::isfinite(tolerance);
    const double tol = exact ? 0.0 : tolerance;
    const double tol2 = tol * tol;
    // Cells of side 2 tol: the points within tol of p lie in the cube
    // [p - tol, p + tol], which meets at most two cells along each axis.
    const double cell = 2.0 * tol;
    auto cell_index = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell)); };
    // Beyond 2^52 cells the indices would lose integer precision.
    auto cell_ok = [&](const glm::vec3& p) {
        const double lim = 4.0e15 * cell;
        return std::fabs(p.x) < lim && std::fabs(p.y) < lim && std::fabs(p.z) < lim;
    };

    auto new_group = [&](std::uint32_t i, const CellKey& key) {
        group[i] = group_count++;
        next_rep[i] = cells.exchange(key, i);
    };

    for (std::uint32_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        if (!finite(p)) {
            group[i] = group_count++;
            continue;
        }
        if (exact || !cell_ok(p)) {
            const CellKey key = exact_key(p);
            const std::uint32_t founder = exact_cells.find(key);
            if (founder != none) {
                group[i] = group[founder];
            } else {
                exact_cells.exchange(key, i);
                group[i] = group_count++;
            }
            continue;
        }
        const CellKey lo{cell_index(p.x - tol), cell_index(p.y - tol), cell_index(p.z - tol)};
        const CellKey hi{cell_index(p.x + tol), cell_index(p.y + tol), cell_index(p.z + tol)};
        std::uint32_t match = none;
        for (std::int64_t x = lo.x; x <= hi.x && match == none; ++x)
            for (std::int64_t y = lo.y; y <= hi.y && match == none; ++y)
                for (std::int64_t z = lo.z; z <= hi.z && match == none; ++z) {
                    for (std::uint32_t r = cells.find({x, y, z}); r != none; r = next_rep[r]) {
                        const glm::dvec3 d = glm::dvec3(positions[r]) - glm::dvec3(p);
                        if (glm::dot(d, d) <= tol2) {
                            match = r;
                            break;
                        }
                    }
                }
        if (match != none) group[i] = group[match];
        else new_group(i, {cell_index(p.x), cell_index(p.y), cell_index(p.z)});
    }
    return group;
}

std::vector<glm::vec3> compute_corner_normals(std::span<const glm::vec3> positions,
                                              std::span<const std::uint32_t> triangles,
                                              const VertexNormalOptions& options) {
    const std::size_t tri_count = triangles.size() / 3;
    std::vector<glm::vec3> result(tri_count * 3, glm::vec3(0, 0, 1));
    if (tri_count == 0) return result;

    const double diag = bounding_diagonal(positions);
    const float tol = static_cast<float>(std::max(0.0, static_cast<double>(options.weld_tolerance)) * diag);
    const std::vector<std::uint32_t> group = weld_positions(positions, tol);
    std::uint32_t group_count = 0;
    for (std::uint32_t g : group) group_count = std::max(group_count, g + 1);

    std::vector<Face> faces(tri_count);
    for (std::size_t t = 0; t < tri_count; ++t) faces[t] = face_of(positions, &triangles[3 * t], group);

    auto group_of_corner = [&](std::size_t corner) -> std::uint32_t {
        const std::uint32_t v = triangles[corner];
        return v < group.size() ? group[v] : none;
    };

    // The smooth sum of every group: every non-degenerate face at the vertex.
    std::vector<glm::dvec3> smooth(group_count, glm::dvec3(0.0));
    for (std::size_t t = 0; t < tri_count; ++t) {
        if (faces[t].degenerate) continue;
        for (int k = 0; k < 3; ++k)
            smooth[group_of_corner(3 * t + k)] += weight_of(faces[t], k, options.weight) * faces[t].unit;
    }

    const bool crease = options.crease_angle_degrees < 180.0f;
    if (!crease) {
        for (std::size_t corner = 0; corner < 3 * tri_count; ++corner) {
            const std::uint32_t g = group_of_corner(corner);
            const Face& f = faces[corner / 3];
            const glm::dvec3 fallback = f.degenerate ? glm::dvec3(0, 0, 1) : f.unit;
            if (g != none) result[corner] = normalized_or(smooth[g], fallback);
        }
        return result;
    }

    // Creased: each corner sums only the faces at its vertex whose normal is
    // within the crease angle of its own face. The corners of each group are
    // listed contiguously (counting sort) so a corner visits only its neighbours.
    std::vector<std::uint32_t> start(group_count + 1, 0);
    for (std::size_t corner = 0; corner < 3 * tri_count; ++corner)
        if (std::uint32_t g = group_of_corner(corner); g != none) ++start[g + 1];
    for (std::uint32_t g = 0; g < group_count; ++g) start[g + 1] += start[g];
    std::vector<std::uint32_t> members(start[group_count]);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t corner = 0; corner < 3 * tri_count; ++corner)
        if (std::uint32_t g = group_of_corner(corner); g != none) members[fill[g]++] = static_cast<std::uint32_t>(corner);

    // Inclusive up to rounding, so that a 90-degree crease keeps a cube's
    // faces apart but counts faces exactly at the limit.
    const double angle = std::max(0.0f, options.crease_angle_degrees) * (3.14159265358979323846 / 180.0);
    const double cos_limit = std::cos(angle) - 1e-9;
    for (std::size_t corner = 0; corner < 3 * tri_count; ++corner) {
        const std::uint32_t g = group_of_corner(corner);
        if (g == none) continue;
        const Face& f = faces[corner / 3];
        if (f.degenerate) {
            result[corner] = normalized_or(smooth[g], glm::dvec3(0, 0, 1));
            continue;
        }
        glm::dvec3 sum(0.0);
        for (std::uint32_t i = start[g]; i < start[g + 1]; ++i) {
            const std::uint32_t other = members[i];
            const Face& o = faces[other / 3];
            if (o.degenerate || glm::dot(o.unit, f.unit) < cos_limit) continue;
            sum += weight_of(o, static_cast<int>(other % 3), options.weight) * o.unit;
        }
        result[corner] = normalized_or(sum, f.unit);
    }
    return result;
}

}  // namespace glim::geometry
