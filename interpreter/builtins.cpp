#include "interpreter/builtins.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <unordered_map>

namespace glim::interp {

namespace {

struct Tables {
    std::unordered_map<std::string_view, const BuiltinInfo*> builtins;
    std::vector<const BuiltinInfo*> builtin_list;
    std::unordered_map<std::string_view, ConstantInfo> constants;
    std::vector<std::string_view> constant_names;

    Tables() {
        for (auto list : {math_builtins(), printf_builtins(), string_builtins(), gl_builtins(), gl_list_builtins(), gl_attrib_builtins(), gl_fragment_builtins(), gl_array_builtins(), gl_eval_builtins(), gl_clip_builtins(), gl_texture_builtins(), glu_glut_builtins(), glim_builtins()})
            for (const BuiltinInfo& b : list) {
                builtins.emplace(b.name, &b);
                builtin_list.push_back(&b);
            }
        // GL enums are int literals in GL/gl.h, unsigned when they exceed INT_MAX (0xFFFFFFFF).
        auto add_enum = [&](std::string_view name, std::uint64_t value) {
            ConstantInfo c{};
            if (value <= 0x7FFFFFFF) {
                c.kind = ScalarKind::i32;
                c.value.i = static_cast<std::int32_t>(value);
            } else {
                c.kind = ScalarKind::u32;
                c.value.u = static_cast<std::uint32_t>(value);
            }
            constants.emplace(name, c);
        };
#define GLIM_ENUM(name, value) add_enum(#name, value);
#include "gl/gl_enum_list.def"
#include "gl/glim_enum_list.def"
#include "gl/glut_enum_list.def"
#undef GLIM_ENUM
        // <stdlib.h>'s and <stddef.h>'s: int constants. NULL is 0 because glim has no void *; it is
        // the null pointer constant for pointers, and accepted where a callback or strtol's
        // endptr is expected.
        add_enum("NULL", 0);
        add_enum("EXIT_SUCCESS", 0);
        add_enum("EXIT_FAILURE", 1);
        add_enum("RAND_MAX", 2147483647);
        // <math.h>'s constants (glibc, XSI): double.
        auto add_double = [&](std::string_view name, double v) {
            ConstantInfo c{};
            c.kind = ScalarKind::f64;
            c.value.d = v;
            constants.emplace(name, c);
        };
        add_double("M_E", 2.7182818284590452354);
        add_double("M_LOG2E", 1.4426950408889634074);
        add_double("M_LOG10E", 0.43429448190325182765);
        add_double("M_LN2", 0.69314718055994530942);
        add_double("M_LN10", 2.30258509299404568402);
        add_double("M_PI", 3.14159265358979323846);
        add_double("M_PI_2", 1.57079632679489661923);
        add_double("M_PI_4", 0.78539816339744830962);
        add_double("M_1_PI", 0.31830988618379067154);
        add_double("M_2_PI", 0.63661977236758134308);
        add_double("M_2_SQRTPI", 1.12837916709551257390);
        add_double("M_SQRT2", 1.41421356237309504880);
        add_double("M_SQRT1_2", 0.70710678118654752440);
        for (const auto& [name, c] : constants) constant_names.push_back(name);
        std::sort(constant_names.begin(), constant_names.end());
    }
};

const Tables& tables() {
    static const Tables t;
    return t;
}

[[noreturn]] void too_short(const BuiltinCall& call, int arg, Ptr p, int n) {
    throw_error(call.args[arg]->range, std::string(call.name) + " reads " + std::to_string(n) +
                                           (n == 1 ? " element" : " elements") + " from argument " +
                                           std::to_string(arg + 1) + ", but it has only " + std::to_string(p.len));
}

template <class T, class F>
void read_cells(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, T* out, F get) {
    if (p.len < static_cast<std::uint32_t>(n)) too_short(call, arg, p, n);
    for (int i = 0; i < n; ++i) {
        const Cell& c = m.mem[p.addr + i];
        if (!c.init)
            throw_error(call.args[arg]->range, std::string(call.name) + " reads element " + std::to_string(i) +
                                                   " of argument " + std::to_string(arg + 1) + ", which is uninitialized");
        out[i] = get(c.v);
    }
}

}  // namespace

const CallbackType* builtin_callback_type(char c) {
    using K = ScalarKind;
    static constexpr K none[1] = {K::i32};
    static constexpr K i1[] = {K::i32};
    static constexpr K i2[] = {K::i32, K::i32};
    static constexpr K key[] = {K::u8, K::i32, K::i32};
    static constexpr K i4[] = {K::i32, K::i32, K::i32, K::i32};
    static constexpr K i3[] = {K::i32, K::i32, K::i32};
    static constexpr K glenum[] = {K::u32};
    static const CallbackType types[] = {
        {std::span<const K>(none, 0), "void"}, {i1, "int"},  {i2, "int, int"},
        {key, "unsigned char, int, int"},       {i4, "int, int, int, int"}, {i3, "int, int, int"},
        {glenum, "GLenum"},
    };
    if (c < '0' || c > '6') return nullptr;
    return &types[c - '0'];
}

const BuiltinInfo* find_builtin(std::string_view name) {
    const auto& t = tables().builtins;
    auto it = t.find(name);
    return it == t.end() ? nullptr : it->second;
}

std::span<const BuiltinInfo* const> all_builtins() { return tables().builtin_list; }

std::optional<ConstantInfo> find_constant(std::string_view name) {
    const auto& t = tables().constants;
    auto it = t.find(name);
    if (it == t.end()) return std::nullopt;
    return it->second;
}

std::span<const std::string_view> all_constant_names() { return tables().constant_names; }

const char* builtin_param_type(char c) {
    switch (c) {
        case 'f': return "GLfloat";
        case 'd': return "GLdouble";
        case 'i': return "GLint";
        case 'u': return "GLuint";
        case 'e': return "GLenum";
        case 'b': return "GLboolean";
        case 'F': return "const GLfloat *";
        case 'D': return "const GLdouble *";
        case 'I': return "const GLint *";
        case 'B': return "const GLubyte *";
        case 'V': return "const GLvoid *";
        case 'G': return "GLfloat *";
        case 'W': return "GLdouble *";
        case 'H': return "GLint *";
        case 'K': return "GLboolean *";
        case 's': return "const char *";
        case 'c': return "char *";
        case 'C': return "char *";
        case 'z': return "size_t";
        case 'P': return "void *";
        case 'T': return "time_t *";
        case 'A': return "va_list";
        case 'q': return "GLUquadric *";
        case 'v': return "char **";
        case 'l': return "long";
        case 'S': return "FILE *";
        case 'n': return "char **";
        case '0': return "void (*)(void)";
        case '1': return "void (*)(int)";
        case '2': return "void (*)(int, int)";
        case '3': return "void (*)(unsigned char, int, int)";
        case '4': return "void (*)(int, int, int, int)";
        case '5': return "void (*)(int, int, int)";
        case '6': return "void (*)(GLenum)";
        case '.': return "...";
    }
    return "?";
}

std::string builtin_prototype(const BuiltinInfo& b) {
    std::string s = b.ret == 'v' ? "void" : builtin_param_type(b.ret);
    if (s.back() != '*') s += ' ';
    s += b.name;
    s += '(';
    const std::string_view p = b.params;
    if (p.empty()) s += "void";
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (i) s += ", ";
        s += builtin_param_type(p[i]);
    }
    s += ')';
    return s;
}

std::string read_c_string(Machine& m, const BuiltinCall& call, std::size_t arg, Ptr p) {
    const SourceRange where = call.args[arg]->range;
    if (is_null(p)) throw_error(where, std::string(call.name) + ": argument " + std::to_string(arg + 1) + " is a null pointer, not a string");
    std::string out;
    for (std::uint32_t i = 0; i < p.len; ++i) {
        const Cell& c = m.mem[p.addr + i];
        if (!c.init)
            throw_error(where, std::string(call.name) + " reads character " + std::to_string(i) + " of argument " +
                                   std::to_string(arg + 1) + ", which is uninitialized",
                        "a string ends at its first NUL character ('\\0')");
        const char ch = static_cast<char>(c.v.i);
        if (ch == '\0') return out;
        out += ch;
    }
    throw_error(where, std::string(call.name) + ": argument " + std::to_string(arg + 1) +
                           " has no terminating NUL before the end of its array (" + std::to_string(p.len) + " characters)",
                "the C program would read past the array; leave room for the '\\0'");
}

std::string BuiltinCall::text(Machine& m, const Value* a, std::size_t i) const {
    if (i < texts.size() && texts[i]) return *texts[i];
    return read_c_string(m, *this, i, a[i].p);
}

void read_floats(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, float* out) {
    read_cells(m, call, arg, p, n, out, [](Value v) { return v.f; });
}
void read_doubles(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, double* out) {
    read_cells(m, call, arg, p, n, out, [](Value v) { return v.d; });
}
void read_ints(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, std::int32_t* out) {
    read_cells(m, call, arg, p, n, out, [](Value v) { return v.i; });
}
void read_ubytes(Machine& m, const BuiltinCall& call, int arg, Ptr p, int n, std::uint8_t* out) {
    read_cells(m, call, arg, p, n, out, [](Value v) { return static_cast<std::uint8_t>(v.i); });
}

std::uint64_t cell_object_bits(const Cell& cell, ScalarKind k) {
    switch (rep_of(k)) {
        case Rep::i32: return static_cast<std::uint32_t>(cell.v.i);  // promoted small integers keep their low bytes
        case Rep::u32: return cell.v.u;
        case Rep::i64: case Rep::u64: return cell.v.ul;
        case Rep::f32: return std::bit_cast<std::uint32_t>(cell.v.f);
        case Rep::f64: return std::bit_cast<std::uint64_t>(cell.v.d);
    }
    return 0;
}

namespace {

/// The value of kind `k` whose object representation is `bits` (its low scalar_bytes(k) bytes).
Value value_of_bits(std::uint64_t bits, ScalarKind k) {
    Value v{};
    switch (k) {
        case ScalarKind::i8: v.i = static_cast<std::int8_t>(bits); break;
        case ScalarKind::u8: v.i = static_cast<std::uint8_t>(bits); break;
        case ScalarKind::i16: v.i = static_cast<std::int16_t>(bits); break;
        case ScalarKind::u16: v.i = static_cast<std::uint16_t>(bits); break;
        default:
            switch (rep_of(k)) {
                case Rep::i32: v.i = static_cast<std::int32_t>(bits); break;
                case Rep::u32: v.u = static_cast<std::uint32_t>(bits); break;
                case Rep::i64: case Rep::u64: v.ul = bits; break;
                case Rep::f32: v.f = std::bit_cast<float>(static_cast<std::uint32_t>(bits)); break;
                case Rep::f64: v.d = std::bit_cast<double>(bits); break;
            }
    }
    return v;
}

}  // namespace

std::vector<std::uint8_t> read_bytes(Machine& m, const BuiltinCall& call, int arg, Ptr p, std::uint64_t bytes,
                                     const std::string& what) {
    const ScalarKind kind = call.arg_kinds[static_cast<std::size_t>(arg)];
    const int size = static_cast<int>(scalar_bytes(kind));
    const std::uint64_t cells = (bytes + size - 1) / size;
    if (cells > p.len)
        throw_error(call.args[arg]->range, std::string(call.name) + " reads " + std::to_string(bytes) + " bytes" +
                                               (what.empty() ? "" : " (" + what + ")") + " from argument " +
                                               std::to_string(arg + 1) + ", but it has only " +
                                               std::to_string(static_cast<std::uint64_t>(p.len) * size) + " bytes");
    m.charge(cells, call.range);
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(cells) * size);
    for (std::uint64_t i = 0; i < cells; ++i) {
        const Cell& cell = m.mem[p.addr + i];
        if (!cell.init)
            throw_error(call.args[arg]->range, std::string(call.name) + " reads element " + std::to_string(i) +
                                                   " of argument " + std::to_string(arg + 1) + ", which is uninitialized");
        const std::uint64_t bits = cell_object_bits(cell, kind);
        for (int k = 0; k < size; ++k) raw[i * size + k] = static_cast<std::uint8_t>(bits >> (8 * k));
    }
    raw.resize(static_cast<std::size_t>(bytes));
    return raw;
}

void write_bytes(Machine& m, const BuiltinCall& call, int arg, Ptr p, std::span<const std::uint8_t> bytes) {
    const ScalarKind kind = call.arg_kinds[static_cast<std::size_t>(arg)];
    const int size = static_cast<int>(scalar_bytes(kind));
    const std::uint64_t cells = (bytes.size() + size - 1) / size;
    if (cells > p.len)
        throw_error(call.args[arg]->range, std::string(call.name) + " writes " + std::to_string(bytes.size()) +
                                               " bytes to argument " + std::to_string(arg + 1) + ", but it has only " +
                                               std::to_string(static_cast<std::uint64_t>(p.len) * size) + " bytes");
    m.charge(cells, call.range);
    for (std::uint64_t i = 0; i < cells; ++i) {
        Cell& cell = m.mem[p.addr + i];
        // A last, partly written element keeps its other bytes.
        std::uint64_t bits = cell.init ? cell_object_bits(cell, kind) : 0;
        for (int k = 0; k < size && i * size + k < bytes.size(); ++k) {
            bits &= ~(std::uint64_t{0xFF} << (8 * k));
            bits |= std::uint64_t{bytes[i * size + k]} << (8 * k);
        }
        cell.v = value_of_bits(bits, kind);
        cell.init = true;
    }
}

void check_room(const BuiltinCall& call, int arg, Ptr p, int n) {
    if (p.len < static_cast<std::uint32_t>(n))
        throw_error(call.args[arg]->range, std::string(call.name) + " writes " + std::to_string(n) +
                                               (n == 1 ? " element" : " elements") + " to argument " +
                                               std::to_string(arg + 1) + ", but it has only " + std::to_string(p.len));
}

bool check_finite(Machine& m, const BuiltinCall& call, const double* v, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) {
            m.gl_failed(gl::GlStatus{gl::GlError::invalid_value, "glim rejects NaN and infinite values in GL calls"}, call.name,
                        call.range);
            return false;
        }
    return true;
}

}  // namespace glim::interp
