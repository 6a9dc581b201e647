#include "cli/teach_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "renderer/explain.hpp"
#include "renderer/normals_overlay.hpp"

namespace glim::cli {

namespace {

bool parse_count(const std::string& text, long long lo, long long hi, long long& out) {
    const char* first = text.data();
    const char* last = first + text.size();
    auto [end, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && end == last && out >= lo && out <= hi;
}

/// A real number, the whole text (strtod accepts what a user types: 0.25, 1e-2); finite.
bool parse_real(const std::string& text, double& out) {
    if (text.empty()) return false;
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return end == text.c_str() + text.size() && std::isfinite(out);
}

/// Splits "a,b,c"; empty items are kept (and rejected by the callers).
std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = text.find(',', start);
        items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return items;
}

bool parse_terms(const std::string& text, unsigned& terms, std::string& error) {
    terms = 0;
    for (const std::string& item : split_list(text)) {
        unsigned bit = 0;
        for (render::Term t : {render::term_ambient, render::term_diffuse, render::term_specular,
                               render::term_emission})
            if (item == render::term_name(t)) bit = t;
        if (bit == 0) {
            error = "--terms takes a comma-separated list of ambient, diffuse, specular and emission ('" + item +
                    "' is none of them)";
            return false;
        }
        if (terms & bit) {
            error = "--terms lists '" + item + "' twice";
            return false;
        }
        terms |= bit;
    }
    return true;
}

bool parse_shadings(const std::string& text, std::vector<render::ShadeModel>& out, std::string& error) {
    out.clear();
    for (const std::string& item : split_list(text)) {
        if (item == "flat") out.push_back(render::ShadeModel::flat);
        else if (item == "smooth" || item == "gouraud") out.push_back(render::ShadeModel::smooth);
        else if (item == "phong") out.push_back(render::ShadeModel::phong);
        else {
            error = "--compare takes a comma-separated list of flat, smooth (or gouraud) and phong ('" + item +
                    "' is none of them)";
            return false;
        }
    }
    if (out.size() > 8) {
        error = "--compare takes at most 8 shading modes";
        return false;
    }
    return true;
}

}  // namespace

TeachOption parse_teach_option(const std::string& name, bool has_inline_value,
                               const std::function<bool(std::string&)>& take_value, Options& o, std::string& error) {
    auto render_only = [&] {
        if (o.command == Command::render) return true;
        error = "option " + name + " is for glim render only";
        return false;
    };
    auto value = [&](std::string& v) {
        if (take_value(v)) return true;
        error = "option " + name + " needs a value";
        return false;
    };
    std::string v;
    if (name == "--terms") {
        if (!render_only() || !value(v) || !parse_terms(v, o.terms, error)) return TeachOption::error;
        return TeachOption::ok;
    }
    if (name == "--compare") {
        if (!render_only() || !value(v) || !parse_shadings(v, o.compare, error)) return TeachOption::error;
        return TeachOption::ok;
    }
    if (name == "--wireframe") {
        if (!render_only()) return TeachOption::error;
        o.wireframe = true;
        // Only the inline form takes a value, so that a scene may follow.
        if (has_inline_value) {
            if (!take_value(v)) return TeachOption::error;
            if (v == "all") o.wireframe_all = true;
            else if (v != "depth") {
                error = "--wireframe takes no value, or =depth (hidden edges hidden, the default) or =all";
                return TeachOption::error;
            }
        }
        return TeachOption::ok;
    }
    if (name == "--normals") {
        if (!render_only()) return TeachOption::error;
        o.normals = render::face_normals | render::vertex_normals;
        // Only the inline form takes a value, as for --wireframe, so that a scene may follow.
        if (has_inline_value) {
            if (!take_value(v)) return TeachOption::error;
            if (v == "face") o.normals = render::face_normals;
            else if (v == "vertex") o.normals = render::vertex_normals;
            else if (v != "both") {
                error = "--normals takes no value, or =face, =vertex or =both (the default)";
                return TeachOption::error;
            }
        }
        return TeachOption::ok;
    }
    if (name == "--normal-length") {
        if (!render_only() || !value(v)) return TeachOption::error;
        // strtod accepts what a user types (0.25, 1e-2); the whole text must be the number.
        char* end = nullptr;
        const double length = v.empty() ? 0.0 : std::strtod(v.c_str(), &end);
        if (v.empty() || end != v.c_str() + v.size() || !std::isfinite(length) || !(length > 0.0) || length > 1e6) {
            error = "--normal-length takes a length in eye-space units, greater than 0 and at most 1e6 ('" + v +
                    "' is not one)";
            return TeachOption::error;
        }
        o.normal_length = static_cast<float>(length);
        return TeachOption::ok;
    }
    if (name == "--labels") {
        if (!render_only() || !value(v)) return TeachOption::error;
        o.labels.clear();
        std::size_t start = 0;
        while (true) {
            const std::size_t bar = v.find('|', start);
            std::string item = v.substr(start, bar == std::string::npos ? std::string::npos : bar - start);
            // Spaces around the bars are for the reader, not the label.
            const std::size_t first = item.find_first_not_of(' '), last = item.find_last_not_of(' ');
            item = first == std::string::npos ? std::string() : item.substr(first, last - first + 1);
            if (item.empty() || item.size() > 80) {
                error = "--labels takes labels separated by '|', each 1 to 80 characters, e.g. --labels 'm = 2|m = 8'";
                return TeachOption::error;
            }
            o.labels.push_back(item);
            if (bar == std::string::npos) break;
            start = bar + 1;
        }
        if (o.labels.size() > 64) {
            error = "--labels takes at most 64 labels";
            return TeachOption::error;
        }
        return TeachOption::ok;
    }
    if (name == "--watch") {
        if (!render_only()) return TeachOption::error;
        o.watch = true;
        return TeachOption::ok;
    }
    if (name == "--watch-iterations") {
        long long n;
        if (!render_only() || !value(v)) return TeachOption::error;
        if (!parse_count(v, 1, 1000000, n)) {
            error = "--watch-iterations takes a number from 1 to 1000000";
            return TeachOption::error;
        }
        o.watch_iterations = static_cast<int>(n);
        return TeachOption::ok;
    }
    auto only_for = [&](Command c, const char* what) {
        if (o.command == c) return true;
        error = "option " + name + " is for " + what + " only";
        return false;
    };
    if (name == "--tolerance") {
        long long n;
        if (!only_for(Command::diff, "glim diff") || !value(v)) return TeachOption::error;
        if (!parse_count(v, 0, 255, n)) {
            error = "--tolerance takes the channel difference a pixel may have, from 0 to 255 ('" + v + "' is not one)";
            return TeachOption::error;
        }
        o.diff_tolerance = static_cast<int>(n);
        return TeachOption::ok;
    }
    if (name == "--max-share") {
        if (!only_for(Command::diff, "glim diff") || !value(v)) return TeachOption::error;
        double share = 0;
        if (!parse_real(v, share) || share < 0.0 || share > 100.0) {
            error = "--max-share takes the percentage of pixels allowed to differ, from 0 to 100 ('" + v +
                    "' is not one)";
            return TeachOption::error;
        }
        o.diff_max_share = share;
        return TeachOption::ok;
    }
    if (name == "--draw") {
        if (!only_for(Command::explain, "glim explain") || !value(v)) return TeachOption::error;
        if (v.empty() || v[0] == '-') {
            error = "--draw needs the PNG to write, e.g. --draw vectors.png";
            return TeachOption::error;
        }
        o.draw_path = v;
        return TeachOption::ok;
    }
    if (name == "--vector-length") {
        if (!only_for(Command::explain, "glim explain") || !value(v)) return TeachOption::error;
        double length = 0;
        if (!parse_real(v, length) || !(length > 0.0) || length > 1e6) {
            error = "--vector-length takes a length in eye-space units, greater than 0 and at most 1e6 ('" + v +
                    "' is not one)";
            return TeachOption::error;
        }
        o.vector_length = static_cast<float>(length);
        return TeachOption::ok;
    }
    if (name == "--y-down") {
        if (o.command != Command::explain) {
            error = "option --y-down is for glim explain only";
            return TeachOption::error;
        }
        o.y_down = true;
        return TeachOption::ok;
    }
    return TeachOption::not_mine;
}

bool parse_explain_coordinate(const std::string& arg, Options& o, std::string& error) {
    long long n;
    if (!parse_count(arg, 0, 16383, n)) {
        error = "glim explain takes the pixel as two numbers X Y from 0 to 16383 ('" + arg + "' is not one)";
        return false;
    }
    if (!o.explain_x) o.explain_x = static_cast<int>(n);
    else if (!o.explain_y) o.explain_y = static_cast<int>(n);
    else {
        error = "glim explain takes one pixel, X Y ('" + arg + "' is one number too many)";
        return false;
    }
    return true;
}

bool validate_teach_options(const Options& o, std::string& error) {
    if (o.command == Command::explain) {
        if (!o.explain_y) {
            error = "glim explain needs a scene and a pixel: glim explain SCENE X Y";
            return false;
        }
        if (o.scene_path == "-") {
            error = "glim explain needs a scene file (it quotes its lines), not standard input";
            return false;
        }
    }
    if (o.command == Command::diff && o.scene_path == "-" && o.other_scene_path == "-") {
        error = "glim diff can read one scene from standard input, not both";
        return false;
    }
    if (o.vector_length > 0.0f && o.draw_path.empty()) {
        error = "--vector-length needs --draw";
        return false;
    }
    if (o.watch && o.scene_path == "-") {
        error = "--watch needs a scene file to watch, not standard input";
        return false;
    }
    if (o.normal_length > 0.0f && o.normals == 0) {
        error = "--normal-length needs --normals";
        return false;
    }
    if (o.watch_iterations > 0 && !o.watch) {
        error = "--watch-iterations needs --watch";
        return false;
    }
    if (!o.compare.empty() && !o.labels.empty()) {
        error = "--compare labels its panels itself; it cannot be combined with --labels";
        return false;
    }
    if (!o.compare.empty() && o.shading) {
        error = "--compare chooses the shading of each panel; it cannot be combined with --shading";
        return false;
    }
    if (o.watch && o.repeat > 1) {
        error = "--watch cannot be combined with --repeat";
        return false;
    }
    return true;
}

const char* teach_usage_text() {
    return "teaching options of render:\n"
           "  --terms LIST            also write OUT-<term>.png for each of ambient, diffuse,\n"
           "                          specular, emission: that lighting term alone\n"
           "  --compare LIST          one image with a labelled panel per shading mode in LIST\n"
           "                          (flat, smooth, phong), e.g. --compare flat,smooth,phong\n"
           "  --wireframe[=all]       draw the edges of the drawn triangles over the image;\n"
           "                          hidden edges stay hidden unless =all\n"
           "  --normals[=face|vertex|both]\n"
           "                          draw face normals (magenta, from each triangle's centroid)\n"
           "                          and vertex normals (green) over the image, depth-tested\n"
           "  --normal-length L       their length in eye-space units (default: 0.2 x the\n"
           "                          scene's bounding radius in eye space)\n"
           "  --labels 'A|B|...'      cut the image into the scene's panels (its viewports, rows\n"
           "                          from the top, left to right) and label each underneath\n"
           "  --watch                 render again whenever SCENE changes (Ctrl-C ends)\n"
           "explain options: --size WxH, --shading MODE, --threads N, --gl-errors, --max-steps,\n"
           "  --y-down                Y counts rows from the image's top (default: GL's window\n"
           "                          coordinates, row 0 at the bottom)\n"
           "  --draw OUT.png          also write the image with N, L, V, R and H drawn at the\n"
           "                          pixel's surface point for each enabled light, labelled\n"
           "  --vector-length L       their length in eye-space units (default: 0.5 x the\n"
           "                          scene's bounding radius in eye space)\n"
           "diff options (A is the reference, B the scene checked against it): -o HEAT.png,\n"
           "  --size WxH (default: A's size, for both), --shading MODE, --threads N,\n"
           "  --tolerance T           a pixel differs when a channel differs by more than T\n"
           "                          (0-255, default 2)\n"
           "  --max-share P           B passes when at most P percent of the pixels differ\n"
           "                          (default 0.1); exit 0 passes, 1 differs, 2 error\n";
}

}  // namespace glim::cli
