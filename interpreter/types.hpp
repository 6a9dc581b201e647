// Static types of the glim language (the C99 subset) and C's conversion rules
// between them. The resolver assigns a Type to every expression before the
// program runs, so evaluation never inspects a type tag.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace glim::interp {

/// C's arithmetic types as glim stores them (LP64: long is 64-bit, char signed).
enum class ScalarKind : std::uint8_t { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

/// How a scalar of some kind sits in a Scalar register: every integer type of
/// rank below int is held promoted in the int field, so loads need no work.
enum class Rep : std::uint8_t { i32, u32, i64, u64, f32, f64 };

constexpr Rep rep_of(ScalarKind k) {
    switch (k) {
        case ScalarKind::i8:
        case ScalarKind::u8:
        case ScalarKind::i16:
        case ScalarKind::u16:
        case ScalarKind::i32: return Rep::i32;
        case ScalarKind::u32: return Rep::u32;
        case ScalarKind::i64: return Rep::i64;
        case ScalarKind::u64: return Rep::u64;
        case ScalarKind::f32: return Rep::f32;
        case ScalarKind::f64: return Rep::f64;
    }
    return Rep::i32;
}

constexpr ScalarKind kind_of(Rep r) {
    switch (r) {
        case Rep::i32: return ScalarKind::i32;
        case Rep::u32: return ScalarKind::u32;
        case Rep::i64: return ScalarKind::i64;
        case Rep::u64: return ScalarKind::u64;
        case Rep::f32: return ScalarKind::f32;
        case Rep::f64: return ScalarKind::f64;
    }
    return ScalarKind::i32;
}

constexpr bool is_floating(ScalarKind k) { return k == ScalarKind::f32 || k == ScalarKind::f64; }
constexpr bool is_integer(ScalarKind k) { return !is_floating(k); }
constexpr bool is_signed(ScalarKind k) {
    return k == ScalarKind::i8 || k == ScalarKind::i16 || k == ScalarKind::i32 || k == ScalarKind::i64 ||
           is_floating(k);
}

/// C's integer promotion: everything narrower than int becomes int.
constexpr ScalarKind promote(ScalarKind k) {
    switch (k) {
        case ScalarKind::i8:
        case ScalarKind::u8:
        case ScalarKind::i16:
        case ScalarKind::u16: return ScalarKind::i32;
        default: return k;
    }
}

/// C99 6.3.1.8, the usual arithmetic conversions, for LP64.
constexpr ScalarKind usual_arithmetic(ScalarKind a, ScalarKind b) {
    if (a == ScalarKind::f64 || b == ScalarKind::f64) return ScalarKind::f64;
    if (a == ScalarKind::f32 || b == ScalarKind::f32) return ScalarKind::f32;
    a = promote(a);
    b = promote(b);
    if (a == b) return a;
    auto rank = [](ScalarKind k) { return (k == ScalarKind::i64 || k == ScalarKind::u64) ? 2 : 1; };
    bool sa = is_signed(a), sb = is_signed(b);
    if (sa == sb) return rank(a) >= rank(b) ? a : b;
    ScalarKind s = sa ? a : b, u = sa ? b : a;
    if (rank(u) >= rank(s)) return u;
    // The signed type is wider (long vs unsigned) and holds every unsigned value.
    return s;
}

const char* scalar_name(ScalarKind k);

struct Record;

/// The most dimensions an array type may have in glim (C sets no limit; GL programs use up to 3).
inline constexpr int max_rank = 8;

/// A glim type: a scalar, an array of scalars of any rank up to max_rank, a pointer to
/// scalars or to arrays of scalars, or one of the opaque kinds builtins use. It is a value:
/// array and pointer types carry their dimensions, so every stride is known to the resolver.
struct Type {
    enum class Shape : std::uint8_t {
        void_,
        scalar,
        array,    // dims[0] elements of the array type dims[1..rank) (of scalars when rank is 1)
        pointer,  // to scalars (rank 0) or to arrays of type elem[dims[0]]...[dims[rank-1]]
        record,   // a struct object
        string,   // a string literal: only as a builtin argument
        quadric,  // GLUquadric *: a handle
        argv,     // char **argv of main: only passed on to glutInit
        function, // a function name used as a value (glutDisplayFunc(display))
        valist,   // <stdarg.h>'s va_list: where a variadic call's arguments are read
    };
    Shape shape = Shape::void_;
    ScalarKind elem = ScalarKind::i32;
    bool is_const = false;
    std::uint8_t rank = 0;  // an array's dimensions, or those of the array a pointer points to
    std::uint32_t dims[max_rank] = {};
    /// The struct that is the base type instead of `elem` (of a record, an array of records,
    /// a pointer to records); owned by the resolved program.
    const Record* record = nullptr;

    static Type void_type() { return {}; }
    static Type scalar(ScalarKind k, bool c = false) {
        Type t;
        t.shape = Shape::scalar;
        t.elem = k;
        t.is_const = c;
        return t;
    }
    /// A pointer to scalars, or (row_len > 0) to rows of row_len scalars.
    static Type pointer(ScalarKind k, std::uint32_t row_len = 0, bool c = false) {
        Type t;
        t.shape = Shape::pointer;
        t.elem = k;
        t.is_const = c;
        if (row_len) {
            t.rank = 1;
            t.dims[0] = row_len;
        }
        return t;
    }
    static Type opaque(Shape s) {
        Type t;
        t.shape = s;
        return t;
    }

    bool is_void() const { return shape == Shape::void_; }
    bool is_scalar() const { return shape == Shape::scalar; }
    bool is_array() const { return shape == Shape::array; }
    bool is_pointer() const { return shape == Shape::pointer; }
    bool is_record() const { return shape == Shape::record; }
    static Type of_record(const Record* r, bool c = false) {
        Type t;
        t.shape = Shape::record;
        t.record = r;
        t.is_const = c;
        return t;
    }
    /// Arrays and pointers: things that can be indexed and passed as `T *`.
    bool is_indexable() const { return is_array() || is_pointer(); }
    /// Number of scalars one object of this type occupies in memory.
    std::uint64_t cell_count() const;
    /// What indexing an array or pointer gives: a scalar or an array of one rank less
    /// (for a pointer, the array it points to).
    Type element() const;
    /// Cells between consecutive elements: element().cell_count().
    std::uint64_t stride() const { return element().cell_count(); }
    /// C's array-to-pointer conversion (6.3.2.1p3): an array becomes a pointer to its first
    /// element; any other type is unchanged.
    Type decayed() const;
};

/// Whether two types are the same C type (qualifiers included).
bool same_type(const Type& a, const Type& b);

/// A member of a struct: where it sits in the struct's cells (each scalar or pointer is one
/// cell) and, for sizeof and offsetof, in C's LP64 bytes.
struct Member {
    std::string name;
    Type type;
    std::uint32_t cell = 0;
    std::uint64_t byte_offset = 0;
};

/// A struct type. Incomplete (declared by `struct tag` alone) until its body is seen.
struct Record {
    std::string tag;  // empty for an anonymous struct
    bool complete = false;
    std::vector<Member> members;
    std::uint32_t cells = 0;
    std::uint64_t bytes = 0;
    std::uint64_t align = 1;
    std::vector<std::uint32_t> pointer_cells;  // cells holding pointers, nested structs' included
    const Member* find(std::string_view name) const {
        for (const Member& m : members)
            if (m.name == name) return &m;
        return nullptr;
    }
};

/// sizeof and _Alignof of a complete object type, LP64 (the scalars' natural alignment).
std::uint64_t byte_size(const Type& t);
std::uint64_t byte_align(const Type& t);
std::uint64_t scalar_bytes(ScalarKind k);

/// "float", "const float[3]", "float *", "float (*)[3]"... for messages.
std::string type_name(const Type& t);

}  // namespace glim::interp
