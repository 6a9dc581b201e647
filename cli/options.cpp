#include "cli/options.hpp"

#include <charconv>

#include "cli/teach_options.hpp"

namespace glim::cli {

namespace {

bool parse_int(const std::string& text, long long lo, long long hi, long long& out) {
    const char* first = text.data();
    const char* last = first + text.size();
    auto [end, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && end == last && out >= lo && out <= hi;
}

// "WxH" with both sides in [1, 16384].
bool parse_size(const std::string& text, int& w, int& h) {
    auto x = text.find('x');
    if (x == std::string::npos) return false;
    long long a, b;
    if (!parse_int(text.substr(0, x), 1, 16384, a) || !parse_int(text.substr(x + 1), 1, 16384, b)) return false;
    w = static_cast<int>(a);
    h = static_cast<int>(b);
    return true;
}

}  // namespace

const char* usage_text() {
    static const std::string text = std::string("usage: glim render SCENE -o OUT.png [options]   render a scene script to a PNG\n"
           "       glim check SCENE                        report the script's errors only\n"
           "       glim export SCENE -o OUT.gltf|OUT.glb   write what the script draws as glTF 2.0\n"
           "       glim explain SCENE X Y [options]        how pixel (X, Y) got its colour\n"
           "       glim diff A B [-o HEAT.png] [options]   compare two scenes' renders (exit 0 same, 1 not)\n"
           "       glim --help | --version\n"
           "\n"
           "SCENE is a scene script (.glim or .c), or - for standard input.\n"
           "\n"
           "render options:\n"
           "  -o, --output FILE       the PNG to write (written atomically)\n"
           "  --size WxH              image size; overrides glutInitWindowSize (default 512x512)\n"
           "  --shading MODE          flat, smooth or phong: overrides every glShadeModel\n"
           "  --threads N             render threads (default: all cores; output is identical)\n"
           "  --repeat N              render N times and report the median render time\n"
           "  --stats                 print timings and counts as JSON on standard error\n"
           ) + teach_usage_text() + std::string(
           "export options: -o FILE (.gltf, or .glb for binary glTF), --size WxH\n"
           "options of render, check, export and explain:\n"
           "  --gl-errors=stop|warn   stop at the first GL error (default) or report and go on\n"
           "  --max-steps N           the interpreter's step budget\n"
           "\n"
           "exit status: 0 success, 1 script error, 2 usage error, 3 I/O error\n");
    return text.c_str();
}

ParseResult parse_options(const std::vector<std::string>& args) {
    Options o;
    auto usage = [](std::string msg) { return ParseResult{std::nullopt, std::move(msg)}; };
    if (args.empty()) return usage("no command given");
    const std::string& cmd = args[0];
    if (cmd == "--help" || cmd == "-h" || cmd == "help") {
        o.command = Command::help;
        return {o, {}};
    }
    if (cmd == "--version") {
        o.command = Command::version;
        return {o, {}};
    }
    if (cmd == "render") o.command = Command::render;
    else if (cmd == "check") o.command = Command::check;
    else if (cmd == "export") o.command = Command::export_gltf;
    else if (cmd == "explain") o.command = Command::explain;
    else if (cmd == "diff") o.command = Command::diff;
    else return usage("unknown command '" + cmd + "' (expected render, check, export, explain or diff)");

    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        // Options take their value either as the next argument or after '='.
        std::string name = a, value;
        bool has_inline = false;
        if (a.rfind("--", 0) == 0) {
            if (auto eq = a.find('='); eq != std::string::npos) {
                name = a.substr(0, eq);
                value = a.substr(eq + 1);
                has_inline = true;
            }
        }
        auto take_value = [&](std::string& out) -> bool {
            if (has_inline) {
                out = value;
                return true;
            }
            if (i + 1 >= args.size()) return false;
            out = args[++i];
            return true;
        };
        auto missing = [&] { return usage("option " + name + " needs a value"); };
        bool render_only = false;
        std::string v;
        if (name == "-o" || name == "--output") {
            render_only = true;
            if (!take_value(v)) return missing();
            o.output_path = v;
        } else if (name == "--size") {
            render_only = true;
            int w, h;
            if (!take_value(v)) return missing();
            if (!parse_size(v, w, h)) return usage("--size takes WxH with each side from 1 to 16384, e.g. 640x480");
            o.width = w;
            o.height = h;
        } else if (name == "--shading") {
            render_only = true;
            if (!take_value(v)) return missing();
            if (v == "flat") o.shading = render::ShadeModel::flat;
            else if (v == "smooth" || v == "gouraud") o.shading = render::ShadeModel::smooth;
            else if (v == "phong") o.shading = render::ShadeModel::phong;
            else return usage("--shading takes flat, smooth or phong");
        } else if (name == "--threads") {
            render_only = true;
            long long n;
            if (!take_value(v)) return missing();
            if (!parse_int(v, 0, 256, n)) return usage("--threads takes a number from 0 (all cores) to 256");
            o.threads = static_cast<int>(n);
        } else if (name == "--repeat") {
            render_only = true;
            long long n;
            if (!take_value(v)) return missing();
            if (!parse_int(v, 1, 100000, n)) return usage("--repeat takes a number from 1 to 100000");
            o.repeat = static_cast<int>(n);
        } else if (name == "--stats") {
            render_only = true;
            o.stats = true;
        } else if (name == "--gl-errors") {
            if (!take_value(v)) return missing();
            if (v == "stop") o.gl_errors = GlErrorMode::stop;
            else if (v == "warn") o.gl_errors = GlErrorMode::warn;
            else return usage("--gl-errors takes stop or warn");
        } else if (name == "--max-steps") {
            long long n;
            if (!take_value(v)) return missing();
            if (!parse_int(v, 1, 1'000'000'000'000LL, n)) return usage("--max-steps takes a positive number");
            o.max_steps = static_cast<unsigned long long>(n);
        } else if (TeachOption r = parse_teach_option(name, has_inline, take_value, o, v); r != TeachOption::not_mine) {
            if (r == TeachOption::error) return usage(v);
            continue;
        } else if (o.command == Command::explain && !o.scene_path.empty() && !a.empty() && a[0] != '-') {
            if (!parse_explain_coordinate(a, o, v)) return usage(v);
            continue;
        } else if (o.command == Command::diff && !o.scene_path.empty() && (a == "-" || a.empty() || a[0] != '-')) {
            if (!o.other_scene_path.empty())
                return usage("glim diff compares two scenes ('" + a + "' is a third)");
            o.other_scene_path = a;
            continue;
        } else if (a == "-" || a.empty() || a[0] != '-') {
            if (!o.scene_path.empty()) return usage("more than one scene given ('" + o.scene_path + "' and '" + a + "')");
            o.scene_path = a;
            continue;
        } else {
            return usage("unknown option '" + a + "'");
        }
        const bool export_option = name == "-o" || name == "--output" || name == "--size";
        const bool explain_option = name == "--size" || name == "--shading" || name == "--threads";
        const bool diff_option = explain_option || name == "-o" || name == "--output";
        if (render_only && o.command != Command::render && !(o.command == Command::export_gltf && export_option) &&
            !(o.command == Command::explain && explain_option) && !(o.command == Command::diff && diff_option))
            return usage("option " + name + " is for glim render only");
    }
    if (o.scene_path.empty()) return usage("no scene given");
    if (o.command == Command::diff && o.other_scene_path.empty())
        return usage("glim diff needs two scenes: glim diff A B (A the reference, B the one to check)");
    if (o.command == Command::render && o.output_path.empty()) return usage("glim render needs -o OUT.png");
    if (std::string error; !validate_teach_options(o, error)) return usage(error);
    if (o.command == Command::export_gltf) {
        auto ends_with = [&](const char* ext) {
            const std::string e(ext);
            return o.output_path.size() > e.size() && o.output_path.compare(o.output_path.size() - e.size(), e.size(), e) == 0;
        };
        if (!ends_with(".gltf") && !ends_with(".glb")) return usage("glim export needs -o OUT.gltf or -o OUT.glb");
    }
    return {o, {}};
}

}  // namespace glim::cli
