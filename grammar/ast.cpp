#include "grammar/ast.hpp"

namespace glim::ast {

const char* scalar_name(Scalar scalar) {
    switch (scalar) {
        case Scalar::void_: return "void";
        case Scalar::char_: return "char";
        case Scalar::schar: return "signed char";
        case Scalar::uchar: return "unsigned char";
        case Scalar::short_: return "short";
        case Scalar::ushort: return "unsigned short";
        case Scalar::int_: return "int";
        case Scalar::uint_: return "unsigned int";
        case Scalar::long_: return "long";
        case Scalar::ulong: return "unsigned long";
        case Scalar::longlong: return "long long";
        case Scalar::ulonglong: return "unsigned long long";
        case Scalar::float_: return "float";
        case Scalar::double_: return "double";
        case Scalar::quadric: return "GLUquadric";
        case Scalar::va_list_: return "va_list";
        case Scalar::file_: return "FILE";
    }
    return "int";
}

const char* unary_op_spelling(UnaryOp op) {
    switch (op) {
        case UnaryOp::negate: return "-";
        case UnaryOp::plus: return "+";
        case UnaryOp::logical_not: return "!";
        case UnaryOp::bit_not: return "~";
        case UnaryOp::pre_inc: return "++";
        case UnaryOp::pre_dec: return "--";
        case UnaryOp::post_inc: return "++";
        case UnaryOp::post_dec: return "--";
        case UnaryOp::deref: return "*";
        case UnaryOp::address_of: return "&";
    }
    return "?";
}

const char* binary_op_spelling(BinaryOp op) {
    switch (op) {
        case BinaryOp::mul: return "*";
        case BinaryOp::div: return "/";
        case BinaryOp::mod: return "%";
        case BinaryOp::add: return "+";
        case BinaryOp::sub: return "-";
        case BinaryOp::shl: return "<<";
        case BinaryOp::shr: return ">>";
        case BinaryOp::less: return "<";
        case BinaryOp::greater: return ">";
        case BinaryOp::less_equal: return "<=";
        case BinaryOp::greater_equal: return ">=";
        case BinaryOp::equal: return "==";
        case BinaryOp::not_equal: return "!=";
        case BinaryOp::bit_and: return "&";
        case BinaryOp::bit_xor: return "^";
        case BinaryOp::bit_or: return "|";
        case BinaryOp::logical_and: return "&&";
        case BinaryOp::logical_or: return "||";
        case BinaryOp::comma: return ",";
    }
    return "?";
}

const char* assign_op_spelling(AssignOp op) {
    switch (op) {
        case AssignOp::assign: return "=";
        case AssignOp::mul: return "*=";
        case AssignOp::div: return "/=";
        case AssignOp::mod: return "%=";
        case AssignOp::add: return "+=";
        case AssignOp::sub: return "-=";
        case AssignOp::shl: return "<<=";
        case AssignOp::shr: return ">>=";
        case AssignOp::bit_and: return "&=";
        case AssignOp::bit_xor: return "^=";
        case AssignOp::bit_or: return "|=";
    }
    return "?";
}

std::optional<BinaryOp> compound_binary_op(AssignOp op) {
    switch (op) {
        case AssignOp::assign: return std::nullopt;
        case AssignOp::mul: return BinaryOp::mul;
        case AssignOp::div: return BinaryOp::div;
        case AssignOp::mod: return BinaryOp::mod;
        case AssignOp::add: return BinaryOp::add;
        case AssignOp::sub: return BinaryOp::sub;
        case AssignOp::shl: return BinaryOp::shl;
        case AssignOp::shr: return BinaryOp::shr;
        case AssignOp::bit_and: return BinaryOp::bit_and;
        case AssignOp::bit_xor: return BinaryOp::bit_xor;
        case AssignOp::bit_or: return BinaryOp::bit_or;
    }
    return std::nullopt;
}

SourceRange range_of(const Expression& expr) {
    return visit([](const auto& node) { return node.range; }, expr);
}

SourceRange range_of(const Statement& stmt) {
    return visit([](const auto& node) { return node.range; }, stmt);
}

}  // namespace glim::ast
