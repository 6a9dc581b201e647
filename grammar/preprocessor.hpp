#pragma once
// The C99 preprocessor (6.10), the stage before the grammar: conditional inclusion, object-
// and function-like macros with '#', '##' and __VA_ARGS__, #undef, #include of the script's
// own headers, #line, #error, #pragma once, __FILE__ and __LINE__, and the macros gcc on
// Linux and the GL, GLU and GLUT headers predefine. It writes one translation unit and the
// SourceMap that takes each of its bytes back to where it was spelled. Text outside
// directives and macro invocations is copied byte for byte (directives and skipped groups
// become blanks), so a script without macros keeps its offsets.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "grammar/diagnostics.hpp"
#include "grammar/source_map.hpp"

namespace glim::grammar {

/// Bounds on what one script may ask of the preprocessor; each stops it with an error.
struct PreprocessLimits {
    int max_group_depth = 64;                      ///< nested #if groups in one file
    int max_include_depth = 32;                    ///< nested #include files
    int max_argument_depth = 128;                  ///< macro calls nested in macro arguments
    std::uint32_t max_file_bytes = 4u << 20;       ///< one header
    std::uint64_t max_read_bytes = 16u << 20;      ///< all headers together
    std::uint64_t max_expansion_tokens = 1'000'000;  ///< tokens made by all macro expansions
    std::uint32_t max_output_bytes = 32u << 20;    ///< the translation unit
};

struct Preprocessed {
    std::string text;
    std::shared_ptr<const SourceMap> map;
};

/// Preprocesses `script`; its quoted #include files are read from `folder` (and below) only.
/// Returns nullopt after reporting an error.
std::optional<Preprocessed> preprocess(const SourceFile& script, const std::filesystem::path& folder,
                                       DiagnosticSink& sink, const PreprocessLimits& limits = {});

/// Whether glim builds in the declarations of this header (GL, GLU, GLUT, the C library).
bool is_built_in_header(std::string_view name);

}  // namespace glim::grammar
