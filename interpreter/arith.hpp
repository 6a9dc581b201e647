// C's arithmetic on typed Values, as templates: conversions (6.3.1), the binary
// operators with glim's checks for what C leaves undefined (signed overflow,
// division by zero, shifts out of range) and the unary operators. nodes.cpp
// turns them into function pointers and typed nodes.
#pragma once

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

#include "interpreter/nodes.hpp"

namespace glim::interp::arith {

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


}  // namespace glim::interp::arith
