#pragma once
// The AST of glim's C99 subset: plain structs, sum types as x3::variant.
//
// Every expression and statement node carries `range`, the bytes of the source it came from,
// so later phases can put a caret under a call, an operand or an operator. Operator nodes also
// carry `op_range`. A parenthesized expression is its inner node (the range excludes the
// parentheses); a statement's range includes its ';'. Recursive alternatives are wrapped in x3::forward_ast; use ast::visit()
// below, which unwraps them, instead of boost::apply_visitor directly.
//
// Name resolution: Identifier, Call, Declarator and Param have a `slot` field that the parser
// leaves at -1 (ast::unresolved) and that the interpreter's resolver may fill in a separate pass
// over a non-const Program; the parser never reads it. Nodes are owned by the Program and do not
// move unless the Program is copied or moved.

#include <cstdint>
#include <memory>
#include <optional>
#include <type_traits>
#include <string>
#include <utility>
#include <vector>

#include <boost/spirit/home/x3/support/ast/variant.hpp>

#include "grammar/source.hpp"

namespace glim::ast {

namespace x3 = boost::spirit::x3;

inline constexpr std::int32_t unresolved = -1;

// ---------------------------------------------------------------------------------------------
// Types

/// The C type a type specifier denotes after the GL typedefs are expanded
/// (GLfloat -> float_, GLuint -> uint_, GLboolean -> uchar, ...).
enum class Scalar : std::uint8_t {
    void_,
    char_,       ///< plain char (signed here, as on x86 gcc)
    schar,       ///< signed char, GLbyte
    uchar,       ///< unsigned char, GLubyte, GLboolean
    short_,      ///< short, GLshort
    ushort,      ///< unsigned short, GLushort
    int_,        ///< int, GLint, GLsizei
    uint_,       ///< unsigned, GLuint, GLenum, GLbitfield
    long_,       ///< long (64-bit, LP64)
    ulong,       ///< unsigned long
    longlong,    ///< long long
    ulonglong,   ///< unsigned long long
    float_,      ///< float, GLfloat, GLclampf
    double_,     ///< double, GLdouble, GLclampd
    quadric,     ///< GLUquadric / GLUquadricObj (only meaningful behind a pointer)
    va_list_,    ///< <stdarg.h>'s va_list
    file_,       ///< <stdio.h>'s FILE (a clear error in the resolver: glim has no files yet)
};

const char* scalar_name(Scalar scalar);

struct EnumSpec;
struct StructSpec;

/// A declaration's specifiers: `static const GLfloat`. Pointers belong to declarators, as in C.
/// The base type is `scalar`, or the script's typedef `typedef_name`, or (scalar int_) the enum
/// `enum_spec` declares or names.
struct TypeSpec {
    Scalar scalar = Scalar::int_;
    bool is_const = false;
    bool is_static = false;
    bool is_typedef = false;        ///< `typedef`: the declarators name types, not objects
    std::string typedef_name;       ///< a typedef of the script used as the base type
    std::shared_ptr<const EnumSpec> enum_spec;
    std::shared_ptr<const StructSpec> struct_spec;  ///< `struct tag { ... }` or `struct tag`
    std::string spelling;  ///< the type words as written, single-spaced: "unsigned int", "GLfloat"
    SourceRange range;
};

/// A type in a cast or sizeof: specifiers plus pointer stars, `(const char *)`, or a pointer
/// to a function, `(void (*)(int))`: then spec and pointer_depth are its result type.
struct TypeName {
    TypeSpec spec;
    std::uint8_t pointer_depth = 0;
    bool function_pointer = false;
    std::vector<TypeName> function_params;  ///< empty for `()` and for `(void)`
    SourceRange range;
};

// ---------------------------------------------------------------------------------------------
// Expressions

/// The C type of an integer literal, chosen as C99 6.4.4.1 does from value, base and suffix.
enum class IntType : std::uint8_t { int_, uint_, long_, ulong, longlong, ulonglong };

struct IntLiteral {
    std::uint64_t value = 0;
    IntType type = IntType::int_;
    std::string spelling;  ///< as written, "0x10u"
    SourceRange range;
};

struct FloatLiteral {
    double value = 0;       ///< for float literals, the value already rounded to float
    bool is_float = false;  ///< suffix f/F: type float, else double
    std::string spelling;
    SourceRange range;
};

/// 'a', '\n', '\x41': type int in C, value of the (plain, signed) char.
struct CharLiteral {
    std::int32_t value = 0;
    std::string spelling;
    SourceRange range;
};

/// "..." with escapes decoded; adjacent literals are concatenated, as in C.
struct StringLiteral {
    std::string value;
    SourceRange range;
};

struct Identifier {
    std::string name;
    SourceRange range;
    std::int32_t slot = unresolved;  ///< for the interpreter's resolver
};

struct Unary;
struct Cast;
struct Binary;
struct Conditional;
struct Assign;
struct Call;
struct Index;
struct SizeOf;
struct Member;
struct VaArg;

/// Alternatives in order (which() index): 0 IntLiteral, 1 FloatLiteral, 2 CharLiteral,
/// 3 StringLiteral, 4 Identifier, 5 Unary, 6 Cast, 7 Binary, 8 Conditional, 9 Assign, 10 Call,
/// 11 Index, 12 SizeOf, 13 Member, 14 VaArg.
struct Expression
    : x3::variant<IntLiteral, FloatLiteral, CharLiteral, StringLiteral, Identifier,
                  x3::forward_ast<Unary>, x3::forward_ast<Cast>, x3::forward_ast<Binary>,
                  x3::forward_ast<Conditional>, x3::forward_ast<Assign>, x3::forward_ast<Call>,
                  x3::forward_ast<Index>, x3::forward_ast<SizeOf>, x3::forward_ast<Member>,
                  x3::forward_ast<VaArg>> {
    using base_type::base_type;
    using base_type::operator=;
};

enum class UnaryOp : std::uint8_t {
    negate,     ///< -x
    plus,       ///< +x
    logical_not,///< !x
    bit_not,    ///< ~x
    pre_inc,    ///< ++x
    pre_dec,    ///< --x
    post_inc,   ///< x++
    post_dec,   ///< x--
    deref,      ///< *p
    address_of, ///< &x
};

enum class BinaryOp : std::uint8_t {
    mul, div, mod,
    add, sub,
    shl, shr,
    less, greater, less_equal, greater_equal,
    equal, not_equal,
    bit_and, bit_xor, bit_or,
    logical_and, logical_or,  ///< short-circuit: evaluate rhs only when needed
    comma,                    ///< a, b: evaluate a, discard, yield b
};

/// `=` and the compound assignments; `a op= b` evaluates a once.
enum class AssignOp : std::uint8_t {
    assign, mul, div, mod, add, sub, shl, shr, bit_and, bit_xor, bit_or,
};

const char* unary_op_spelling(UnaryOp op);    ///< "-", "++", ... (post forms also "++"/"--")
const char* binary_op_spelling(BinaryOp op);  ///< "*", "&&", ","
const char* assign_op_spelling(AssignOp op);  ///< "=", "+="
/// The compound assignment's arithmetic (AssignOp::add -> BinaryOp::add); nullopt for '='.
std::optional<BinaryOp> compound_binary_op(AssignOp op);

struct Unary {
    UnaryOp op = UnaryOp::negate;
    Expression operand;
    SourceRange op_range;
    SourceRange range;
};

struct Cast {
    TypeName type;
    Expression operand;
    SourceRange range;
};

struct Binary {
    BinaryOp op = BinaryOp::add;
    Expression lhs, rhs;
    SourceRange op_range;
    SourceRange range;
};

struct Conditional {
    Expression cond, then_expr, else_expr;
    SourceRange range;
};

struct Assign {
    AssignOp op = AssignOp::assign;
    Expression lhs, rhs;  ///< the parser guarantees nothing about lhs being an lvalue
    SourceRange op_range;
    SourceRange range;
};

/// f(a, b): the callee is a plain name (glim has no function pointers).
struct Call {
    Identifier callee;
    std::vector<Expression> args;
    SourceRange range;
};

struct Index {
    Expression base, index;
    SourceRange range;  ///< a[i]: from a to ']'
};

/// sizeof(type) or sizeof expr: exactly one of type/operand is set.
struct SizeOf {
    std::optional<TypeName> type;
    std::optional<Expression> operand;
    SourceRange range;
};

/// s.x or p->x.
struct Member {
    Expression base;
    Identifier member;
    bool arrow = false;
    SourceRange op_range;  ///< the '.' or '->'
    SourceRange range;
};

/// va_arg(list, type): <stdarg.h>'s macro, whose second operand is a type name.
struct VaArg {
    Expression list;
    TypeName type;
    SourceRange range;
};

/// The range of any expression node.
SourceRange range_of(const Expression& expr);

template <class T> const T& unwrap(const T& node) { return node; }
template <class T> const T& unwrap(const x3::forward_ast<T>& node) { return node.get(); }
template <class T> T& unwrap(T& node) { return node; }
template <class T> T& unwrap(x3::forward_ast<T>& node) { return node.get(); }

/// Calls f with the node held by a variant (Expression, Statement, Initializer, TopLevel),
/// forward_ast unwrapped: f(const ast::Binary&), f(const ast::If&), ...
template <class F, class V>
decltype(auto) visit(F&& f, const V& variant) {
    return boost::apply_visitor(
        [&](const auto& node) -> decltype(auto) { return f(unwrap(node)); }, variant.get());
}
template <class F, class V>
decltype(auto) visit_mut(F&& f, V& variant) {
    return boost::apply_visitor(
        [&](auto& node) -> decltype(auto) { return f(unwrap(node)); }, variant.get());
}

/// The node of type T held by a variant (forward_ast looked through), or nullptr:
/// `if (auto* call = ast::get_if<ast::Call>(expr)) ...`
template <class T, class V>
const T* get_if(const V& variant) {
    return visit(
        [](const auto& node) -> const T* {
            if constexpr (std::is_same_v<std::decay_t<decltype(node)>, T>) {
                return &node;
            } else {
                return nullptr;
            }
        },
        variant);
}

// ---------------------------------------------------------------------------------------------
// Declarations

/// `RED`, `GREEN = 4` in an enum's braces.
struct Enumerator {
    Identifier name;
    std::optional<Expression> value;
};

/// `enum tag { A, B = 2 }` (has_body) or `enum tag` naming one declared before.
struct EnumSpec {
    std::string tag;  ///< empty for an anonymous enum
    SourceRange tag_range;
    bool has_body = false;
    std::vector<Enumerator> enumerators;
    SourceRange range;
};

struct InitList;

/// An initializer: an expression or a braced list. Alternatives: 0 Expression, 1 InitList.
struct Initializer : x3::variant<Expression, x3::forward_ast<InitList>> {
    using base_type::base_type;
    using base_type::operator=;
};

/// {1, 2, 3} or {{1,2},{3,4}}; a trailing comma is allowed, as in C.
struct InitList {
    std::vector<Initializer> items;
    SourceRange range;
};

/// One declared name: `*p`, `v[3] = {1,2,3}`, `m[][3]`. An empty array size (nullopt) is
/// inferred by the interpreter from the initializer (or, for parameters, left unsized).
struct Declarator {
    std::string name;
    SourceRange name_range;
    std::uint8_t pointer_depth = 0;
    /// `(*p)[3][4]`: p is a pointer to the array type the sizes give (pointer_depth is the
    /// stars before the parenthesis, which belong to the array's element type).
    bool pointer_to_array = false;
    std::vector<std::optional<Expression>> array_sizes;  ///< outermost first: m[2][3] -> {2, 3}
    std::optional<Initializer> init;
    SourceRange range;
    std::int32_t slot = unresolved;
};

/// `float a = 1, b[3] = {1,2,3};`
struct Declaration {
    TypeSpec type;
    std::vector<Declarator> declarators;
    SourceRange range;
};

/// `struct tag { float x, y; struct tag *next; }` (has_body) or `struct tag`; `union` alike.
struct StructSpec {
    bool is_union = false;
    std::string tag;  ///< empty for an anonymous struct
    SourceRange tag_range;
    bool has_body = false;
    std::vector<Declaration> members;
    SourceRange range;
};

// ---------------------------------------------------------------------------------------------
// Statements

struct Block;
struct If;
struct For;
struct While;
struct DoWhile;
struct Switch;

struct ExprStmt {
    Expression expr;
    SourceRange range;  ///< includes the ';'
};

struct Break { SourceRange range; };
struct Continue { SourceRange range; };
struct Return {
    std::optional<Expression> value;
    SourceRange range;
};
struct Empty { SourceRange range; };  ///< a lone ';'

/// `case value:`, a label of the enclosing switch's body; the statement it labels follows it
/// in the body's statement list.
struct Case {
    Expression value;
    SourceRange range;  ///< from 'case' to the ':'
};
/// `default:`, like Case.
struct Default { SourceRange range; };

/// Alternatives in order (which() index): 0 ExprStmt, 1 Declaration, 2 Block, 3 If, 4 For,
/// 5 While, 6 DoWhile, 7 Break, 8 Continue, 9 Return, 10 Empty, 11 Switch, 12 Case, 13 Default.
struct Statement
    : x3::variant<ExprStmt, Declaration, x3::forward_ast<Block>, x3::forward_ast<If>,
                  x3::forward_ast<For>, x3::forward_ast<While>, x3::forward_ast<DoWhile>, Break,
                  Continue, Return, Empty, x3::forward_ast<Switch>, Case, Default> {
    using base_type::base_type;
    using base_type::operator=;
};

struct Block {
    std::vector<Statement> statements;
    SourceRange range;  ///< from '{' to '}'
};

struct If {
    Expression cond;
    Statement then_branch;
    std::optional<Statement> else_branch;
    SourceRange range;
};

/// for (init; cond; step) body. init is a Declaration (scoped to the loop) or an expression.
struct For {
    std::optional<Declaration> init_decl;
    std::optional<Expression> init_expr;
    std::optional<Expression> cond;  ///< nullopt: loop forever
    std::optional<Expression> step;
    Statement body;
    SourceRange range;
};

struct While {
    Expression cond;
    Statement body;
    SourceRange range;
};

struct DoWhile {
    Statement body;
    Expression cond;
    SourceRange range;
};

/// switch (value) body: the body's case and default labels are Case and Default statements.
struct Switch {
    Expression value;
    Statement body;
    SourceRange range;
};

SourceRange range_of(const Statement& stmt);

// ---------------------------------------------------------------------------------------------
// Functions and the program

/// `float v[3]`, `float m[][3]`, `float *p`, `GLUquadric *q`; an array parameter is a pointer
/// to its first element, as in C (array_sizes keeps what was written). name may be empty in a
/// prototype.
struct Param {
    TypeSpec type;
    std::uint8_t pointer_depth = 0;
    std::string name;
    SourceRange name_range;
    std::vector<std::optional<Expression>> array_sizes;
    SourceRange range;
    std::int32_t slot = unresolved;
    bool ellipsis = false;  ///< the `...` of a variadic function: the last entry, with no type
};

/// A definition (body set) or a prototype (body nullopt). `f(void)` has no params.
struct FunctionDef {
    TypeSpec return_type;
    std::uint8_t return_pointer_depth = 0;
    Identifier name;
    std::vector<Param> params;
    std::optional<Block> body;
    SourceRange range;
};

/// #include <GL/gl.h> or "file.h": recorded and otherwise ignored.
struct Include {
    std::string header;
    bool angled = true;
    SourceRange range;
};

/// #define NAME constant-expression, or #define NAME alone (value nullopt). A named constant,
/// not textual substitution: the interpreter evaluates value where NAME is used.
struct Define {
    Identifier name;
    std::optional<Expression> value;
    SourceRange range;
};

/// #pragma lines: recorded and ignored.
struct Pragma {
    std::string text;
    SourceRange range;
};

/// Alternatives in order (which() index): 0 FunctionDef, 1 Declaration (a global), 2 Statement
/// (a top-level statement, glim's quick-script extension; never a Declaration), 3 Include,
/// 4 Define, 5 Pragma.
struct TopLevel : x3::variant<FunctionDef, Declaration, Statement, Include, Define, Pragma> {
    using base_type::base_type;
    using base_type::operator=;
};

/// A whole script, items in source order.
struct Program {
    std::vector<TopLevel> items;
    /// The preprocessor's translation unit: the text every range of the program indexes (the
    /// script's own text where no macro or #include changed it). Pass it to the interpreter.
    std::shared_ptr<const SourceFile> unit;
};

}  // namespace glim::ast
