#pragma once
// Macro definitions (C99 6.10.3) and the hide sets of the expansion algorithm: a token
// remembers the macros whose expansion produced it, and a macro is never expanded inside its
// own expansion (6.10.3.4p2), however the tokens travel through other macros' arguments.

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "grammar/pp_lexer.hpp"

namespace glim::grammar {

struct MacroDefinition {
    std::string name;
    bool function_like = false;
    bool variadic = false;             ///< the last parameter is __VA_ARGS__
    std::vector<std::string> params;
    std::vector<PpToken> body;         ///< the replacement list
    std::vector<int> param_of;         ///< per body token: the parameter it names, or -1
    Origin at;                         ///< the macro's name in its #define
};

/// C99 6.10.3p2: a macro may be redefined only with the same parameters and the same
/// replacement list (same tokens, white space between them in the same places).
bool same_definition(const MacroDefinition& a, const MacroDefinition& b);

/// Interned sets of macro numbers; set 0 is empty.
class HideSets {
public:
    HideSets() : sets_(1) {}
    bool contains(std::uint32_t set, std::uint32_t macro) const;
    std::uint32_t add(std::uint32_t set, std::uint32_t macro);
    std::uint32_t unite(std::uint32_t a, std::uint32_t b);
    std::uint32_t intersect(std::uint32_t a, std::uint32_t b);

private:
    std::uint32_t intern(std::vector<std::uint32_t> members);
    std::vector<std::vector<std::uint32_t>> sets_;
    std::map<std::vector<std::uint32_t>, std::uint32_t> index_;
    std::unordered_map<std::uint64_t, std::uint32_t> unite_cache_;
};

}  // namespace glim::grammar
