#include "grammar/diagnostics.hpp"

#include <algorithm>
#include <vector>

#include "grammar/source_map.hpp"

namespace glim {

void DiagnosticSink::set_source_map(std::shared_ptr<const SourceMap> map) { map_ = std::move(map); }

void DiagnosticSink::report(Diagnostic diagnostic) {
    if (map_ && !diagnostic.file) {
        std::vector<Diagnostic> mapped = map_->translate(diagnostic);
        if (diagnostic.severity == Severity::error) ++error_count_;
        if (diagnostic.severity == Severity::warning) ++warning_count_;
        for (Diagnostic& d : mapped) diagnostics_.push_back(std::move(d));
        return;
    }
    if (diagnostic.severity == Severity::error) ++error_count_;
    if (diagnostic.severity == Severity::warning) ++warning_count_;
    diagnostics_.push_back(std::move(diagnostic));
}

void DiagnosticSink::report(Severity severity, SourceRange range, std::string message, std::string hint) {
    report(Diagnostic{severity, range, std::move(message), std::move(hint)});
}

void DiagnosticSink::error(SourceRange range, std::string message, std::string hint) {
    report(Severity::error, range, std::move(message), std::move(hint));
}

void DiagnosticSink::warning(SourceRange range, std::string message, std::string hint) {
    report(Severity::warning, range, std::move(message), std::move(hint));
}

void DiagnosticSink::note(SourceRange range, std::string message, std::string hint) {
    report(Severity::note, range, std::move(message), std::move(hint));
}

void DiagnosticSink::clear() {
    diagnostics_.clear();
    error_count_ = 0;
    warning_count_ = 0;
}

const char* severity_name(Severity severity) {
    switch (severity) {
        case Severity::error: return "error";
        case Severity::warning: return "warning";
        case Severity::note: return "note";
    }
    return "error";
}

namespace {

constexpr unsigned tab_width = 8;

bool is_utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// Display column (0-based) reached after the bytes [0, n) of a line: tabs expanded, a UTF-8
// sequence counted as one column (as a terminal shows it).
unsigned display_column(std::string_view line, std::size_t n) {
    unsigned column = 0;
    for (std::size_t i = 0; i < n && i < line.size(); ++i) {
        if (line[i] == '\t') {
            column = (column / tab_width + 1) * tab_width;
        } else if (!is_utf8_continuation(line[i])) {
            ++column;
        }
    }
    return column;
}

std::string expand_tabs(std::string_view line) {
    std::string out;
    unsigned column = 0;
    for (char c : line) {
        if (c == '\t') {
            unsigned next = (column / tab_width + 1) * tab_width;
            out.append(next - column, ' ');
            column = next;
        } else {
            out.push_back(c);
            if (!is_utf8_continuation(c)) ++column;
        }
    }
    return out;
}

}  // namespace

std::string format_diagnostic(const Diagnostic& diagnostic, const SourceFile& script) {
    const SourceFile& file = diagnostic.file ? *diagnostic.file : script;
    SourceLoc loc = file.loc_of(diagnostic.range.begin);
    std::string out = file.name() + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) +
                      ": " + severity_name(diagnostic.severity) + ": " + diagnostic.message + "\n";

    std::string_view line = file.line_text(loc.line);
    std::size_t begin_byte = loc.column - 1;
    // The underline stops at the end of the first line of a multi-line range.
    std::size_t line_end_offset = file.line_start(loc.line) + line.size();
    std::size_t end_offset = std::min<std::size_t>(std::max(diagnostic.range.end, diagnostic.range.begin), line_end_offset);
    std::size_t end_byte = std::max(begin_byte, end_offset - file.line_start(loc.line));

    out += "    " + expand_tabs(line) + "\n";
    unsigned caret = display_column(line, begin_byte);
    unsigned stop = display_column(line, end_byte);
    out += "    " + std::string(caret, ' ') + "^";
    if (stop > caret + 1) out += std::string(stop - caret - 1, '~');
    out += "\n";
    if (!diagnostic.hint.empty()) out += "hint: " + diagnostic.hint + "\n";
    return out;
}

std::string format_diagnostics(const DiagnosticSink& sink, const SourceFile& file) {
    std::string out;
    for (const Diagnostic& d : sink.diagnostics()) out += format_diagnostic(d, file);
    return out;
}

namespace {

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Optimal-string-alignment distance in quarter edits: a substitution that only changes letter
// case costs 1, every other edit 4 (so gl_light0 -> GL_LIGHT0 is a near miss). Returns a value
// > limit as soon as the limit cannot be met.
unsigned edit_cost(std::string_view a, std::string_view b, unsigned limit) {
    std::size_t diff = a.size() > b.size() ? a.size() - b.size() : b.size() - a.size();
    if (diff * 4 > limit) return limit + 1;
    std::vector<unsigned> prev2(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<unsigned>(4 * j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = static_cast<unsigned>(4 * i);
        unsigned row_min = cur[0];
        for (std::size_t j = 1; j <= b.size(); ++j) {
            unsigned sub = a[i - 1] == b[j - 1] ? 0 : lower(a[i - 1]) == lower(b[j - 1]) ? 1 : 4;
            unsigned best = std::min({prev[j] + 4, cur[j - 1] + 4, prev[j - 1] + sub});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                best = std::min(best, prev2[j - 2] + 4);
            }
            cur[j] = best;
            row_min = std::min(row_min, best);
        }
        if (row_min > limit) return limit + 1;
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

}  // namespace

NearestName::NearestName(std::string_view name) : name_(name) {
    // A third of the length, at least one edit; in quarter-edit units.
    unsigned edits = std::max<unsigned>(1, static_cast<unsigned>(name.size() / 3));
    best_cost_ = 4 * edits;
}

void NearestName::consider(std::string_view candidate) {
    if (candidate == name_ || candidate.empty()) return;
    unsigned cost = edit_cost(name_, candidate, best_cost_);
    if (cost > best_cost_) return;
    if (!found_ || cost < best_cost_ || candidate < best_) {
        best_cost_ = cost;
        best_ = std::string(candidate);
        found_ = true;
    }
}

std::optional<std::string> NearestName::best() const {
    if (!found_) return std::nullopt;
    return best_;
}

std::optional<std::string> nearest_name(std::string_view name, std::span<const std::string_view> candidates) {
    NearestName finder(name);
    for (std::string_view c : candidates) finder.consider(c);
    return finder.best();
}

std::optional<std::string> nearest_name(std::string_view name, std::span<const std::string> candidates) {
    NearestName finder(name);
    for (const std::string& c : candidates) finder.consider(c);
    return finder.best();
}

}  // namespace glim
