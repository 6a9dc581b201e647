// The command line: option parsing, atomic image writing, and (when the whole
// tool is built) exit statuses and "nothing is lost" behaviour of build/glim.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>

#include "cli/file_io.hpp"
#include "cli/options.hpp"

using namespace glim::cli;
namespace fs = std::filesystem;

namespace {

ParseResult parse(std::initializer_list<const char*> args) {
    std::vector<std::string> v(args.begin(), args.end());
    return parse_options(v);
}

fs::path temp_dir(const std::string& name) {
    fs::path d = fs::temp_directory_path() / ("glim_cli_test_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

}  // namespace

TEST_CASE("render options parse and validate", "[cli]") {
    auto r = parse({"render", "a.glim", "-o", "out.png", "--size", "640x480", "--shading", "phong", "--threads", "2",
                    "--repeat", "5", "--stats", "--gl-errors=warn"});
    REQUIRE(r.options);
    CHECK(r.options->command == Command::render);
    CHECK(r.options->scene_path == "a.glim");
    CHECK(r.options->output_path == "out.png");
    CHECK(*r.options->width == 640);
    CHECK(*r.options->height == 480);
    CHECK(*r.options->shading == glim::render::ShadeModel::phong);
    CHECK(r.options->threads == 2);
    CHECK(r.options->repeat == 5);
    CHECK(r.options->stats);
    CHECK(r.options->gl_errors == GlErrorMode::warn);

    auto s = parse({"check", "-"});
    REQUIRE(s.options);
    CHECK(s.options->scene_path == "-");
}

TEST_CASE("usage errors say what is wrong", "[cli]") {
    CHECK(parse({}).error == "no command given");
    CHECK(parse({"draw", "a"}).error == "unknown command 'draw' (expected render, check, export, explain or diff)");
    CHECK(parse({"render", "a.glim"}).error == "glim render needs -o OUT.png");
    CHECK(parse({"render", "-o", "x.png"}).error == "no scene given");
    CHECK(parse({"render", "a", "-o", "x.png", "--size", "0x10"}).error.find("--size takes WxH") == 0);
    CHECK(parse({"render", "a", "-o", "x.png", "--size", "20000x10"}).error.find("--size takes WxH") == 0);
    CHECK(parse({"render", "a", "-o", "x.png", "--shading", "toon"}).error == "--shading takes flat, smooth or phong");
    CHECK(parse({"render", "a", "-o"}).error == "option -o needs a value");
    CHECK(parse({"render", "a", "b", "-o", "x.png"}).error == "more than one scene given ('a' and 'b')");
    CHECK(parse({"check", "a", "--size", "10x10"}).error == "option --size is for glim render only");
    CHECK(parse({"check", "a", "--frobnicate"}).error == "unknown option '--frobnicate'");
}

TEST_CASE("images are written atomically and never over the scene", "[cli]") {
    fs::path d = temp_dir("atomic");
    fs::path out = d / "out.png";
    std::string error;
    std::vector<unsigned char> first{1, 2, 3}, second{4, 5, 6, 7};
    REQUIRE(write_atomically(out.string(), first, "scene.glim", error));
    CHECK(slurp(out) == std::string("\1\2\3"));
    REQUIRE(write_atomically(out.string(), second, "scene.glim", error));
    CHECK(slurp(out) == std::string("\4\5\6\7"));
    // No temporary file is left behind.
    CHECK(std::distance(fs::directory_iterator(d), fs::directory_iterator()) == 1);

    // The output may not be the input.
    CHECK_FALSE(write_atomically(out.string(), first, out.string(), error));
    CHECK(error.find("is the scene itself") != std::string::npos);
    CHECK(slurp(out) == std::string("\4\5\6\7"));

    // An unwritable directory is an error and leaves nothing behind.
    fs::path missing = d / "no" / "such" / "dir" / "x.png";
    CHECK_FALSE(write_atomically(missing.string(), first, "scene.glim", error));
    CHECK(error.find("cannot create a file in") != std::string::npos);
    fs::remove_all(d);
}

TEST_CASE("reading a missing scene is an error naming it", "[cli]") {
    std::string error;
    CHECK_FALSE(read_text("/nonexistent/scene.glim", error));
    CHECK(error.find("cannot open '/nonexistent/scene.glim'") == 0);
    CHECK_FALSE(read_text("/tmp", error));
    CHECK(error == "'/tmp' is a directory");
}
