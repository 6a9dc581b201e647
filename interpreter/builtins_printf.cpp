// printf, fprintf to stdout or stderr, puts, fputs, putchar, fflush: the resolver has
// checked the format against the arguments' types, so
// here each conversion is handed to the C library's snprintf with its own spec,
// which makes the output identical to the same program built as C.
#include <cstdio>
#include <cstring>
#include <ostream>
#include <string>

#include "interpreter/builtins.hpp"
#include "interpreter/run.hpp"

namespace glim::interp {

namespace {

void append(std::string& out, const char* spec, auto value) {
    char buf[512];
    int n = std::snprintf(buf, sizeof buf, spec, value);
    if (n < 0) return;
    if (static_cast<std::size_t>(n) < sizeof buf) {
        out.append(buf, static_cast<std::size_t>(n));
        return;
    }
    std::string big(static_cast<std::size_t>(n) + 1, '\0');
    std::snprintf(big.data(), big.size(), spec, value);
    out.append(big.data(), static_cast<std::size_t>(n));
}

/// Writes to the script's stdout (stream 1) or stderr (2); both count against the output limit.
void emit(Machine& m, const BuiltinCall& call, const std::string& text, int stream = 1) {
    m.output_bytes += text.size();
    if (m.output_bytes > m.options.max_output_bytes)
        throw_error(call.range, "output limit of " + std::to_string(m.options.max_output_bytes) + " bytes exceeded",
                    "the limit is RunOptions::max_output_bytes");
    std::ostream* out = stream == 2 ? m.options.error_output : m.options.output;
    if (out) out->write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace

std::string format_text(Machine& m, const Value* args, const BuiltinCall& call, std::size_t format) {
    const std::string& fmt = *call.texts[format];
    std::string out;
    std::size_t next = format + 1;
    for (std::size_t i = 0; i < fmt.size(); ++i) {
        if (fmt[i] != '%') {
            out += fmt[i];
            continue;
        }
        if (i + 1 < fmt.size() && fmt[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        const std::size_t start = i++;
        while (i < fmt.size() && !std::strchr("diuxXocfFeEgGs", fmt[i])) ++i;
        // Widths above 300 would only make giant strings; C allows them, glim caps them.
        std::string spec = fmt.substr(start, i - start + 1);
        const char conv = fmt[i];
        const std::size_t a = next++;
        if (conv == 's') {
            append(out, spec.c_str(), call.text(m, args, a).c_str());
        } else if (std::strchr("fFeEgG", conv)) {
            append(out, spec.c_str(), args[a].d);
        } else {
            switch (call.arg_kinds[a]) {
                case ScalarKind::i64: append(out, spec.c_str(), static_cast<long>(args[a].l)); break;
                case ScalarKind::u64: append(out, spec.c_str(), static_cast<unsigned long>(args[a].ul)); break;
                case ScalarKind::u32: append(out, spec.c_str(), args[a].u); break;
                default: append(out, spec.c_str(), args[a].i); break;
            }
        }
    }
    return out;
}

std::string format_va_list(Machine& m, const Value* args, const BuiltinCall& call, std::size_t format, std::size_t list) {
    // The format is known only now (it is usually the variadic function's own parameter), so it
    // is checked here against the kinds the variable arguments were passed with, as the
    // resolver checks a literal one: a mismatch is undefined in C.
    const std::string fmt = call.text(m, args, format);
    VaListState s = unpack_va_list(args[list]);
    const VarArgs& va = va_list_args(m, s, call.args[list]->range);
    const SourceRange fr = call.args[format]->range;
    auto fail = [&](const std::string& what) {
        throw_error(fr, std::string(call.name) + ": " + what, "the format is \"" + fmt + "\"");
    };
    std::size_t next = s.next;
    std::string out;
    for (std::size_t i = 0; i < fmt.size(); ++i) {
        if (fmt[i] != '%') {
            out += fmt[i];
            continue;
        }
        if (i + 1 < fmt.size() && fmt[i + 1] == '%') {
            out += '%';
            ++i;
            continue;
        }
        const std::size_t start = i++;
        while (i < fmt.size() && std::strchr("-+ #0", fmt[i])) ++i;
        auto number = [&]() {
            const std::size_t from = i;
            while (i < fmt.size() && fmt[i] >= '0' && fmt[i] <= '9') ++i;
            if (i - from > 4 || (i > from && std::stoi(fmt.substr(from, i - from)) > 4096))
                fail("printf widths and precisions above 4096 are not supported");
        };
        number();
        if (i < fmt.size() && fmt[i] == '.') {
            ++i;
            number();
        }
        if (i < fmt.size() && fmt[i] == '*') fail("'*' widths and precisions are not supported in printf formats");
        int longs = 0;
        while (i < fmt.size() && fmt[i] == 'l') {
            ++longs;
            ++i;
        }
        if (i >= fmt.size()) fail("incomplete conversion specifier at the end of the format string");
        const char conv = fmt[i];
        if (!std::strchr("diuxXocfFeEgGs", conv)) fail(std::string("invalid conversion specifier '") + conv + "'");
        if (next >= va.values.size()) fail("more '%' conversions than variable arguments");
        const ScalarKind k = va.kinds[next];
        const Value v = va.values[next++];
        const std::string spec = fmt.substr(start, i - start + 1);
        const char* passed = k == ScalarKind::i8 ? "char *" : scalar_name(k);
        if (conv == 's') {
            if (k != ScalarKind::i8) fail(std::string("format '%s' expects a string, but the argument is '") + passed + "'");
            append(out, spec.c_str(), read_c_string(m, call, list, v.p).c_str());
        } else if (std::strchr("fFeEgG", conv)) {
            if (k != ScalarKind::f64) fail(std::string("format '%") + conv + "' expects a double, but the argument is '" + passed + "'");
            append(out, spec.c_str(), v.d);
        } else {
            const bool wide = k == ScalarKind::i64 || k == ScalarKind::u64;
            if (k == ScalarKind::i8 || is_floating(k) || (conv == 'c' && longs) || (longs > 0) != wide)
                fail(std::string("format '") + spec + "' does not match the argument's type '" + passed + "'");
            switch (k) {
                case ScalarKind::i64: append(out, spec.c_str(), static_cast<long>(v.l)); break;
                case ScalarKind::u64: append(out, spec.c_str(), static_cast<unsigned long>(v.ul)); break;
                case ScalarKind::u32: append(out, spec.c_str(), v.u); break;
                default: append(out, spec.c_str(), v.i); break;
            }
        }
    }
    return out;
}

namespace {

Value printf_builtin(Machine& m, const Value* args, const BuiltinCall& call) {
    const std::string out = format_text(m, args, call, 0);
    emit(m, call, out);
    return make_int(static_cast<std::int32_t>(out.size()));
}

Value fprintf_builtin(Machine& m, const Value* args, const BuiltinCall& call) {
    const std::string out = format_text(m, args, call, 1);
    emit(m, call, out, args[0].i);
    return make_int(static_cast<std::int32_t>(out.size()));
}

Value puts_builtin(Machine& m, const Value* args, const BuiltinCall& call) {
    const std::string line = call.text(m, args, 0) + "\n";
    emit(m, call, line);
    return make_int(static_cast<std::int32_t>(line.size()));
}

Value fputs_builtin(Machine& m, const Value* args, const BuiltinCall& call) {
    emit(m, call, call.text(m, args, 0), args[1].i);
    return make_int(1);  // glibc's "a nonnegative number" on success
}

Value putchar_builtin(Machine& m, const Value* args, const BuiltinCall& call) {
    const auto c = static_cast<unsigned char>(args[0].i);
    emit(m, call, std::string(1, static_cast<char>(c)));
    return make_int(c);
}

Value vprintf_builtin(Machine& m, const Value* args, const BuiltinCall& call) {
    const std::string out = format_va_list(m, args, call, 0, 1);
    emit(m, call, out);
    return make_int(static_cast<std::int32_t>(out.size()));
}

Value vfprintf_builtin(Machine& m, const Value* args, const BuiltinCall& call) {
    const std::string out = format_va_list(m, args, call, 1, 2);
    emit(m, call, out, args[0].i);
    return make_int(static_cast<std::int32_t>(out.size()));
}

Value fflush_builtin(Machine& m, const Value* args, const BuiltinCall&) {
    std::ostream* out = args[0].i == 2 ? m.options.error_output : m.options.output;
    if (out) out->flush();
    return make_int(0);
}

const BuiltinInfo table[] = {
    {"printf", 'i', "s.", &printf_builtin},
    {"puts", 'i', "s", &puts_builtin},
    {"fprintf", 'i', "Ss.", &fprintf_builtin},
    {"fputs", 'i', "sS", &fputs_builtin},
    {"putchar", 'i', "i", &putchar_builtin},
    {"fflush", 'i', "S", &fflush_builtin},
    {"vprintf", 'i', "sA", &vprintf_builtin},
    {"vfprintf", 'i', "SsA", &vfprintf_builtin},
};

}  // namespace

std::span<const BuiltinInfo> printf_builtins() { return table; }

}  // namespace glim::interp
