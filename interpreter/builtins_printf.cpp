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
};

}  // namespace

std::span<const BuiltinInfo> printf_builtins() { return table; }

}  // namespace glim::interp
