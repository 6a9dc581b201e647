#include "grammar/if_expression.hpp"

#include <limits>
#include <set>

#include "grammar/parse_state.hpp"

namespace glim::grammar {

namespace {

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_ident_char(char c) { return is_ident_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

struct Token {
    enum class Kind { number, identifier, punct, end } kind = Kind::end;
    std::string text;
    SourceRange range;
    std::uint64_t value = 0;  ///< numbers
    bool is_unsigned = false;
};

/// A value of #if arithmetic: intmax_t or uintmax_t (both 64-bit here), held as its bits.
struct Value {
    std::uint64_t bits = 0;
    bool is_unsigned = false;

    std::int64_t as_signed() const { return static_cast<std::int64_t>(bits); }
    bool truth() const { return bits != 0; }
};

Value make_bool(bool b) { return {b ? 1u : 0u, false}; }

[[noreturn]] void fail(SourceRange range, std::string message, std::string hint = {}) {
    throw SyntaxError{range, std::move(message), std::move(hint)};
}

/// C99 6.4.4.1 for #if: decimal, octal or hex digits and u/l suffixes; a constant too large
/// for intmax_t is uintmax_t, as gcc treats it.
Token number_token(std::string_view text, SourceRange range) {
    Token t{Token::Kind::number, std::string(text), range};
    std::size_t i = 0;
    unsigned base = 10;
    if (text.size() > 1 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
        base = 16;
        i = 2;
    } else if (text[0] == '0') {
        base = 8;
    }
    std::uint64_t v = 0;
    bool any = base == 8;  // "0" alone is an octal zero
    for (; i < text.size(); ++i) {
        const char c = text[i];
        unsigned d;
        if (is_digit(c)) d = static_cast<unsigned>(c - '0');
        else if (base == 16 && c >= 'a' && c <= 'f') d = static_cast<unsigned>(c - 'a' + 10);
        else if (base == 16 && c >= 'A' && c <= 'F') d = static_cast<unsigned>(c - 'A' + 10);
        else break;
        if (d >= base) fail(range, "invalid digit '" + std::string(1, c) + "' in " + (base == 8 ? "octal" : "decimal") + " constant");
        if (v > (std::numeric_limits<std::uint64_t>::max() - d) / base) fail(range, "integer constant is too large");
        v = v * base + d;
        any = true;
    }
    if (!any) fail(range, "invalid integer constant '" + std::string(text) + "'");
    bool u = false;
    int longs = 0;
    for (; i < text.size(); ++i) {
        const char c = text[i];
        if ((c == 'u' || c == 'U') && !u) u = true;
        else if ((c == 'l' || c == 'L') && longs < 2) ++longs;
        else if (c == '.' || c == 'e' || c == 'E' || c == 'p' || c == 'P' || c == 'f' || c == 'F')
            fail(range, "floating constant in preprocessor expression");
        else fail(range, "invalid suffix '" + std::string(text.substr(i)) + "' on integer constant");
    }
    t.value = v;
    t.is_unsigned = u || v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    return t;
}

/// A character constant's value: an int holding a (signed) char, as gcc on x86-64.
Token char_token(std::string_view text, SourceRange range) {
    if (text.size() < 3 || text.back() != '\'') fail(range, "missing terminating ' character");
    std::string_view body = text.substr(1, text.size() - 2);
    unsigned v = 0;
    if (body[0] != '\\') {
        if (body.size() != 1) fail(range, "multi-character constants are not supported by glim");
        v = static_cast<unsigned char>(body[0]);
    } else if (body.size() >= 2) {
        const char e = body[1];
        switch (e) {
            case 'n': v = '\n'; break;
            case 't': v = '\t'; break;
            case 'r': v = '\r'; break;
            case 'a': v = '\a'; break;
            case 'b': v = '\b'; break;
            case 'f': v = '\f'; break;
            case 'v': v = '\v'; break;
            case '\\': case '\'': case '"': case '?': v = static_cast<unsigned char>(e); break;
            case 'x':
                for (std::size_t k = 2; k < body.size(); ++k) {
                    const char c = body[k];
                    const unsigned d = is_digit(c) ? c - '0' : (c | 0x20) >= 'a' && (c | 0x20) <= 'f' ? (c | 0x20) - 'a' + 10 : 99u;
                    if (d == 99u) fail(range, "invalid hexadecimal escape");
                    v = (v * 16 + d) & 0xffu;
                }
                break;
            default:
                if (e < '0' || e > '7') fail(range, "unknown escape sequence '\\" + std::string(1, e) + "'");
                for (std::size_t k = 1; k < body.size() && k < 4; ++k) {
                    if (body[k] < '0' || body[k] > '7') fail(range, "invalid octal escape");
                    v = (v * 8 + static_cast<unsigned>(body[k] - '0')) & 0xffu;
                }
        }
    }
    Token t{Token::Kind::number, std::string(text), range};
    t.value = static_cast<std::uint64_t>(static_cast<std::int64_t>(static_cast<signed char>(v)));
    return t;
}

/// Splits #if text into tokens, resolving `defined` and replacing object-like macros by their
/// replacement lists (a macro is not replaced inside its own replacement, C99 6.10.3.4).
class Tokenizer {
  public:
    Tokenizer(const MacroTable& macros, int max_depth) : macros_(macros), max_depth_(max_depth) {}

    void run(std::string_view text, const DirectiveText* line, SourceRange use, int depth) {
        if (depth > max_depth_) fail(use, "macro expansion in #if nests deeper than glim's limit of " + std::to_string(max_depth_));
        std::size_t i = 0;
        while (i < text.size()) {
            const char c = text[i];
            if (c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r' || c == '\n') {
                ++i;
                continue;
            }
            if (out.size() >= max_tokens)
                fail(use, "the #if expression expands to more than " + std::to_string(max_tokens) + " tokens");
            const std::size_t start = i;
            auto range_of = [&](std::size_t e) { return line ? line->range(start, e) : use; };
            if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
                while (i < text.size() && (is_ident_char(text[i]) || text[i] == '.' ||
                                           ((text[i] == '+' || text[i] == '-') && (text[i - 1] | 0x20) == 'e')))
                    ++i;
                out.push_back(number_token(text.substr(start, i - start), range_of(i)));
                continue;
            }
            if (c == '\'') {
                ++i;
                while (i < text.size() && text[i] != '\'') i += text[i] == '\\' ? 2 : 1;
                i = i < text.size() ? i + 1 : text.size();
                out.push_back(char_token(text.substr(start, i - start), range_of(i)));
                continue;
            }
            if (is_ident_start(c)) {
                while (i < text.size() && is_ident_char(text[i])) ++i;
                const std::string name(text.substr(start, i - start));
                const SourceRange r = range_of(i);
                if (name == "defined") {
                    i = defined_operand(text, i, line, r);
                    continue;
                }
                identifier(name, r, depth);
                continue;
            }
            static constexpr std::string_view two[] = {"<<", ">>", "<=", ">=", "==", "!=", "&&", "||"};
            std::size_t len = 1;
            for (std::string_view p : two)
                if (text.substr(i, 2) == p) len = 2;
            if (len == 1 && std::string_view("()!~-+*/%<>&^|?:,").find(c) == std::string_view::npos)
                fail(range_of(i + 1), "invalid token '" + std::string(1, c) + "' in #if expression");
            i += len;
            out.push_back(Token{Token::Kind::punct, std::string(text.substr(start, len)), range_of(i)});
        }
    }

    std::vector<Token> out;

  private:
    // Macros that each expand to two others grow exponentially: bound the expansion.
    static constexpr std::size_t max_tokens = 100'000;

    std::size_t defined_operand(std::string_view text, std::size_t i, const DirectiveText* line, SourceRange at) {
        auto skip = [&] {
            while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
        };
        skip();
        const bool paren = i < text.size() && text[i] == '(';
        if (paren) {
            ++i;
            skip();
        }
        const std::size_t name_begin = i;
        while (i < text.size() && is_ident_char(text[i])) ++i;
        if (name_begin == i || is_digit(text[name_begin]))
            fail(at, "macro name missing after 'defined'", "write defined(NAME) or defined NAME");
        const std::string name(text.substr(name_begin, i - name_begin));
        if (paren) {
            skip();
            if (i >= text.size() || text[i] != ')') fail(at, "missing ')' after 'defined(" + name + "'");
            ++i;
        }
        Token t{Token::Kind::number, name, line ? line->range(name_begin, i) : at};
        t.value = macros_.count(name) ? 1 : 0;
        out.push_back(t);
        return i;
    }

    void identifier(const std::string& name, SourceRange r, int depth) {
        const auto it = macros_.find(name);
        if (it == macros_.end() || expanding_.count(name)) {
            // C99 6.10.1p4: an identifier that is not a macro is 0 (true and false included).
            Token t{Token::Kind::number, name, r};
            out.push_back(t);
            return;
        }
        if (it->second.function_like)
            fail(r, "function-like macro '" + name + "' in an #if expression is not supported by glim");
        expanding_.insert(name);
        run(it->second.replacement, nullptr, r, depth + 1);
        expanding_.erase(name);
    }

    const MacroTable& macros_;
    int max_depth_;
    std::set<std::string> expanding_;
};

/// Precedence climbing over the tokens; `live` is false in an operand that is not evaluated
/// (after && with a false left side, || with a true one, the unchosen arm of ?:), where a
/// division by zero is no error.
class Evaluator {
  public:
    explicit Evaluator(const std::vector<Token>& tokens, SourceRange whole) : t_(tokens), whole_(whole) {}

    Value run() {
        if (t_.empty()) fail(whole_, "#if with no expression");
        Value v = conditional(true);
        if (pos_ < t_.size()) fail(t_[pos_].range, "missing binary operator before token '" + t_[pos_].text + "'");
        return v;
    }

  private:
    const Token* peek() const { return pos_ < t_.size() ? &t_[pos_] : nullptr; }
    bool accept(std::string_view p) {
        if (const Token* t = peek(); t && t->kind == Token::Kind::punct && t->text == p) {
            ++pos_;
            return true;
        }
        return false;
    }
    SourceRange here() const { return pos_ < t_.size() ? t_[pos_].range : SourceRange{whole_.end, whole_.end}; }

    Value conditional(bool live) {
        Value c = binary(0, live);
        if (!accept("?")) return c;
        Value a = conditional(live && c.truth());
        if (!accept(":")) fail(here(), "expected ':' in #if expression");
        Value b = conditional(live && !c.truth());
        const bool u = a.is_unsigned || b.is_unsigned;
        Value r = c.truth() ? a : b;
        r.is_unsigned = u;
        return r;
    }

    static int precedence(const std::string& op) {
        static const std::pair<std::string_view, int> table[] = {
            {"||", 1}, {"&&", 2}, {"|", 3}, {"^", 4}, {"&", 5}, {"==", 6}, {"!=", 6}, {"<", 7}, {">", 7},
            {"<=", 7}, {">=", 7}, {"<<", 8}, {">>", 8}, {"+", 9}, {"-", 9}, {"*", 10}, {"/", 10}, {"%", 10}};
        for (const auto& [name, p] : table)
            if (name == op) return p;
        return 0;
    }

    Value binary(int min_prec, bool live) {
        Value l = unary(live);
        for (;;) {
            const Token* t = peek();
            if (!t || t->kind != Token::Kind::punct) return l;
            const int p = precedence(t->text);
            if (p == 0 || p <= min_prec) return l;
            const Token op = *t;
            ++pos_;
            const bool right_live = op.text == "&&" ? live && l.truth() : op.text == "||" ? live && !l.truth() : live;
            const Value r = binary(p, right_live);
            l = apply(op, l, r, right_live);
        }
    }

    Value apply(const Token& op, Value l, Value r, bool live) {
        const std::string& o = op.text;
        if (o == "&&") return make_bool(l.truth() && r.truth());
        if (o == "||") return make_bool(l.truth() || r.truth());
        const bool u = l.is_unsigned || r.is_unsigned;
        auto less = [&](Value a, Value b) { return u ? a.bits < b.bits : a.as_signed() < b.as_signed(); };
        if (o == "==") return make_bool(l.bits == r.bits);
        if (o == "!=") return make_bool(l.bits != r.bits);
        if (o == "<") return make_bool(less(l, r));
        if (o == ">") return make_bool(less(r, l));
        if (o == "<=") return make_bool(!less(r, l));
        if (o == ">=") return make_bool(!less(l, r));
        if (o == "<<" || o == ">>") {
            const bool bad = r.is_unsigned ? r.bits >= 64 : r.as_signed() < 0 || r.as_signed() >= 64;
            if (bad) {
                if (live) fail(op.range, "shift count out of range in #if expression");
                return {0, l.is_unsigned};
            }
            const unsigned n = static_cast<unsigned>(r.bits);
            if (o == "<<") return {l.bits << n, l.is_unsigned};
            return {l.is_unsigned ? l.bits >> n : static_cast<std::uint64_t>(l.as_signed() >> n), l.is_unsigned};
        }
        if (o == "/" || o == "%") {
            if (r.bits == 0) {
                if (live) fail(op.range, "division by zero in #if expression");
                return {0, u};
            }
            if (!u && l.as_signed() == std::numeric_limits<std::int64_t>::min() && r.as_signed() == -1) {
                if (live) fail(op.range, "integer overflow in #if expression");
                return {0, u};
            }
            if (u) return {o == "/" ? l.bits / r.bits : l.bits % r.bits, true};
            const std::int64_t q = o == "/" ? l.as_signed() / r.as_signed() : l.as_signed() % r.as_signed();
            return {static_cast<std::uint64_t>(q), false};
        }
        // + - * & ^ |: the same bits for intmax_t and uintmax_t (wrapping, as gcc computes).
        std::uint64_t v = 0;
        if (o == "+") v = l.bits + r.bits;
        else if (o == "-") v = l.bits - r.bits;
        else if (o == "*") v = l.bits * r.bits;
        else if (o == "&") v = l.bits & r.bits;
        else if (o == "^") v = l.bits ^ r.bits;
        else v = l.bits | r.bits;
        return {v, u};
    }

    Value unary(bool live) {
        // Parentheses and prefix operators recurse: bound them, as the grammar bounds nesting.
        struct Depth {
            int& d;
            explicit Depth(int& depth) : d(depth) { ++d; }
            ~Depth() { --d; }
        } nest(depth_);
        if (depth_ > max_depth) fail(here(), "#if expression nests deeper than glim's limit of " + std::to_string(max_depth));
        const Token* t = peek();
        if (!t) fail(here(), "expected value in #if expression");
        if (t->kind == Token::Kind::number) {
            ++pos_;
            return {t->value, t->is_unsigned};
        }
        const Token op = *t;
        ++pos_;
        if (op.text == "(") {
            Value v = conditional(live);
            if (!accept(")")) fail(here(), "missing ')' in #if expression");
            return v;
        }
        if (op.text == "+") return unary(live);
        if (op.text == "-") {
            Value v = unary(live);
            return {0 - v.bits, v.is_unsigned};
        }
        if (op.text == "~") {
            Value v = unary(live);
            return {~v.bits, v.is_unsigned};
        }
        if (op.text == "!") return make_bool(!unary(live).truth());
        fail(op.range, "expected value in #if expression before '" + op.text + "'");
    }

    static constexpr int max_depth = 256;
    const std::vector<Token>& t_;
    SourceRange whole_;
    std::size_t pos_ = 0;
    int depth_ = 0;
};

}  // namespace

bool evaluate_if(const DirectiveText& line, std::size_t begin, std::size_t end, const MacroTable& macros,
                 int max_expansion_depth) {
    Tokenizer tokens(macros, max_expansion_depth);
    const std::string_view text(line.text);
    // Token ranges index the whole line; tokenize from `begin` by blanking what precedes it.
    std::string expression(begin, ' ');
    expression.append(text.substr(begin, end - begin));
    DirectiveText shifted{expression, line.offset};
    tokens.run(shifted.text, &shifted, line.range(begin, end), 0);
    return Evaluator(tokens.out, line.range(begin, end)).run().truth();
}

}  // namespace glim::grammar
