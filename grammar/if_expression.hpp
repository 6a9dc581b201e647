#pragma once
// The controlling expression of #if and #elif (C99 6.10.1): integer constants, character
// constants, `defined`, macros replaced by their replacement lists, identifiers that are not
// macros as 0, and C's operators on intmax_t and uintmax_t.

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "grammar/source.hpp"

namespace glim::grammar {

struct Macro {
    std::string replacement;  ///< the replacement list, comments removed
    bool function_like = false;
};

using MacroTable = std::unordered_map<std::string, Macro>;

/// A directive's text beside the script offset of each byte (comments and line splices
/// already blanked, so the two have the same length).
struct DirectiveText {
    std::string text;
    std::uint32_t offset = 0;  ///< of text[0] in the script

    SourceRange range(std::size_t begin, std::size_t end) const {
        return {offset + static_cast<std::uint32_t>(begin), offset + static_cast<std::uint32_t>(end)};
    }
};

/// Evaluates text[begin, end) of an #if or #elif line; nonzero is true. Throws SyntaxError
/// (parse_state.hpp) with the offending token's range.
bool evaluate_if(const DirectiveText& line, std::size_t begin, std::size_t end, const MacroTable& macros,
                 int max_expansion_depth);

}  // namespace glim::grammar
