#pragma once
// Conditional inclusion (C99 6.10.1), the preprocessor's first task, done before lexing:
// #if, #ifdef, #ifndef, #elif, #else and #endif choose the groups of lines the grammar sees,
// with the macros of C99 6.10.8, gcc's on x86-64 Linux and the GL, GLU and GLUT headers'
// (predefined_macros.def) and the script's own #define and #undef. #error in a group that is
// kept is an error. Skipped groups and the conditional directives themselves are blanked
// (every byte but the line ends becomes a space), so a position in the text the grammar
// parses is the same position in the script: diagnostics need no mapping.

#include <optional>
#include <string>

#include "grammar/diagnostics.hpp"
#include "grammar/source.hpp"

namespace glim::grammar {

/// Bounds on what one script may ask of the pass.
struct ConditionalLimits {
    int max_group_depth = 64;          ///< nested #if groups
    int max_expansion_depth = 64;      ///< macros expanding into macros in an #if expression
};

/// The script's text with its skipped groups blanked, or nullopt after reporting an error.
std::optional<std::string> select_groups(const SourceFile& file, DiagnosticSink& sink,
                                         const ConditionalLimits& limits = {});

}  // namespace glim::grammar
