#pragma once
// Preprocessing tokens (C99 6.4): the units the preprocessor works on. The lexer reads one
// file's text; comments and line splices count as white space, and it records which tokens
// start a line (a '#' there opens a directive).

#include <cstdint>
#include <string_view>

#include "grammar/source_map.hpp"

namespace glim::grammar {

enum class PpKind : std::uint8_t {
    identifier,
    number,
    character,
    string,
    punct,
    other,        ///< a character that is no token of C (the grammar reports it)
    unterminated, ///< a quote that does not close on its line
    placemarker,  ///< an empty macro argument next to '##' (C99 6.10.3.3p2)
    end,          ///< the end of the file
};

struct PpToken {
    PpKind kind = PpKind::end;
    bool space_before = false;  ///< white space or a comment precedes it
    bool line_start = false;    ///< first token of its line
    bool exact = true;          ///< `text` is spelled at `origin` (false for '#' and '##' results)
    std::uint32_t hide = 0;     ///< hide set: the macros it may not expand again (6.10.3.4)
    std::string_view text;
    Origin origin;

    bool is(std::string_view punct) const { return kind == PpKind::punct && text == punct; }
};

class PpLexer {
public:
    PpLexer(std::string_view text, std::uint32_t file) : text_(text), file_(file) {}

    /// The next token; kind `end` at the end of the text. An unterminated block comment sets
    /// unterminated_comment() and ends the text.
    PpToken next();
    /// Offset of the end of the current line (the '\n' or the end of the text), where the
    /// lexer stands after the last token of a line.
    std::size_t position() const { return pos_; }
    bool unterminated_comment() const { return comment_at_ != npos; }
    std::size_t comment_at() const { return comment_at_; }
    /// Skips to the end of the current line (for #error text and skipped directives).
    void skip_line();
    /// The raw text from the current position to the end of the logical line.
    std::string_view rest_of_line() const;

private:
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
    bool skip_space();  // returns whether a line ended
    std::size_t splice_at(std::size_t i) const;

    std::string_view text_;
    std::uint32_t file_;
    std::size_t pos_ = 0;
    bool at_line_start_ = true;
    std::size_t comment_at_ = npos;
};

/// Lexes `text` as exactly one preprocessing token (for the result of '##'); false otherwise.
bool is_single_token(std::string_view text);

}  // namespace glim::grammar
