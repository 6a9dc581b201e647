// <math.h> and <stdlib.h>: each math function runs the C library's at the precision of its
// C prototype (sinf in float, sin in double), so results match a C build bit for bit; the
// stdlib functions are C's with every undefined case (abs(INT_MIN), atoi out of range) an error.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "interpreter/run.hpp"

#include "interpreter/builtins.hpp"

namespace glim::interp {

namespace {

template <double (*F)(double)>
Value d1(Machine&, const Value* a, const BuiltinCall&) {
    Value v;
    v.d = F(a[0].d);
    return v;
}
template <double (*F)(double, double)>
Value d2(Machine&, const Value* a, const BuiltinCall&) {
    Value v;
    v.d = F(a[0].d, a[1].d);
    return v;
}
template <float (*F)(float)>
Value f1(Machine&, const Value* a, const BuiltinCall&) {
    Value v;
    v.f = F(a[0].f);
    return v;
}
template <float (*F)(float, float)>
Value f2(Machine&, const Value* a, const BuiltinCall&) {
    Value v;
    v.f = F(a[0].f, a[1].f);
    return v;
}

// Named wrappers: taking the address of an overloaded std:: function is ill-formed.
double c_sqrt(double x) { return std::sqrt(x); }
double c_sin(double x) { return std::sin(x); }
double c_cos(double x) { return std::cos(x); }
double c_tan(double x) { return std::tan(x); }
double c_asin(double x) { return std::asin(x); }
double c_acos(double x) { return std::acos(x); }
double c_atan(double x) { return std::atan(x); }
double c_exp(double x) { return std::exp(x); }
double c_log(double x) { return std::log(x); }
double c_log10(double x) { return std::log10(x); }
double c_fabs(double x) { return std::fabs(x); }
double c_floor(double x) { return std::floor(x); }
double c_ceil(double x) { return std::ceil(x); }
double c_round(double x) { return std::round(x); }
double c_atan2(double y, double x) { return std::atan2(y, x); }
double c_pow(double x, double y) { return std::pow(x, y); }
double c_fmod(double x, double y) { return std::fmod(x, y); }
double c_fmin(double x, double y) { return std::fmin(x, y); }
double c_fmax(double x, double y) { return std::fmax(x, y); }
double c_hypot(double x, double y) { return std::hypot(x, y); }
float c_sqrtf(float x) { return std::sqrt(x); }
float c_sinf(float x) { return std::sin(x); }
float c_cosf(float x) { return std::cos(x); }
float c_tanf(float x) { return std::tan(x); }
float c_asinf(float x) { return std::asin(x); }
float c_acosf(float x) { return std::acos(x); }
float c_atanf(float x) { return std::atan(x); }
float c_expf(float x) { return std::exp(x); }
float c_logf(float x) { return std::log(x); }
float c_log10f(float x) { return std::log10(x); }
float c_fabsf(float x) { return std::fabs(x); }
float c_floorf(float x) { return std::floor(x); }
float c_ceilf(float x) { return std::ceil(x); }
float c_roundf(float x) { return std::round(x); }
float c_atan2f(float y, float x) { return std::atan2(y, x); }
float c_powf(float x, float y) { return std::pow(x, y); }
float c_fmodf(float x, float y) { return std::fmod(x, y); }
float c_fminf(float x, float y) { return std::fmin(x, y); }
float c_fmaxf(float x, float y) { return std::fmax(x, y); }
float c_hypotf(float x, float y) { return std::hypot(x, y); }

Value abs_int(Machine&, const Value* a, const BuiltinCall& call) {
    // abs(INT_MIN) is undefined behaviour in C.
    if (a[0].i == std::numeric_limits<std::int32_t>::min())
        throw_error(call.range, "abs(-2147483648) cannot be represented in type 'int'");
    return make_int(a[0].i < 0 ? -a[0].i : a[0].i);
}

Value abs_long(Machine&, const Value* a, const BuiltinCall& call) {
    if (a[0].l == std::numeric_limits<std::int64_t>::min())
        throw_error(call.range, std::string(call.name) + "(-9223372036854775808) cannot be represented in type 'long'");
    Value v;
    v.l = a[0].l < 0 ? -a[0].l : a[0].l;
    return v;
}

// --- <stdlib.h> ---
Value exit_program(Machine&, const Value*, const BuiltinCall&) { throw ProgramExit{}; }
Value abort_program(Machine&, const Value*, const BuiltinCall& call) {
    throw_error(call.range, "the program called abort()", "abort ends a C program abnormally (SIGABRT)");
}

/// strtol on a string literal: the value and whether it is out of long's range.
long parse_long(const std::string& text, int base, bool& overflow) {
    errno = 0;
    const long v = std::strtol(text.c_str(), nullptr, base);
    overflow = errno == ERANGE;
    return v;
}
Value atoi_builtin(Machine& m, const Value* a, const BuiltinCall& call) {
    bool overflow = false;
    const std::string text = call.text(m, a, 0);
    const long v = parse_long(text, 10, overflow);
    // atoi of a value int cannot hold is undefined in C (glibc truncates strtol's result).
    if (overflow || v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
        throw_error(call.args[0]->range,
                    "atoi(\"" + text + "\"): the value cannot be represented in type 'int'");
    return make_int(static_cast<std::int32_t>(v));
}
Value atol_builtin(Machine& m, const Value* a, const BuiltinCall& call) {
    bool overflow = false;
    const std::string text = call.text(m, a, 0);
    Value v;
    v.l = parse_long(text, 10, overflow);
    if (overflow)
        throw_error(call.args[0]->range, std::string(call.name) + "(\"" + text +
                                             "\"): the value cannot be represented in type 'long'");
    return v;
}
Value strtol_builtin(Machine& m, const Value* a, const BuiltinCall& call) {
    // Defined for every input: out of range gives LONG_MIN or LONG_MAX, a bad base 0.
    bool overflow = false;
    Value v;
    v.l = parse_long(call.text(m, a, 0), a[2].i, overflow);
    return v;
}
Value atof_builtin(Machine& m, const Value* a, const BuiltinCall& call) {
    Value v;
    v.d = std::strtod(call.text(m, a, 0).c_str(), nullptr);
    return v;
}
Value rand_builtin(Machine& m, const Value*, const BuiltinCall&) { return make_int(m.random.next()); }
Value srand_builtin(Machine& m, const Value* a, const BuiltinCall&) {
    m.random.seed(a[0].u);
    return {};
}

const BuiltinInfo table[] = {
    {"sqrt", 'd', "d", &d1<c_sqrt>},     {"sin", 'd', "d", &d1<c_sin>},       {"cos", 'd', "d", &d1<c_cos>},
    {"tan", 'd', "d", &d1<c_tan>},       {"asin", 'd', "d", &d1<c_asin>},     {"acos", 'd', "d", &d1<c_acos>},
    {"atan", 'd', "d", &d1<c_atan>},     {"exp", 'd', "d", &d1<c_exp>},       {"log", 'd', "d", &d1<c_log>},
    {"log10", 'd', "d", &d1<c_log10>},   {"fabs", 'd', "d", &d1<c_fabs>},     {"floor", 'd', "d", &d1<c_floor>},
    {"ceil", 'd', "d", &d1<c_ceil>},     {"round", 'd', "d", &d1<c_round>},   {"atan2", 'd', "dd", &d2<c_atan2>},
    {"pow", 'd', "dd", &d2<c_pow>},      {"fmod", 'd', "dd", &d2<c_fmod>},    {"fmin", 'd', "dd", &d2<c_fmin>},
    {"fmax", 'd', "dd", &d2<c_fmax>},    {"hypot", 'd', "dd", &d2<c_hypot>},
    {"sqrtf", 'f', "f", &f1<c_sqrtf>},   {"sinf", 'f', "f", &f1<c_sinf>},     {"cosf", 'f', "f", &f1<c_cosf>},
    {"tanf", 'f', "f", &f1<c_tanf>},     {"asinf", 'f', "f", &f1<c_asinf>},   {"acosf", 'f', "f", &f1<c_acosf>},
    {"atanf", 'f', "f", &f1<c_atanf>},   {"expf", 'f', "f", &f1<c_expf>},     {"logf", 'f', "f", &f1<c_logf>},
    {"log10f", 'f', "f", &f1<c_log10f>}, {"fabsf", 'f', "f", &f1<c_fabsf>},   {"floorf", 'f', "f", &f1<c_floorf>},
    {"ceilf", 'f', "f", &f1<c_ceilf>},   {"roundf", 'f', "f", &f1<c_roundf>}, {"atan2f", 'f', "ff", &f2<c_atan2f>},
    {"powf", 'f', "ff", &f2<c_powf>},    {"fmodf", 'f', "ff", &f2<c_fmodf>},  {"fminf", 'f', "ff", &f2<c_fminf>},
    {"fmaxf", 'f', "ff", &f2<c_fmaxf>},  {"hypotf", 'f', "ff", &f2<c_hypotf>},
    {"abs", 'i', "i", &abs_int},
    {"labs", 'l', "l", &abs_long},
    {"llabs", 'l', "l", &abs_long},
    {"exit", 'v', "i", &exit_program},
    {"abort", 'v', "", &abort_program},
    {"atoi", 'i', "s", &atoi_builtin},
    {"atol", 'l', "s", &atol_builtin},
    {"atoll", 'l', "s", &atol_builtin},
    {"atof", 'd', "s", &atof_builtin},
    {"strtod", 'd', "sn", &atof_builtin},
    {"strtol", 'l', "sni", &strtol_builtin},
    {"rand", 'i', "", &rand_builtin},
    {"srand", 'v', "u", &srand_builtin},
};

}  // namespace

std::span<const BuiltinInfo> math_builtins() { return table; }

}  // namespace glim::interp
