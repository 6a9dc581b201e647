// A log of GL calls for comparing glim's GLU/GLUT geometry with the real
// libGLU/freeglut bit for bit: the tests record the libraries' calls through
// interposed GL entry points and glim's through a recording GlSink, then
// compare the two logs value by value (bit patterns, so -0 != +0).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "interpreter/gl_sink.hpp"

namespace glim::test {

struct GlCall {
    enum class Kind : std::uint8_t { begin, end, normal, vertex, tex_coord, mult_matrix_d, mult_matrix_f, translate_d, ortho };
    Kind kind = Kind::end;
    std::uint32_t mode = 0;
    bool is_float = false;     // arguments were floats (compare as float bits)
    int count = 0;             // number of arguments in `values`
    std::array<double, 16> values{};
};

inline const char* kind_name(GlCall::Kind k)
{
    switch (k) {
    case GlCall::Kind::begin: return "glBegin";
    case GlCall::Kind::end: return "glEnd";
    case GlCall::Kind::normal: return "glNormal3f";
    case GlCall::Kind::vertex: return "glVertex3f";
    case GlCall::Kind::tex_coord: return "glTexCoord2f";
    case GlCall::Kind::mult_matrix_d: return "glMultMatrixd";
    case GlCall::Kind::mult_matrix_f: return "glMultMatrixf";
    case GlCall::Kind::translate_d: return "glTranslated";
    case GlCall::Kind::ortho: return "glOrtho";
    }
    return "?";
}

class GlCallLog {
  public:
    std::vector<GlCall> calls;

    void begin(std::uint32_t mode) { calls.push_back({GlCall::Kind::begin, mode, false, 0, {}}); }
    void end() { calls.push_back({GlCall::Kind::end, 0, false, 0, {}}); }
    void floats(GlCall::Kind k, std::initializer_list<float> v)
    {
        GlCall c{k, 0, true, static_cast<int>(v.size()), {}};
        int i = 0;
        for (float x : v) c.values[i++] = x;
        calls.push_back(c);
    }
    void doubles(GlCall::Kind k, const double* v, int n)
    {
        GlCall c{k, 0, false, n, {}};
        for (int i = 0; i < n; ++i) c.values[i] = v[i];
        calls.push_back(c);
    }
    void floats_n(GlCall::Kind k, const float* v, int n)
    {
        GlCall c{k, 0, true, n, {}};
        for (int i = 0; i < n; ++i) c.values[i] = v[i];
        calls.push_back(c);
    }
    void clear() { calls.clear(); }
};

/// A GlSink that appends to a GlCallLog.
class RecordingSink final : public interp::GlSink {
  public:
    explicit RecordingSink(GlCallLog& log) : log_(log) {}
    void begin(interp::GLenum mode) override { log_.begin(mode); }
    void end() override { log_.end(); }
    void normal(float x, float y, float z) override { log_.floats(GlCall::Kind::normal, {x, y, z}); }
    void vertex(float x, float y, float z) override { log_.floats(GlCall::Kind::vertex, {x, y, z}); }
    void tex_coord(float s, float t) override { log_.floats(GlCall::Kind::tex_coord, {s, t}); }
    void mult_matrix(const double m[16]) override { log_.doubles(GlCall::Kind::mult_matrix_d, m, 16); }
    void mult_matrix_f(const float m[16]) override { log_.floats_n(GlCall::Kind::mult_matrix_f, m, 16); }
    void translate(double x, double y, double z) override
    {
        const double v[3] = {x, y, z};
        log_.doubles(GlCall::Kind::translate_d, v, 3);
    }
    void ortho(double l, double r, double b, double t, double n, double f) override
    {
        const double v[6] = {l, r, b, t, n, f};
        log_.doubles(GlCall::Kind::ortho, v, 6);
    }

  private:
    GlCallLog& log_;
};

/// Distance in units in the last place between two floats (or doubles);
/// 0 means bit-identical. Signed zeros count as one unit apart.
inline std::uint64_t ulp_distance(double a, double b, bool as_float)
{
    auto ordered = [](auto bits, auto sign_bit) {
        using U = decltype(bits);
        return (bits & sign_bit) ? static_cast<U>(sign_bit - (bits & ~sign_bit)) : static_cast<U>(bits + sign_bit);
    };
    if (as_float) {
        const auto x = ordered(std::bit_cast<std::uint32_t>(static_cast<float>(a)), std::uint32_t{0x80000000u});
        const auto y = ordered(std::bit_cast<std::uint32_t>(static_cast<float>(b)), std::uint32_t{0x80000000u});
        const std::uint32_t d = x > y ? x - y : y - x;
        return d + ((std::signbit(a) != std::signbit(b) && a == 0 && b == 0) ? 1 : 0);
    }
    const auto x = ordered(std::bit_cast<std::uint64_t>(a), std::uint64_t{0x8000000000000000ull});
    const auto y = ordered(std::bit_cast<std::uint64_t>(b), std::uint64_t{0x8000000000000000ull});
    return (x > y ? x - y : y - x) + ((std::signbit(a) != std::signbit(b) && a == 0 && b == 0) ? 1 : 0);
}

struct Comparison {
    std::size_t calls_compared = 0;
    std::size_t values_compared = 0;
    std::size_t values_differing = 0;
    std::uint64_t max_ulp = 0;
    bool structure_equal = true; // same calls, kinds and modes in the same order
    std::string first_difference;
};

/// Compares `ours` against `reference`. `skip_value(call_index, value_index)`
/// exempts single values the reference computes from undefined data.
template <class Skip>
Comparison compare_logs(const GlCallLog& reference, const GlCallLog& ours, Skip skip_value)
{
    Comparison r;
    const auto& a = reference.calls;
    const auto& b = ours.calls;
    if (a.size() != b.size()) {
        r.structure_equal = false;
        std::ostringstream os;
        os << "call count: reference " << a.size() << ", glim " << b.size();
        r.first_difference = os.str();
    }
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
        ++r.calls_compared;
        if (a[i].kind != b[i].kind || a[i].mode != b[i].mode || a[i].count != b[i].count ||
            a[i].is_float != b[i].is_float) {
            r.structure_equal = false;
            if (r.first_difference.empty()) {
                std::ostringstream os;
                os << "call " << i << ": reference " << kind_name(a[i].kind) << "(" << a[i].mode << "), glim "
                   << kind_name(b[i].kind) << "(" << b[i].mode << ")";
                r.first_difference = os.str();
            }
            break;
        }
        for (int k = 0; k < a[i].count; ++k) {
            if (skip_value(i, k)) continue;
            ++r.values_compared;
            const std::uint64_t d = ulp_distance(a[i].values[k], b[i].values[k], a[i].is_float);
            if (d != 0) {
                ++r.values_differing;
                if (d > r.max_ulp) r.max_ulp = d;
                if (r.first_difference.empty()) {
                    std::ostringstream os;
                    os.precision(9);
                    os << "call " << i << " " << kind_name(a[i].kind) << " value " << k << ": reference "
                       << a[i].values[k] << ", glim " << b[i].values[k] << " (" << d << " ulp)";
                    r.first_difference = os.str();
                }
            }
        }
    }
    return r;
}

inline Comparison compare_logs(const GlCallLog& reference, const GlCallLog& ours)
{
    return compare_logs(reference, ours, [](std::size_t, int) { return false; });
}

} // namespace glim::test
