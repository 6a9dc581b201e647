// Interpreter speed: a script issuing 1,000,000 glVertex3f calls from nested
// loops inside glBegin(GL_TRIANGLES)/glEnd. Prints the median of 5 runs of
// interpretation (resolve + run into a fresh Scene; parsing excluded).
// Target (language issue): at most 0.15 s for the loops, 0.3 s for the struct walk, on one core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "grammar/parse.hpp"
#include "gl/gl_context.hpp"
#include "interpreter/run.hpp"
#include "renderer/scene.hpp"

namespace {

// 1000 x 1000 vertices = 333,333 triangles (+1 vertex left for GL to drop).
const char* vertex_script = R"(
void display(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 1000; i++) {
        float y = i * 0.002f - 1.0f;
        for (int j = 0; j < 1000; j++) {
            glVertex3f(j * 0.002f - 1.0f, y, 0.5f);
        }
    }
    glEnd();
}
)";

// The same loops calling glNormal3f, which only sets GL's current normal: what
// the interpreter itself costs, without the Scene's vertex storage.
const char* normal_script = R"(
void display(void) {
    for (int i = 0; i < 1000; i++) {
        float y = i * 0.002f - 1.0f;
        for (int j = 0; j < 1000; j++) {
            glNormal3f(j * 0.002f - 1.0f, y, 0.5f);
        }
    }
}
)";

// The same 1000 x 1000 grid walked through an array of structs by pointer: a row of 1000
// vertices in a struct array, read through `p->x` while `p` steps along it.
const char* struct_script = R"(
struct vertex { float x, y, z; };
struct vertex row[1000];
void display(void) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int j = 0; j < 1000; j++) {
        row[j].x = j * 0.002f - 1.0f;
        row[j].y = 0.0f;
        row[j].z = 0.5f;
    }
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 1000; i++) {
        float y = i * 0.002f - 1.0f;
        struct vertex *p = row;
        for (int j = 0; j < 1000; j++) {
            glVertex3f(p->x, p->y + y, p->z);
            p = p + 1;
        }
    }
    glEnd();
}
)";

struct Result {
    double median = 0, min = 0, max = 0;
    std::size_t vertices = 0;
};

bool measure(const char* name, const char* script, Result& r, bool reserve = false) {
    using namespace glim;
    SourceFile file(name, script);
    DiagnosticSink sink;
    auto program = parse_program(file, sink);
    if (!program) {
        std::fputs(format_diagnostics(sink, file).c_str(), stderr);
        return false;
    }
    std::vector<double> seconds;
    std::size_t vertices = 0;
    for (int run = 0; run < 5; ++run) {
        render::Scene scene;
        if (reserve) {
            // What the run costs when the Scene's arrays never grow (see the report line).
            scene.vertices.position_eye.reserve(1'000'000);
            scene.vertices.normal_eye.reserve(1'000'000);
            scene.vertices.color.reserve(1'000'000);
            scene.indices.reserve(1'000'000);
        }
        gl::GlContext gl(scene);
        interp::RunOptions options;
        auto t0 = std::chrono::steady_clock::now();
        interp::RunStatus status = interp::run_program(*program, file, gl, options, sink);
        auto t1 = std::chrono::steady_clock::now();
        if (status != interp::RunStatus::ok) {
            std::fputs(format_diagnostics(sink, file).c_str(), stderr);
            return false;
        }
        seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
        vertices = scene.vertices.size();
    }
    std::sort(seconds.begin(), seconds.end());
    r.median = seconds[2];
    r.min = seconds.front();
    r.max = seconds.back();
    r.vertices = vertices;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    Result v, n;
    if (argc > 1 && std::string(argv[1]) == "--interpreter-only") {
        // For profiling the evaluator alone.
        if (!measure("normal_bench.glim", normal_script, n)) return 1;
        std::printf("glNormal3f loops: median %.3f s\n", n.median);
        return 0;
    }
    Result pre, st;
    if (!measure("vertex_bench.glim", vertex_script, v) || !measure("normal_bench.glim", normal_script, n) ||
        !measure("vertex_bench.glim", vertex_script, pre, true) || !measure("struct_bench.glim", struct_script, st))
        return 1;
    std::printf("interp_bench: 1,000,000 glVertex3f calls from nested loops (%zu vertices in the Scene)\n", v.vertices);
    std::printf("  interpretation time: median %.3f s of 5 runs (min %.3f, max %.3f), %.0f ns per call; target <= 0.150 s\n",
                v.median, v.min, v.max, v.median * 1e3);
    std::printf("  the same loops with glNormal3f (no vertex storage): median %.3f s (min %.3f, max %.3f), %.0f ns per call\n",
                n.median, n.min, n.max, n.median * 1e3);
    std::printf("  the glVertex3f loops into a Scene with its arrays reserved in advance: median %.3f s (min %.3f, max %.3f)\n",
                pre.median, pre.min, pre.max);
    std::printf("  the grid walked through an array of structs by pointer (p->x, p = p + 1): median %.3f s (min %.3f, "
                "max %.3f), %zu vertices; target <= 0.300 s\n",
                st.median, st.min, st.max, st.vertices);
    return v.median <= 0.15 && st.median <= 0.3 ? 0 : 2;
}
