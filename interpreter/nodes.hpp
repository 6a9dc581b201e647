// The resolved form a program runs as: a tree of expression and statement
// nodes whose names are already slots, whose types are fixed and whose
// conversions are explicit nodes. Evaluating one is a virtual call; it never
// looks up a name, inspects a type tag or allocates.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "interpreter/machine.hpp"

namespace glim::interp {

/// The null pointer is {0, 0}: no object's pointer can be (see NullPointer).
inline bool is_null(Ptr p) { return p.addr == 0 && p.len == 0; }

struct Expr {
    SourceRange range;
    virtual ~Expr() = default;
    virtual Value eval(Machine& m) const = 0;
};

/// A scalar object: evaluating it loads the value (an error if never written).
struct LValue : Expr {
    const std::string* name = nullptr;  // for messages; null for elements
    virtual std::uint32_t address(Machine& m) const = 0;
    Value eval(Machine& m) const override {
        const Cell& c = m.mem[address(m)];
        if (!c.init) uninitialized(m);
        return c.v;
    }
    [[noreturn]] void uninitialized(Machine& m) const;
};

/// An array or what a pointer points to: evaluating it gives the pointer it decays to.
struct Region : Expr {
    virtual Ptr region(Machine& m) const = 0;
    Value eval(Machine& m) const final {
        Value v;
        v.p = region(m);
        return v;
    }
};

enum class Flow : std::uint8_t { normal, break_, continue_, return_ };

struct Stmt {
    SourceRange range;
    virtual ~Stmt() = default;
    virtual Flow exec(Machine& m) const = 0;
};

/// Owns every node of a resolved program; nodes refer to each other by raw pointer.
class NodeArena {
  public:
    template <class T, class... A>
    T* make(A&&... a) {
        auto p = std::make_unique<T>(std::forward<A>(a)...);
        T* raw = p.get();
        if constexpr (std::is_base_of_v<Expr, T>)
            exprs_.push_back(std::move(p));
        else
            stmts_.push_back(std::move(p));
        return raw;
    }

  private:
    std::vector<std::unique_ptr<Expr>> exprs_;
    std::vector<std::unique_ptr<Stmt>> stmts_;
};

// ---------------------------------------------------------------------------------------------
// Typed access to a Value's fields.

template <Rep R> struct RepTraits;
template <> struct RepTraits<Rep::i32> { using T = std::int32_t; static T get(Value v) { return v.i; } static Value make(T x) { Value v{}; v.i = x; return v; } };
template <> struct RepTraits<Rep::u32> { using T = std::uint32_t; static T get(Value v) { return v.u; } static Value make(T x) { Value v{}; v.u = x; return v; } };
template <> struct RepTraits<Rep::i64> { using T = std::int64_t; static T get(Value v) { return v.l; } static Value make(T x) { Value v{}; v.l = x; return v; } };
template <> struct RepTraits<Rep::u64> { using T = std::uint64_t; static T get(Value v) { return v.ul; } static Value make(T x) { Value v{}; v.ul = x; return v; } };
template <> struct RepTraits<Rep::f32> { using T = float; static T get(Value v) { return v.f; } static Value make(T x) { Value v{}; v.f = x; return v; } };
template <> struct RepTraits<Rep::f64> { using T = double; static T get(Value v) { return v.d; } static Value make(T x) { Value v{}; v.d = x; return v; } };

inline Value make_int(std::int32_t x) { return RepTraits<Rep::i32>::make(x); }

/// A value of kind `k` as a double, for messages and printf.
double value_as_double(Value v, ScalarKind k);
/// "3", "2.5", "4294967295": a value for messages.
std::string value_text(Value v, ScalarKind k);

// Function-pointer forms of the operations, for compound assignment, ++/-- and
// constant folding, where one node serves every type.
using ConvertFn = Value (*)(Value, Machine&, SourceRange);
using BinaryFn = Value (*)(Value, Value, Machine&, SourceRange);

/// C's conversion of a value of kind `from` to kind `to` (6.3.1); floating to
/// integer out of range is an error instead of undefined behaviour.
ConvertFn convert_fn(ScalarKind from, ScalarKind to);

enum class ArithOp : std::uint8_t { add, sub, mul, div, mod, shl, shr, bit_and, bit_or, bit_xor, lt, gt, le, ge, eq, ne };
/// The operation on two operands already converted to `rep` (for shifts: the
/// left operand's rep; the right operand is then converted to i64 by the caller).
BinaryFn binary_fn(ArithOp op, Rep rep);

// ---------------------------------------------------------------------------------------------
// Leaves

struct Constant final : Expr {
    Value value;
    Value eval(Machine&) const override { return value; }
};

/// argv[i] of main's argv: glim runs main with argc = 1, so argv[0], the script's name, is
/// the only string and argv[1] is the null pointer that ends the list; any other index is an
/// error when it is evaluated.
struct ArgvElement final : Region {
    const Expr* index = nullptr;  // converted to long
    Ptr argv0{};                  // the char array holding the name
    Ptr region(Machine& m) const override;
};

struct LocalVar final : LValue {
    std::uint32_t slot = 0;
    std::uint32_t address(Machine& m) const override { return m.fp + slot; }
    Value eval(Machine& m) const override {  // the commonest load: no second virtual call
        const Cell& c = m.mem[m.fp + slot];
        if (!c.init) uninitialized(m);
        return c.v;
    }
};

struct GlobalVar final : LValue {
    std::uint32_t addr = 0;
    std::uint32_t address(Machine&) const override { return addr; }
};

struct LocalArray final : Region {
    std::uint32_t slot = 0, len = 0;
    Ptr region(Machine& m) const override { return {m.fp + slot, len}; }
};

struct GlobalArray final : Region {
    std::uint32_t addr = 0, len = 0;
    Ptr region(Machine&) const override { return {addr, len}; }
};

/// What a pointer variable points to: its value.
struct PointerTarget final : Region {
    const LValue* pointer = nullptr;
    Ptr region(Machine& m) const override { return pointer->eval(m).p; }
};

// A Ptr's len runs to the end of the complete object it points into, so a pointer taken
// from an element (`&m[1][2]`, a row `m[1]` decaying) reaches every cell after it, as the
// flat layout of C's arrays and every GL program that passes `&ctrl[0][0][0]` assume. A
// subscript of an array-typed expression is checked against its dimension (`count`); a
// subscript of a pointer against the cells the pointer reaches.

/// The null pointer: {0, 0}, which no object's pointer can be (an object at cell 0 has cells,
/// and a pointer one past its end has an address above 0).
struct NullPointer final : Region {
    Ptr region(Machine&) const override { return {0, 0}; }
};

/// p++, ++p on a pointer variable: one element further, up to one past the end.
struct PointerStep final : Expr {
    const LValue* target = nullptr;
    std::uint32_t stride = 1;
    bool yields_old = false;
    Value eval(Machine& m) const override;
};

/// p == q, p < q, ...: addresses compared; an ordering needs both in one object (the same end).
struct PointerCompare final : Expr {
    const Region* lhs = nullptr;
    const Region* rhs = nullptr;
    ArithOp op = ArithOp::eq;
    Value eval(Machine& m) const override;
};

/// p - q in elements (a long): both must point into one object.
struct PointerDiff final : Expr {
    const Region* lhs = nullptr;
    const Region* rhs = nullptr;
    std::uint32_t stride = 1;
    Value eval(Machine& m) const override;
};

/// A pointer as a truth value: 1 unless null.
struct PointerTruth final : Expr {
    const Region* operand = nullptr;
    Value eval(Machine& m) const override { return make_int(!is_null(operand->region(m))); }
};

/// A pointer computed by an expression that is not an object (`(p = q)`, `(i++, p)`).
struct PointerValue final : Region {
    const Expr* value = nullptr;
    Ptr region(Machine& m) const override { return value->eval(m).p; }
};

/// a[i] where a[i] is itself an array (a row of a 2-D array, a plane of a 3-D one, or the
/// array a pointer to arrays points to).
struct IndexRow final : Region {
    const Region* base = nullptr;
    const Expr* index = nullptr;  // converted to i64
    std::uint32_t stride = 1;     // cells per element
    std::uint32_t count = 0;      // the base array's dimension; 0 for a pointer base
    Ptr region(Machine& m) const override;
};

/// a[i] where a[i] is a scalar.
struct IndexElement final : LValue {
    const Region* base = nullptr;
    const Expr* index = nullptr;  // converted to i64
    std::uint32_t count = 0;      // the base array's dimension; 0 for a pointer base
    std::uint32_t address(Machine& m) const override;
};

[[noreturn]] void not_whole_struct(SourceRange where, const Record* record, Ptr p);

/// s.x, p->x where x is a scalar or pointer member. Through a pointer (`need` > 0) the
/// pointer must reach a whole struct: one past the end of an array of structs does not.
struct MemberLValue final : LValue {
    const Region* base = nullptr;
    std::uint32_t offset = 0;  // the member's first cell
    std::uint32_t need = 0;    // the struct's cells, for a pointer base
    const Record* record = nullptr;
    std::uint32_t address(Machine& m) const override {
        const Ptr b = base->region(m);
        if (b.len < need) not_whole_struct(range, record, b);
        return b.addr + offset;
    }
};

/// s.v, p->inner where the member is an array or a struct: its cells (a pointer taken from
/// a member reaches that member only).
struct MemberRegion final : Region {
    const Region* base = nullptr;
    std::uint32_t offset = 0;
    std::uint32_t cells = 0;
    std::uint32_t need = 0;
    const Record* record = nullptr;
    Ptr region(Machine& m) const override {
        const Ptr b = base->region(m);
        if (b.len < need) not_whole_struct(range, record, b);
        return {b.addr + offset, cells};
    }
};


/// a = b for structs: copies b's cells (written or not, as C copies indeterminate members).
struct AssignRecord final : Expr {
    const Region* target = nullptr;
    const Region* value = nullptr;
    std::uint32_t cells = 0;
    const std::vector<std::uint32_t>* pointer_cells = nullptr;  // checked like pointer stores
    Value eval(Machine& m) const override;
};

/// `struct P q = p;`
struct InitCopy final : Stmt {
    bool local = true;
    std::uint32_t base = 0, len = 0;
    const Region* value = nullptr;
    Flow exec(Machine& m) const override;
};

/// cond ? a : b where a and b are arrays or pointers: the pointer either decays to.
struct ConditionalRegion final : Region {
    const Expr* cond = nullptr;  // a Truth node
    const Region* then_region = nullptr;
    const Region* else_region = nullptr;
    Ptr region(Machine& m) const override {
        return cond->eval(m).i ? then_region->region(m) : else_region->region(m);
    }
};

/// &x: a pointer to one scalar (or, for a struct member, to it and the members of its type
/// that follow it contiguously).
struct AddressOf final : Region {
    const LValue* target = nullptr;
    std::uint32_t len = 1;
    Ptr region(Machine& m) const override { return {target->address(m), len}; }
};

/// &a[i]: a pointer into an array, which may index up to the array's end.
struct AddressOfElement final : Region {
    const IndexElement* element = nullptr;
    Ptr region(Machine& m) const override;
};

/// p + k, p - k: a pointer k elements (or rows) further into the same array. Only
/// forward of the array's start: a pointer never points outside its object.
struct PointerOffset final : Region {
    const Region* base = nullptr;
    const Expr* offset = nullptr;  // i64
    std::uint32_t stride = 1;
    bool subtract = false;
    Ptr region(Machine& m) const override;
};

[[noreturn]] void index_out_of_bounds(SourceRange where, std::int64_t index, std::uint64_t count);

// ---------------------------------------------------------------------------------------------
// Operators

/// Any conversion, by function pointer (the conversion table has 60 entries).
struct ConvertNode final : Expr {
    const Expr* operand = nullptr;
    ConvertFn fn = nullptr;
    Value eval(Machine& m) const override { return fn(operand->eval(m), m, range); }
};

/// The node for `lhs op rhs` on operands already converted to `rep`, with the
/// arithmetic inlined into its eval (one node type per operation and rep).
const Expr* make_binary(NodeArena& arena, ArithOp op, Rep rep, const Expr* lhs, const Expr* rhs, SourceRange r);
/// The node converting `operand` (of kind `from`) to kind `to`.
const Expr* make_convert(NodeArena& arena, ScalarKind from, ScalarKind to, const Expr* operand, SourceRange r);

/// ++i, i++, --i, i-- on an int local: the loop counter's fast path.
struct IncLocalInt final : Expr {
    const LocalVar* target = nullptr;
    std::int32_t delta = 1;
    bool yields_old = false;
    Value eval(Machine& m) const override;
};

/// 0 or 1 (as int) from a value of some rep: C's "compares unequal to 0".
template <Rep R>
struct Truth final : Expr {
    const Expr* operand = nullptr;
    Value eval(Machine& m) const override { return make_int(RepTraits<R>::get(operand->eval(m)) != 0); }
};

struct LogicalNot final : Expr {
    const Expr* operand = nullptr;  // a Truth node
    Value eval(Machine& m) const override { return make_int(operand->eval(m).i == 0); }
};

struct LogicalAnd final : Expr {
    const Expr* lhs = nullptr;  // Truth nodes
    const Expr* rhs = nullptr;
    Value eval(Machine& m) const override { return make_int(lhs->eval(m).i && rhs->eval(m).i); }
};

struct LogicalOr final : Expr {
    const Expr* lhs = nullptr;
    const Expr* rhs = nullptr;
    Value eval(Machine& m) const override { return make_int(lhs->eval(m).i || rhs->eval(m).i); }
};

struct Conditional final : Expr {
    const Expr* cond = nullptr;  // a Truth node
    const Expr* then_expr = nullptr;
    const Expr* else_expr = nullptr;
    Value eval(Machine& m) const override { return cond->eval(m).i ? then_expr->eval(m) : else_expr->eval(m); }
};

struct Comma final : Expr {
    const Expr* lhs = nullptr;
    const Expr* rhs = nullptr;
    Value eval(Machine& m) const override {
        lhs->eval(m);
        return rhs->eval(m);
    }
};

/// -x, ~x on a promoted operand.
struct UnaryNode final : Expr {
    const Expr* operand = nullptr;
    ConvertFn fn = nullptr;
    Value eval(Machine& m) const override { return fn(operand->eval(m), m, range); }
};
ConvertFn negate_fn(Rep rep);
ConvertFn bit_not_fn(Rep rep);

/// x = v (v already converted to x's kind).
struct Assign final : Expr {
    const LValue* target = nullptr;
    const Expr* value = nullptr;
    Value eval(Machine& m) const override {
        std::uint32_t a = target->address(m);
        Value v = value->eval(m);
        m.check_writable(a, range);
        m.mem[a] = {v, true};
        return v;
    }
};

/// Pointer assignment p = q: the same shape as Assign, with a Region on the right. A pointer
/// to a local stored where it would outlive the local is an error (Machine::check_pointer_store).
struct AssignPointer final : Expr {
    const LValue* target = nullptr;
    const Region* value = nullptr;
    Value eval(Machine& m) const override {
        std::uint32_t a = target->address(m);
        Value v = value->eval(m);
        m.check_writable(a, range);
        m.check_pointer_store(a, v.p, range);
        m.mem[a] = {v, true};
        return v;
    }
};

/// x op= v, ++x, x++, --x, x--: x is evaluated once; the arithmetic happens in
/// the common type and the result converts back to x's kind.
struct CompoundAssign final : Expr {
    const LValue* target = nullptr;
    const Expr* value = nullptr;  // already in the operation's rep (or i64 for shifts)
    ConvertFn to_common = nullptr;
    BinaryFn op = nullptr;
    ConvertFn to_target = nullptr;
    bool yields_old = false;  // postfix ++/--
    Value eval(Machine& m) const override;
};

// ---------------------------------------------------------------------------------------------
// Calls

struct UserCall final : Expr {
    const Function* function = nullptr;
    std::vector<const Expr*> args;  // converted to the parameter types
    Value eval(Machine& m) const override;
};

/// A call of a variadic user function: the arguments after the named ones are promoted
/// (float to double, small integers to int) and kept with their kinds in Machine::varargs for
/// the call's va_start and va_arg.
struct VariadicCall final : Expr {
    const Function* function = nullptr;
    std::vector<const Expr*> args;     // the named parameters', converted to their types
    std::vector<const Expr*> extra;    // promoted
    std::vector<ScalarKind> extra_kinds;
    Value eval(Machine& m) const override;
};

/// A va_list's value: which call's variable arguments (an index into Machine::varargs and that
/// call's serial, so a list of an ended call is caught) and the next one va_arg reads.
struct VaListState {
    std::uint32_t serial;
    std::uint16_t index;
    std::uint16_t next;
};
inline Value pack_va_list(VaListState s) {
    Value v{};
    v.ul = (std::uint64_t{s.serial} << 32) | (std::uint64_t{s.index} << 16) | s.next;
    return v;
}
inline VaListState unpack_va_list(Value v) {
    return {static_cast<std::uint32_t>(v.ul >> 32), static_cast<std::uint16_t>(v.ul >> 16), static_cast<std::uint16_t>(v.ul)};
}
/// The variable arguments a va_list value reads; an error if its call has returned.
const VarArgs& va_list_args(Machine& m, VaListState s, SourceRange where);

/// va_start(ap, last): ap reads the current call's variable arguments from the first.
struct VaStart final : Expr {
    const LValue* list = nullptr;
    Value eval(Machine& m) const override;
};

/// va_arg(ap, T): the next variable argument, which must have been passed as T (after the
/// promotions); reading another type or past the last one is undefined in C, an error here.
struct VaArgRead final : Expr {
    const LValue* list = nullptr;
    ScalarKind kind = ScalarKind::i32;  // i8: a char pointer
    const char* type_spelling = "";
    Value eval(Machine& m) const override;
};

/// va_end(ap): ap may not be read again until the next va_start.
struct VaEnd final : Expr {
    const LValue* list = nullptr;
    Value eval(Machine& m) const override {
        m.mem[list->address(m)].init = false;
        return Value{};
    }
};

/// Calls a user function with arguments already evaluated (glutMainLoop's callbacks).
Value call_function(Machine& m, const Function& f, const Value* args, std::size_t count, SourceRange where);

struct BuiltinCall;
using BuiltinFn = Value (*)(Machine& m, const Value* args, const BuiltinCall& call);

struct BuiltinCall final : Expr {
    BuiltinFn fn = nullptr;
    const char* name = nullptr;
    SourceLoc loc;  // of the call, for gl::GlContext::set_source_position
    std::vector<const Expr*> args;
    std::vector<ScalarKind> arg_kinds;  // each argument's kind as passed (printf needs them)
    std::vector<const std::string*> texts;  // string literal arguments by position (else null)
    std::vector<const Record*> records;     // the struct an array argument holds (memset, memcpy)
    std::int32_t function_arg = -1;     // index into the resolved functions (glutDisplayFunc)
    Value eval(Machine& m) const override;
    /// The string argument `i` (a `const char *` parameter): the literal's text, or the
    /// characters read from memory up to the NUL, checked like any other read.
    std::string text(Machine& m, const Value* args, std::size_t i) const;
};

// ---------------------------------------------------------------------------------------------
// Statements

struct ExprStmt final : Stmt {
    const Expr* expr = nullptr;
    Flow exec(Machine& m) const override {
        expr->eval(m);
        return Flow::normal;
    }
};

struct Block final : Stmt {
    std::vector<const Stmt*> body;
    Flow exec(Machine& m) const override {
        for (const Stmt* s : body) {
            m.tick(s->range);
            Flow f = s->exec(m);
            if (f != Flow::normal) return f;
        }
        return Flow::normal;
    }
};

struct If final : Stmt {
    const Expr* cond = nullptr;  // Truth
    const Stmt* then_branch = nullptr;
    const Stmt* else_branch = nullptr;
    Flow exec(Machine& m) const override {
        if (cond->eval(m).i) return then_branch->exec(m);
        if (else_branch) return else_branch->exec(m);
        return Flow::normal;
    }
};

/// for, while and do-while: init; [cond]; body; step.
struct Loop final : Stmt {
    const Stmt* init = nullptr;
    const Expr* cond = nullptr;  // Truth, or null
    const Stmt* body = nullptr;
    const Expr* step = nullptr;
    bool test_first = true;  // false for do-while
    Flow exec(Machine& m) const override;
};

/// switch: runs the body's statements from the matching case label (or default) on,
/// falling through the labels after it, until a break.
struct Switch final : Stmt {
    static constexpr std::uint32_t none = 0xffffffffu;
    struct Label {
        Value value;          // converted to the promoted type of the controlling expression
        std::uint32_t index;  // the body statement it labels
    };
    const Expr* value = nullptr;  // promoted
    Rep rep = Rep::i32;
    std::vector<Label> cases;
    std::uint32_t default_index = none;
    std::vector<const Stmt*> body;
    Flow exec(Machine& m) const override;
};

/// Whether two integer values of representation `rep` are equal.
bool same_integer(Value a, Value b, Rep rep);

struct Jump final : Stmt {
    Flow flow = Flow::break_;
    Flow exec(Machine&) const override { return flow; }
};

struct Return final : Stmt {
    const Expr* value = nullptr;  // converted to the return type, or null
    Flow exec(Machine& m) const override {
        if (value) m.ret = value->eval(m);
        return Flow::return_;
    }
};

/// `return p;` from a function returning a pointer: a pointer into the returning call's own
/// frame would dangle, so it is an error (C leaves using it undefined).
struct ReturnPointer final : Stmt {
    const Expr* value = nullptr;  // a Region
    Flow exec(Machine& m) const override {
        m.ret = value->eval(m);
        if (m.ret.p.addr >= m.fp && m.ret.p.len != 0) returning_local();
        return Flow::return_;
    }
    [[noreturn]] void returning_local() const;
};

/// Marks cells [slot, slot+len) of the frame unwritten: a declaration without
/// initializer, executed again on every pass (the object's value is indeterminate).
struct ClearLocal final : Stmt {
    std::uint32_t slot = 0, len = 0;
    Flow exec(Machine& m) const override {
        m.charge(len, range);
        for (std::uint32_t i = 0; i < len; ++i) m.mem[m.fp + slot + i].init = false;
        return Flow::normal;
    }
};

/// Writes initial values into cells of an object: `base + offsets[i] = values[i]`,
/// the rest of [base, base+len) zero (C's partial initializers).
struct InitObject final : Stmt {
    bool local = true;
    std::uint32_t base = 0, len = 0;
    std::vector<std::uint32_t> offsets;
    std::vector<const Expr*> values;  // converted to the element kind
    Value zero{};                     // all bits zero: 0 and +0.0 alike
    Flow exec(Machine& m) const override;
};

/// A scalar (or pointer) object's initializer: `float t = i * 0.5f;`.
struct InitScalar final : Stmt {
    bool local = true;
    std::uint32_t addr = 0;
    const Expr* value = nullptr;  // converted to the object's kind
    Flow exec(Machine& m) const override {
        Value v = value->eval(m);
        m.mem[local ? m.fp + addr : addr] = {v, true};
        return Flow::normal;
    }
};

struct Sequence final : Stmt {
    std::vector<const Stmt*> body;
    Flow exec(Machine& m) const override {
        for (const Stmt* s : body) s->exec(m);
        return Flow::normal;
    }
};

struct Nop final : Stmt {
    Flow exec(Machine&) const override { return Flow::normal; }
};

}  // namespace glim::interp
