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
    if (shape == Shape::array) return rank == 2 ? std::uint64_t{dims[0]} * dims[1] : dims[0];
    return 1;
}

std::string type_name(const Type& t) {
    const std::string c = t.is_const ? "const " : "";
    switch (t.shape) {
        case Type::Shape::void_: return "void";
        case Type::Shape::scalar: return c + scalar_name(t.elem);
        case Type::Shape::array: {
            std::string s = c + scalar_name(t.elem) + "[" + std::to_string(t.dims[0]) + "]";
            if (t.rank == 2) s += "[" + std::to_string(t.dims[1]) + "]";
            return s;
        }
        case Type::Shape::pointer:
            if (t.row) return c + scalar_name(t.elem) + " (*)[" + std::to_string(t.row) + "]";
            return c + scalar_name(t.elem) + " *";
        case Type::Shape::string: return "string literal";
        case Type::Shape::quadric: return "GLUquadric *";
        case Type::Shape::argv: return "char **";
        case Type::Shape::function: return "function";
    }
    return "?";
}

}  // namespace glim::interp
