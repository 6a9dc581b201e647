#pragma once
// Diagnostics shared by every phase: collected in a sink, printed gcc/clang style.

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/source.hpp"

namespace glim {

class SourceMap;

enum class Severity { error, warning, note };

/// One message about a range of the source. An empty range puts a lone caret at range.begin.
struct Diagnostic {
    Severity severity = Severity::error;
    SourceRange range;
    std::string message;
    std::string hint;  ///< printed as "hint: ..." after the caret line when not empty
    /// The file the range indexes when it is not the script (a header); null: the script.
    std::shared_ptr<const SourceFile> file = {};
};

/// Collects diagnostics in the order reported; nothing is printed here.
class DiagnosticSink {
public:
    /// From now on, ranges reported without a file index the preprocessor's translation unit:
    /// they are taken back to the text they were spelled in (with the notes of the macro
    /// expansions and #includes on the way). parse_program installs it; null removes it.
    void set_source_map(std::shared_ptr<const SourceMap> map);

    void report(Diagnostic diagnostic);
    void report(Severity severity, SourceRange range, std::string message, std::string hint = {});
    void error(SourceRange range, std::string message, std::string hint = {});
    void warning(SourceRange range, std::string message, std::string hint = {});
    void note(SourceRange range, std::string message, std::string hint = {});

    std::size_t error_count() const { return error_count_; }
    std::size_t warning_count() const { return warning_count_; }
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
    void clear();

private:
    std::vector<Diagnostic> diagnostics_;
    std::shared_ptr<const SourceMap> map_;
    std::size_t error_count_ = 0;
    std::size_t warning_count_ = 0;
};

const char* severity_name(Severity severity);

/// Formats one diagnostic (in `file`, or in diagnostic.file when set), ending with a newline:
///   scene.glim:12:5: error: message
///       <source line, tabs expanded to 8 columns>
///       ^~~~~~
///   hint: ...            (only when there is a hint)
/// The range is underlined with '~' after the '^'; a range spanning lines is underlined to the
/// end of its first line.
std::string format_diagnostic(const Diagnostic& diagnostic, const SourceFile& file);
/// All diagnostics of a sink, in order.
std::string format_diagnostics(const DiagnosticSink& sink, const SourceFile& file);

/// The candidate closest to `name` by edit distance (insertions, deletions, substitutions and
/// transpositions; a change of letter case costs a quarter), if it is close enough to be a
/// plausible typo: at most a third of the name's length (at least 1) edits. Ties go to the
/// candidate that sorts first. An exact match is never suggested.
std::optional<std::string> nearest_name(std::string_view name, std::span<const std::string_view> candidates);
std::optional<std::string> nearest_name(std::string_view name, std::span<const std::string> candidates);

/// Incremental form of nearest_name for candidates that live in several tables.
class NearestName {
public:
    explicit NearestName(std::string_view name);
    void consider(std::string_view candidate);
    std::optional<std::string> best() const;

private:
    std::string name_;
    std::string best_;
    unsigned best_cost_;  // in quarter edits
    bool found_ = false;
};

}  // namespace glim
