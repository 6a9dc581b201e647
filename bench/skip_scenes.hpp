// Scene pairs for the "cost follows what the scene uses" ratios: each variant
// differs from its base in exactly one thing the renderer should skip or pay
// only a rejection for.
#pragma once

#include <string>
#include <vector>

namespace glim::bench {

struct SkipCase {
    std::string name;         // file stem
    std::string what;         // what the variant lets the renderer skip
    std::string base, variant;  // C-compatible glim scripts
    std::string expectation;  // the ratio the design promises
};

std::vector<SkipCase> skip_cases();

}  // namespace glim::bench
