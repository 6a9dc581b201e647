#include "interpreter/nodes.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

namespace glim::interp {

namespace {

template <ScalarKind K> struct KindTraits;
template <> struct KindTraits<ScalarKind::i8> { using T = std::int8_t; };
template <> struct KindTraits<ScalarKind::u8> { using T = std::uint8_t; };
template <> struct KindTraits<ScalarKind::i16> { using T = std::int16_t; };
template <> struct KindTraits<ScalarKind::u16> { using T = std::uint16_t; };
template <> struct KindTraits<ScalarKind::i32> { using T = std::int32_t; };
template <> struct KindTraits<ScalarKind::u32> { using T = std::uint32_t; };
template <> struct KindTraits<ScalarKind::i64> { using T = std::int64_t; };
template <> struct KindTraits<ScalarKind::u64> { using T = std::uint64_t; };
template <> struct KindTraits<ScalarKind::f32> { using T = float; };
template <> struct KindTraits<ScalarKind::f64> { using T = double; };

template <Rep From, ScalarKind To>
Value convert_impl(Value v, Machine&, SourceRange where) {
    using F = typename RepTraits<From>::T;
    using T = typename KindTraits<To>::T;
    constexpr Rep to_rep = rep_of(To);
    F x = RepTraits<From>::get(v);
    if constexpr (std::is_floating_point_v<F> && std::is_integral_v<T>) {
        // C truncates toward zero; a value whose integer part does not fit is
        // undefined behaviour in C (6.3.1.4) and an error here. The bounds are
        // exact in long double, x86's 64-bit mantissa format.
        const long double lo = static_cast<long double>(std::numeric_limits<T>::min()) - 1.0L;
        const long double hi = static_cast<long double>(std::numeric_limits<T>::max()) + 1.0L;
        const long double lx = x;
        if (!(lx > lo && lx < hi)) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%g", static_cast<double>(x));
            throw_error(where, std::string("value ") + buf + " is out of range for conversion to '" +
                                   scalar_name(To) + "'");
        }
    }
    T t = static_cast<T>(x);
    return RepTraits<to_rep>::make(static_cast<typename RepTraits<to_rep>::T>(t));
}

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

template <class T>
std::string number_text(T x) {
    if constexpr (std::is_floating_point_v<T>) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%g", static_cast<double>(x));
        return buf;
    } else {
        return std::to_string(x);
    }
}

template <Rep R>
const char* rep_name() {
    return scalar_name(kind_of(R));
}

template <Rep R>
[[noreturn]] void overflow(SourceRange where, typename RepTraits<R>::T a, const char* op, typename RepTraits<R>::T b) {
    throw_error(where, "signed integer overflow: " + number_text(a) + " " + op + " " + number_text(b) +
                           " cannot be represented in type '" + rep_name<R>() + "'");
}

template <ArithOp Op, Rep R>
Value binary_impl(Value va, Value vb, Machine&, SourceRange where) {
    using T = typename RepTraits<R>::T;
    constexpr bool floating = std::is_floating_point_v<T>;
    constexpr bool is_signed_int = std::is_signed_v<T> && !floating;
    T a = RepTraits<R>::get(va);
    if constexpr (Op == ArithOp::shl || Op == ArithOp::shr) {
        if constexpr (floating) {
            return va;  // rejected by the resolver
        } else {
            const std::int64_t n = vb.l;
            constexpr int bits = sizeof(T) * 8;
            if (n < 0 || n >= bits)
                throw_error(where, "shift count " + std::to_string(n) + " is out of range for type '" +
                                       rep_name<R>() + "' (" + std::to_string(bits) + " bits)");
            if constexpr (Op == ArithOp::shr) {
                return RepTraits<R>::make(static_cast<T>(a >> n));
            } else {
                if constexpr (is_signed_int) {
                    if (a < 0)
                        throw_error(where, "left shift of negative value " + number_text(a));
                    if (a > (std::numeric_limits<T>::max() >> n))
                        throw_error(where, "left shift of " + number_text(a) + " by " + std::to_string(n) +
                                               " places cannot be represented in type '" + rep_name<R>() + "'");
                }
                return RepTraits<R>::make(static_cast<T>(a << n));
            }
        }
    } else {
        T b = RepTraits<R>::get(vb);
        if constexpr (Op == ArithOp::lt) return make_int(a < b);
        else if constexpr (Op == ArithOp::gt) return make_int(a > b);
        else if constexpr (Op == ArithOp::le) return make_int(a <= b);
        else if constexpr (Op == ArithOp::ge) return make_int(a >= b);
        else if constexpr (Op == ArithOp::eq) return make_int(a == b);
        else if constexpr (Op == ArithOp::ne) return make_int(a != b);
        else if constexpr (Op == ArithOp::add) {
            if constexpr (is_signed_int) {
                T r;
                if (__builtin_add_overflow(a, b, &r)) overflow<R>(where, a, "+", b);
                return RepTraits<R>::make(r);
            } else {
                return RepTraits<R>::make(static_cast<T>(a + b));
            }
        } else if constexpr (Op == ArithOp::sub) {
            if constexpr (is_signed_int) {
                T r;
                if (__builtin_sub_overflow(a, b, &r)) overflow<R>(where, a, "-", b);
                return RepTraits<R>::make(r);
            } else {
                return RepTraits<R>::make(static_cast<T>(a - b));
            }
        } else if constexpr (Op == ArithOp::mul) {
            if constexpr (is_signed_int) {
                T r;
                if (__builtin_mul_overflow(a, b, &r)) overflow<R>(where, a, "*", b);
                return RepTraits<R>::make(r);
            } else {
                return RepTraits<R>::make(static_cast<T>(a * b));
            }
        } else if constexpr (Op == ArithOp::div || Op == ArithOp::mod) {
            if constexpr (floating) {
                if constexpr (Op == ArithOp::div) return RepTraits<R>::make(a / b);
                else return va;  // rejected by the resolver
            } else {
                if (b == 0) throw_error(where, Op == ArithOp::div ? "division by zero" : "remainder by zero");
                if constexpr (is_signed_int) {
                    if (a == std::numeric_limits<T>::min() && b == -1)
                        overflow<R>(where, a, Op == ArithOp::div ? "/" : "%", b);
                }
                return RepTraits<R>::make(static_cast<T>(Op == ArithOp::div ? a / b : a % b));
            }
        } else {
            if constexpr (floating) {
                return va;  // rejected by the resolver
            } else if constexpr (Op == ArithOp::bit_and) {
                return RepTraits<R>::make(static_cast<T>(a & b));
            } else if constexpr (Op == ArithOp::bit_or) {
                return RepTraits<R>::make(static_cast<T>(a | b));
            } else {
                return RepTraits<R>::make(static_cast<T>(a ^ b));
            }
        }
    }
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

template <Rep R>
Value negate_impl(Value v, Machine&, SourceRange where) {
    using T = typename RepTraits<R>::T;
    T a = RepTraits<R>::get(v);
    if constexpr (std::is_signed_v<T> && !std::is_floating_point_v<T>) {
        if (a == std::numeric_limits<T>::min())
            throw_error(where, "signed integer overflow: -(" + number_text(a) + ") cannot be represented in type '" +
                                   rep_name<R>() + "'");
    }
    return RepTraits<R>::make(static_cast<T>(-a));
}

template <Rep R>
Value bit_not_impl(Value v, Machine&, SourceRange) {
    using T = typename RepTraits<R>::T;
    if constexpr (std::is_floating_point_v<T>) {
        return v;  // rejected by the resolver
    } else {
        return RepTraits<R>::make(static_cast<T>(~RepTraits<R>::get(v)));
    }
}

}  // namespace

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
    std::uint64_t rows = b.len / stride;
    if (i < 0 || static_cast<std::uint64_t>(i) >= rows) index_out_of_bounds(range, i, rows);
    return {b.addr + static_cast<std::uint32_t>(i) * stride, stride};
}

std::uint32_t IndexElement::address(Machine& m) const {
    Ptr b = base->region(m);
    std::int64_t i = index->eval(m).l;
    if (i < 0 || static_cast<std::uint64_t>(i) >= b.len) index_out_of_bounds(range, i, b.len);
    return b.addr + static_cast<std::uint32_t>(i);
}

Ptr AddressOfElement::region(Machine& m) const {
    Ptr b = element->base->region(m);
    std::int64_t i = element->index->eval(m).l;
    if (i < 0 || static_cast<std::uint64_t>(i) >= b.len) index_out_of_bounds(element->range, i, b.len);
    return {b.addr + static_cast<std::uint32_t>(i), b.len - static_cast<std::uint32_t>(i)};
}

Value CompoundAssign::eval(Machine& m) const {
    std::uint32_t a = target->address(m);
    Value rhs = value->eval(m);  // may call functions and move memory: read the target after
    const Cell& c = m.mem[a];
    if (!c.init) target->uninitialized(m);
    Value old = c.v;
    Value result = to_target(op(to_common(old, m, range), rhs, m, range), m, range);
    m.mem[a] = {result, true};
    return yields_old ? old : result;
}

Value call_function(Machine& m, const Function& f, const Value* args, std::size_t count, SourceRange where) {
    if (m.depth >= m.max_depth)
        throw_error(where, "call depth limit of " + std::to_string(m.max_depth) + " exceeded in call to '" + f.name + "'",
                    "unbounded recursion? the limit is RunOptions::max_call_depth");
    const std::uint32_t base = m.sp;
    const std::uint64_t top = static_cast<std::uint64_t>(base) + f.frame_size;
    m.reserve_cells(top, where);
    for (std::size_t i = 0; i < count; ++i) m.mem[base + i] = {args[i], true};
    for (std::uint32_t i = static_cast<std::uint32_t>(count); i < f.frame_size; ++i) m.mem[base + i].init = false;
    const std::uint32_t saved_fp = m.fp;
    m.sp = static_cast<std::uint32_t>(top);
    m.fp = base;
    ++m.depth;
    Flow flow = f.body->exec(m);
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

Value UserCall::eval(Machine& m) const {
    const Function& f = *function;
    if (m.depth >= m.max_depth)
        throw_error(range, "call depth limit of " + std::to_string(m.max_depth) + " exceeded in call to '" + f.name + "'",
                    "unbounded recursion? the limit is RunOptions::max_call_depth");
    // The frame is claimed before the arguments run, so calls inside them build above it.
    const std::uint32_t base = m.sp;
    const std::uint64_t top = static_cast<std::uint64_t>(base) + f.frame_size;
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
    Flow flow = f.body->exec(m);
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

Flow InitObject::exec(Machine& m) const {
    const std::uint32_t b = local ? m.fp + base : base;
    for (std::uint32_t i = 0; i < len; ++i) m.mem[b + i] = {zero, true};
    for (std::size_t i = 0; i < values.size(); ++i) {
        Value v = values[i]->eval(m);
        m.mem[b + offsets[i]] = {v, true};
    }
    return Flow::normal;
}

}  // namespace glim::interp
