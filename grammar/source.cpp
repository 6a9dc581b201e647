#include "grammar/source.hpp"

#include <algorithm>
#include <filesystem>

#include "grammar/source_map.hpp"

namespace glim {

SourceFile::SourceFile(std::string name, std::string text)
    : name_(std::move(name)), text_(std::move(text)) {
    line_starts_.push_back(0);
    for (std::uint32_t i = 0; i < text_.size(); ++i) {
        // "\r\n" and "\n" end a line; a lone '\r' does too (old Mac files).
        if (text_[i] == '\n') {
            line_starts_.push_back(i + 1);
        } else if (text_[i] == '\r' && (i + 1 >= text_.size() || text_[i + 1] != '\n')) {
            line_starts_.push_back(i + 1);
        }
    }
}

SourceFile::SourceFile(std::string name, std::string text, std::shared_ptr<const SourceMap> map)
    : SourceFile(std::move(name), std::move(text)) {
    map_ = std::move(map);
}

std::string SourceFile::folder() const {
    if (!folder_.empty()) return folder_;
    if (name_.starts_with("<")) return ".";  // <stdin>: the current folder
    const std::filesystem::path parent = std::filesystem::path(name_).parent_path();
    return parent.empty() ? "." : parent.string();
}

SourceLoc SourceFile::loc_of(std::uint32_t offset) const {
    if (map_) return map_->script_loc(offset);
    offset = std::min(offset, size());
    auto next = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    auto line = static_cast<std::uint32_t>(next - line_starts_.begin());  // >= 1: starts[0] == 0
    return {line, offset - line_starts_[line - 1] + 1};
}

std::uint32_t SourceFile::line_start(std::uint32_t line) const {
    if (line == 0 || line > line_starts_.size()) return size();
    return line_starts_[line - 1];
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
    if (line == 0 || line > line_starts_.size()) return {};
    std::uint32_t begin = line_starts_[line - 1];
    std::uint32_t end = line < line_starts_.size() ? line_starts_[line] : size();
    while (end > begin && (text_[end - 1] == '\n' || text_[end - 1] == '\r')) --end;
    return std::string_view(text_).substr(begin, end - begin);
}

}  // namespace glim
