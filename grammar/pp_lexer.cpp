#include "grammar/pp_lexer.hpp"

namespace glim::grammar {

namespace {

bool is_ident_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }
bool is_newline(char c) { return c == '\n' || c == '\r'; }

constexpr std::string_view punctuators[] = {
    "%:%:", "...", "<<=", ">>=", "->", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "*=", "/=",
    "%=",   "+=",  "-=",  "&=",  "^=", "|=", "##", "<:", ":>", "<%", "%>", "%:", "[",  "]",  "(",  ")",  "{",
    "}",    ".",   "&",   "*",   "+",  "-",  "~",  "!",  "/",  "%",  "<",  ">",  "^",  "|",  "?",  ":",  ";",
    "=",    ",",   "#"};

}  // namespace

// A backslash followed by a line end joins two physical lines (C99 5.1.1.2 phase 2): the
// length of the splice starting at i, or 0.
std::size_t PpLexer::splice_at(std::size_t i) const {
    if (i >= text_.size() || text_[i] != '\\') return 0;
    std::size_t j = i + 1;
    while (j < text_.size() && (text_[j] == ' ' || text_[j] == '\t') && j - i < 64) ++j;  // gcc allows blanks
    if (j >= text_.size() || !is_newline(text_[j])) return 0;
    if (text_[j] == '\r' && j + 1 < text_.size() && text_[j + 1] == '\n') ++j;
    return j + 1 - i;
}

bool PpLexer::skip_space() {
    bool line_ended = false;
    while (pos_ < text_.size()) {
        const char c = text_[pos_];
        if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
            ++pos_;
        } else if (is_newline(c)) {
            line_ended = true;
            ++pos_;
        } else if (std::size_t s = splice_at(pos_)) {
            pos_ += s;
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
            const std::size_t close = text_.find("*/", pos_ + 2);
            if (close == std::string_view::npos) {
                comment_at_ = pos_;
                pos_ = text_.size();
                return line_ended;
            }
            pos_ = close + 2;
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
            // A // comment runs to the end of the line, spliced lines included.
            while (pos_ < text_.size() && !is_newline(text_[pos_])) {
                if (std::size_t n = splice_at(pos_)) pos_ += n;
                else ++pos_;
            }
        } else {
            break;
        }
    }
    return line_ended;
}

PpToken PpLexer::next() {
    const std::size_t before = pos_;
    if (skip_space()) at_line_start_ = true;
    PpToken t;
    t.space_before = pos_ != before;
    t.line_start = at_line_start_;
    t.origin = {file_, static_cast<std::uint32_t>(pos_), 0};
    if (pos_ >= text_.size()) {
        t.kind = PpKind::end;
        return t;
    }
    at_line_start_ = false;
    const std::size_t begin = pos_;
    const char c = text_[pos_];
    auto rest = text_.substr(pos_);
    if (is_ident_start(c)) {
        while (pos_ < text_.size() && is_ident_char(text_[pos_])) ++pos_;
        t.kind = PpKind::identifier;
    } else if (is_digit(c) || (c == '.' && pos_ + 1 < text_.size() && is_digit(text_[pos_ + 1]))) {
        ++pos_;
        while (pos_ < text_.size()) {
            const char d = text_[pos_];
            const char prev = text_[pos_ - 1];
            if (is_ident_char(d) || d == '.') ++pos_;
            else if ((d == '+' || d == '-') && (prev == 'e' || prev == 'E' || prev == 'p' || prev == 'P')) ++pos_;
            else break;
        }
        t.kind = PpKind::number;
    } else if (c == '"' || c == '\'') {
        ++pos_;
        while (pos_ < text_.size() && text_[pos_] != c && !is_newline(text_[pos_]))
            pos_ += (text_[pos_] == '\\' && pos_ + 1 < text_.size() && !is_newline(text_[pos_ + 1])) ? 2 : 1;
        if (pos_ < text_.size() && text_[pos_] == c) {
            ++pos_;
            t.kind = c == '"' ? PpKind::string : PpKind::character;
        } else {
            // Only the quote: in a skipped group this is no error (an apostrophe in prose).
            pos_ = begin + 1;
            t.kind = PpKind::unterminated;
        }
    } else {
        t.kind = PpKind::other;
        for (std::string_view p : punctuators) {
            if (p.front() == c && rest.starts_with(p)) {
                pos_ += p.size();
                t.kind = PpKind::punct;
                break;
            }
        }
        if (t.kind == PpKind::other) {
            ++pos_;
            // A UTF-8 sequence stays one token, so that a diagnostic underlines the character.
            if (static_cast<unsigned char>(c) >= 0x80)
                while (pos_ < text_.size() && (static_cast<unsigned char>(text_[pos_]) & 0xC0) == 0x80) ++pos_;
        }
    }
    t.text = text_.substr(begin, pos_ - begin);
    return t;
}

void PpLexer::skip_line() {
    while (pos_ < text_.size() && !is_newline(text_[pos_])) {
        if (std::size_t s = splice_at(pos_)) {
            pos_ += s;
        } else if (text_[pos_] == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
            const std::size_t close = text_.find("*/", pos_ + 2);
            if (close == std::string_view::npos) {
                comment_at_ = pos_;
                pos_ = text_.size();
                return;
            }
            pos_ = close + 2;
        } else {
            ++pos_;
        }
    }
}

std::string_view PpLexer::rest_of_line() const {
    std::size_t end = pos_;
    while (end < text_.size() && !is_newline(text_[end])) {
        if (std::size_t s = splice_at(end)) end += s;
        else ++end;
    }
    return text_.substr(pos_, end - pos_);
}

bool is_single_token(std::string_view text) {
    if (text.empty()) return false;
    PpLexer lexer(text, 0);
    PpToken t = lexer.next();
    if (t.kind == PpKind::end || t.kind == PpKind::unterminated || t.space_before) return false;
    return lexer.next().kind == PpKind::end && t.text.size() == text.size();
}

}  // namespace glim::grammar
