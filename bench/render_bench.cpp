// The render benchmark (performance issue): glim against Mesa's llvmpipe on
// the same scenes, sizes and thread counts, side by side in one run; then the
// "skip what a scene doesn't need" ratios; then run time against error for the
// analytic sphere (CSV + SVG). Run by hand:
//   build/bench/render_bench [--quick] [--threads N] [--out DIR] [--only llvmpipe|skip|error]
// Every time is the median of several frames; the machine is noisy, so the
// ratios, measured in the same run, are what to read.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "bench/host_probe.hpp"
#include "bench/skip_scenes.hpp"
#include "tools/png_io.hpp"
#include "tools/sphere_reference.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

struct Config {
    bool quick = false;
    int threads = 2;
    int frames = 7;
    fs::path out = "bench_results";
    std::string only;  // one section (llvmpipe, skip, error), or all
    fs::path work;
};

/// Runs a shell command and returns its standard output and error together.
std::optional<std::string> run(const std::string& cmd) {
    std::FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return std::nullopt;
    std::string text;
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
    int status = ::pclose(p);
    if (status != 0) {
        std::fprintf(stderr, "bench: command failed (%d): %s\n%s\n", status, cmd.c_str(), text.c_str());
        return std::nullopt;
    }
    return text;
}

/// The number after `key` in `text` ("render_ms": 12.5 or median_ms=12.5).
std::optional<double> number_after(const std::string& text, const std::string& key) {
    auto at = text.find(key);
    if (at == std::string::npos) return std::nullopt;
    at += key.size();
    while (at < text.size() && (text[at] == '"' || text[at] == ':' || text[at] == '=' || text[at] == ' ')) ++at;
    char* end = nullptr;
    double v = std::strtod(text.c_str() + at, &end);
    if (end == text.c_str() + at) return std::nullopt;
    return v;
}

struct GlimTiming {
    double render_ms = 0, interpret_ms = 0;
};

std::optional<GlimTiming> time_glim(const Config& c, const fs::path& scene, const std::string& size,
                                    const std::string& extra = "") {
    std::string cmd = std::string(GLIM_BINARY_DIR) + "/glim render " + scene.string() + " -o " +
                      (c.work / "bench.png").string() + " --size " + size + " --threads " + std::to_string(c.threads) +
                      " --repeat " + std::to_string(c.frames) + " --stats " + extra;
    auto text = run(cmd);
    if (!text) return std::nullopt;
    auto r = number_after(*text, "\"render_ms\"");
    auto i = number_after(*text, "\"interpret_ms\"");
    if (!r || !i) return std::nullopt;
    return GlimTiming{*r, *i};
}

std::optional<double> time_llvmpipe(const Config& c, const std::string& reference, const std::string& size) {
    std::string cmd = std::string(GLIM_REF_BIN_DIR) + "/" + reference + " -o " + (c.work / "ref.png").string() +
                      " --size " + size + " --threads " + std::to_string(c.threads) + " --repeat " +
                      std::to_string(c.frames);
    auto text = run(cmd);
    if (!text) return std::nullopt;
    return number_after(*text, "median_ms");
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

/// Wall time of whole `glim render` processes, median of `runs`.
std::optional<double> time_process(const Config& c, const fs::path& scene, const std::string& size, int runs) {
    std::vector<double> t;
    for (int i = 0; i < runs; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        std::string cmd = std::string(GLIM_BINARY_DIR) + "/glim render " + scene.string() + " -o " +
                          (c.work / "process.png").string() + " --size " + size;
        if (!run(cmd)) return std::nullopt;
        t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return median(t);
}

struct Mode {
    const char* name;
    std::string extra;
    const char* target;
    std::vector<double> ms, ratio, ratio_with_interp;
};

/// One scene against its Mesa reference program: llvmpipe and each glim mode take turns.
void compare_scene(const Config& c, const char* name, const char* reference, std::vector<Mode> modes,
                   const std::string& size, int rounds) {
    const fs::path scene = fs::path(GLIM_SOURCE_DIR) / "bench/scenes" / (std::string(name) + ".glim");
    std::vector<double> llvm_ms;
    for (int round = 0; round < rounds; ++round) {
        const auto llvm = time_llvmpipe(c, reference, size);
        if (!llvm) break;
        llvm_ms.push_back(*llvm);
        for (Mode& m : modes) {
            const auto g = time_glim(c, scene, size, m.extra);
            if (!g) continue;
            m.ms.push_back(g->render_ms);
            m.ratio.push_back(g->render_ms / *llvm);
            m.ratio_with_interp.push_back((g->render_ms + g->interpret_ms) / *llvm);
        }
    }
    for (const Mode& m : modes) {
        if (llvm_ms.size() != static_cast<std::size_t>(rounds) || m.ms.size() != llvm_ms.size()) {
            std::printf("%-22s %-10s %-10s   (failed)\n", name, size.c_str(), m.name);
            continue;
        }
        std::printf("%-22s %-10s %-10s %10.1f %12.1f %9.2fx %15.2fx   target <= %s\n", name, size.c_str(), m.name,
                    median(m.ms), median(llvm_ms), median(m.ratio), median(m.ratio_with_interp), m.target);
    }
}

void versus_llvmpipe(const Config& c) {
    const std::string size = c.quick ? "960x540" : "1920x1080";
    // llvmpipe, glim Gouraud and glim Phong take turns, three rounds: the
    // host's load changes from minute to minute, and a ratio of two frames
    // measured seconds apart inside one round is steadier than one of
    // frames measured a minute apart.
    const int rounds = c.quick ? 1 : 3;
    std::printf("\n== glim against llvmpipe (%d threads each, median of %d frames, %d alternating rounds) ==\n",
                c.threads, c.frames, rounds);
    std::printf("glim frame = rendering the interpreted Scene; llvmpipe frame = display() with its immediate-mode\n"
                "submission; the last column adds glim's interpretation to its frame for the like-for-like total.\n"
                "ms: medians over the rounds; ratios: medians of each round's ratio.\n\n");
    std::printf("%-22s %-10s %-10s %10s %12s %10s %16s\n", "scene", "size", "mode", "glim ms", "llvmpipe ms", "ratio",
                "ratio with interp");
    compare_scene(c, "heavy_grid", "glim_bench_ref_heavy_grid",
                  {{"gouraud", "", "0.5x", {}, {}, {}}, {"phong", "--shading phong", "0.75x", {}, {}, {}}}, size, rounds);
    // The wireframe of the same grid (glPolygonMode GL_LINE): issue 24's target.
    compare_scene(c, "heavy_grid_wire", "glim_bench_ref_heavy_grid_wire", {{"gouraud", "", "0.5x", {}, {}, {}}}, size,
                  rounds);
    // Fog and blending on the same grid: the fragment path.
    compare_scene(c, "heavy_grid_fog", "glim_bench_ref_heavy_grid_fog", {{"gouraud", "", "0.5x", {}, {}, {}}}, size,
                  rounds);
    compare_scene(c, "heavy_grid_blend", "glim_bench_ref_heavy_grid_blend", {{"gouraud", "", "0.5x", {}, {}, {}}}, size,
                  rounds);

    const fs::path lecture = fs::path(GLIM_SOURCE_DIR) / "examples/lecture/lecture_sphere.glim";
    if (auto p = time_process(c, lecture, "512x512", c.quick ? 5 : 11))
        std::printf("\nlecture_sphere 512x512, whole process (start to PNG written): %.1f ms   target <= 30 ms\n", *p);
}

void skip_ratios(const Config& c) {
    std::printf("\n== cost follows what the scene uses: glim render ms (medians), variant / base (median of the "
                "rounds' ratios) ==\n\n");
    std::printf("%-55s %10s %10s %8s   %s\n", "what is skipped", "base ms", "variant ms", "ratio", "expectation");
    const std::string size = c.quick ? "512x384" : "1024x768";
    for (const bench::SkipCase& k : bench::skip_cases()) {
        fs::path base = c.work / (k.name + "_base.glim"), variant = c.work / (k.name + "_variant.glim");
        std::ofstream(base) << k.base;
        std::ofstream(variant) << k.variant;
        // These frames are a few milliseconds, and the host's load changes
        // within a second: base and variant alternate seven times (21 frames
        // each), and the ratio is the median of the rounds' ratios, each of
        // two frames measured a fraction of a second apart, so that a burst
        // of machine noise on one side of one round does not move it.
        Config many = c;
        many.frames = c.quick ? c.frames : 21;
        const int rounds = c.quick ? 3 : 7;
        std::vector<double> bs, vs, ratios;
        for (int round = 0; round < rounds; ++round) {
            auto b = time_glim(many, base, size), v = time_glim(many, variant, size);
            if (!b || !v) break;
            bs.push_back(b->render_ms);
            vs.push_back(v->render_ms);
            ratios.push_back(v->render_ms / std::max(b->render_ms, 1e-3));
        }
        if (bs.size() != static_cast<std::size_t>(rounds)) {
            std::printf("%-55s (failed)\n", k.what.c_str());
            continue;
        }
        std::printf("%-55s %10.2f %10.2f %7.2fx   %s\n", k.what.c_str(), median(bs), median(vs), median(ratios),
                    k.expectation.c_str());
    }
}

struct TradeoffPoint {
    std::string mode;
    int size, slices;
    double ms, mean, max;
};

void write_svg(const std::vector<TradeoffPoint>& pts, const fs::path& path) {
    // Log-log axes: time (x) against mean error (y), one polyline per mode and size.
    const double w = 760, h = 480, left = 70, right = 160, top = 30, bottom = 50;
    double tmin = 1e9, tmax = 0, emin = 1e9, emax = 0;
    for (auto& p : pts) {
        tmin = std::min(tmin, p.ms);
        tmax = std::max(tmax, p.ms);
        emin = std::min(emin, std::max(p.mean, 1e-3));
        emax = std::max(emax, p.mean);
    }
    tmin = std::pow(10, std::floor(std::log10(tmin)));
    tmax = std::pow(10, std::ceil(std::log10(tmax)));
    emin = std::pow(10, std::floor(std::log10(emin)));
    emax = std::pow(10, std::ceil(std::log10(emax)));
    auto x = [&](double t) { return left + (w - left - right) * (std::log10(t) - std::log10(tmin)) / (std::log10(tmax) - std::log10(tmin)); };
    auto y = [&](double e) {
        e = std::max(e, emin);
        return h - bottom - (h - top - bottom) * (std::log10(e) - std::log10(emin)) / (std::log10(emax) - std::log10(emin));
    };
    std::ofstream o(path);
    o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << w << "' height='" << h
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' fill='white'/>\n";
    for (double t = tmin; t <= tmax * 1.0001; t *= 10)
        o << "<line x1='" << x(t) << "' y1='" << top << "' x2='" << x(t) << "' y2='" << h - bottom
          << "' stroke='#ddd'/><text x='" << x(t) << "' y='" << h - bottom + 16 << "' text-anchor='middle'>" << t
          << "</text>\n";
    for (double e = emin; e <= emax * 1.0001; e *= 10)
        o << "<line x1='" << left << "' y1='" << y(e) << "' x2='" << w - right << "' y2='" << y(e)
          << "' stroke='#ddd'/><text x='" << left - 6 << "' y='" << y(e) + 4 << "' text-anchor='end'>" << e << "</text>\n";
    o << "<text x='" << (left + w - right) / 2 << "' y='" << h - 12 << "' text-anchor='middle'>render time (ms, log)</text>\n"
      << "<text transform='rotate(-90)' x='" << -(top + h - bottom) / 2 << "' y='18' text-anchor='middle'>mean |error| vs "
      << "ray-cast sphere (0-255, log)</text>\n";
    const std::map<std::string, std::string> colors = {{"flat", "#d62728"}, {"gouraud", "#1f77b4"}, {"phong", "#2ca02c"}};
    int legend = 0;
    for (const auto& [mode, color] : colors) {
        for (int size : {256, 1024}) {
            std::ostringstream line;
            for (auto& p : pts)
                if (p.mode == mode && p.size == size) line << x(p.ms) << "," << y(p.mean) << " ";
            if (line.str().empty()) continue;
            o << "<polyline fill='none' stroke='" << color << "' stroke-width='2'"
              << (size == 256 ? " stroke-dasharray='5,4'" : "") << " points='" << line.str() << "'/>\n";
            for (auto& p : pts)
                if (p.mode == mode && p.size == size)
                    o << "<circle cx='" << x(p.ms) << "' cy='" << y(p.mean) << "' r='3' fill='" << color << "'/>\n";
            double ly = top + 16 + 18 * legend++;
            o << "<line x1='" << w - right + 12 << "' y1='" << ly - 4 << "' x2='" << w - right + 40 << "' y2='" << ly - 4
              << "' stroke='" << color << "' stroke-width='2'" << (size == 256 ? " stroke-dasharray='5,4'" : "")
              << "/><text x='" << w - right + 46 << "' y='" << ly << "'>" << mode << " " << size << "&#178;</text>\n";
        }
    }
    o << "</svg>\n";
}

void error_vs_time(const Config& c) {
    std::printf("\n== run time against error: gluSphere against the ray-cast sphere ==\n\n");
    std::printf("%-8s %6s %10s %10s %10s %8s\n", "mode", "size", "slices", "render ms", "mean err", "max err");
    std::vector<TradeoffPoint> pts;
    const std::vector<int> tess = c.quick ? std::vector<int>{8, 32, 128} : std::vector<int>{8, 16, 32, 64, 128, 256};
    const std::array<std::pair<const char*, const char*>, 3> modes = {
        {{"flat", "GL_FLAT"}, {"gouraud", "GL_SMOOTH"}, {"phong", "GL_PHONG_WIN"}}};
    for (int size : {256, 1024}) {
        tools::SphereScene s;
        s.width = s.height = size;
        tools::Image reference = tools::render_sphere_reference(s);
        for (auto [mode, gl_mode] : modes) {
            for (int n : tess) {
                fs::path script = c.work / ("sphere.glim");
                std::ofstream(script) << tools::sphere_script(s, n, n / 2, gl_mode);
                std::string sz = std::to_string(size) + "x" + std::to_string(size);
                auto t = time_glim(c, script, sz);
                auto img = tools::read_png((c.work / "bench.png").string());
                if (!t || !img) continue;
                tools::ImageError e = tools::compare_to_reference(reference, *img);
                pts.push_back({mode, size, n, t->render_ms, e.mean, double(e.max)});
                std::printf("%-8s %6d %6dx%-4d %10.2f %10.3f %8d\n", mode, size, n, n / 2, t->render_ms, e.mean, e.max);
            }
        }
    }
    fs::create_directories(c.out);
    std::ofstream csv(c.out / "error_vs_time.csv");
    csv << "mode,size,slices,stacks,render_ms,mean_error,max_error\n";
    for (auto& p : pts) csv << p.mode << "," << p.size << "," << p.slices << "," << p.slices / 2 << "," << p.ms << "," << p.mean << "," << p.max << "\n";
    write_svg(pts, c.out / "error_vs_time.svg");
    std::printf("\nwrote %s and %s\n", (c.out / "error_vs_time.csv").c_str(), (c.out / "error_vs_time.svg").c_str());
}

/// The host's state (bench/host_probe.hpp), printed at the start and the
/// end of a run: on a shared host, frame times and the overdraw ratio mean
/// little without it.
void print_host_probe(const char* when) {
    const bench::HostProbe p = bench::probe_host();
    if (!p.available) {
        std::printf("\nhost probe %s: ALU chain %.2f ns a step (no AVX-512: no store loop)\n", when, p.alu_ns);
        return;
    }
    std::printf("\nhost probe %s: L1 store loop %.2f ns a group, ALU chain %.2f ns a step, ratio %.2f\n"
                "  (on the development VM 0.5-0.7 in quiet minutes and 0.85-1.0 in busy ones, in which the\n"
                "  store-heavy layers of overdraw slow down far more than the lighting)\n",
                when, p.store_ns, p.alu_ns, p.ratio());
}

}  // namespace

int main(int argc, char** argv) {
    Config c;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--quick") c.quick = true;
        else if (a == "--threads" && i + 1 < argc) c.threads = std::atoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc) c.out = argv[++i];
        else if (a == "--only" && i + 1 < argc) c.only = argv[++i];
        else {
            std::fprintf(stderr, "usage: render_bench [--quick] [--threads N] [--out DIR] [--only llvmpipe|skip|error]\n");
            return 2;
        }
    }
    if (c.quick) c.frames = 5;
    c.work = fs::temp_directory_path() / ("glim_bench_" + std::to_string(::getpid()));
    fs::create_directories(c.work);
    std::printf("glim render benchmark: %d threads, %s\n", c.threads, c.quick ? "quick" : "full");
    print_host_probe("at the start");
    if (c.only.empty() || c.only == "llvmpipe") versus_llvmpipe(c);
    if (c.only.empty() || c.only == "skip") skip_ratios(c);
    if (c.only.empty() || c.only == "error") error_vs_time(c);
    print_host_probe("at the end");
    fs::remove_all(c.work);
    return 0;
}
