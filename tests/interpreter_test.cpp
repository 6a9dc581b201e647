// Runs every tests/scripts/**/*.glim and checks its inline expectations, clox style:
//   // expect: <line>              a line printf writes, in order
//   // expect error: L:C: <msg>    an error diagnostic at line L, column C, in order
//   // expect warning: L:C: <msg>  a warning diagnostic, in order
//   // run: gl-errors=warn          run with GL errors as warnings (RunOptions::gl_errors)
//   // run: max-steps=N             run with a step budget of N
// A script with no expectation at all is a test defect and fails.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/script_runner.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

struct Expectations {
    interp::RunOptions options;
    std::vector<std::string> output;
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
};

Expectations parse_expectations(const std::string& text) {
    Expectations e;
    std::istringstream in(text);
    std::string line;
    auto take = [&](const std::string& marker, std::vector<std::string>& into) {
        auto p = line.find(marker);
        if (p == std::string::npos) return false;
        into.push_back(line.substr(p + marker.size()));
        return true;
    };
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (take("// expect error: ", e.errors)) continue;
        if (take("// expect warning: ", e.warnings)) continue;
        if (line.find("// run: gl-errors=warn") != std::string::npos) e.options.gl_errors = interp::GlErrorMode::warn;
        if (auto p = line.find("// run: max-steps="); p != std::string::npos)
            e.options.max_steps = std::stoull(line.substr(p + 18));
        if (auto p = line.find("// run: max-call-depth="); p != std::string::npos)
            e.options.max_call_depth = std::stoi(line.substr(p + 23));
        take("// expect: ", e.output);
    }
    return e;
}

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> v;
    std::istringstream in(s);
    std::string line;
    while (std::getline(in, line)) v.push_back(line);
    return v;
}

std::vector<fs::path> scripts() {
    std::vector<fs::path> v;
    for (const auto& e : fs::recursive_directory_iterator(fs::path(GLIM_SOURCE_DIR) / "tests" / "scripts"))
        if (e.is_regular_file() && e.path().extension() == ".glim") v.push_back(e.path());
    std::sort(v.begin(), v.end());
    return v;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += "  " + x + "\n";
    return s;
}

}  // namespace

TEST_CASE("every script meets its inline expectations", "[interpreter]") {
    const auto files = scripts();
    REQUIRE(files.size() >= 40);
    for (const fs::path& path : files) {
        const std::string rel = fs::relative(path, fs::path(GLIM_SOURCE_DIR) / "tests" / "scripts").string();
        SourceFile file(rel, test::read_text(path.string()));
        const Expectations want = parse_expectations(std::string(file.text()));
        test::ScriptResult r;
        test::run_script(file, r, want.options);
        std::vector<std::string> errors, warnings;
        for (const Diagnostic& d : r.sink.diagnostics()) {
            if (d.severity == Severity::note) continue;
            SourceLoc loc = file.loc_of(d.range.begin);
            std::string s = std::to_string(loc.line) + ":" + std::to_string(loc.column) + ": " + d.message;
            (d.severity == Severity::error ? errors : warnings).push_back(s);
        }
        const auto got = lines_of(r.output);
        INFO("script " << rel << "\n--- diagnostics ---\n" << format_diagnostics(r.sink, file) << "--- output ---\n"
                       << r.output);
        CHECK((!want.output.empty() || !want.errors.empty() || !want.warnings.empty()));
        CHECK(join(got) == join(want.output));
        CHECK(join(errors) == join(want.errors));
        CHECK(join(warnings) == join(want.warnings));
        CHECK((r.status == interp::RunStatus::ok) == want.errors.empty());
    }
}
