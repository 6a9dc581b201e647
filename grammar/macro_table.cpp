#include "grammar/macro_table.hpp"

#include <algorithm>

namespace glim::grammar {

bool same_definition(const MacroDefinition& a, const MacroDefinition& b) {
    if (a.function_like != b.function_like || a.variadic != b.variadic || a.params != b.params ||
        a.body.size() != b.body.size())
        return false;
    for (std::size_t i = 0; i < a.body.size(); ++i) {
        if (a.body[i].text != b.body[i].text) return false;
        if (i > 0 && a.body[i].space_before != b.body[i].space_before) return false;
    }
    return true;
}

bool HideSets::contains(std::uint32_t set, std::uint32_t macro) const {
    const auto& s = sets_[set];
    return std::binary_search(s.begin(), s.end(), macro);
}

std::uint32_t HideSets::intern(std::vector<std::uint32_t> members) {
    if (members.empty()) return 0;
    auto [it, inserted] = index_.try_emplace(members, static_cast<std::uint32_t>(sets_.size()));
    if (inserted) sets_.push_back(std::move(members));
    return it->second;
}

std::uint32_t HideSets::add(std::uint32_t set, std::uint32_t macro) {
    if (contains(set, macro)) return set;
    std::vector<std::uint32_t> m = sets_[set];
    m.insert(std::upper_bound(m.begin(), m.end(), macro), macro);
    return intern(std::move(m));
}

std::uint32_t HideSets::unite(std::uint32_t a, std::uint32_t b) {
    if (a == b || b == 0) return a;
    if (a == 0) return b;
    const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
    if (auto it = unite_cache_.find(key); it != unite_cache_.end()) return it->second;
    std::vector<std::uint32_t> m;
    std::set_union(sets_[a].begin(), sets_[a].end(), sets_[b].begin(), sets_[b].end(), std::back_inserter(m));
    const std::uint32_t r = intern(std::move(m));
    unite_cache_.emplace(key, r);
    return r;
}

std::uint32_t HideSets::intersect(std::uint32_t a, std::uint32_t b) {
    if (a == b) return a;
    if (a == 0 || b == 0) return 0;
    std::vector<std::uint32_t> m;
    std::set_intersection(sets_[a].begin(), sets_[a].end(), sets_[b].begin(), sets_[b].end(), std::back_inserter(m));
    return intern(std::move(m));
}

}  // namespace glim::grammar
