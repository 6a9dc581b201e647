#pragma once
// A script's text and the mapping from byte offsets to line and column.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace glim {

class SourceMap;

/// A 1-based line and column; the column counts bytes (as clang does), tabs count as one.
struct SourceLoc {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

/// A half-open range [begin, end) of byte offsets into SourceFile::text().
struct SourceRange {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;

    bool empty() const { return end <= begin; }
    friend bool operator==(const SourceRange&, const SourceRange&) = default;
};

/// Joins two ranges into the smallest range covering both.
inline SourceRange merge(SourceRange a, SourceRange b) {
    return {a.begin < b.begin ? a.begin : b.begin, a.end > b.end ? a.end : b.end};
}

/// Owns a script's name and text; builds the line-start table once.
/// Keep it alive while its AST and diagnostics are in use: ranges index into its text.
/// A translation unit (the preprocessor's output) also owns the map back to its sources.
class SourceFile {
public:
    SourceFile(std::string name, std::string text);
    SourceFile(std::string name, std::string text, std::shared_ptr<const SourceMap> map);

    const std::string& name() const { return name_; }
    std::string_view text() const { return text_; }
    std::uint32_t size() const { return static_cast<std::uint32_t>(text_.size()); }

    /// Line and column of a byte offset; offsets past the end map to the end of the text.
    /// In a translation unit, the line and column in the script the text came from (text from
    /// a header or a macro expansion counts as the #include or the invocation).
    SourceLoc loc_of(std::uint32_t offset) const;
    /// The folder the script's own headers (#include "x.h") are read from, and which files it
    /// reads must stay inside: the one set, or else the folder of name().
    std::string folder() const;
    void set_folder(std::string folder) { folder_ = std::move(folder); }
    /// The map back to the sources of a translation unit; null for a file as read.
    const std::shared_ptr<const SourceMap>& map() const { return map_; }
    /// The text of a 1-based line without its line terminator ("" for lines out of range).
    std::string_view line_text(std::uint32_t line) const;
    /// Byte offset where a 1-based line starts (size() for lines out of range).
    std::uint32_t line_start(std::uint32_t line) const;
    std::uint32_t line_count() const { return static_cast<std::uint32_t>(line_starts_.size()); }

private:
    std::string name_;
    std::string text_;
    std::vector<std::uint32_t> line_starts_;
    std::shared_ptr<const SourceMap> map_;
    std::string folder_;
};

}  // namespace glim
