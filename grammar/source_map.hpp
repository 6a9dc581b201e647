#pragma once
// Where the text the grammar parses came from. The preprocessor writes one translation unit
// from the script, the headers it includes and the macros it expands; the SourceMap takes an
// offset of that text back to the file and offset it was spelled at, and to the chain of macro
// expansions and #includes that put it there, so that a diagnostic points at the original
// text and carries gcc's notes ("in expansion of macro 'N'", "in file included from here").

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grammar/diagnostics.hpp"
#include "grammar/source.hpp"

namespace glim {

/// A position where a character was spelled: a byte of one of the map's files, reached
/// through macro expansion number `expansion` (0: written in the file itself).
struct Origin {
    std::uint32_t file = 0;
    std::uint32_t offset = 0;
    std::uint32_t expansion = 0;
    friend bool operator==(const Origin&, const Origin&) = default;
};

/// One macro invocation: which macro, where it is defined, and where it was called (the call
/// may itself lie in another expansion, which is how the chain of notes is found).
struct Expansion {
    std::uint32_t macro = 0;  ///< index into SourceMap::macro_names
    Origin definition;        ///< the macro's name in its #define
    Origin call;              ///< the macro's name where it was invoked
    Origin call_last;         ///< the last character of the invocation (the name or its ')')
    bool function_like = false;
};

/// A run of the translation unit's text spelled contiguously at `origin` (exact), or a token
/// made by '#' or '##' whose characters all map to the operator (not exact).
struct MapPiece {
    std::uint32_t out = 0;
    std::uint32_t length = 0;
    Origin origin;
    bool exact = true;
};

class SourceMap {
public:
    /// The files text was read from; files[0] is the script itself.
    std::vector<std::shared_ptr<const SourceFile>> files;
    /// For each file, the header name of the #include that read it (none for the script and
    /// for the predefined macros).
    std::vector<std::optional<Origin>> included_from;
    std::vector<std::string> macro_names;
    /// The macros the script and its headers define (not the predefined ones), sorted: names a
    /// "did you mean" hint may offer.
    std::vector<std::string> script_macros;
    std::vector<Expansion> expansions;  ///< expansion number n is expansions[n - 1]
    std::vector<MapPiece> pieces;       ///< in order of `out`, not overlapping

    /// Appends a piece, merging it into the previous one when it continues it.
    void add(std::uint32_t out, std::uint32_t length, Origin origin, bool exact);

    /// The origin of the translation unit's byte `out`; an offset between pieces maps to the
    /// end of the piece before it.
    Origin origin_of(std::uint32_t out) const;

    /// The diagnostics that show a message about the characters [first, last] (`empty`: a
    /// caret at `first`): the message in the file the text was spelled in, then its notes.
    std::vector<Diagnostic> describe(Severity severity, Origin first, Origin last, bool empty, std::string message,
                                     std::string hint) const;
    /// The same for a diagnostic whose range indexes the translation unit.
    std::vector<Diagnostic> translate(const Diagnostic& d) const;

    /// Line and column in the script of a translation unit offset: text from a macro
    /// expansion counts as its invocation, text from a header as its #include.
    SourceLoc script_loc(std::uint32_t out) const;
    /// The origin moved out of macro expansions and headers to the script's own text.
    Origin in_script(Origin o) const;
    /// The origin moved out of macro expansions only (it stays in its file).
    Origin in_file(Origin o, bool last = false) const;

private:
    unsigned depth(Origin o) const;
    std::shared_ptr<const SourceFile> file_pointer(std::uint32_t file) const;
};

}  // namespace glim
