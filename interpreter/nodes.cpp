#include "interpreter/nodes.hpp"

#include "interpreter/arith.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <type_traits>

namespace glim::interp {

namespace {

using namespace arith;

template <Rep From>
ConvertFn convert_from(ScalarKind to) {
    switch (to) {
        case ScalarKind::i8: return &convert_impl<From, ScalarKind::i8>;
        case ScalarKind::u8: return &convert_impl<From, ScalarKind::u8>;
        case ScalarKind::i16: return &convert_impl<From, ScalarKind::i16>;
        case ScalarKind::u16: return &convert_impl<From, ScalarKind::u16>;
        case ScalarKind::i32: return &convert_impl<From, ScalarKind::i32>;
        case ScalarKind::u32: return &convert_impl<From, ScalarKind::u32>;
        case ScalarKind::i64: return &convert_impl<From, ScalarKind::i64>;
        case ScalarKind::u64: return &convert_impl<From, ScalarKind::u64>;
        case ScalarKind::f32: return &convert_impl<From, ScalarKind::f32>;
        case ScalarKind::f64: return &convert_impl<From, ScalarKind::f64>;
    }
    return nullptr;
}

template <Rep R>
BinaryFn binary_for(ArithOp op) {
    switch (op) {
        case ArithOp::add: return &binary_impl<ArithOp::add, R>;
        case ArithOp::sub: return &binary_impl<ArithOp::sub, R>;
        case ArithOp::mul: return &binary_impl<ArithOp::mul, R>;
        case ArithOp::div: return &binary_impl<ArithOp::div, R>;
        case ArithOp::mod: return &binary_impl<ArithOp::mod, R>;
        case ArithOp::shl: return &binary_impl<ArithOp::shl, R>;
        case ArithOp::shr: return &binary_impl<ArithOp::shr, R>;
        case ArithOp::bit_and: return &binary_impl<ArithOp::bit_and, R>;
        case ArithOp::bit_or: return &binary_impl<ArithOp::bit_or, R>;
        case ArithOp::bit_xor: return &binary_impl<ArithOp::bit_xor, R>;
        case ArithOp::lt: return &binary_impl<ArithOp::lt, R>;
        case ArithOp::gt: return &binary_impl<ArithOp::gt, R>;
        case ArithOp::le: return &binary_impl<ArithOp::le, R>;
        case ArithOp::ge: return &binary_impl<ArithOp::ge, R>;
        case ArithOp::eq: return &binary_impl<ArithOp::eq, R>;
        case ArithOp::ne: return &binary_impl<ArithOp::ne, R>;
    }
    return nullptr;
}

template <ArithOp Op, Rep R>
struct BinaryT final : Expr {
    const Expr* lhs = nullptr;
    const Expr* rhs = nullptr;
    Value eval(Machine& m) const override {
        Value a = lhs->eval(m);
        Value b = rhs->eval(m);
        return binary_impl<Op, R>(a, b, m, range);
    }
};

/// lhs op constant (`i * 0.002f`, `i < 1000`): one virtual call fewer.
template <ArithOp Op, Rep R>
struct BinaryConstRightT final : Expr {
    const Expr* lhs = nullptr;
    Value rhs{};
    Value eval(Machine& m) const override { return binary_impl<Op, R>(lhs->eval(m), rhs, m, range); }
};

template <ArithOp Op, Rep R>
struct BinaryConstLeftT final : Expr {
    Value lhs{};
    const Expr* rhs = nullptr;
    Value eval(Machine& m) const override { return binary_impl<Op, R>(lhs, rhs->eval(m), m, range); }
};

template <Rep From, ScalarKind To>
struct ConvertT final : Expr {
    const Expr* operand = nullptr;
    Value eval(Machine& m) const override { return convert_impl<From, To>(operand->eval(m), m, range); }
};

template <ArithOp Op, Rep R>
const Expr* binary_node(NodeArena& arena, const Expr* l, const Expr* r, SourceRange where) {
    const auto* lc = dynamic_cast<const Constant*>(l);
    const auto* rc = dynamic_cast<const Constant*>(r);
    if (rc && !lc) {
        auto* n = arena.make<BinaryConstRightT<Op, R>>();
        n->lhs = l;
        n->rhs = rc->value;
        n->range = where;
        return n;
    }
    if (lc && !rc) {
        auto* n = arena.make<BinaryConstLeftT<Op, R>>();
        n->lhs = lc->value;
        n->rhs = r;
        n->range = where;
        return n;
    }
    auto* n = arena.make<BinaryT<Op, R>>();
    n->lhs = l;
    n->rhs = r;
    n->range = where;
    return n;
}

template <Rep R>
const Expr* binary_node_for(NodeArena& a, ArithOp op, const Expr* l, const Expr* r, SourceRange w) {
    switch (op) {
        case ArithOp::add: return binary_node<ArithOp::add, R>(a, l, r, w);
        case ArithOp::sub: return binary_node<ArithOp::sub, R>(a, l, r, w);
        case ArithOp::mul: return binary_node<ArithOp::mul, R>(a, l, r, w);
        case ArithOp::div: return binary_node<ArithOp::div, R>(a, l, r, w);
        case ArithOp::mod: return binary_node<ArithOp::mod, R>(a, l, r, w);
        case ArithOp::shl: return binary_node<ArithOp::shl, R>(a, l, r, w);
        case ArithOp::shr: return binary_node<ArithOp::shr, R>(a, l, r, w);
        case ArithOp::bit_and: return binary_node<ArithOp::bit_and, R>(a, l, r, w);
        case ArithOp::bit_or: return binary_node<ArithOp::bit_or, R>(a, l, r, w);
        case ArithOp::bit_xor: return binary_node<ArithOp::bit_xor, R>(a, l, r, w);
        case ArithOp::lt: return binary_node<ArithOp::lt, R>(a, l, r, w);
        case ArithOp::gt: return binary_node<ArithOp::gt, R>(a, l, r, w);
        case ArithOp::le: return binary_node<ArithOp::le, R>(a, l, r, w);
        case ArithOp::ge: return binary_node<ArithOp::ge, R>(a, l, r, w);
        case ArithOp::eq: return binary_node<ArithOp::eq, R>(a, l, r, w);
        case ArithOp::ne: return binary_node<ArithOp::ne, R>(a, l, r, w);
    }
    return nullptr;
}

template <Rep From, ScalarKind To>
const Expr* convert_node(NodeArena& arena, const Expr* operand, SourceRange where) {
    auto* n = arena.make<ConvertT<From, To>>();
    n->operand = operand;
    n->range = where;
    return n;
}

template <Rep From>
const Expr* convert_node_from(NodeArena& a, ScalarKind to, const Expr* e, SourceRange w) {
    switch (to) {
        case ScalarKind::i8: return convert_node<From, ScalarKind::i8>(a, e, w);
        case ScalarKind::u8: return convert_node<From, ScalarKind::u8>(a, e, w);
        case ScalarKind::i16: return convert_node<From, ScalarKind::i16>(a, e, w);
        case ScalarKind::u16: return convert_node<From, ScalarKind::u16>(a, e, w);
        case ScalarKind::i32: return convert_node<From, ScalarKind::i32>(a, e, w);
        case ScalarKind::u32: return convert_node<From, ScalarKind::u32>(a, e, w);
        case ScalarKind::i64: return convert_node<From, ScalarKind::i64>(a, e, w);
        case ScalarKind::u64: return convert_node<From, ScalarKind::u64>(a, e, w);
        case ScalarKind::f32: return convert_node<From, ScalarKind::f32>(a, e, w);
        case ScalarKind::f64: return convert_node<From, ScalarKind::f64>(a, e, w);
    }
    return nullptr;
}

}  // namespace

const Expr* make_binary(NodeArena& arena, ArithOp op, Rep rep, const Expr* lhs, const Expr* rhs, SourceRange r) {
    switch (rep) {
        case Rep::i32: return binary_node_for<Rep::i32>(arena, op, lhs, rhs, r);
        case Rep::u32: return binary_node_for<Rep::u32>(arena, op, lhs, rhs, r);
        case Rep::i64: return binary_node_for<Rep::i64>(arena, op, lhs, rhs, r);
        case Rep::u64: return binary_node_for<Rep::u64>(arena, op, lhs, rhs, r);
        case Rep::f32: return binary_node_for<Rep::f32>(arena, op, lhs, rhs, r);
        case Rep::f64: return binary_node_for<Rep::f64>(arena, op, lhs, rhs, r);
    }
    return nullptr;
}

const Expr* make_convert(NodeArena& arena, ScalarKind from, ScalarKind to, const Expr* operand, SourceRange r) {
    switch (rep_of(from)) {
        case Rep::i32: return convert_node_from<Rep::i32>(arena, to, operand, r);
        case Rep::u32: return convert_node_from<Rep::u32>(arena, to, operand, r);
        case Rep::i64: return convert_node_from<Rep::i64>(arena, to, operand, r);
        case Rep::u64: return convert_node_from<Rep::u64>(arena, to, operand, r);
        case Rep::f32: return convert_node_from<Rep::f32>(arena, to, operand, r);
        case Rep::f64: return convert_node_from<Rep::f64>(arena, to, operand, r);
    }
    return nullptr;
}

Value IncLocalInt::eval(Machine& m) const {
    Cell& c = m.mem[m.fp + target->slot];
    if (!c.init) target->uninitialized(m);
    const std::int32_t old = c.v.i;
    std::int32_t r;
    if (__builtin_add_overflow(old, delta, &r)) overflow<Rep::i32>(range, old, delta > 0 ? "+" : "-", 1);
    c.v.i = r;
    return make_int(yields_old ? old : r);
}

ConvertFn convert_fn(ScalarKind from, ScalarKind to) {
    switch (rep_of(from)) {
        case Rep::i32: return convert_from<Rep::i32>(to);
        case Rep::u32: return convert_from<Rep::u32>(to);
        case Rep::i64: return convert_from<Rep::i64>(to);
        case Rep::u64: return convert_from<Rep::u64>(to);
        case Rep::f32: return convert_from<Rep::f32>(to);
        case Rep::f64: return convert_from<Rep::f64>(to);
    }
    return nullptr;
}

BinaryFn binary_fn(ArithOp op, Rep rep) {
    switch (rep) {
        case Rep::i32: return binary_for<Rep::i32>(op);
        case Rep::u32: return binary_for<Rep::u32>(op);
        case Rep::i64: return binary_for<Rep::i64>(op);
        case Rep::u64: return binary_for<Rep::u64>(op);
        case Rep::f32: return binary_for<Rep::f32>(op);
        case Rep::f64: return binary_for<Rep::f64>(op);
    }
    return nullptr;
}

ConvertFn negate_fn(Rep rep) {
    switch (rep) {
        case Rep::i32: return &negate_impl<Rep::i32>;
        case Rep::u32: return &negate_impl<Rep::u32>;
        case Rep::i64: return &negate_impl<Rep::i64>;
        case Rep::u64: return &negate_impl<Rep::u64>;
        case Rep::f32: return &negate_impl<Rep::f32>;
        case Rep::f64: return &negate_impl<Rep::f64>;
    }
    return nullptr;
}

ConvertFn bit_not_fn(Rep rep) {
    switch (rep) {
        case Rep::i32: return &bit_not_impl<Rep::i32>;
        case Rep::u32: return &bit_not_impl<Rep::u32>;
        case Rep::i64: return &bit_not_impl<Rep::i64>;
        case Rep::u64: return &bit_not_impl<Rep::u64>;
        case Rep::f32: return &bit_not_impl<Rep::f32>;
        case Rep::f64: return &bit_not_impl<Rep::f64>;
    }
    return nullptr;
}

double value_as_double(Value v, ScalarKind k) {
    switch (rep_of(k)) {
        case Rep::i32: return v.i;
        case Rep::u32: return v.u;
        case Rep::i64: return static_cast<double>(v.l);
        case Rep::u64: return static_cast<double>(v.ul);
        case Rep::f32: return v.f;
        case Rep::f64: return v.d;
    }
    return 0;
}

std::string value_text(Value v, ScalarKind k) {
    switch (rep_of(k)) {
        case Rep::i32: return std::to_string(v.i);
        case Rep::u32: return std::to_string(v.u);
        case Rep::i64: return std::to_string(v.l);
        case Rep::u64: return std::to_string(v.ul);
        case Rep::f32: return number_text(v.f);
        case Rep::f64: return number_text(v.d);
    }
    return {};
}

void LValue::uninitialized(Machine&) const {
    if (name) throw_error(range, "variable '" + *name + "' is used uninitialized");
    throw_error(range, "use of an uninitialized array element");
}

void index_out_of_bounds(SourceRange where, std::int64_t index, std::uint64_t count) {
    throw_error(where, "index " + std::to_string(index) + " is out of bounds for an array of " + std::to_string(count) +
                           (count == 1 ? " element" : " elements"));
}

Ptr IndexRow::region(Machine& m) const {
    Ptr b = base->region(m);
    std::int64_t i = index->eval(m).l;
    const std::uint64_t rows = count ? count : b.len / stride;
    if (i < 0 || static_cast<std::uint64_t>(i) >= rows) {
        if (!count && is_null(b)) throw_error(range, "dereferencing a null pointer");
        index_out_of_bounds(range, i, rows);
    }
    const std::uint32_t cells = static_cast<std::uint32_t>(i) * stride;
    return {b.addr + cells, b.len - cells};
}

std::uint32_t IndexElement::address(Machine& m) const {
    Ptr b = base->region(m);
    std::int64_t i = index->eval(m).l;
    const std::uint64_t n = count ? count : b.len;
    if (i < 0 || static_cast<std::uint64_t>(i) >= n) {
        if (!count && is_null(b)) throw_error(range, "dereferencing a null pointer");
        index_out_of_bounds(range, i, n);
    }
    return b.addr + static_cast<std::uint32_t>(i);
}

Ptr AddressOfElement::region(Machine& m) const {
    Ptr b = element->base->region(m);
    std::int64_t i = element->index->eval(m).l;
    const std::uint64_t n = element->count ? element->count : b.len;
    if (i < 0 || static_cast<std::uint64_t>(i) >= n) index_out_of_bounds(element->range, i, n);
    return {b.addr + static_cast<std::uint32_t>(i), b.len - static_cast<std::uint32_t>(i)};
}

Ptr PointerOffset::region(Machine& m) const {
    Ptr b = base->region(m);
    std::int64_t k = offset->eval(m).l;
    if (subtract) k = k == INT64_MIN ? INT64_MAX : -k;
    const std::uint64_t rows = b.len / stride;
    if (k < 0 || static_cast<std::uint64_t>(k) > rows)
        throw_error(range, "pointer offset " + std::to_string(k) + " is outside the " + std::to_string(rows) +
                               (rows == 1 ? " element" : " elements") + " the pointer reaches",
                    k < 0 ? "glim pointers cannot move before the start of the array they were taken from" : "");
    const std::uint32_t cells = static_cast<std::uint32_t>(k) * stride;
    return {b.addr + cells, b.len - cells};
}

void not_whole_struct(SourceRange where, const Record* record, Ptr p) {
    if (is_null(p)) throw_error(where, "member access through a null pointer");
    const std::uint32_t cells = p.len;
    const std::string name = record->tag.empty() ? "struct (anonymous)" : "struct " + record->tag;
    throw_error(where, "member access through a pointer that does not reach a whole '" + name + "'",
                cells == 0 ? "the pointer is one past the end of its array" : "the pointer reaches only " + std::to_string(cells) + " cells");
}

Value PointerStep::eval(Machine& m) const {
    const std::uint32_t a = target->address(m);
    Cell& c = m.mem[a];
    if (!c.init) target->uninitialized(m);
    const Ptr old = c.v.p;
    if (old.len < stride)
        throw_error(range, is_null(old) ? "incrementing a null pointer"
                                        : "incrementing a pointer that is already one past the end of its array");
    Value v{};
    v.p = {old.addr + stride, old.len - stride};
    c.v = v;
    if (!yields_old) return v;
    Value o{};
    o.p = old;
    return o;
}

Value PointerCompare::eval(Machine& m) const {
    const Ptr a = lhs->region(m), b = rhs->region(m);
    if (op != ArithOp::eq && op != ArithOp::ne && a.addr + a.len != b.addr + b.len)
        throw_error(range, "ordering pointers into different objects",
                    "C compares pointers only within one array; compare indices instead");
    switch (op) {
        case ArithOp::eq: return make_int(a.addr == b.addr && a.len == b.len);
        case ArithOp::ne: return make_int(!(a.addr == b.addr && a.len == b.len));
        case ArithOp::lt: return make_int(a.addr < b.addr);
        case ArithOp::gt: return make_int(a.addr > b.addr);
        case ArithOp::le: return make_int(a.addr <= b.addr);
        default: return make_int(a.addr >= b.addr);
    }
}

Value PointerDiff::eval(Machine& m) const {
    const Ptr a = lhs->region(m), b = rhs->region(m);
    if (is_null(a) || is_null(b) || a.addr + a.len != b.addr + b.len)
        throw_error(range, "subtracting pointers into different objects",
                    "C subtracts pointers only within one array");
    Value v{};
    v.l = (static_cast<std::int64_t>(a.addr) - static_cast<std::int64_t>(b.addr)) / stride;
    return v;
}

Value AssignRecord::eval(Machine& m) const {
    const Ptr to = target->region(m);
    const Ptr from = value->region(m);
    m.charge(cells, range);
    if (to.addr < m.fp)
        for (std::uint32_t c : *pointer_cells)
            if (m.mem[from.addr + c].init) m.check_pointer_store(to.addr + c, m.mem[from.addr + c].v.p, range);
    std::memmove(m.mem + to.addr, m.mem + from.addr, sizeof(Cell) * cells);
    return Value{};
}

Flow InitCopy::exec(Machine& m) const {
    const Ptr from = value->region(m);
    m.charge(len, range);
    std::memmove(m.mem + (local ? m.fp + base : base), m.mem + from.addr, sizeof(Cell) * len);
    return Flow::normal;
}

Value CompoundAssign::eval(Machine& m) const {
    std::uint32_t a = target->address(m);
    Value rhs = value->eval(m);  // may call functions and move memory: read the target after
    const Cell& c = m.mem[a];
    if (!c.init) target->uninitialized(m);
    Value old = c.v;
    Value result = to_target(op(to_common(old, m, range), rhs, m, range), m, range);
    m.check_writable(a, range);
    m.mem[a] = {result, true};
    return yields_old ? old : result;
}

Value call_function(Machine& m, const Function& f, const Value* args, std::size_t count, SourceRange where) {
    m.check_native_stack(where);
    if (m.depth >= m.max_depth)
        throw_error(where, "call depth limit of " + std::to_string(m.max_depth) + " exceeded in call to '" + f.name + "'",
                    "unbounded recursion? the limit is RunOptions::max_call_depth");
    const std::uint32_t base = m.sp;
    const std::uint64_t top = static_cast<std::uint64_t>(base) + f.frame_size;
    m.charge(f.frame_size, where);
    m.reserve_cells(top, where);
    for (std::size_t i = 0; i < count; ++i) m.mem[base + i] = {args[i], true};
    for (std::uint32_t i = static_cast<std::uint32_t>(count); i < f.frame_size; ++i) m.mem[base + i].init = false;
    const std::uint32_t saved_fp = m.fp;
    m.sp = static_cast<std::uint32_t>(top);
    m.fp = base;
    ++m.depth;
    m.frames.push_back(base);
    m.frame_serials.push_back(++m.frame_serial);
    Flow flow = f.body->exec(m);
    m.frame_serials.pop_back();
    m.frames.pop_back();
    --m.depth;
    m.fp = saved_fp;
    m.sp = base;
    if (flow != Flow::return_ && !f.return_type.is_void()) {
        if (!f.is_main)
            throw_error(f.end_range, "control reached the end of non-void function '" + f.name + "' without a return");
        m.ret = make_int(0);  // C99 5.1.2.2.3: reaching the end of main returns 0
    }
    return m.ret;
}

Value VariadicCall::eval(Machine& m) const {
    Value fixed[16];
    const std::size_t n = args.size();
    for (std::size_t i = 0; i < n; ++i) fixed[i] = args[i]->eval(m);
    VarArgs va;
    va.values.reserve(extra.size());
    for (const Expr* e : extra) va.values.push_back(e->eval(m));
    va.kinds = extra_kinds;
    va.fp = m.sp;  // where call_function puts the frame
    va.serial = ++m.varargs_serial;
    if (m.varargs.size() >= 0xffff) throw_error(range, "too many nested variadic calls");
    m.varargs.push_back(std::move(va));
    struct Pop {
        Machine& m;
        ~Pop() { m.varargs.pop_back(); }
    } pop{m};
    return call_function(m, *function, fixed, n, range);
}

const VarArgs& va_list_args(Machine& m, VaListState s, SourceRange where) {
    if (s.index >= m.varargs.size() || m.varargs[s.index].serial != s.serial)
        throw_error(where, "the va_list belongs to a call that has returned",
                    "a va_list is valid only while its variadic function runs");
    return m.varargs[s.index];
}

Value VaStart::eval(Machine& m) const {
    // The resolver allows va_start only in a variadic function, whose call is the innermost.
    const std::uint32_t a = list->address(m);
    if (m.varargs.empty() || m.varargs.back().fp != m.fp)
        throw_error(range, "va_start outside the call of its variadic function");
    const auto index = static_cast<std::uint16_t>(m.varargs.size() - 1);
    m.mem[a] = {pack_va_list({m.varargs.back().serial, index, 0}), true};
    return Value{};
}

Value VaArgRead::eval(Machine& m) const {
    const std::uint32_t a = list->address(m);
    if (!m.mem[a].init)
        throw_error(range, "va_arg on a va_list that va_start has not started (or after va_end)");
    VaListState s = unpack_va_list(m.mem[a].v);
    const VarArgs& va = va_list_args(m, s, range);
    if (s.next >= va.values.size())
        throw_error(range, "va_arg reads past the last variable argument",
                    "the call passed " + std::to_string(va.values.size()) + " variable argument" +
                        (va.values.size() == 1 ? "" : "s"));
    const ScalarKind got = va.kinds[s.next];
    if (got != kind)
        throw_error(range, std::string("va_arg(..., ") + type_spelling + ") reads an argument passed as '" +
                               (got == ScalarKind::i8 ? "char *" : scalar_name(got)) + "'",
                    "reading a variable argument as another type is undefined in C");
    const Value v = va.values[s.next];
    ++s.next;
    m.mem[a].v = pack_va_list(s);
    return v;
}

Value UserCall::eval(Machine& m) const {
    const Function& f = *function;
    m.check_native_stack(range);
    if (m.depth >= m.max_depth)
        throw_error(range, "call depth limit of " + std::to_string(m.max_depth) + " exceeded in call to '" + f.name + "'",
                    "unbounded recursion? the limit is RunOptions::max_call_depth");
    // The frame is claimed before the arguments run, so calls inside them build above it.
    const std::uint32_t base = m.sp;
    const std::uint64_t top = static_cast<std::uint64_t>(base) + f.frame_size;
    m.charge(f.frame_size, range);
    m.reserve_cells(top, range);
    m.sp = static_cast<std::uint32_t>(top);
    const std::size_t n = args.size();
    for (std::size_t i = 0; i < n; ++i) {
        Value v = args[i]->eval(m);
        m.mem[base + i] = {v, true};
    }
    for (std::uint32_t i = static_cast<std::uint32_t>(n); i < f.frame_size; ++i) m.mem[base + i].init = false;
    const std::uint32_t saved_fp = m.fp;
    m.fp = base;
    ++m.depth;
    m.frames.push_back(base);
    m.frame_serials.push_back(++m.frame_serial);
    Flow flow = f.body->exec(m);
    m.frame_serials.pop_back();
    m.frames.pop_back();
    --m.depth;
    m.fp = saved_fp;
    m.sp = base;
    if (flow != Flow::return_ && !f.return_type.is_void()) {
        if (!f.is_main)
            throw_error(f.end_range, "control reached the end of non-void function '" + f.name + "' without a return");
        m.ret = make_int(0);
    }
    return m.ret;
}

Value BuiltinCall::eval(Machine& m) const {
    Value a[16];
    const std::size_t n = args.size();
    for (std::size_t i = 0; i < n; ++i) a[i] = args[i]->eval(m);
    return fn(m, a, *this);
}

Flow Loop::exec(Machine& m) const {
    if (init) init->exec(m);
    if (test_first) {
        for (;;) {
            m.tick(range);
            if (cond && !cond->eval(m).i) break;
            Flow f = body->exec(m);
            if (f == Flow::break_) break;
            if (f == Flow::return_) return f;
            if (step) step->eval(m);
        }
    } else {
        for (;;) {
            m.tick(range);
            Flow f = body->exec(m);
            if (f == Flow::break_) break;
            if (f == Flow::return_) return f;
            if (!cond->eval(m).i) break;
        }
    }
    return Flow::normal;
}

Ptr ArgvElement::region(Machine& m) const {
    const std::int64_t i = index->eval(m).l;
    if (i == 0) return argv0;
    if (i == 1) return {0, 0};  // argv[argc] is a null pointer (C99 5.1.2.2.1)
    throw_error(range, "argv[" + std::to_string(i) + "] is past main's arguments: glim runs the program with argc = 1",
                "argv[0] is the script's file name; there are no command-line arguments");
}

void ReturnPointer::returning_local() const {
    throw_error(range, "returning a pointer to a local object of the function",
                "the object ends when the function returns; return a pointer to a global, a static or a caller's object");
}

bool same_integer(Value a, Value b, Rep rep) {
    switch (rep) {
        case Rep::i32: return a.i == b.i;
        case Rep::u32: return a.u == b.u;
        case Rep::i64: return a.l == b.l;
        case Rep::u64: return a.ul == b.ul;
        case Rep::f32:
        case Rep::f64: break;
    }
    return false;
}

Flow Switch::exec(Machine& m) const {
    const Value v = value->eval(m);
    std::uint32_t start = default_index;
    for (const Label& c : cases) {
        if (same_integer(v, c.value, rep)) {
            start = c.index;
            break;
        }
    }
    if (start == none) return Flow::normal;
    for (std::size_t i = start; i < body.size(); ++i) {
        m.tick(body[i]->range);
        const Flow f = body[i]->exec(m);
        if (f == Flow::break_) return Flow::normal;
        if (f != Flow::normal) return f;
    }
    return Flow::normal;
}

Flow InitObject::exec(Machine& m) const {
    m.charge(len, range);
    const std::uint32_t b = local ? m.fp + base : base;
    for (std::uint32_t i = 0; i < len; ++i) m.mem[b + i] = {zero, true};
    for (std::size_t i = 0; i < values.size(); ++i) {
        Value v = values[i]->eval(m);
        m.mem[b + offsets[i]] = {v, true};
    }
    return Flow::normal;
}

}  // namespace glim::interp
