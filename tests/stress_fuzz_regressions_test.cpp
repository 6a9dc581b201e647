// Replays every input the fuzzers found (fuzz/regressions/<target>/*) through
// the same entry points as the libFuzzer targets (fuzz/fuzz_entry_*.cpp), in the
// ordinary build: each must run without breaking an invariant (and, under
// GLIM_SANITIZE, without a sanitizer report). The seed scenes go through the
// same path, so the entry points' invariants are checked on real scenes too.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_entry.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<fs::path> files_in(const fs::path& dir, const std::string& ext = {}) {
    std::vector<fs::path> out;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext) && e.path().filename() != "README.md")
            out.push_back(e.path());
    return out;
}

const fs::path root = GLIM_SOURCE_DIR;

}  // namespace

TEST_CASE("fuzzer-found script inputs replay cleanly", "[stress][fuzz]") {
    auto inputs = files_in(root / "fuzz" / "regressions" / "script");
    REQUIRE_FALSE(inputs.empty());  // a missing corpus must not pass as a clean replay
    for (const fs::path& p : inputs) {
        DYNAMIC_SECTION(p.filename().string()) {
            const std::string bytes = read_bytes(p);
            auto o = glim::fuzz::run_script_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            CHECK(o.violation == "");
        }
    }
}

TEST_CASE("fuzzer-found glTF inputs replay cleanly", "[stress][fuzz]") {
    auto inputs = files_in(root / "fuzz" / "regressions" / "gltf");
    REQUIRE_FALSE(inputs.empty());  // a missing corpus must not pass as a clean replay
    for (const fs::path& p : inputs) {
        DYNAMIC_SECTION(p.filename().string()) {
            const std::string bytes = read_bytes(p);
            auto o = glim::fuzz::run_gltf_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            CHECK(o.violation == "");
        }
    }
}

TEST_CASE("the seed scenes pass the fuzz entry points' invariants", "[stress][fuzz]") {
    std::size_t rendered = 0;
    for (const char* dir : {"tests/scenes", "tests/stress", "examples/lecture"}) {
        for (const fs::path& p : files_in(root / dir, ".glim")) {
            const std::string bytes = read_bytes(p);
            auto o = glim::fuzz::run_script_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
            INFO(p.string());
            CHECK(o.violation == "");
            CHECK(o.parsed);
            rendered += o.rendered;
        }
    }
    CHECK(rendered > 40);
    for (const fs::path& p : files_in(root / "examples" / "gltf")) {
        if (p.extension() != ".gltf" && p.extension() != ".glb") continue;
        const std::string bytes = read_bytes(p);
        auto o = glim::fuzz::run_gltf_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
        INFO(p.string());
        CHECK(o.violation == "");
        // .gltf files with external buffers fail here (the fuzz entry resolves
        // no files); embedded and .glb ones load.
    }
}
