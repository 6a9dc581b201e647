#include "grammar/lexer.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

namespace glim::grammar {

const Token* TokenTable::at_or_after(std::uint32_t offset) const {
    auto it = std::lower_bound(tokens.begin(), tokens.end(), offset,
                               [](const Token& t, std::uint32_t off) { return t.range.begin < off; });
    return it == tokens.end() ? nullptr : &*it;
}

std::uint32_t TokenTable::end_before(std::uint32_t offset) const {
    auto it = std::upper_bound(tokens.begin(), tokens.end(), offset,
                               [](std::uint32_t off, const Token& t) { return off < t.range.end; });
    return it == tokens.begin() ? 0 : std::prev(it)->range.end;
}

const Bracket* TokenTable::enclosing(char open, std::uint32_t offset) const {
    const Bracket* best = nullptr;
    for (const Bracket& b : brackets) {
        if (b.open_at >= offset) break;
        if (b.open == open && (b.close_at == no_close || b.close_at >= offset)) best = &b;
    }
    return best;
}

namespace {

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

char closer_of(char open) { return open == '(' ? ')' : open == '[' ? ']' : '}'; }

std::string quoted(char c) { return std::string("'") + c + "'"; }

class Lexer {
public:
    Lexer(const SourceFile& file, DiagnosticSink& sink, TokenTable& table, unsigned max_depth)
        : text_(file.text()), sink_(sink), table_(table), max_depth_(max_depth) {}

    bool run() {
        table_.file_size = static_cast<std::uint32_t>(text_.size());
        while (ok_) {
            skip_space_and_comments();
            if (!ok_ || pos_ >= text_.size()) break;
            scan_token();
        }
        if (ok_ && checking_ && !open_.empty()) {
            const Open& open = open_.back();
            std::uint32_t at = table_.tokens.empty() ? 0 : table_.tokens.back().range.end;
            bracket_error(at, {Severity::error, {at, at}, "expected " + quoted(closer_of(open.c)) + " at end of input", ""});
            table_.bracket_errors.push_back(
                {Severity::note, {open.offset, open.offset + 1}, "to match this " + quoted(open.c), ""});
        }
        return ok_;
    }

private:
    struct Open {
        char c;
        std::uint32_t offset;
        std::size_t index;  // into table_.brackets
    };

    // Records the first bracket error and stops checking (the stack no longer means anything).
    void bracket_error(std::uint32_t at, Diagnostic d) {
        table_.bracket_error_at = at;
        table_.bracket_errors.push_back(std::move(d));
        checking_ = false;
    }

    std::uint32_t pos32() const { return static_cast<std::uint32_t>(pos_); }
    char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }

    void fail(SourceRange range, std::string message, std::string hint = {}) {
        sink_.error(range, std::move(message), std::move(hint));
        ok_ = false;
    }

    // Skips a /* */ comment starting at pos_; false (and an error) if it is unterminated.
    bool skip_block_comment() {
        std::size_t start = pos_;
        std::size_t close = text_.find("*/", pos_ + 2);
        if (close == std::string_view::npos) {
            fail({static_cast<std::uint32_t>(start), static_cast<std::uint32_t>(start + 2)}, "unterminated comment",
                 "a comment opened with '/*' must be closed with '*/'");
            return false;
        }
        pos_ = close + 2;
        return true;
    }

    void skip_line_comment() {
        while (pos_ < text_.size() && text_[pos_] != '\n' && text_[pos_] != '\r') ++pos_;
    }

    void skip_space_and_comments() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
                if (c == '\n' || c == '\r') line_has_token_ = false;
                ++pos_;
            } else if (c == '/' && peek(1) == '*') {
                if (!skip_block_comment()) return;
            } else if (c == '/' && peek(1) == '/') {
                skip_line_comment();
            } else {
                return;
            }
        }
    }

    void push(TokenKind kind, std::size_t begin) {
        table_.tokens.push_back({kind, {static_cast<std::uint32_t>(begin), pos32()}});
        line_has_token_ = true;
    }

    void scan_token() {
        std::size_t begin = pos_;
        char c = text_[pos_];
        if (c == '#') {
            // The preprocessor has carried out every directive, so a '#' here is in the middle
            // of a line or was made by a macro expansion: neither is a directive (C99 6.10.3.4p3).
            ++pos_;
            fail({static_cast<std::uint32_t>(begin), pos32()}, "stray '#' in program",
                 line_has_token_ ? "a preprocessor directive must be the first thing on its line"
                                 : "a '#' that a macro expansion makes is not a directive");
            return;
        } else if (is_ident_start(c)) {
            while (pos_ < text_.size() && is_ident_char(text_[pos_])) ++pos_;
            push(TokenKind::word, begin);
        } else if (is_digit(c) || (c == '.' && is_digit(peek(1)))) {
            scan_number();
            push(TokenKind::number, begin);
        } else if (c == '"' || c == '\'') {
            if (scan_quoted(c)) push(c == '"' ? TokenKind::string : TokenKind::character, begin);
        } else if (c == '(' || c == '[' || c == '{') {
            ++pos_;
            if (checking_) {
                open_.push_back({c, static_cast<std::uint32_t>(begin), table_.brackets.size()});
                table_.brackets.push_back({c, static_cast<std::uint32_t>(begin), no_close});
            }
            if (open_.size() > max_depth_) {
                fail({static_cast<std::uint32_t>(begin), pos32()},
                     "brackets nested too deeply (more than " + std::to_string(max_depth_) + " levels)",
                     "split the expression or block into smaller parts");
                return;
            }
            push(TokenKind::punct, begin);
        } else if (c == ')' || c == ']' || c == '}') {
            ++pos_;
            if (checking_) scan_closer(c, begin);
            push(TokenKind::punct, begin);
        } else if (std::string_view("+-*/%<>=!&|^~?:;,.").find(c) != std::string_view::npos) {
            scan_operator();
            push(TokenKind::punct, begin);
        } else {
            report_stray(begin);
        }
    }

    void report_stray(std::size_t begin) {
        auto byte = static_cast<unsigned char>(text_[begin]);
        if (byte >= 0x80) {
            // Underline the whole UTF-8 sequence so the caret sits under one visible character.
            std::size_t end = begin + 1;
            while (end < text_.size() && (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) ++end;
            fail({static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(end)}, "non-ASCII character in program",
                 "outside comments and string literals a script is plain ASCII C");
            return;
        }
        char buffer[32];
        if (byte < 0x20 || byte == 0x7f) {
            std::snprintf(buffer, sizeof buffer, "stray '\\x%02x' in program", byte);
        } else {
            std::snprintf(buffer, sizeof buffer, "stray '%c' in program", static_cast<char>(byte));
        }
        fail({static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(begin + 1)}, buffer);
    }

    void scan_closer(char c, std::size_t begin) {
        SourceRange here{static_cast<std::uint32_t>(begin), pos32()};
        if (open_.empty()) {
            if (c == '}') {
                bracket_error(here.begin, {Severity::error, here, "extraneous closing brace ('}')", "this '}' has no matching '{'"});
            } else {
                bracket_error(here.begin, {Severity::error, here, "unmatched " + quoted(c), "this " + quoted(c) + " closes nothing"});
            }
            return;
        }
        Open open = open_.back();
        if (closer_of(open.c) != c) {
            bracket_error(here.begin,
                          {Severity::error, here, "expected " + quoted(closer_of(open.c)) + " before " + quoted(c), ""});
            table_.bracket_errors.push_back(
                {Severity::note, {open.offset, open.offset + 1}, "to match this " + quoted(open.c), ""});
            return;
        }
        table_.brackets[open.index].close_at = here.begin;
        open_.pop_back();
    }

    // A C preprocessing number: digits, letters, '.', and signs after an exponent letter.
    // Whether it is a valid literal is the parser's business (it reports bad suffixes etc.).
    void scan_number() {
        ++pos_;
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            char prev = text_[pos_ - 1];
            if (is_ident_char(c) || c == '.') {
                ++pos_;
            } else if ((c == '+' || c == '-') && (prev == 'e' || prev == 'E' || prev == 'p' || prev == 'P')) {
                ++pos_;
            } else {
                break;
            }
        }
    }

    bool scan_quoted(char quote) {
        std::size_t begin = pos_;
        ++pos_;
        while (pos_ < text_.size() && text_[pos_] != quote) {
            char c = text_[pos_];
            if (c == '\n' || c == '\r') break;
            pos_ += (c == '\\' && pos_ + 1 < text_.size() && text_[pos_ + 1] != '\n') ? 2 : 1;
        }
        if (pos_ >= text_.size() || text_[pos_] != quote) {
            std::string q(1, quote);
            fail({static_cast<std::uint32_t>(begin), static_cast<std::uint32_t>(begin + 1)},
                 "missing terminating " + q + " character",
                 quote == '"' ? "close the string literal on the same line" : "close the character literal with '");
            return false;
        }
        ++pos_;
        if (quote == '\'' && pos_ - begin == 2) {
            fail({static_cast<std::uint32_t>(begin), pos32()}, "empty character constant");
            return false;
        }
        return true;
    }

    void scan_operator() {
        // Longest match among C's punctuators; the parser decides what each means.
        static constexpr std::string_view three[] = {"<<=", ">>=", "..."};
        static constexpr std::string_view two[] = {"++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||",
                                                   "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "->"};
        std::string_view rest = text_.substr(pos_);
        for (auto op : three) {
            if (rest.starts_with(op)) {
                pos_ += 3;
                return;
            }
        }
        for (auto op : two) {
            if (rest.starts_with(op)) {
                pos_ += 2;
                return;
            }
        }
        ++pos_;
    }

    std::string_view text_;
    DiagnosticSink& sink_;
    TokenTable& table_;
    unsigned max_depth_;
    std::size_t pos_ = 0;
    bool ok_ = true;
    bool line_has_token_ = false;
    bool checking_ = true;  // bracket balance, until the first bracket error
    std::vector<Open> open_;
};

}  // namespace

bool lex(const SourceFile& file, DiagnosticSink& sink, TokenTable& table, unsigned max_depth) {
    table = TokenTable{};
    return Lexer(file, sink, table, max_depth).run();
}

}  // namespace glim::grammar
