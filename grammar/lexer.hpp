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

class TokenTable {
public:
    std::vector<Token> tokens;
    std::uint32_t file_size = 0;

    /// The first token starting at or after offset; nullptr at the end of the input.
    const Token* at_or_after(std::uint32_t offset) const;
    /// The end of the last token ending at or before offset (0 if none).
    std::uint32_t end_before(std::uint32_t offset) const;
};

/// Tokenizes `file`; on lexical or bracket errors reports them and returns false.
bool lex(const SourceFile& file, DiagnosticSink& sink, TokenTable& table, unsigned max_depth);

}  // namespace glim::grammar
