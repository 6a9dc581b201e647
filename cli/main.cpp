// glim: renders scene scripts written as OpenGL 1.x programs.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/export_command.hpp"
#include "cli/options.hpp"
#include "cli/teach_diff.hpp"
#include "cli/teach_explain.hpp"
#include "cli/teach_watch.hpp"
#include "cli/version.hpp"

int main(int argc, char** argv) {
    using namespace glim::cli;
    std::vector<std::string> args(argv + 1, argv + argc);
    ParseResult parsed = parse_options(args);
    if (!parsed.options) {
        std::fprintf(stderr, "glim: %s\n\n%s", parsed.error.c_str(), usage_text());
        return exit_usage;
    }
    const Options& o = *parsed.options;
    switch (o.command) {
        case Command::help: std::fputs(usage_text(), stdout); return exit_ok;
        case Command::version: std::fputs(version_text().c_str(), stdout); return exit_ok;
        case Command::check: return run_check(o);
        case Command::render: return o.watch ? run_watch(o) : run_render(o);
        case Command::explain: return run_explain(o);
        case Command::diff: return run_diff(o);
        case Command::export_gltf: return run_export(o);
    }
    return exit_usage;
}
