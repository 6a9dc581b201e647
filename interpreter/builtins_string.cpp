// <string.h>, <ctype.h>, sprintf/snprintf and time(): the C library functions programs use
// on char strings. Strings live in glim's checked memory, one char per cell, so every
// function reads and writes through the same bounds and initialisation checks as the
// program's own code; what C leaves undefined (a missing NUL, an overflowing copy,
// overlapping copies) is an error at the call.
#include <algorithm>
#include <string>
#include <string_view>

#include "interpreter/builtins.hpp"

namespace glim::interp {

namespace {

using thunk::Args;
using thunk::Call;

std::string arg_text(Machine& m, Call c, Args a, std::size_t i) { return c.text(m, a, i); }

/// At most `limit` characters of the string at argument `i`, stopping at its NUL: strncmp and
/// strncpy read no further, so an unterminated array is fine when it is long enough.
std::string bounded_text(Machine& m, Call c, Args a, std::size_t i, std::uint64_t limit) {
    const Ptr p = a[i].p;
    if (is_null(p)) throw_error(c.args[i]->range, std::string(c.name) + ": argument " + std::to_string(i + 1) + " is a null pointer, not a string");
    std::string out;
    for (std::uint64_t k = 0; k < limit; ++k) {
        if (k >= p.len)
            throw_error(c.args[i]->range, std::string(c.name) + " reads past the end of argument " + std::to_string(i + 1) +
                                              " (" + std::to_string(p.len) + " characters) before finding its NUL");
        const Cell& cell = m.mem[p.addr + k];
        if (!cell.init)
            throw_error(c.args[i]->range, std::string(c.name) + " reads character " + std::to_string(k) + " of argument " +
                                              std::to_string(i + 1) + ", which is uninitialized");
        const char ch = static_cast<char>(cell.v.i);
        if (ch == '\0') break;
        out += ch;
    }
    return out;
}

Value char_value(char ch, ScalarKind k) {
    return make_int(k == ScalarKind::u8 ? static_cast<unsigned char>(ch) : static_cast<signed char>(ch));
}

/// Writes `s` (and a NUL if `nul`) at cell `offset` of the buffer at argument `i`.
void write_chars(Machine& m, Call c, Args a, std::size_t i, std::uint32_t offset, std::string_view s, bool nul) {
    const Ptr p = a[i].p;
    const SourceRange where = c.args[i]->range;
    if (is_null(p)) throw_error(where, std::string(c.name) + ": argument " + std::to_string(i + 1) + " is a null pointer");
    const std::uint64_t need = std::uint64_t{offset} + s.size() + (nul ? 1 : 0);
    if (need > p.len)
        throw_error(where, std::string(c.name) + " writes " + std::to_string(need) + " characters" + (nul ? " (with the NUL)" : "") +
                               " to argument " + std::to_string(i + 1) + ", which has room for only " + std::to_string(p.len),
                    "the C program would overflow the array; make it larger");
    if (need > 0) m.check_writable(p.addr, c.range);
    const ScalarKind k = c.arg_kinds[i];
    for (std::size_t j = 0; j < s.size(); ++j) m.mem[p.addr + offset + j] = {char_value(s[j], k), true};
    if (nul) m.mem[p.addr + offset + s.size()] = {make_int(0), true};
}

/// Copying between overlapping objects is undefined in C (strcpy, strcat, memcpy).
void check_no_overlap(Call c, Ptr dst, std::uint64_t dst_cells, Ptr src, std::uint64_t src_cells) {
    const std::uint64_t d0 = dst.addr, d1 = d0 + dst_cells, s0 = src.addr, s1 = s0 + src_cells;
    if (dst_cells && src_cells && d0 < s1 && s0 < d1)
        throw_error(c.range, std::string(c.name) + ": the source and destination overlap",
                    "copying between overlapping objects is undefined in C; use memmove for arrays");
}

Value pointer_into(Ptr p, std::uint32_t k) {
    Value v{};
    v.p = {p.addr + k, p.len - k};
    return v;
}

// --- <string.h> ---
Value strlen_builtin(Machine& m, Args a, Call c) {
    Value v{};
    v.ul = arg_text(m, c, a, 0).size();
    return v;
}
int sign(int x) { return (x > 0) - (x < 0); }
Value strcmp_builtin(Machine& m, Args a, Call c) {
    // glibc compares as unsigned char and returns the difference's sign in practice;
    // C promises only the sign, so glim gives -1, 0 or 1.
    const std::string x = arg_text(m, c, a, 0), y = arg_text(m, c, a, 1);
    return make_int(sign(std::string_view(x).compare(y)));
}
Value strncmp_builtin(Machine& m, Args a, Call c) {
    const std::uint64_t n = a[2].ul;
    const std::string x = bounded_text(m, c, a, 0, n), y = bounded_text(m, c, a, 1, n);
    return make_int(sign(std::string_view(x).compare(y)));
}
Value strcpy_builtin(Machine& m, Args a, Call c) {
    const std::string s = arg_text(m, c, a, 1);
    check_no_overlap(c, a[0].p, s.size() + 1, a[1].p, s.size() + 1);
    write_chars(m, c, a, 0, 0, s, true);
    return a[0];
}
Value strncpy_builtin(Machine& m, Args a, Call c) {
    // Copies at most n characters and pads with NULs to n; no NUL when the source is longer.
    const std::uint64_t n = a[2].ul;
    const std::string s = bounded_text(m, c, a, 1, n);
    std::string out = s;
    if (n > a[0].p.len)
        throw_error(c.args[0]->range, std::string(c.name) + " writes " + std::to_string(n) + " characters to argument 1, which has room for only " +
                                          std::to_string(a[0].p.len));
    out.resize(static_cast<std::size_t>(n), '\0');
    check_no_overlap(c, a[0].p, n, a[1].p, std::min<std::uint64_t>(s.size() + 1, n));
    write_chars(m, c, a, 0, 0, out, false);
    return a[0];
}
Value strcat_builtin(Machine& m, Args a, Call c) {
    const std::string d = arg_text(m, c, a, 0), s = arg_text(m, c, a, 1);
    check_no_overlap(c, a[0].p, d.size() + s.size() + 1, a[1].p, s.size() + 1);
    write_chars(m, c, a, 0, static_cast<std::uint32_t>(d.size()), s, true);
    return a[0];
}
Value strncat_builtin(Machine& m, Args a, Call c) {
    const std::string d = arg_text(m, c, a, 0), s = bounded_text(m, c, a, 1, a[2].ul);
    check_no_overlap(c, a[0].p, d.size() + s.size() + 1, a[1].p, s.size());
    write_chars(m, c, a, 0, static_cast<std::uint32_t>(d.size()), s, true);
    return a[0];
}
Value find_result(Ptr p, std::size_t pos) {
    if (pos == std::string::npos) return Value{};  // the null pointer
    return pointer_into(p, static_cast<std::uint32_t>(pos));
}
Value strchr_builtin(Machine& m, Args a, Call c) {
    const std::string s = arg_text(m, c, a, 0);
    const char ch = static_cast<char>(a[1].i);
    // The terminating NUL is part of the string for strchr and strrchr (C99 7.21.5.2).
    return find_result(a[0].p, ch == '\0' ? s.size() : s.find(ch));
}
Value strrchr_builtin(Machine& m, Args a, Call c) {
    const std::string s = arg_text(m, c, a, 0);
    const char ch = static_cast<char>(a[1].i);
    return find_result(a[0].p, ch == '\0' ? s.size() : s.rfind(ch));
}
Value strstr_builtin(Machine& m, Args a, Call c) {
    const std::string s = arg_text(m, c, a, 0), t = arg_text(m, c, a, 1);
    return find_result(a[0].p, s.find(t));
}

/// The bytes and cells of one element of array argument `i`, for memset and memcpy.
struct ElementSize {
    std::uint64_t bytes;
    std::uint32_t cells;
};
ElementSize element_size(Call c, std::size_t i) {
    if (i < c.records.size() && c.records[i]) return {c.records[i]->bytes, c.records[i]->cells};
    return {scalar_bytes(c.arg_kinds[i]), 1};
}
/// How many whole elements `n` bytes are: glim's memory holds typed values, so a byte count
/// that splits an element cannot be given C's meaning.
std::uint32_t whole_elements(Call c, std::size_t i, std::uint64_t n, ElementSize e) {
    if (n % e.bytes != 0)
        throw_error(c.args[2]->range, std::string(c.name) + " of " + std::to_string(n) + " bytes does not cover whole elements of argument " +
                                          std::to_string(i + 1) + " (" + std::to_string(e.bytes) + " bytes each)",
                    "glim's memory holds typed values; pass a multiple of sizeof the element");
    return static_cast<std::uint32_t>(std::min<std::uint64_t>(n / e.bytes, 0xffffffffu));
}
void check_cells(Call c, std::size_t i, Ptr p, std::uint64_t cells, std::uint64_t n) {
    if (cells > p.len)
        throw_error(c.args[i]->range, std::string(c.name) + " of " + std::to_string(n) + " bytes reaches past the end of argument " +
                                          std::to_string(i + 1));
    if (cells && is_null(p)) throw_error(c.args[i]->range, std::string(c.name) + ": argument " + std::to_string(i + 1) + " is a null pointer");
}

Value memset_builtin(Machine& m, Args a, Call c) {
    const ElementSize e = element_size(c, 0);
    const std::uint64_t n = a[2].ul;
    const std::uint64_t cells = std::uint64_t{whole_elements(c, 0, n, e)} * e.cells;
    const Ptr p = a[0].p;
    check_cells(c, 0, p, cells, n);
    if (cells == 0) return {};
    m.check_writable(p.addr, c.range);
    const auto byte = static_cast<unsigned char>(a[1].i);
    const ScalarKind k = c.arg_kinds[0];
    const bool is_char = e.cells == 1 && (k == ScalarKind::i8 || k == ScalarKind::u8);
    Value v{};
    if (is_char) {
        v = char_value(static_cast<char>(byte), k);
    } else if (byte == 0xff && e.cells == 1 && is_integer(k)) {
        // Every byte 0xff: -1 in a signed type, the maximum in an unsigned one.
        if (rep_of(k) == Rep::i32) v = make_int(k == ScalarKind::u16 ? 0xffff : -1);
        else if (rep_of(k) == Rep::u32) v.u = 0xffffffffu;
        else v.ul = ~std::uint64_t{0};
    } else if (byte != 0) {
        throw_error(c.args[1]->range, "memset with the byte " + std::to_string(byte) + " on an array of '" +
                                          (c.records.size() > 0 && c.records[0] ? "struct" : scalar_name(k)) + "' is not supported",
                    "glim's memory holds typed values: memset may fill char arrays with any byte, other objects with 0 (or 0xff for integers)");
    }
    m.charge(cells, c.range);
    for (std::uint64_t j = 0; j < cells; ++j) m.mem[p.addr + j] = {v, true};
    return {};
}
Value memcpy_builtin(Machine& m, Args a, Call c) {
    const ElementSize e = element_size(c, 0), f = element_size(c, 1);
    const bool same = c.arg_kinds[0] == c.arg_kinds[1] &&
                      (c.records.size() > 1 ? c.records[0] == c.records[1] : c.records.empty() || !c.records[0]);
    if (!same || e.bytes != f.bytes)
        throw_error(c.range, std::string(c.name) + " between objects of different types is not supported",
                    "glim's memory holds typed values; copy between arrays of one element type");
    const std::uint64_t n = a[2].ul;
    const std::uint64_t cells = std::uint64_t{whole_elements(c, 0, n, e)} * e.cells;
    const Ptr dst = a[0].p, src = a[1].p;
    check_cells(c, 0, dst, cells, n);
    check_cells(c, 1, src, cells, n);
    if (cells == 0) return {};
    if (std::string_view(c.name) == "memcpy") check_no_overlap(c, dst, cells, src, cells);
    m.check_writable(dst.addr, c.range);
    m.charge(cells, c.range);
    if (!c.records.empty() && c.records[0] && dst.addr < m.fp)
        for (std::uint64_t r = 0; r < cells; r += e.cells)
            for (std::uint32_t pc : c.records[0]->pointer_cells)
                if (m.mem[src.addr + r + pc].init) m.check_pointer_store(static_cast<std::uint32_t>(dst.addr + r + pc), m.mem[src.addr + r + pc].v.p, c.range);
    std::copy_n(m.mem + src.addr, cells, m.mem + dst.addr);  // copy_n is memmove-safe for trivially copyable cells
    return {};
}

// --- sprintf, snprintf ---
Value sprintf_builtin(Machine& m, Args a, Call c) {
    const std::string out = format_text(m, a, c, 1);
    write_chars(m, c, a, 0, 0, out, true);
    return make_int(static_cast<std::int32_t>(out.size()));
}
Value vsprintf_builtin(Machine& m, Args a, Call c) {
    const std::string out = format_va_list(m, a, c, 1, 2);
    write_chars(m, c, a, 0, 0, out, true);
    return make_int(static_cast<std::int32_t>(out.size()));
}
Value vsnprintf_builtin(Machine& m, Args a, Call c) {
    const std::string out = format_va_list(m, a, c, 2, 3);
    const std::uint64_t n = a[1].ul;
    if (n > 0) write_chars(m, c, a, 0, 0, std::string_view(out).substr(0, static_cast<std::size_t>(std::min<std::uint64_t>(n - 1, out.size()))), true);
    return make_int(static_cast<std::int32_t>(out.size()));
}
Value snprintf_builtin(Machine& m, Args a, Call c) {
    const std::string out = format_text(m, a, c, 2);
    const std::uint64_t n = a[1].ul;
    if (n > 0) write_chars(m, c, a, 0, 0, std::string_view(out).substr(0, static_cast<std::size_t>(std::min<std::uint64_t>(n - 1, out.size()))), true);
    return make_int(static_cast<std::int32_t>(out.size()));
}

// --- <ctype.h>, in the "C" locale ---
int ctype_arg(Call c, Args a) {
    const int ch = a[0].i;
    // C99 7.4p1: the argument must be EOF or representable as unsigned char.
    if (ch != -1 && (ch < 0 || ch > 255))
        throw_error(c.args[0]->range, std::string(c.name) + "(" + std::to_string(ch) + "): the argument must be EOF or an unsigned char value",
                    "cast a char to unsigned char first: " + std::string(c.name) + "((unsigned char)ch)");
    return ch;
}
// glibc's classification bits (ctype.h's _ISupper ... _ISalnum on a little-endian machine):
// the nonzero value glibc's macros give, so `printf("%d", isdigit('7'))` prints 2048 as the C
// build does. The classes are those of the "C" locale.
enum CtypeBit : int {
    upper = 256, lower = 512, alpha = 1024, digit = 2048, xdigit = 4096, space = 8192,
    print = 16384, graph = 32768, cntrl = 2, punct = 4, alnum = 8,
};
bool in_class(int ch, CtypeBit bit) {
    if (ch < 0 || ch > 127) return false;  // EOF and the bytes above ASCII are in no class in "C"
    const bool is_upper = ch >= 'A' && ch <= 'Z', is_lower = ch >= 'a' && ch <= 'z', is_digit = ch >= '0' && ch <= '9';
    const bool is_graph = ch > ' ' && ch < 127;
    switch (bit) {
        case upper: return is_upper;
        case lower: return is_lower;
        case alpha: return is_upper || is_lower;
        case digit: return is_digit;
        case xdigit: return is_digit || (ch >= 'a' && ch <= 'f') || (ch >= 'A' && ch <= 'F');
        case space: return ch == ' ' || (ch >= '\t' && ch <= '\r');
        case print: return is_graph || ch == ' ';
        case graph: return is_graph;
        case cntrl: return ch < ' ' || ch == 127;
        case punct: return is_graph && !is_upper && !is_lower && !is_digit;
        case alnum: return is_upper || is_lower || is_digit;
    }
    return false;
}
template <CtypeBit B>
Value classify(Machine&, Args a, Call c) {
    return make_int(in_class(ctype_arg(c, a), B) ? B : 0);
}
Value toupper_builtin(Machine&, Args a, Call c) {
    const int ch = ctype_arg(c, a);
    return make_int(ch >= 'a' && ch <= 'z' ? ch - 'a' + 'A' : ch);
}
Value tolower_builtin(Machine&, Args a, Call c) {
    const int ch = ctype_arg(c, a);
    return make_int(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
}

// --- <time.h> ---
Value time_builtin(Machine& m, Args, Call) {
    // The virtual clock, so a program seeding rand with time(NULL) draws the same image every run.
    Value v{};
    v.l = static_cast<std::int64_t>(m.glut.elapsed_ms / 1000);
    return v;
}

const BuiltinInfo table[] = {
    {"strlen", 'z', "s", &strlen_builtin},
    {"strcmp", 'i', "ss", &strcmp_builtin},
    {"strncmp", 'i', "ssz", &strncmp_builtin},
    {"strcpy", 'C', "cs", &strcpy_builtin},
    {"strncpy", 'C', "csz", &strncpy_builtin},
    {"strcat", 'C', "cs", &strcat_builtin},
    {"strncat", 'C', "csz", &strncat_builtin},
    {"strchr", 'C', "si", &strchr_builtin},
    {"strrchr", 'C', "si", &strrchr_builtin},
    {"strstr", 'C', "ss", &strstr_builtin},
    {"memset", 'v', "Piz", &memset_builtin},
    {"memcpy", 'v', "PVz", &memcpy_builtin},
    {"memmove", 'v', "PVz", &memcpy_builtin},
    {"sprintf", 'i', "cs.", &sprintf_builtin},
    {"snprintf", 'i', "czs.", &snprintf_builtin},
    {"vsprintf", 'i', "csA", &vsprintf_builtin},
    {"vsnprintf", 'i', "czsA", &vsnprintf_builtin},
    {"isalpha", 'i', "i", &classify<alpha>},
    {"isdigit", 'i', "i", &classify<digit>},
    {"isalnum", 'i', "i", &classify<alnum>},
    {"isspace", 'i', "i", &classify<space>},
    {"isupper", 'i', "i", &classify<upper>},
    {"islower", 'i', "i", &classify<lower>},
    {"isprint", 'i', "i", &classify<print>},
    {"ispunct", 'i', "i", &classify<punct>},
    {"isxdigit", 'i', "i", &classify<xdigit>},
    {"iscntrl", 'i', "i", &classify<cntrl>},
    {"isgraph", 'i', "i", &classify<graph>},
    {"toupper", 'i', "i", &toupper_builtin},
    {"tolower", 'i', "i", &tolower_builtin},
    {"time", 'l', "T", &time_builtin},
};

}  // namespace

std::span<const BuiltinInfo> string_builtins() { return table; }

}  // namespace glim::interp
