#pragma once
// A pre-scan of the script into tokens, before the Spirit parser runs.
//
// It reports the errors a PEG parser reports badly (unterminated comments and literals, stray
// characters, unbalanced or too deeply nested brackets, each with a hint or a note pointing at
// the opening bracket) and gives the parser's error reporting the token boundaries it needs:
// the token at an error position, and the end of the token before it ("expected ';'" points
// just after the previous token, as clang does).

#include <cstdint>
#include <vector>

#include "grammar/diagnostics.hpp"
#include "grammar/source.hpp"

namespace glim::grammar {

enum class TokenKind : std::uint8_t { word, number, character, string, punct, directive };

struct Token {
    TokenKind kind;
    SourceRange range;
};

/// A bracket pair; close == no_close when it is never closed (or bracket checking stopped).
struct Bracket {
    char open;
    std::uint32_t open_at;
    std::uint32_t close_at;
};
inline constexpr std::uint32_t no_close = 0xffffffffu;

class TokenTable {
public:
    std::vector<Token> tokens;
    std::vector<Bracket> brackets;  ///< in order of the opening bracket
    std::uint32_t file_size = 0;

    /// The first unbalanced bracket (with a note at its partner, if any). Reported only if the
    /// parser does not fail earlier: "expected '(' after 'if'" beats "expected '}' before ')'".
    std::vector<Diagnostic> bracket_errors;
    std::uint32_t bracket_error_at = 0;

    /// The innermost bracket opened with `open` that encloses offset (or is still open there).
    const Bracket* enclosing(char open, std::uint32_t offset) const;

    /// The first token starting at or after offset; nullptr at the end of the input.
    const Token* at_or_after(std::uint32_t offset) const;
    /// The end of the last token ending at or before offset (0 if none).
    std::uint32_t end_before(std::uint32_t offset) const;
};

/// Tokenizes `file`; on lexical errors (unterminated comment or literal, stray character,
/// brackets nested too deeply) reports them and returns false. Unbalanced brackets are only
/// recorded in the table.
bool lex(const SourceFile& file, DiagnosticSink& sink, TokenTable& table, unsigned max_depth);

}  // namespace glim::grammar
