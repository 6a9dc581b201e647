#include "grammar/source_map.hpp"

#include <algorithm>

namespace glim {

void SourceMap::add(std::uint32_t out, std::uint32_t length, Origin origin, bool exact) {
    if (length == 0) return;
    if (!pieces.empty()) {
        MapPiece& p = pieces.back();
        if (p.exact && exact && p.out + p.length == out && p.origin.file == origin.file &&
            p.origin.expansion == origin.expansion && p.origin.offset + p.length == origin.offset) {
            p.length += length;
            return;
        }
    }
    pieces.push_back({out, length, origin, exact});
}

Origin SourceMap::origin_of(std::uint32_t out) const {
    auto it = std::upper_bound(pieces.begin(), pieces.end(), out,
                               [](std::uint32_t o, const MapPiece& p) { return o < p.out; });
    if (it == pieces.begin()) return pieces.empty() ? Origin{} : pieces.front().origin;
    const MapPiece& p = *std::prev(it);
    Origin o = p.origin;
    if (!p.exact) return o;
    o.offset += std::min(out - p.out, p.length);
    return o;
}

unsigned SourceMap::depth(Origin o) const {
    unsigned d = 0;
    while (o.expansion != 0 && o.expansion <= expansions.size()) {
        o = expansions[o.expansion - 1].call;
        ++d;
    }
    return d;
}

Origin SourceMap::in_file(Origin o, bool last) const {
    while (o.expansion != 0 && o.expansion <= expansions.size()) {
        const Expansion& e = expansions[o.expansion - 1];
        o = last ? e.call_last : e.call;
    }
    return o;
}

Origin SourceMap::in_script(Origin o) const {
    o = in_file(o);
    for (unsigned guard = 0; o.file < included_from.size() && included_from[o.file] && guard < 1000; ++guard)
        o = in_file(*included_from[o.file]);
    return o;
}

SourceLoc SourceMap::script_loc(std::uint32_t out) const {
    const Origin o = in_script(origin_of(out));
    if (files.empty()) return {1, 1};
    return files[o.file < files.size() ? o.file : 0]->loc_of(o.offset);
}

std::shared_ptr<const SourceFile> SourceMap::file_pointer(std::uint32_t file) const {
    // The script is the file the caller formats with; headers carry their own SourceFile.
    if (file == 0 || file >= files.size()) return nullptr;
    return files[file];
}

std::vector<Diagnostic> SourceMap::describe(Severity severity, Origin first, Origin last, bool empty,
                                            std::string message, std::string hint) const {
    std::vector<Diagnostic> out;
    std::vector<Diagnostic> notes;
    if (!empty && (first.expansion != last.expansion || first.file != last.file || last.offset < first.offset)) {
        // The range runs into or out of a macro expansion: show it as the text the user wrote
        // (the invocation), and say where the macro came from.
        for (const Origin* end : {&first, &last}) {
            if (end->expansion == 0) continue;
            const Expansion& e = expansions[end->expansion - 1];
            Origin def = e.definition;
            const std::string& name = macro_names[e.macro];
            if (notes.empty() || notes.back().message.find("'" + name + "'") == std::string::npos)
                notes.push_back({Severity::note, {def.offset, def.offset + static_cast<std::uint32_t>(name.size())},
                                 "expanded from macro '" + name + "'", "", file_pointer(def.file)});
        }
        while (first.expansion != last.expansion || first.file != last.file) {
            const unsigned df = depth(first), dl = depth(last);
            if (df == 0 && dl == 0) {
                last = first;
                break;
            }
            if (df >= dl) first = expansions[first.expansion - 1].call;
            if (dl >= df) last = expansions[last.expansion - 1].call_last;
        }
        if (last.offset < first.offset) last = first;
    }
    SourceRange range{first.offset, empty ? first.offset : last.offset + 1};
    out.push_back({severity, range, std::move(message), std::move(hint), file_pointer(first.file)});
    // gcc's chain: each macro the text came through, innermost first, at its invocation; a
    // long chain shows its three innermost calls and the outermost one.
    std::vector<const Expansion*> calls;
    for (std::uint32_t e = first.expansion; e != 0 && e <= expansions.size(); e = expansions[e - 1].call.expansion)
        calls.push_back(&expansions[e - 1]);
    constexpr std::size_t shown_calls = 3;
    for (std::size_t i = 0; i < calls.size(); ++i) {
        if (i >= shown_calls && i + 1 < calls.size()) continue;
        const Expansion& x = *calls[i];
        const auto length = static_cast<std::uint32_t>(macro_names[x.macro].size());
        std::string note = "in expansion of macro '" + macro_names[x.macro] + "'";
        if (i + 1 == calls.size() && calls.size() > shown_calls + 1)
            note += " (through " + std::to_string(calls.size() - shown_calls - 1) + " more macros)";
        out.push_back({Severity::note, {x.call.offset, x.call.offset + length}, std::move(note), "",
                       file_pointer(x.call.file)});
        first = x.call;
    }
    for (Diagnostic& n : notes) out.push_back(std::move(n));
    // Then the #include lines that led to the file, innermost first.
    std::vector<Origin> chain;
    Origin at = in_file(first);
    for (unsigned guard = 0; at.file < included_from.size() && included_from[at.file] && guard < 1000; ++guard) {
        at = in_file(*included_from[at.file]);
        chain.push_back(at);
    }
    // A deep chain shows its three innermost levels and the script's own #include.
    constexpr std::size_t shown = 3;
    for (std::size_t i = 0; i < chain.size(); ++i) {
        if (i >= shown && i + 1 < chain.size()) continue;
        std::string note = "in file included from here";
        if (i + 1 == chain.size() && chain.size() > shown + 1)
            note += " (through " + std::to_string(chain.size() - shown - 1) + " more #include levels)";
        out.push_back({Severity::note, {chain[i].offset, chain[i].offset}, std::move(note), "", file_pointer(chain[i].file)});
    }
    return out;
}

std::vector<Diagnostic> SourceMap::translate(const Diagnostic& d) const {
    const bool empty = d.range.empty();
    const Origin first = origin_of(d.range.begin);
    const Origin last = empty ? first : origin_of(d.range.end - 1);
    if (empty || pieces.empty()) return describe(d.severity, first, last, empty, d.message, d.hint);
    // The pieces the range covers: when they all lie in one context (the script's text, or
    // one macro's replacement list) the range is shown where it is spelled.
    auto piece = [&](std::uint32_t out) {
        auto it = std::upper_bound(pieces.begin(), pieces.end(), out,
                                   [](std::uint32_t o, const MapPiece& p) { return o < p.out; });
        return it == pieces.begin() ? std::size_t{0} : static_cast<std::size_t>(it - pieces.begin() - 1);
    };
    const std::size_t lo = piece(d.range.begin), hi = piece(d.range.end - 1);
    bool one_context = true;
    for (std::size_t i = lo; i <= hi && one_context; ++i)
        one_context = pieces[i].origin.expansion == first.expansion && pieces[i].origin.file == first.file;
    if (one_context) return describe(d.severity, first, last, false, d.message, d.hint);
    // Text from the script and from macro expansions mixed (an argument's tokens with the
    // replacement list around them): show the whole of the text as the user wrote it, the
    // macro calls included, and where the macros are defined.
    Origin begin = in_file(first), end = in_file(last, true);
    std::vector<std::uint32_t> macros;
    std::vector<Diagnostic> notes;
    for (std::size_t i = lo; i <= hi; ++i) {
        const MapPiece& p = pieces[i];
        Origin a = in_file(p.origin), b = in_file(p.origin, true);
        if (p.exact && p.origin.expansion == 0) b.offset += p.length - 1;
        if (a.file == begin.file && a.offset < begin.offset) begin = a;
        if (b.file == end.file && b.offset > end.offset) end = b;
        for (std::uint32_t e = p.origin.expansion; e != 0 && e <= expansions.size();
             e = expansions[e - 1].call.expansion) {
            const Expansion& x = expansions[e - 1];
            if (x.call.expansion != 0 || std::find(macros.begin(), macros.end(), x.macro) != macros.end()) continue;
            macros.push_back(x.macro);
            const auto length = static_cast<std::uint32_t>(macro_names[x.macro].size());
            if (notes.size() < 3)
                notes.push_back({Severity::note, {x.definition.offset, x.definition.offset + length},
                                 "expanded from macro '" + macro_names[x.macro] + "'", "", file_pointer(x.definition.file)});
        }
    }
    if (begin.file != end.file || end.offset < begin.offset) end = begin;
    std::vector<Diagnostic> out = describe(d.severity, begin, end, false, d.message, d.hint);
    for (Diagnostic& n : notes) out.push_back(std::move(n));
    return out;
}

}  // namespace glim
