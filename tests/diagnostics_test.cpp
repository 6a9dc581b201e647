// Golden diagnostics: every tests/diagnostics/NAME.glim is checked (parsed, then
// interpreted into a throwaway Scene) and its formatted diagnostics must equal
// NAME.expect byte for byte. Set GLIM_UPDATE_GOLDEN=1 to rewrite the .expect files
// (then review the diff: a golden file is only as good as its review).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/script_runner.hpp"

namespace fs = std::filesystem;
using namespace glim;

TEST_CASE("bad scripts produce their golden diagnostics", "[diagnostics]") {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(fs::path(GLIM_SOURCE_DIR) / "tests" / "diagnostics"))
        if (e.path().extension() == ".glim") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 30);
    const bool update = std::getenv("GLIM_UPDATE_GOLDEN") != nullptr;
    for (const fs::path& path : files) {
        SourceFile file(path.filename().string(), test::read_text(path.string()));
        file.set_folder(path.parent_path().string());  // its #include "x.h" files are beside it
        test::ScriptResult r;
        interp::RunOptions options;
        // Budgets small enough that the limit scripts fail fast.
        options.max_steps = 100'000;
        test::run_script(file, r, options);
        const std::string got = format_diagnostics(r.sink, file);
        fs::path expect = path;
        expect.replace_extension(".expect");
        if (update) {
            std::ofstream(expect, std::ios::binary) << got;
            continue;
        }
        INFO("script " << path.filename().string());
        CHECK(r.sink.error_count() > 0);
        CHECK(r.status == interp::RunStatus::error);
        CHECK(got == test::read_text(expect.string()));
    }
}
