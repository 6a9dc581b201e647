#include "grammar/conditional.hpp"

#include <vector>

#include "grammar/if_expression.hpp"
#include "grammar/parse_state.hpp"

namespace glim::grammar {

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r'; }
bool is_ident_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

MacroTable predefined_macros() {
    MacroTable m;
#define GLIM_PREDEFINED(name, value) m[#name] = Macro{value, false};
#include "grammar/predefined_macros.def"
#undef GLIM_PREDEFINED
    return m;
}

/// One #if ... #endif group being read.
struct Group {
    SourceRange opened;        ///< the #if, #ifdef or #ifndef, for "unterminated" errors
    bool parent_active = true; ///< the enclosing group keeps its lines
    bool taken = false;        ///< an earlier branch of this group was kept
    bool active = false;       ///< the current branch is kept
    bool seen_else = false;
};

class Selector {
  public:
    Selector(const SourceFile& file, DiagnosticSink& sink, const ConditionalLimits& limits)
        : file_(file), sink_(sink), limits_(limits), out_(file.text()), macros_(predefined_macros()) {}

    std::optional<std::string> run() {
        const std::string_view text = file_.text();
        std::size_t pos = 0;
        while (pos < text.size()) {
            std::size_t end = logical_line_end(pos);
            line(pos, end);
            pos = end < text.size() ? end + 1 : end;
        }
        if (!groups_.empty() && !failed_)
            sink_.error(groups_.back().opened, "unterminated conditional directive",
                        "every #if, #ifdef and #ifndef needs its #endif");
        if (failed_ || !groups_.empty()) return std::nullopt;
        return std::move(out_);
    }

  private:
    bool active() const { return groups_.empty() || groups_.back().active; }

    /// The end (the '\n', or the text's end) of the logical line starting at pos: a directive
    /// continues over backslash-newline; a block comment carries the lexer's state along.
    std::size_t logical_line_end(std::size_t pos) const {
        const std::string_view text = file_.text();
        std::size_t i = pos;
        while (i < text.size() && text[i] != '\n') ++i;
        while (i < text.size() && i > pos && (text[i - 1] == '\\' || (text[i - 1] == '\r' && i >= 2 && text[i - 2] == '\\'))) {
            ++i;
            while (i < text.size() && text[i] != '\n') ++i;
        }
        return i;
    }

    void blank(std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            if (out_[i] != '\n' && out_[i] != '\r') out_[i] = ' ';
    }

    /// Whether `name` is an object-like macro that expands to nothing (directly, or through
    /// macros that do), as `#define CALLBACK` on systems other than Windows.
    bool expands_to_nothing(const std::string& name, int depth = 0) const {
        const auto it = macros_.find(name);
        if (it == macros_.end() || it->second.function_like || depth > limits_.max_expansion_depth) return false;
        std::size_t b = 0, e = it->second.replacement.size();
        const std::string& r = it->second.replacement;
        while (b < e && is_blank(r[b])) ++b;
        while (e > b && is_blank(r[e - 1])) --e;
        if (b == e) return true;
        for (std::size_t i = b; i < e; ++i)
            if (!is_ident_char(r[i])) return false;
        return r[b] > '9' && expands_to_nothing(r.substr(b, e - b), depth + 1);
    }

    /// Scans text[begin, end) for comment and literal state; with `strip`, returns the text
    /// with comments and line splices blanked (same length), else an empty string. With
    /// `replace_empty`, identifiers naming macros that expand to nothing are blanked: that is
    /// their whole replacement, and it keeps every position.
    std::string scan(std::size_t begin, std::size_t end, bool strip, bool replace_empty = false) {
        const std::string_view text = file_.text();
        std::string copy = strip ? std::string(text.substr(begin, end - begin)) : std::string();
        char quote = 0;
        for (std::size_t i = begin; i < end; ++i) {
            const char c = text[i];
            if (in_comment_) {
                if (strip) copy[i - begin] = ' ';
                if (c == '*' && i + 1 < end && text[i + 1] == '/') {
                    if (strip) copy[i + 1 - begin] = ' ';
                    ++i;
                    in_comment_ = false;
                }
                continue;
            }
            if (quote) {
                if (c == '\\') ++i;
                else if (c == quote || c == '\n') quote = 0;
                continue;
            }
            if (c == '"' || c == '\'') quote = c;
            else if (replace_empty && is_ident_char(c) && !(c >= '0' && c <= '9') &&
                     (i == begin || !is_ident_char(text[i - 1]))) {
                std::size_t e = i;
                while (e < end && is_ident_char(text[e])) ++e;
                if (expands_to_nothing(std::string(text.substr(i, e - i)))) blank(i, e);
                i = e - 1;
            } else if (c == '/' && i + 1 < end && text[i + 1] == '*') {
                in_comment_ = true;
                if (strip) copy[i - begin] = copy[i + 1 - begin] = ' ';
                ++i;
            } else if (c == '/' && i + 1 < end && text[i + 1] == '/') {
                // A // comment ends at the line's end, splices included.
                if (strip)
                    for (std::size_t k = i; k < end; ++k) copy[k - begin] = ' ';
                return copy;
            } else if (c == '\\' && i + 1 < end && (text[i + 1] == '\n' || text[i + 1] == '\r')) {
                if (strip) copy[i - begin] = ' ';
            }
        }
        if (strip)
            for (char& ch : copy)
                if (ch == '\n' || ch == '\r') ch = ' ';
        return copy;
    }

    void line(std::size_t begin, std::size_t end) {
        const std::string_view text = file_.text();
        std::size_t p = begin;
        const bool starts_in_comment = in_comment_;
        while (p < end && is_blank(text[p])) ++p;
        if (starts_in_comment || p >= end || text[p] != '#') {
            scan(begin, end, false, active());
            if (!active()) blank(begin, end);
            return;
        }
        DirectiveText d{scan(begin, end, true), static_cast<std::uint32_t>(begin)};
        std::size_t q = p - begin + 1;
        while (q < d.text.size() && is_blank(d.text[q])) ++q;
        const std::size_t name_begin = q;
        while (q < d.text.size() && is_ident_char(d.text[q])) ++q;
        const std::string name = d.text.substr(name_begin, q - name_begin);
        try {
            if (conditional(name, d, name_begin, q)) {
                blank(begin, end);
                return;
            }
            if (!active() || other(name, d, name_begin, q)) blank(begin, end);
        } catch (const SyntaxError& e) {
            sink_.error(e.range, e.message, e.hint);
            failed_ = true;
            blank(begin, end);
        }
    }

    /// The name following a directive name, and a warning for what follows it.
    std::string macro_name(const DirectiveText& d, std::size_t& q, SourceRange directive) {
        while (q < d.text.size() && is_blank(d.text[q])) ++q;
        const std::size_t b = q;
        while (q < d.text.size() && is_ident_char(d.text[q])) ++q;
        if (b == q || (d.text[b] >= '0' && d.text[b] <= '9'))
            throw SyntaxError{b == q ? directive : d.range(b, q), "macro name must be an identifier"};
        return d.text.substr(b, q - b);
    }

    void extra_tokens(const DirectiveText& d, std::size_t q, const std::string& directive) {
        while (q < d.text.size() && is_blank(d.text[q])) ++q;
        if (q < d.text.size())
            sink_.warning(d.range(q, d.text.size()), "extra tokens at end of #" + directive + " directive");
    }

    /// Handles #if, #ifdef, #ifndef, #elif, #else, #endif; false for any other directive.
    bool conditional(const std::string& name, const DirectiveText& d, std::size_t name_begin, std::size_t q) {
        const SourceRange where = d.range(name_begin > 0 ? name_begin - 1 : 0, q);
        if (name == "if" || name == "ifdef" || name == "ifndef") {
            if (static_cast<int>(groups_.size()) >= limits_.max_group_depth)
                throw SyntaxError{where, "#if groups nest deeper than glim's limit of " +
                                             std::to_string(limits_.max_group_depth)};
            Group g;
            g.opened = where;
            g.parent_active = active();
            // A group whose condition is in error still opens, as skipped, so that its
            // #else and #endif do not report errors of their own.
            g.taken = true;
            groups_.push_back(g);
            bool keep = false;
            if (g.parent_active) {
                if (name == "if") {
                    keep = evaluate_if(d, q, d.text.size(), macros_, limits_.max_expansion_depth);
                } else {
                    std::size_t k = q;
                    keep = macros_.count(macro_name(d, k, where)) != 0;
                    if (name == "ifndef") keep = !keep;
                    extra_tokens(d, k, name);
                }
            }
            groups_.back().active = g.parent_active && keep;
            groups_.back().taken = groups_.back().active;
            return true;
        }
        if (name == "elif" || name == "else" || name == "endif") {
            if (groups_.empty())
                throw SyntaxError{where, "#" + name + " without #if", "check that every #if has its #endif"};
            Group& g = groups_.back();
            if (name == "endif") {
                extra_tokens(d, q, name);
                groups_.pop_back();
                return true;
            }
            if (g.seen_else) throw SyntaxError{where, "#" + name + " after #else"};
            if (name == "else") {
                extra_tokens(d, q, name);
                g.seen_else = true;
                g.active = g.parent_active && !g.taken;
            } else {
                // The expression of an #elif is evaluated only when no branch was kept yet;
                // one in error skips the rest of the group.
                const bool was_taken = g.taken;
                g.active = false;
                g.taken = true;
                g.active = g.parent_active && !was_taken &&
                           evaluate_if(d, q, d.text.size(), macros_, limits_.max_expansion_depth);
                g.taken = was_taken || g.active;
            }
            g.taken = g.taken || g.active;
            return true;
        }
        return false;
    }

    /// A directive in a kept group other than a conditional one: #define and #undef keep the
    /// macro table current (the grammar still reads them itself), #error and #warning report.
    /// Returns whether the line is done with (blanked for the grammar).
    bool other(const std::string& name, const DirectiveText& d, std::size_t name_begin, std::size_t q) {
        const SourceRange where = d.range(name_begin > 0 ? name_begin - 1 : 0, q);
        if (name == "define") {
            std::size_t k = q;
            const std::string macro = macro_name(d, k, where);
            Macro m;
            m.function_like = k < d.text.size() && d.text[k] == '(';
            std::size_t v = k;
            if (m.function_like)
                while (v < d.text.size() && d.text[v] != ')') ++v;
            m.replacement = v < d.text.size() ? d.text.substr(m.function_like ? v + 1 : v) : std::string();
            macros_[macro] = std::move(m);
        } else if (name == "undef") {
            std::size_t k = q;
            macros_.erase(macro_name(d, k, where));
        } else if (name == "error" || name == "warning") {
            std::size_t k = q;
            while (k < d.text.size() && is_blank(d.text[k])) ++k;
            std::string message(1, '#');
            message += name;
            if (k < d.text.size()) message.append(" ").append(d.text, k, std::string::npos);
            while (!message.empty() && message.back() == ' ') message.pop_back();
            if (name == "error") throw SyntaxError{where, message};
            sink_.warning(where, message);
            return true;
        }
        return false;
    }

    const SourceFile& file_;
    DiagnosticSink& sink_;
    ConditionalLimits limits_;
    std::string out_;
    MacroTable macros_;
    std::vector<Group> groups_;
    bool in_comment_ = false;
    bool failed_ = false;
};

}  // namespace

std::optional<std::string> select_groups(const SourceFile& file, DiagnosticSink& sink,
                                         const ConditionalLimits& limits) {
    return Selector(file, sink, limits).run();
}

}  // namespace glim::grammar
