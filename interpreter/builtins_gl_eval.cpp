// The evaluator entry points (GL 1.x section 5.1). glMap reads its control points from
// the script's array with the strides it is given and packs them, as GL copies them;
// the double forms convert to float, as Mesa stores them. gl::GlContext evaluates.
#include <vector>

#include "interpreter/builtins.hpp"
#include "gl/evaluator.hpp"

namespace glim::interp {

namespace {

using namespace thunk;

/// The control points of a map from argument `arg` (`first` and `second` orders with
/// their strides; a curve has second = 1), packed; empty when the arguments are ones
/// GL rejects (the context then raises the error).
template <class Read>
std::vector<float> read_points(Machine& m, Call c, int arg, Ptr p, GLenum target, int uorder, int ustride, int vorder,
                               int vstride, Read read) {
    const int k = gl::evaluator_components(target);
    std::vector<float> out;
    if (k == 0 || uorder < 1 || vorder < 1 || uorder > gl::max_eval_order || vorder > gl::max_eval_order ||
        ustride < k || vstride < k)
        return out;
    const std::int64_t needed =
        std::int64_t{uorder - 1} * ustride + std::int64_t{vorder - 1} * vstride + k;
    if (needed > std::int64_t{p.len})
        throw_error(c.args[arg]->range, std::string(c.name) + " reads " + std::to_string(needed) +
                                            " values from its control points (orders and strides), but the array has only " +
                                            std::to_string(p.len));
    std::vector<double> raw(static_cast<std::size_t>(needed));
    read(m, c, arg, p, static_cast<int>(needed), raw.data());
    out.reserve(static_cast<std::size_t>(uorder * vorder * k));
    for (int i = 0; i < uorder; ++i)
        for (int j = 0; j < vorder; ++j)
            for (int x = 0; x < k; ++x) out.push_back(static_cast<float>(raw[i * ustride + j * vstride + x]));
    return out;
}

void read_f(Machine& m, Call c, int arg, Ptr p, int n, double* out) {
    std::vector<float> f(static_cast<std::size_t>(n));
    read_floats(m, c, arg, p, n, f.data());
    for (int i = 0; i < n; ++i) out[i] = f[i];
}
void read_d(Machine& m, Call c, int arg, Ptr p, int n, double* out) { read_doubles(m, c, arg, p, n, out); }

template <bool Double>
Value map1(Machine& m, Args a, Call c) {
    at(m, c);
    const float u1 = Double ? static_cast<float>(a[1].d) : a[1].f, u2 = Double ? static_cast<float>(a[2].d) : a[2].f;
    const std::vector<float> pts = read_points(m, c, 5, a[5].p, a[0].u, a[4].i, a[3].i, 1, gl::evaluator_components(a[0].u),
                                               Double ? &read_d : &read_f);
    check(m, c, m.gl.map1(a[0].u, u1, u2, a[3].i, a[4].i, pts));
    return {};
}

template <bool Double>
Value map2(Machine& m, Args a, Call c) {
    at(m, c);
    const auto f = [&](int i) { return Double ? static_cast<float>(a[i].d) : a[i].f; };
    const std::vector<float> pts =
        read_points(m, c, 9, a[9].p, a[0].u, a[4].i, a[3].i, a[8].i, a[7].i, Double ? &read_d : &read_f);
    check(m, c, m.gl.map2(a[0].u, f(1), f(2), a[3].i, a[4].i, f(5), f(6), a[7].i, a[8].i, pts));
    return {};
}

template <bool Double>
Value map_grid1(Machine& m, Args a, Call c) {
    at(m, c);
    const auto f = [&](int i) { return Double ? static_cast<float>(a[i].d) : a[i].f; };
    check(m, c, m.gl.map_grid1(a[0].i, f(1), f(2)));
    return {};
}

template <bool Double>
Value map_grid2(Machine& m, Args a, Call c) {
    at(m, c);
    const auto f = [&](int i) { return Double ? static_cast<float>(a[i].d) : a[i].f; };
    check(m, c, m.gl.map_grid2(a[0].i, f(1), f(2), a[3].i, f(4), f(5)));
    return {};
}

Value eval_coord1f(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.eval_coord1(a[0].f)); return {}; }
Value eval_coord1d(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.eval_coord1(static_cast<float>(a[0].d))); return {}; }
Value eval_coord2f(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.eval_coord2(a[0].f, a[1].f)); return {}; }
Value eval_coord2d(Machine& m, Args a, Call c) {
    at(m, c);
    check(m, c, m.gl.eval_coord2(static_cast<float>(a[0].d), static_cast<float>(a[1].d)));
    return {};
}
template <int N>
Value eval_coord_fv(Machine& m, Args a, Call c) {
    at(m, c);
    float v[2];
    read_floats(m, c, 0, a[0].p, N, v);
    check(m, c, N == 1 ? m.gl.eval_coord1(v[0]) : m.gl.eval_coord2(v[0], v[1]));
    return {};
}
template <int N>
Value eval_coord_dv(Machine& m, Args a, Call c) {
    at(m, c);
    double v[2];
    read_doubles(m, c, 0, a[0].p, N, v);
    check(m, c, N == 1 ? m.gl.eval_coord1(static_cast<float>(v[0]))
                       : m.gl.eval_coord2(static_cast<float>(v[0]), static_cast<float>(v[1])));
    return {};
}
Value eval_point1(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.eval_point1(a[0].i)); return {}; }
Value eval_point2(Machine& m, Args a, Call c) { at(m, c); check(m, c, m.gl.eval_point2(a[0].i, a[1].i)); return {}; }
/// The points a mesh evaluates along one direction (0 when i2 < i1).
std::uint64_t mesh_points(std::int32_t i1, std::int32_t i2) {
    return i2 < i1 ? 0 : static_cast<std::uint64_t>(std::int64_t{i2} - i1 + 1);
}
// A mesh costs a step per 16 points against the budget, as large array work does.
Value eval_mesh1(Machine& m, Args a, Call c) {
    at(m, c);
    m.charge(mesh_points(a[1].i, a[2].i), c.range);
    check(m, c, m.gl.eval_mesh1(a[0].u, a[1].i, a[2].i));
    return {};
}
Value eval_mesh2(Machine& m, Args a, Call c) {
    at(m, c);
    const std::uint64_t u = mesh_points(a[1].i, a[2].i), v = mesh_points(a[3].i, a[4].i);
    m.charge(v != 0 && u > ~std::uint64_t{0} / v ? ~std::uint64_t{0} : u * v, c.range);
    check(m, c, m.gl.eval_mesh2(a[0].u, a[1].i, a[2].i, a[3].i, a[4].i));
    return {};
}

/// glGetMap{f,d,i}v: `put` stores one value into a cell.
template <class Put>
Value get_map(Machine& m, Args a, Call c, Put put) {
    at(m, c);
    std::vector<float> v;
    const gl::GlStatus s = m.gl.get_map(a[0].u, a[1].u, v);
    if (!s) {
        check(m, c, s);
        return {};
    }
    check_room(c, 2, a[2].p, static_cast<int>(v.size()));
    for (std::size_t i = 0; i < v.size(); ++i) {
        Value x{};
        put(x, v[i]);
        m.mem[a[2].p.addr + i] = {x, true};
    }
    return {};
}
Value get_mapfv(Machine& m, Args a, Call c) { return get_map(m, a, c, [](Value& x, float f) { x.f = f; }); }
Value get_mapdv(Machine& m, Args a, Call c) { return get_map(m, a, c, [](Value& x, float f) { x.d = f; }); }
Value get_mapiv(Machine& m, Args a, Call c) {
    // Mesa rounds the values (IROUND) for the integer query.
    return get_map(m, a, c, [](Value& x, float f) {
        const double r = f >= 0 ? static_cast<double>(f) + 0.5 : static_cast<double>(f) - 0.5;
        x.i = r > -2147483649.0 && r < 2147483648.0 ? static_cast<std::int32_t>(r) : (r < 0 ? INT32_MIN : INT32_MAX);
    });
}

const BuiltinInfo table[] = {
    {"glMap1f", 'v', "effiiF", &map1<false>},
    {"glMap1d", 'v', "eddiiD", &map1<true>},
    {"glMap2f", 'v', "effiiffiiF", &map2<false>},
    {"glMap2d", 'v', "eddiiddiiD", &map2<true>},
    {"glMapGrid1f", 'v', "iff", &map_grid1<false>},
    {"glMapGrid1d", 'v', "idd", &map_grid1<true>},
    {"glMapGrid2f", 'v', "iffiff", &map_grid2<false>},
    {"glMapGrid2d", 'v', "iddidd", &map_grid2<true>},
    {"glEvalCoord1f", 'v', "f", &eval_coord1f},
    {"glEvalCoord1d", 'v', "d", &eval_coord1d},
    {"glEvalCoord2f", 'v', "ff", &eval_coord2f},
    {"glEvalCoord2d", 'v', "dd", &eval_coord2d},
    {"glEvalCoord1fv", 'v', "F", &eval_coord_fv<1>},
    {"glEvalCoord2fv", 'v', "F", &eval_coord_fv<2>},
    {"glEvalCoord1dv", 'v', "D", &eval_coord_dv<1>},
    {"glEvalCoord2dv", 'v', "D", &eval_coord_dv<2>},
    {"glEvalPoint1", 'v', "i", &eval_point1},
    {"glEvalPoint2", 'v', "ii", &eval_point2},
    {"glEvalMesh1", 'v', "eii", &eval_mesh1},
    {"glEvalMesh2", 'v', "eiiii", &eval_mesh2},
    {"glGetMapfv", 'v', "eeG", &get_mapfv},
    {"glGetMapdv", 'v', "eeW", &get_mapdv},
    {"glGetMapiv", 'v', "eeH", &get_mapiv},
};

}  // namespace

std::span<const BuiltinInfo> gl_eval_builtins() { return table; }

}  // namespace glim::interp
