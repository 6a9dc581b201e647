// One conformance check: renders a scene with the Mesa reference and with
// glim at the same size, compares the images and prints one line of figures.
//
//   glim_conformance_compare --name N --scene FILE --size WxH --reference REF
//                            --out DIR [--glim GLIM | --self-check] [--reference-glsl]
//                            [--shading flat|smooth|phong]
//
// Without --glim only the reference runs (it must succeed and draw something).
// --self-check compares the reference with itself lit by the harness's GLSL
// per-vertex program instead of Mesa's fixed function (--glsl-lighting): it
// validates the lighting code the GL_PHONG_WIN reference is built on.
// --reference-glsl lights the reference with that program for scenes marked
// "// glim: reference glsl", where Mesa's fixed function is known wrong.
// --shading is passed to both renderers (glim's override of glShadeModel).
// Exit status: 0 pass, 1 fail, 2 usage, 77 skipped (the reference cannot
// reproduce the scene, e.g. it loads glTF).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "tests/conformance/compare/image_compare.hpp"

namespace {

using glim::conformance::Image;
using glim::conformance::Metrics;
using glim::conformance::Rgba8;

struct Options {
    std::string name, scene, size, reference, glim, out;
    std::string shading;  // --shading for both renderers, empty for the scene's own
    bool self_check = false;
    bool reference_glsl = false;  // light the reference with the harness's GLSL (a Mesa bug workaround)
};

struct RunResult {
    int status = -1;  // exit status, or -1 if it did not exit normally
    std::string stdout_text;
};

// Runs argv without a shell; stdout is captured, stderr passes through so
// the test log shows the renderer's diagnostics.
RunResult run(const std::vector<std::string>& args)
{
    RunResult result;
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) return result;
    pid_t pid = fork();
    if (pid < 0) return result;
    if (pid == 0) {
        dup2(pipe_fds[1], STDOUT_FILENO);
        close(pipe_fds[0]);
        close(pipe_fds[1]);
        std::vector<char*> argv;
        for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv(argv[0], argv.data());
        std::perror(argv[0]);
        _exit(127);
    }
    close(pipe_fds[1]);
    char buffer[4096];
    ssize_t n;
    while ((n = read(pipe_fds[0], buffer, sizeof buffer)) > 0) result.stdout_text.append(buffer, std::size_t(n));
    close(pipe_fds[0]);
    int wstatus = 0;
    if (waitpid(pid, &wstatus, 0) == pid && WIFEXITED(wstatus)) result.status = WEXITSTATUS(wstatus);
    return result;
}

bool parse_background(const std::string& facts, Rgba8& bg)
{
    std::size_t at = facts.find("background=");
    if (at == std::string::npos) return false;
    unsigned v[4];
    if (std::sscanf(facts.c_str() + at, "background=%u,%u,%u,%u", &v[0], &v[1], &v[2], &v[3]) != 4) return false;
    for (int c = 0; c < 4; ++c) bg[c] = std::uint8_t(v[c]);
    return true;
}

std::string percent(double fraction)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.3f%%", fraction * 100.0);
    return text;
}

int usage()
{
    std::cerr << "usage: glim_conformance_compare --name N --scene FILE --size WxH --reference REF --out DIR "
                 "[--glim GLIM | --self-check] [--reference-glsl] [--shading flat|smooth|phong]\n";
    return 2;
}

int reference_only(const Options& o, const Image& mesa, const Rgba8& bg)
{
    std::size_t drawn = 0;
    for (int y = 0; y < mesa.height; ++y)
        for (int x = 0; x < mesa.width; ++x) {
            const std::uint8_t* p = mesa.pixel(x, y);
            if (p[0] != bg[0] || p[1] != bg[1] || p[2] != bg[2] || p[3] != bg[3]) ++drawn;
        }
    double fraction = double(drawn) / (double(mesa.width) * mesa.height);
    bool ok = drawn > 0;
    std::cout << "conformance_reference " << o.name << ' ' << o.size << " drawn=" << percent(fraction)
              << (ok ? " OK" : " FAIL (the reference drew nothing)") << '\n';
    return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv)
{
    Options o;
    std::vector<std::string> args(argv + 1, argv + argc);
    for (auto it = args.begin(); it != args.end();) {
        if (*it == "--self-check" || *it == "--reference-glsl") {
            (*it == "--self-check" ? o.self_check : o.reference_glsl) = true;
            it = args.erase(it);
        } else {
            ++it;
        }
    }
    if (args.size() % 2 != 0) return usage();
    for (std::size_t i = 0; i + 1 < args.size(); i += 2) {
        const std::string& key = args[i];
        const std::string& value = args[i + 1];
        if (key == "--name") o.name = value;
        else if (key == "--scene") o.scene = value;
        else if (key == "--size") o.size = value;
        else if (key == "--reference") o.reference = value;
        else if (key == "--glim") o.glim = value;
        else if (key == "--out") o.out = value;
        else if (key == "--shading") o.shading = value;
        else return usage();
    }
    if (o.name.empty() || o.scene.empty() || o.size.empty() || o.reference.empty() || o.out.empty())
        return usage();

    const std::string mesa_png = o.out + "/" + o.name + ".mesa.png";
    const std::string glim_png = o.out + "/" + o.name + (o.self_check ? ".glsl.png" : ".glim.png");
    const std::string diff_png = o.out + "/" + o.name + ".diff.png";
    std::remove(diff_png.c_str());

    std::vector<std::string> ref_args{o.reference, "-o", mesa_png, "--size", o.size};
    if (o.reference_glsl) ref_args.push_back("--glsl-lighting");
    if (!o.shading.empty()) ref_args.insert(ref_args.end(), {"--shading", o.shading});
    RunResult ref = run(ref_args);
    if (ref.status == 77) {
        std::cout << "conformance " << o.name << " SKIP (see the reference's message above)\n";
        return 77;
    }
    Rgba8 bg{};
    if (ref.status != 0 || !parse_background(ref.stdout_text, bg)) {
        std::cout << "conformance " << o.name << " FAIL: the Mesa reference failed (status " << ref.status << ")\n";
        return 1;
    }
    Image mesa, ours;
    std::string error;
    if (!glim::conformance::read_png(mesa_png, mesa, error)) {
        std::cout << "conformance " << o.name << " FAIL: " << error << '\n';
        return 1;
    }
    if (o.glim.empty() && !o.self_check) return reference_only(o, mesa, bg);

    std::remove(glim_png.c_str());
    const char* label = o.self_check ? "conformance_selfcheck " : "conformance ";
    std::vector<std::string> ours_args =
        o.self_check ? std::vector<std::string>{o.reference, "-o", glim_png, "--size", o.size, "--glsl-lighting"}
                     : std::vector<std::string>{o.glim, "render", o.scene, "-o", glim_png, "--size", o.size};
    if (!o.shading.empty()) ours_args.insert(ours_args.end(), {"--shading", o.shading});
    RunResult ours_run = run(ours_args);
    if (o.self_check && ours_run.status == 77) {
        // The scene needs what only fixed function reproduces (see the reference's message).
        std::cout << label << o.name << " SKIP (see the reference's message above)\n";
        return 77;
    }
    if (ours_run.status != 0) {
        std::cout << label << o.name << " FAIL: " << (o.self_check ? "the GLSL-lit reference" : "glim render")
                  << " exited with status " << ours_run.status << '\n';
        return 1;
    }
    if (!glim::conformance::read_png(glim_png, ours, error)) {
        std::cout << "conformance " << o.name << " FAIL: " << error << '\n';
        return 1;
    }
    if (ours.width != mesa.width || ours.height != mesa.height) {
        std::cout << "conformance " << o.name << " FAIL: glim wrote " << ours.width << 'x' << ours.height
                  << ", Mesa " << mesa.width << 'x' << mesa.height << '\n';
        return 1;
    }

    Metrics m = glim::conformance::compare(ours, mesa, bg);
    bool pass = glim::conformance::passes(m);
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.4f", m.mean_abs_diff);
    std::cout << label << o.name << ' ' << o.size << " mean=" << mean << " over2=" << percent(m.fraction_over_2)
              << " coverage=" << percent(m.coverage_diff) << " max=" << m.max_channel_diff
              << (pass ? " PASS" : " FAIL") << '\n';
    if (!pass) {
        glim::conformance::write_png(diff_png, glim::conformance::diff_heatmap(ours, mesa, bg));
        std::cout << "  images: " << glim_png << ' ' << mesa_png << ' ' << diff_png << '\n';
    }
    return pass ? 0 : 1;
}
