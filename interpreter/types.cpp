#include "interpreter/types.hpp"

namespace glim::interp {

const char* scalar_name(ScalarKind k) {
    switch (k) {
        case ScalarKind::i8: return "char";
        case ScalarKind::u8: return "unsigned char";
        case ScalarKind::i16: return "short";
        case ScalarKind::u16: return "unsigned short";
        case ScalarKind::i32: return "int";
        case ScalarKind::u32: return "unsigned int";
        case ScalarKind::i64: return "long";
        case ScalarKind::u64: return "unsigned long";
        case ScalarKind::f32: return "float";
        case ScalarKind::f64: return "double";
    }
    return "?";
}

std::uint64_t Type::cell_count() const {
    if (shape == Shape::record) return record->cells;
    if (shape != Shape::array) return 1;
    std::uint64_t n = record ? record->cells : 1;
    for (int i = 0; i < rank; ++i) n *= dims[i];
    return n;
}

Type Type::element() const {
    if ((shape == Shape::pointer && rank == 0) || (shape == Shape::array && rank == 1))
        return record ? of_record(record, is_const) : scalar(elem, is_const);
    Type t = *this;
    t.shape = Shape::array;
    if (shape == Shape::array) {
        t.rank = static_cast<std::uint8_t>(rank - 1);
        for (int i = 0; i < max_rank; ++i) t.dims[i] = i + 1 < max_rank ? dims[i + 1] : 0;
    }
    return t;
}

Type Type::decayed() const {
    if (shape != Shape::array) return *this;
    Type t = *this;
    t.shape = Shape::pointer;
    t.rank = static_cast<std::uint8_t>(rank - 1);
    for (int i = 0; i < max_rank; ++i) t.dims[i] = i + 1 < max_rank ? dims[i + 1] : 0;
    return t;
}

bool same_type(const Type& a, const Type& b) {
    if (a.shape != b.shape || a.is_const != b.is_const) return false;
    if (a.shape == Type::Shape::void_ || a.shape > Type::Shape::record) return true;
    if (a.record != b.record) return false;
    if (a.record == nullptr && a.elem != b.elem) return false;
    if (a.rank != b.rank) return false;
    for (int i = 0; i < a.rank; ++i)
        if (a.dims[i] != b.dims[i]) return false;
    return true;
}

std::uint64_t scalar_bytes(ScalarKind k) {
    switch (k) {
        case ScalarKind::i8:
        case ScalarKind::u8: return 1;
        case ScalarKind::i16:
        case ScalarKind::u16: return 2;
        case ScalarKind::i32:
        case ScalarKind::u32:
        case ScalarKind::f32: return 4;
        default: return 8;
    }
}

std::uint64_t byte_size(const Type& t) {
    switch (t.shape) {
        case Type::Shape::scalar: return scalar_bytes(t.elem);
        case Type::Shape::record: return t.record->bytes;
        case Type::Shape::array: {
            std::uint64_t n = t.record ? t.record->bytes : scalar_bytes(t.elem);
            for (int i = 0; i < t.rank; ++i) n *= t.dims[i];
            return n;
        }
        case Type::Shape::valist: return 24;  // x86-64's __va_list_tag[1]
        default: return 8;  // pointers and handles
    }
}

std::uint64_t byte_align(const Type& t) {
    if (t.shape == Type::Shape::pointer || t.shape > Type::Shape::record) return 8;
    if (t.record) return t.record->align;
    return scalar_bytes(t.elem);
}

namespace {

std::string base_name(const Type& t) {
    if (!t.record) return scalar_name(t.elem);
    return t.record->tag.empty() ? std::string("struct (anonymous)") : "struct " + t.record->tag;
}

std::string dims_text(const Type& t) {
    std::string s;
    for (int i = 0; i < t.rank; ++i) s += "[" + std::to_string(t.dims[i]) + "]";
    return s;
}

}  // namespace

std::string type_name(const Type& t) {
    const std::string c = t.is_const ? "const " : "";
    switch (t.shape) {
        case Type::Shape::void_: return "void";
        case Type::Shape::scalar: return c + scalar_name(t.elem);
        case Type::Shape::record: return c + base_name(t);
        case Type::Shape::array: return c + base_name(t) + dims_text(t);
        case Type::Shape::pointer:
            if (t.rank) return c + base_name(t) + " (*)" + dims_text(t);
            return c + base_name(t) + " *";
        case Type::Shape::string: return "string literal";
        case Type::Shape::quadric: return "GLUquadric *";
        case Type::Shape::argv: return "char **";
        case Type::Shape::function: return "function";
        case Type::Shape::valist: return "va_list";
    }
    return "?";
}

}  // namespace glim::interp
