#include "grammar/preprocessor.hpp"

#include <algorithm>
#include <deque>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "grammar/if_expression.hpp"
#include "grammar/macro_table.hpp"
#include "grammar/parse_state.hpp"
#include "grammar/pp_lexer.hpp"

namespace glim::grammar {

namespace fs = std::filesystem;

bool is_built_in_header(std::string_view h) {
    static constexpr std::string_view built_in[] = {
        "GL/gl.h",     "GL/glu.h",     "GL/glut.h", "GL/freeglut.h", "GL/freeglut_std.h", "GL/freeglut_ext.h",
        "GL/glext.h",  "GLUT/glut.h",  "OpenGL/gl.h", "OpenGL/glu.h", "stdio.h",          "stdlib.h",
        "string.h",    "math.h",       "time.h",    "stdbool.h",     "stddef.h",          "stdint.h",
        "limits.h",    "float.h",      "ctype.h",   "assert.h",      "stdarg.h",          "errno.h",
        "inttypes.h",  "iso646.h",     "signal.h",  "setjmp.h",      "locale.h",          "unistd.h",
        "sys/types.h", "sys/time.h",   "GL/glx.h",  "GL/osmesa.h"};
    for (std::string_view b : built_in)
        if (h == b) return true;
    return false;
}

namespace {

/// An error of the preprocessor: a message about the characters [first, last] of the
/// sources, with notes.
struct PpError {
    Origin first;
    Origin last;
    std::string message;
    std::string hint = {};
    struct Note {
        Origin at;
        std::uint32_t length;
        std::string message;
    };
    std::vector<Note> notes = {};
    bool empty = false;  ///< a caret at `first`, no character underlined
};

Origin last_char(const PpToken& t) {
    Origin o = t.origin;
    if (t.exact && !t.text.empty()) o.offset += static_cast<std::uint32_t>(t.text.size() - 1);
    return o;
}

PpError error_at(const PpToken& t, std::string message, std::string hint = {}) {
    return PpError{t.origin, last_char(t), std::move(message), std::move(hint)};
}

std::string in_quotes(std::string_view s) { return "'" + std::string(s) + "'"; }

bool is_ident_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

// Whether two tokens written side by side would read as other tokens than they are.
bool could_paste(char a, char b) {
    static constexpr std::string_view joining = "+-*/%<>=!&|^#.:";
    if ((is_ident_char(a) || a == '.') && (is_ident_char(b) || b == '.' || b == '"' || b == '\'')) return true;
    return joining.find(a) != std::string_view::npos && joining.find(b) != std::string_view::npos;
}

/// One #if ... #endif group being read.
struct Group {
    PpToken opened;             ///< the directive name, for "unterminated" errors
    bool parent_active = true;
    bool taken = false;         ///< an earlier branch was kept
    bool active = false;
    bool seen_else = false;
};

/// A file being read: the script or an #include'd header.
struct FileState {
    std::uint32_t file = 0;
    PpLexer lexer;
    std::uint32_t cursor = 0;  ///< its text before this offset is in the output
    std::optional<PpToken> peeked;
    std::vector<Group> groups;
    std::int64_t line_delta = 0;  ///< #line: presumed line minus physical line
    std::string presumed_name;
    fs::path folder;              ///< where its quoted #includes are looked for
    std::string display_folder;   ///< the same, as diagnostics name it

    bool active() const { return groups.empty() || groups.back().active; }
};

/// Where a macro call reads its arguments: tokens waiting to be rescanned, then (at the top
/// level) the file.
struct Input {
    std::deque<PpToken>* queue;
    bool file;
};

std::string predefined_text() {
    std::string s;
#define GLIM_PREDEFINED(name, value) s += "#define " #name " " value "\n";
#include "grammar/predefined_macros.def"
#undef GLIM_PREDEFINED
    return s;
}

class Preprocessor {
public:
    Preprocessor(const SourceFile& script, const fs::path& folder, DiagnosticSink& sink, const PreprocessLimits& limits)
        : script_(script), folder_(folder), sink_(sink), limits_(limits), map_(std::make_shared<SourceMap>()) {}

    std::optional<Preprocessed> run() {
        try {
            std::error_code ec;
            root_ = fs::weakly_canonical(fs::absolute(folder_, ec), ec);
            map_->files.push_back(std::make_shared<SourceFile>(script_.name(), std::string(script_.text())));
            map_->included_from.emplace_back();
            load_predefined();
            open(0, folder_, display_folder_of(script_.name()));
            top_level();
            map_->script_macros.assign(script_macros_.begin(), script_macros_.end());
        } catch (const PpError& e) {
            report(Severity::error, e);
            return std::nullopt;
        } catch (const std::bad_alloc&) {
            sink_.error({0, 0}, "out of memory while preprocessing");
            return std::nullopt;
        }
        return Preprocessed{std::move(out_), std::move(map_)};
    }

private:
    // ---- diagnostics ------------------------------------------------------------------

    void report(Severity severity, const PpError& e) {
        for (Diagnostic& d : map_->describe(severity, e.first, e.last, e.empty, e.message, e.hint))
            sink_.report(std::move(d));
        for (const PpError::Note& n : e.notes)
            for (Diagnostic& d : map_->describe(Severity::note, n.at,
                                                Origin{n.at.file, n.at.offset + (n.length ? n.length - 1 : 0), n.at.expansion},
                                                n.length == 0, n.message, ""))
                sink_.report(std::move(d));
    }

    static std::string display_folder_of(const std::string& name) {
        if (name.starts_with("<")) return "";
        return fs::path(name).parent_path().string();
    }

    // ---- files ------------------------------------------------------------------------

    void load_predefined() {
        // The predefined macros are read from a file of their own, so that an expansion of
        // one of them can show its definition like any other.
        auto file = std::make_shared<SourceFile>("<built-in>", predefined_text());
        const auto index = static_cast<std::uint32_t>(map_->files.size());
        builtin_file = index;
        map_->files.push_back(file);
        map_->included_from.emplace_back();
        PpLexer lexer(file->text(), index);
        std::vector<PpToken> line;
        for (PpToken t = lexer.next();; t = lexer.next()) {
            if (t.kind == PpKind::end || t.line_start) {
                if (line.size() > 2) define(std::vector<PpToken>(line.begin() + 1, line.end()));  // past '#'

                line.clear();
                if (t.kind == PpKind::end) break;
            }
            line.push_back(t);
        }
    }

    void open(std::uint32_t file, fs::path folder, std::string display_folder) {
        files_.push_back(FileState{file, PpLexer(map_->files[file]->text(), file), 0, std::nullopt, {}, 0, {}, {}, {}});
        FileState& f = files_.back();
        f.presumed_name = map_->files[file]->name();
        f.folder = std::move(folder);
        f.display_folder = std::move(display_folder);
    }

    FileState& cur() { return files_.back(); }
    const SourceFile& cur_file() { return *map_->files[cur().file]; }

    PpToken lex(FileState& f) {
        if (f.peeked) {
            PpToken t = *f.peeked;
            f.peeked.reset();
            return t;
        }
        PpToken t = f.lexer.next();
        if (f.lexer.unterminated_comment()) {
            const auto at = static_cast<std::uint32_t>(f.lexer.comment_at());
            throw PpError{{f.file, at, 0}, {f.file, at + 1, 0}, "unterminated comment",
                          "a comment opened with '/*' must be closed with '*/'"};
        }
        return t;
    }

    const PpToken& peek_file() {
        FileState& f = cur();
        if (!f.peeked) f.peeked = lex(f);
        return *f.peeked;
    }

    // ---- output -----------------------------------------------------------------------

    void write_source(FileState& f, std::uint32_t end, bool blank) {
        const std::string_view text = map_->files[f.file]->text();
        end = std::min<std::uint32_t>(end, static_cast<std::uint32_t>(text.size()));
        if (end <= f.cursor) return;
        const auto out = static_cast<std::uint32_t>(out_.size());
        for (std::uint32_t i = f.cursor; i < end; ++i) {
            const char c = text[i];
            if (c == '\n' || c == '\r') out_ += c;
            else if (blank || (c == '\\' && i + 1 < end && (text[i + 1] == '\n' || text[i + 1] == '\r'))) out_ += ' ';
            else out_ += c;
        }
        map_->add(out, end - f.cursor, Origin{f.file, f.cursor, 0}, true);
        f.cursor = end;
        after_expansion_ = false;
        check_output();
    }

    /// A file token that goes into the output or into a macro call: the white space before
    /// it is written as it is.
    void consume(FileState& f, const PpToken& t) {
        write_source(f, t.origin.offset, false);
        f.cursor = std::max<std::uint32_t>(f.cursor, t.origin.offset + static_cast<std::uint32_t>(t.text.size()));
    }

    void emit(const PpToken& t, bool direct) {
        if (t.kind == PpKind::placemarker || t.text.empty()) return;
        const bool separated = !out_.empty() && (out_.back() == ' ' || out_.back() == '\n' || out_.back() == '\t');
        if (!separated && !out_.empty() && (!direct || after_expansion_) &&
            (t.space_before || could_paste(out_.back(), t.text.front())))
            out_ += ' ';
        map_->add(static_cast<std::uint32_t>(out_.size()), static_cast<std::uint32_t>(t.text.size()), t.origin, t.exact);
        out_ += t.text;
        after_expansion_ = !direct;
        check_output();
    }

    void check_output() {
        if (out_.size() > limits_.max_output_bytes)
            throw PpError{map_->origin_of(static_cast<std::uint32_t>(out_.size() - 1)), {},
                          "the preprocessed program is larger than glim's limit of " +
                              std::to_string(limits_.max_output_bytes >> 20) + " MiB"};
    }

    // ---- the token stream -------------------------------------------------------------

    /// The next token for the top level: rescanned tokens first, then the file's, with
    /// directives carried out and skipped groups blanked.
    PpToken next_top() {
        if (!pending_.empty()) {
            PpToken t = pending_.front();
            pending_.pop_front();
            direct_ = false;
            return t;
        }
        for (;;) {
            FileState& f = cur();
            PpToken t = lex(f);
            if (t.kind == PpKind::end) return t;
            if (t.line_start && t.is("#")) {
                directive(t);
                continue;
            }
            if (!f.active()) {
                write_source(f, t.origin.offset + static_cast<std::uint32_t>(t.text.size()), true);
                continue;
            }
            if (t.kind == PpKind::unterminated) throw unterminated(t);
            consume(f, t);
            direct_ = true;
            return t;
        }
    }

    static PpError unterminated(const PpToken& t) {
        const bool string = t.text == "\"";
        return error_at(t, "missing terminating " + std::string(t.text) + " character",
                        string ? "close the string literal on the same line" : "close the character literal with '");
    }

    /// A token of a macro call's arguments.
    std::optional<PpToken> take(Input& in, const PpToken& macro) {
        if (!in.queue->empty()) {
            PpToken t = in.queue->front();
            in.queue->pop_front();
            return t;
        }
        if (!in.file) return std::nullopt;
        FileState& f = cur();
        PpToken t = lex(f);
        if (t.kind == PpKind::end) return std::nullopt;
        if (t.line_start && t.is("#")) {
            PpError e = error_at(t, "preprocessor directive inside the arguments of macro " + in_quotes(macro.text),
                                 "close the macro's argument list before the directive");
            e.notes.push_back({macro.origin, static_cast<std::uint32_t>(macro.text.size()), "the macro call starts here"});
            throw e;
        }
        if (t.kind == PpKind::unterminated) throw unterminated(t);
        consume(f, t);
        return t;
    }

    const PpToken* peek(Input& in) {
        if (!in.queue->empty()) return &in.queue->front();
        if (!in.file) return nullptr;
        const PpToken& t = peek_file();
        return t.kind == PpKind::end ? nullptr : &t;
    }

    void top_level() {
        Input in{&pending_, true};
        while (!files_.empty()) {
            PpToken t = next_top();
            if (t.kind == PpKind::end) {
                close_file();
                continue;
            }
            const bool direct = direct_;
            if (t.kind == PpKind::identifier && try_expand(t, in, 0)) continue;
            emit(t, direct);
        }
    }

    void close_file() {
        FileState& f = cur();
        if (!f.groups.empty())
            throw error_at(f.groups.back().opened, "unterminated conditional directive",
                           "every #if, #ifdef and #ifndef needs its #endif");
        write_source(f, map_->files[f.file]->size(), false);
        files_.pop_back();
    }

    // ---- macro expansion (C99 6.10.3) -------------------------------------------------

    std::uint32_t macro_id(const std::string& name) {
        auto [it, inserted] = macro_ids_.try_emplace(name, static_cast<std::uint32_t>(map_->macro_names.size()));
        if (inserted) map_->macro_names.push_back(name);
        return it->second;
    }

    std::string_view keep(std::string s) {
        arena_.push_back(std::move(s));
        return arena_.back();
    }

    /// __LINE__ and __FILE__: the presumed position (after #line) of the invocation.
    bool dynamic_macro(const PpToken& t, Input& in) {
        if (t.text != "__LINE__" && t.text != "__FILE__") return false;
        const Origin at = map_->in_file(t.origin);
        const FileState* f = &cur();
        for (auto it = files_.rbegin(); it != files_.rend(); ++it)
            if (it->file == at.file) f = &*it;
        PpToken r = t;
        r.exact = false;
        if (t.text == "__LINE__") {
            const std::int64_t line = map_->files[at.file]->loc_of(at.offset).line + f->line_delta;
            r.kind = PpKind::number;
            r.text = keep(std::to_string(line));
        } else {
            r.kind = PpKind::string;
            r.text = keep(string_literal(f->presumed_name));
        }
        in.queue->push_front(r);
        return true;
    }

    static std::string string_literal(std::string_view s) {
        std::string out = "\"";
        for (char c : s) {
            if (c == '"' || c == '\\') out += '\\';
            out += c;
        }
        return out + "\"";
    }

    /// If t names a macro that may expand here, replaces it (and its arguments) by its
    /// expansion at the front of the input, to be rescanned with the rest (6.10.3.4p1).
    bool try_expand(const PpToken& t, Input& in, int depth) {
        const auto it = macros_.find(std::string(t.text));
        if (it == macros_.end()) return dynamic_macro(t, in);
        const MacroDefinition& m = it->second;
        const std::uint32_t id = macro_id(m.name);
        if (hides_.contains(t.hide, id)) return false;
        if (!m.function_like) {
            push_front(*in.queue, substitute(m, {}, t, t, hides_.add(t.hide, id), depth));
            return true;
        }
        const PpToken* open = peek(in);
        if (open == nullptr || !open->is("(")) return false;
        const PpToken paren = *take(in, t);
        std::vector<std::vector<PpToken>> args(1);
        int nesting = 0;
        PpToken close;
        for (;;) {
            std::optional<PpToken> a = take(in, t);
            if (!a) {
                PpError e = error_at(t, "unterminated argument list invoking macro " + in_quotes(m.name),
                                     "the call needs its closing ')'");
                e.notes.push_back({paren.origin, 1, "the argument list opens here"});
                throw e;
            }
            if (a->is("(")) {
                ++nesting;
            } else if (a->is(")")) {
                if (nesting == 0) {
                    close = *a;
                    break;
                }
                --nesting;
            } else if (a->is(",") && nesting == 0 && !(m.variadic && args.size() == m.params.size())) {
                args.emplace_back();
                continue;
            }
            args.back().push_back(*a);
            if (++argument_tokens_ > limits_.max_expansion_tokens) throw too_many(t);
        }
        check_argument_count(m, t, args);
        const std::uint32_t hide = hides_.add(hides_.intersect(t.hide, close.hide), id);
        push_front(*in.queue, substitute(m, args, t, close, hide, depth));
        return true;
    }

    PpError too_many(const PpToken& t) const {
        return error_at(t, "macro expansion makes more than glim's limit of " +
                               std::to_string(limits_.max_expansion_tokens) + " tokens",
                        "a macro that doubles its text in a chain of macros grows exponentially");
    }

    void check_argument_count(const MacroDefinition& m, const PpToken& t, std::vector<std::vector<PpToken>>& args) const {
        const std::size_t want = m.params.size();
        if (want == 0 && args.size() == 1 && args[0].empty()) {
            args.clear();
            return;
        }
        if (m.variadic && args.size() == want - 1) args.emplace_back();  // F(x) for F(x, ...)
        if (args.size() == want) return;
        const std::string n = std::to_string(want) + (want == 1 ? " argument" : " arguments");
        PpError e = error_at(t, args.size() < want
                                    ? "macro " + in_quotes(m.name) + " requires " + n + ", but only " +
                                          std::to_string(args.size()) + " given"
                                    : "macro " + in_quotes(m.name) + " passed " + std::to_string(args.size()) +
                                          " arguments, but takes just " + std::to_string(want),
                             args.size() > want && want > 0
                                 ? "an argument that contains a comma outside parentheses is two arguments"
                                 : "");
        e.notes.push_back({m.at, static_cast<std::uint32_t>(m.name.size()), "macro " + in_quotes(m.name) + " defined here"});
        throw e;
    }

    static void push_front(std::deque<PpToken>& q, std::vector<PpToken>&& tokens) {
        q.insert(q.begin(), std::make_move_iterator(tokens.begin()), std::make_move_iterator(tokens.end()));
    }

    /// A list of tokens macro-expanded on its own (an argument, an #if line).
    std::vector<PpToken> expand_list(const std::vector<PpToken>& tokens, int depth) {
        if (depth > limits_.max_argument_depth && !tokens.empty())
            throw error_at(tokens.front(), "macro calls nest deeper than glim's limit of " +
                                               std::to_string(limits_.max_argument_depth) + " in macro arguments");
        std::deque<PpToken> q(tokens.begin(), tokens.end());
        Input in{&q, false};
        std::vector<PpToken> out;
        while (!q.empty()) {
            PpToken t = q.front();
            q.pop_front();
            if (t.kind == PpKind::identifier && try_expand(t, in, depth)) continue;
            out.push_back(t);
        }
        return out;
    }

    /// The replacement list with its parameters replaced (6.10.3.1-3); every token gets the
    /// macro in its hide set.
    std::vector<PpToken> substitute(const MacroDefinition& m, const std::vector<std::vector<PpToken>>& args,
                                    const PpToken& call, const PpToken& close, std::uint32_t hide, int depth) {
        Expansion x;
        x.macro = macro_id(m.name);
        x.definition = m.at;
        x.call = call.origin;
        x.function_like = m.function_like;
        x.call_last = close.origin.file == call.origin.file && close.origin.expansion == call.origin.expansion
                          ? last_char(close)
                          : last_char(call);
        map_->expansions.push_back(x);
        const auto exp = static_cast<std::uint32_t>(map_->expansions.size());
        auto relocate = [&](PpToken b) {
            b.origin.expansion = exp;
            return b;
        };

        std::vector<std::optional<std::vector<PpToken>>> expanded(args.size());
        std::vector<PpToken> out;
        const std::size_t n = m.body.size();
        for (std::size_t i = 0; i < n; ++i) {
            const PpToken& b = m.body[i];
            if (m.function_like && b.is("#") && i + 1 < n && m.param_of[i + 1] >= 0) {
                out.push_back(stringize(args[m.param_of[i + 1]], relocate(b)));
                ++i;
                continue;
            }
            if (b.is("##") && i > 0 && i + 1 < n && m.variadic && out.back().is(",") &&
                m.param_of[i + 1] == static_cast<int>(m.params.size()) - 1) {
                // gcc's `, ## __VA_ARGS__`, which programs built with gcc rely on: the comma
                // goes when there are no variable arguments, and nothing is pasted otherwise.
                const std::vector<PpToken>& rest = args[m.param_of[i + 1]];
                if (rest.empty()) out.pop_back();
                for (const PpToken& t : rest) out.push_back(t);
                if (!rest.empty()) out[out.size() - rest.size()].space_before = true;
                ++i;
                continue;
            }
            if (b.is("##") && i > 0 && i + 1 < n) {
                std::vector<PpToken> rhs;
                if (m.param_of[i + 1] >= 0) rhs = args[m.param_of[i + 1]];
                else rhs.push_back(relocate(m.body[i + 1]));
                PpToken lhs = out.back();
                out.pop_back();
                PpToken first;
                first.kind = PpKind::placemarker;
                if (!rhs.empty()) first = rhs.front();
                out.push_back(paste(lhs, first, relocate(b)));
                for (std::size_t k = 1; k < rhs.size(); ++k) out.push_back(rhs[k]);
                ++i;
                continue;
            }
            if (const int p = m.param_of[i]; p >= 0) {
                const bool raw = i + 1 < n && m.body[i + 1].is("##");
                const std::vector<PpToken>* list = &args[p];
                if (!raw) {
                    if (!expanded[p]) expanded[p] = expand_list(args[p], depth + 1);
                    list = &*expanded[p];
                }
                if (list->empty() && raw) {
                    PpToken mark;
                    mark.kind = PpKind::placemarker;
                    mark.origin = relocate(b).origin;
                    out.push_back(mark);
                }
                for (std::size_t k = 0; k < list->size(); ++k) {
                    out.push_back((*list)[k]);
                    if (k == 0) out.back().space_before = b.space_before;
                }
                continue;
            }
            out.push_back(relocate(b));
        }
        std::erase_if(out, [](const PpToken& t) { return t.kind == PpKind::placemarker; });
        for (PpToken& t : out)
            if (t.kind == PpKind::identifier) t.hide = hides_.unite(t.hide, hide);
        if (!out.empty()) out.front().space_before = call.space_before;
        expansion_tokens_ += out.size() + 1;
        if (expansion_tokens_ > limits_.max_expansion_tokens) throw too_many(call);
        return out;
    }

    /// '#': the argument's spelling as a string literal (6.10.3.2).
    PpToken stringize(const std::vector<PpToken>& arg, PpToken op) {
        std::string s = "\"";
        for (std::size_t i = 0; i < arg.size(); ++i) {
            if (i > 0 && arg[i].space_before) s += ' ';
            const bool literal = arg[i].kind == PpKind::string || arg[i].kind == PpKind::character;
            for (char c : arg[i].text) {
                if (literal && (c == '"' || c == '\\')) s += '\\';
                s += c;
            }
        }
        s += '"';
        op.kind = PpKind::string;
        op.text = keep(std::move(s));
        op.exact = false;
        return op;
    }

    /// '##': one token from two (6.10.3.3).
    PpToken paste(const PpToken& lhs, const PpToken& rhs, PpToken op) {
        if (lhs.kind == PpKind::placemarker) return rhs;
        if (rhs.kind == PpKind::placemarker) return lhs;
        std::string text = std::string(lhs.text) + std::string(rhs.text);
        if (!is_single_token(text))
            throw PpError{op.origin, last_char(op),
                          "pasting \"" + std::string(lhs.text) + "\" and \"" + std::string(rhs.text) +
                              "\" does not give a valid preprocessing token",
                          "'##' must make one token, such as an identifier or a number; to place two tokens side "
                          "by side, leave the '##' out"};
        PpLexer relex(text, 0);
        op.kind = relex.next().kind;
        op.text = keep(std::move(text));
        op.exact = false;
        op.space_before = lhs.space_before;
        op.hide = 0;
        return op;
    }

    // ---- directives (C99 6.10) --------------------------------------------------------

    /// The rest of a directive's line, after '#'.
    std::vector<PpToken> line_tokens(FileState& f) {
        std::vector<PpToken> line;
        for (;;) {
            PpToken t = lex(f);
            if (t.kind == PpKind::end || t.line_start) {
                f.peeked = t;
                return line;
            }
            line.push_back(t);
        }
    }

    void directive(const PpToken& hash) {
        FileState& f = cur();
        std::vector<PpToken> line = line_tokens(f);
        const PpToken& last = line.empty() ? hash : line.back();
        write_source(f, last.origin.offset + static_cast<std::uint32_t>(last.text.size()), true);
        if (line.empty()) return;  // the null directive
        const std::string_view n = line.front().text;
        // Diagnostics about the directive underline "#name", as the directive is written.
        PpToken name = line.front();
        const std::string_view text = cur_file().text();
        if (name.origin.offset > hash.origin.offset && !name.text.empty()) {
            name.origin = hash.origin;
            name.text = text.substr(hash.origin.offset, line.front().origin.offset + n.size() - hash.origin.offset);
        }
        if (line.front().kind == PpKind::identifier && conditional(n, name, line)) return;
        if (!f.active()) return;
        if (line.front().kind != PpKind::identifier)
            throw error_at(line.front(), "invalid preprocessing directive",
                           "a line that starts with '#' is a directive: #define, #include, #if, ...");
        if (n == "define") return define(line);
        if (n == "undef") {
            macros_.erase(std::string(macro_name(line, name).text));
            extra_tokens(line, 2, "#undef");
            return;
        }
        if (n == "include") return include(line, name);
        if (n == "line") return line_directive(line, name);
        if (n == "error" || n == "warning") {
            std::string message = "#" + std::string(n);
            for (std::size_t i = 1; i < line.size(); ++i) {
                message += i == 1 || line[i].space_before ? " " : "";
                message += line[i].text;
            }
            PpError e{name.origin, last_char(name), message};
            if (n == "error") throw e;
            report(Severity::warning, e);
            return;
        }
        if (n == "pragma") {
            if (line.size() >= 2 && line[1].text == "once") once_.insert(f.file);
            return;  // other pragmas do not change what a GL 1.x program means
        }
        throw error_at(line.front(), "invalid preprocessing directive #" + std::string(n),
                       "the directives are #define, #undef, #include, #if, #ifdef, #ifndef, #elif, #else, #endif, "
                       "#line, #error, #warning and #pragma");
    }

    const PpToken& macro_name(const std::vector<PpToken>& line, const PpToken& directive) {
        if (line.size() < 2) {
            std::string d(directive.text);
            if (!d.starts_with("#")) d = "#" + d;
            throw error_at(directive, "macro name missing after " + d);
        }
        const PpToken& t = line[1];
        if (t.kind != PpKind::identifier) throw error_at(t, "macro name must be an identifier");
        if (t.text == "defined") throw error_at(t, "'defined' cannot be used as a macro name");
        return t;
    }

    void extra_tokens(const std::vector<PpToken>& line, std::size_t from, const std::string& directive) {
        if (line.size() > from)
            report(Severity::warning, PpError{line[from].origin, last_char(line.back()),
                                              "extra tokens at end of " + directive + " directive"});
    }

    bool conditional(std::string_view n, const PpToken& name, const std::vector<PpToken>& line) {
        FileState& f = cur();
        if (n == "if" || n == "ifdef" || n == "ifndef") {
            if (static_cast<int>(f.groups.size()) >= limits_.max_group_depth)
                throw error_at(name, "#if groups nest deeper than glim's limit of " +
                                         std::to_string(limits_.max_group_depth));
            Group g;
            g.opened = name;
            g.parent_active = f.active();
            g.taken = true;
            f.groups.push_back(g);
            bool keep = false;
            if (g.parent_active) {
                if (n == "if") {
                    keep = evaluate(line, name);
                } else {
                    keep = macros_.count(std::string(macro_name(line, name).text)) != 0;
                    if (n == "ifndef") keep = !keep;
                    extra_tokens(line, 2, "#" + std::string(n));
                }
            }
            f.groups.back().active = g.parent_active && keep;
            f.groups.back().taken = f.groups.back().active;
            return true;
        }
        if (n != "elif" && n != "else" && n != "endif") return false;
        if (f.groups.empty())
            throw error_at(name, "#" + std::string(n) + " without #if", "check that every #if has its #endif");
        Group& g = f.groups.back();
        if (n == "endif") {
            if (g.parent_active) extra_tokens(line, 1, "#endif");
            f.groups.pop_back();
            return true;
        }
        if (g.seen_else) throw error_at(name, "#" + std::string(n) + " after #else");
        if (n == "else") {
            if (g.parent_active) extra_tokens(line, 1, "#else");
            g.seen_else = true;
            g.active = g.parent_active && !g.taken;
        } else {
            // Evaluated only when no branch was kept yet; one in error ends preprocessing.
            const bool was_taken = g.taken;
            g.active = false;
            g.active = g.parent_active && !was_taken && evaluate(line, name);
            g.taken = was_taken || g.active;
        }
        g.taken = g.taken || g.active;
        return true;
    }

    /// The controlling expression of #if and #elif (6.10.1): `defined` first, then macros,
    /// then C's integer arithmetic on what is left.
    bool evaluate(const std::vector<PpToken>& line, const PpToken& name) {
        std::vector<PpToken> tokens;
        for (std::size_t i = 1; i < line.size(); ++i) {
            if (line[i].text != "defined" || line[i].kind != PpKind::identifier) {
                tokens.push_back(line[i]);
                continue;
            }
            std::size_t k = i + 1;
            const bool paren = k < line.size() && line[k].is("(");
            if (paren) ++k;
            if (k >= line.size() || line[k].kind != PpKind::identifier)
                throw error_at(k < line.size() ? line[k] : line[i], "operator 'defined' requires an identifier");
            if (paren && (k + 1 >= line.size() || !line[k + 1].is(")")))
                throw error_at(line[k], "missing ')' after \"defined\"");
            PpToken v = line[i];
            v.kind = PpKind::number;
            v.text = macros_.count(std::string(line[k].text)) || line[k].text == "__LINE__" ||
                             line[k].text == "__FILE__"
                         ? "1"
                         : "0";
            tokens.push_back(v);
            i = paren ? k + 1 : k;
        }
        if (tokens.empty()) {
            const Origin after{name.origin.file, name.origin.offset + static_cast<std::uint32_t>(name.text.size()), 0};
            throw PpError{after, after, "#" + std::string(line.front().text) + " with no expression", "", {}, true};
        }
        const std::vector<PpToken> expanded = expand_list(tokens, 0);
        DirectiveText text;
        std::vector<std::uint32_t> starts;
        for (const PpToken& t : expanded) {
            if (!text.text.empty()) text.text += ' ';
            starts.push_back(static_cast<std::uint32_t>(text.text.size()));
            text.text += t.text;
        }
        try {
            static const MacroTable none;
            return evaluate_if(text, 0, text.text.size(), none, 1);
        } catch (const SyntaxError& e) {
            auto at = [&](std::uint32_t offset) {
                if (expanded.empty()) return name.origin;
                auto it = std::upper_bound(starts.begin(), starts.end(), offset);
                const std::size_t k = it == starts.begin() ? 0 : static_cast<std::size_t>(it - starts.begin() - 1);
                Origin o = expanded[k].origin;
                const std::uint32_t delta = offset - starts[k];
                if (expanded[k].exact) o.offset += std::min<std::uint32_t>(delta, static_cast<std::uint32_t>(
                                                                               expanded[k].text.size() - 1));
                return o;
            };
            if (!expanded.empty() && e.range.begin >= text.text.size()) {
                // At the end of the line: just after its last token.
                Origin end = last_char(expanded.back());
                ++end.offset;
                throw PpError{end, end, e.message, e.hint, {}, true};
            }
            const Origin first = at(e.range.begin);
            throw PpError{first, e.range.empty() ? first : at(e.range.end - 1), e.message, e.hint, {}, e.range.empty()};
        }
    }

    void define(const std::vector<PpToken>& line) {
        const PpToken& name = macro_name(line, line.front());
        MacroDefinition m;
        m.name = std::string(name.text);
        m.at = name.origin;
        std::size_t i = 2;
        if (i < line.size() && line[i].is("(") && !line[i].space_before) {
            m.function_like = true;
            parameters(line, i, m);
        }
        for (; i < line.size(); ++i) {
            if (line[i].kind == PpKind::unterminated) throw unterminated(line[i]);
            m.body.push_back(line[i]);
        }
        if (!m.body.empty()) m.body.front().space_before = false;
        check_body(m);
        if (const auto it = macros_.find(m.name); it != macros_.end() && !same_definition(it->second, m)) {
            PpError e = error_at(name, in_quotes(m.name) + " macro redefined",
                                 "a macro may be defined again only with the same replacement list; #undef it first "
                                 "to change it");
            e.notes.push_back({it->second.at, static_cast<std::uint32_t>(m.name.size()), "previous definition is here"});
            throw e;
        }
        if (m.at.file != builtin_file) script_macros_.insert(m.name);
        macros_[m.name] = std::move(m);
    }

    void parameters(const std::vector<PpToken>& line, std::size_t& i, MacroDefinition& m) {
        const PpToken& open = line[i++];
        for (;;) {
            if (i >= line.size()) throw error_at(open, "missing ')' in macro parameter list");
            const PpToken& t = line[i];
            if (t.is(")") && m.params.empty()) {
                ++i;
                return;
            }
            if (t.is("...")) {
                m.variadic = true;
                m.params.push_back("__VA_ARGS__");
                if (i + 1 >= line.size() || !line[i + 1].is(")"))
                    throw error_at(i + 1 < line.size() ? line[i + 1] : t, "expected ')' after \"...\"");
                i += 2;
                return;
            }
            if (t.kind != PpKind::identifier)
                throw error_at(t, "expected parameter name, found \"" + std::string(t.text) + "\"");
            if (t.text == "__VA_ARGS__")
                throw error_at(t, "__VA_ARGS__ can only appear in the expansion of a C99 variadic macro");
            if (std::find(m.params.begin(), m.params.end(), t.text) != m.params.end())
                throw error_at(t, "duplicate macro parameter \"" + std::string(t.text) + "\"");
            m.params.emplace_back(t.text);
            ++i;
            if (i < line.size() && line[i].is(",")) {
                ++i;
                continue;
            }
            if (i < line.size() && line[i].is(")")) {
                ++i;
                return;
            }
            if (i < line.size() && line[i].is("..."))
                throw error_at(line[i], "glim does not support GNU named variadic parameters ('x...')",
                               "write '...' and use __VA_ARGS__ in the replacement list");
            throw error_at(i < line.size() ? line[i] : t, "expected ',' or ')' in macro parameter list");
        }
    }

    void check_body(MacroDefinition& m) {
        const std::size_t n = m.body.size();
        m.param_of.assign(n, -1);
        for (std::size_t i = 0; i < n; ++i) {
            const PpToken& t = m.body[i];
            if (t.kind == PpKind::identifier) {
                const auto p = std::find(m.params.begin(), m.params.end(), t.text);
                if (p != m.params.end()) m.param_of[i] = static_cast<int>(p - m.params.begin());
                else if (t.text == "__VA_ARGS__")
                    throw error_at(t, "__VA_ARGS__ can only appear in the expansion of a C99 variadic macro",
                                   "declare the macro with '...' as its last parameter");
            }
        }
        for (std::size_t i = 0; i < n; ++i) {
            const PpToken& t = m.body[i];
            if (t.is("##") && (i == 0 || i + 1 == n))
                throw error_at(t, "'##' cannot appear at either end of a macro expansion",
                               "'##' joins the tokens on its two sides");
            if (m.function_like && t.is("#") && (i + 1 >= n || m.param_of[i + 1] < 0))
                throw error_at(t, "'#' is not followed by a macro parameter",
                               "in a function-like macro '#' makes a string of the parameter after it");
        }
    }

    void include(const std::vector<PpToken>& line, const PpToken& name) {
        std::vector<PpToken> tokens(line.begin() + 1, line.end());
        if (!tokens.empty() && tokens[0].kind != PpKind::string && !tokens[0].is("<")) tokens = expand_list(tokens, 0);
        if (tokens.empty()) throw error_at(name, "#include expects \"FILENAME\" or <FILENAME>");
        std::string header;
        bool angle = false;
        std::size_t used = 1;
        if (tokens[0].kind == PpKind::string && tokens[0].text.size() >= 2) {
            header = std::string(tokens[0].text.substr(1, tokens[0].text.size() - 2));
        } else if (tokens[0].is("<")) {
            angle = true;
            std::size_t k = 1;
            for (; k < tokens.size() && !tokens[k].is(">"); ++k) {
                if (k > 1 && tokens[k].space_before) header += ' ';
                header += tokens[k].text;
            }
            if (k >= tokens.size()) throw error_at(tokens[0], "missing terminating > character");
            used = k + 1;
        } else {
            throw error_at(tokens[0], "#include expects \"FILENAME\" or <FILENAME>");
        }
        extra_tokens(tokens, used, "#include");
        if (angle || is_built_in_header(header)) return;  // built in: nothing to read
        read_header(header, tokens[0], PpToken(tokens[used - 1]));
    }

    void read_header(const std::string& header, const PpToken& at, const PpToken& last) {
        const PpError where{at.origin, last_char(last), ""};
        auto fail = [&](std::string message, std::string hint) {
            PpError e = where;
            e.message = std::move(message);
            e.hint = std::move(hint);
            return e;
        };
        if (static_cast<int>(files_.size()) > limits_.max_include_depth)
            throw fail("#include nested deeper than glim's limit of " + std::to_string(limits_.max_include_depth) +
                           " files",
                       "a header that includes itself needs an include guard (#ifndef NAME_H) or #pragma once");
        const fs::path relative(header);
        const fs::path path = cur().folder / relative;
        std::error_code ec;
        const fs::path real = fs::weakly_canonical(fs::absolute(path, ec), ec);
        const auto [root_end, real_it] = std::mismatch(root_.begin(), root_.end(), real.begin(), real.end());
        if (relative.is_absolute() || ec || root_end != root_.end())
            throw fail("#include \"" + header + "\" reads outside the script's folder",
                       "glim reads a script's headers from its folder and the folders below it");
        if (!fs::is_regular_file(real, ec))
            throw fail("'" + header + "' file not found",
                       "glim looks for a quoted #include in the folder of the file that includes it");
        for (std::uint32_t i = 0; i < map_->files.size(); ++i)
            if (once_.count(i) && paths_[i] == real) return;
        const auto size = fs::file_size(real, ec);
        if (ec || size > limits_.max_file_bytes)
            throw fail("'" + header + "' is larger than glim's limit of " +
                           std::to_string(limits_.max_file_bytes >> 20) + " MiB for a header",
                       "");
        read_bytes_ += size;
        if (read_bytes_ > limits_.max_read_bytes)
            throw fail("the headers read are larger than glim's limit of " +
                           std::to_string(limits_.max_read_bytes >> 20) + " MiB in all",
                       "");
        std::ifstream in(real, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        if (!in && !in.eof()) throw fail("cannot read '" + header + "'", "");
        const std::string display = (fs::path(cur().display_folder) / relative).lexically_normal().string();
        const auto index = static_cast<std::uint32_t>(map_->files.size());
        map_->files.push_back(std::make_shared<SourceFile>(display, text.str()));
        map_->included_from.emplace_back(at.origin);
        paths_[index] = real;
        open(index, real.parent_path(), fs::path(display).parent_path().string());
    }

    void line_directive(const std::vector<PpToken>& line, const PpToken& name) {
        const std::vector<PpToken> tokens = expand_list(std::vector<PpToken>(line.begin() + 1, line.end()), 0);
        if (tokens.empty()) throw error_at(name, "#line expects a line number");
        const PpToken& number = tokens[0];
        const bool digits = number.kind == PpKind::number &&
                            std::all_of(number.text.begin(), number.text.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (!digits)
            throw error_at(number, "\"" + std::string(number.text) + "\" after #line is not a positive integer",
                           "#line takes a decimal line number and, optionally, a file name in quotes");
        std::uint64_t value = 0;
        for (char c : number.text) value = std::min<std::uint64_t>(value * 10 + static_cast<unsigned>(c - '0'), 1ull << 40);
        if (value == 0 || value > 2147483647)
            throw error_at(number, "line number out of range", "C99 allows #line 1 to #line 2147483647");
        FileState& f = cur();
        if (tokens.size() >= 2) {
            if (tokens[1].kind != PpKind::string)
                throw error_at(tokens[1], "invalid filename \"" + std::string(tokens[1].text) + "\" after #line");
            f.presumed_name = std::string(tokens[1].text.substr(1, tokens[1].text.size() - 2));
            extra_tokens(tokens, 2, "#line");
        }
        // The line after the directive is line `value`.
        const std::uint32_t next_line = cur_file().loc_of(name.origin.offset).line + 1;
        f.line_delta = static_cast<std::int64_t>(value) - next_line;
    }

    const SourceFile& script_;
    fs::path folder_;
    fs::path root_;
    DiagnosticSink& sink_;
    PreprocessLimits limits_;
    std::shared_ptr<SourceMap> map_;
    std::string out_;
    std::vector<FileState> files_;
    std::deque<PpToken> pending_;
    std::unordered_map<std::string, MacroDefinition> macros_;
    std::unordered_map<std::string, std::uint32_t> macro_ids_;
    HideSets hides_;
    std::deque<std::string> arena_;
    std::set<std::uint32_t> once_;
    std::set<std::string> script_macros_;
    std::uint32_t builtin_file = 1;
    std::unordered_map<std::uint32_t, fs::path> paths_;
    std::uint64_t expansion_tokens_ = 0;
    std::uint64_t argument_tokens_ = 0;
    std::uint64_t read_bytes_ = 0;
    bool direct_ = false;
    bool after_expansion_ = false;
};

}  // namespace

std::optional<Preprocessed> preprocess(const SourceFile& script, const fs::path& folder, DiagnosticSink& sink,
                                       const PreprocessLimits& limits) {
    return Preprocessor(script, folder, sink, limits).run();
}

}  // namespace glim::grammar
