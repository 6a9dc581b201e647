// glim explain for the per-fragment operations: the fog factor, and for
// blending, logic op and the colour mask the destination colour, which is
// the pixel as everything drawn before the fragment left it.
#include <algorithm>

#include "renderer/explain.hpp"
#include "renderer/accumulation.hpp"
#include "renderer/fragment_ops.hpp"
#include "renderer/shaders.hpp"

namespace glim::render {

namespace {

/// The scene's commands before the explained fragment's primitive: the
/// earlier commands, and the earlier primitives of its own batch.
Scene scene_before(const Scene& scene, const PixelSource& src) {
    Scene prefix = scene;
    prefix.commands.resize(std::min<std::size_t>(src.command, scene.commands.size()));
    switch (src.kind) {
        case SourceKind::triangle: {
            DrawBatch b = scene.batches[src.batch];
            b.index_count = 3 * src.element;
            prefix.batches.push_back(b);
            prefix.commands.push_back({Command::Kind::draw, static_cast<std::uint32_t>(prefix.batches.size() - 1)});
            break;
        }
        case SourceKind::line:
        case SourceKind::point: {
            const bool line = src.kind == SourceKind::line;
            PrimitiveBatch b = (line ? scene.line_batches : scene.point_batches)[src.batch];
            b.count = src.element;
            std::vector<PrimitiveBatch>& list = line ? prefix.line_batches : prefix.point_batches;
            list.push_back(b);
            prefix.commands.push_back(
                {line ? Command::Kind::lines : Command::Kind::points, static_cast<std::uint32_t>(list.size() - 1)});
            break;
        }
    }
    return prefix;
}

}  // namespace

void explain_fragment_ops(const Scene& scene, const RenderOptions& options, const RenderState& state,
                          PixelExplanation& e) {
    const FragmentProgram p = fragment_program_of(state.fragment, scene.buffers);
    if (!p.fog && !p.reads_color()) return;
    FragmentOpsExplanation& x = e.ops;
    glm::vec4 c = e.final_color;
    x.before_fog = c;
    if (p.fog) {
        x.fog = true;
        x.fog_mode = p.fog_mode;
        x.fog_coordinate = e.fog_coordinate;
        x.fog_factor = fog_factor(p, e.fog_coordinate);
        x.fog_color = p.fog_color;
        c = apply_fog(p, c, e.fog_coordinate);
    }
    x.after_fog = c;
    x.source = to_rgba8(c);
    RGBA8 out = x.source;
    if (p.reads_color()) {
        x.reads_destination = true;
        const Framebuffer before = render(scene_before(scene, e.source), options);
        x.destination = before.at(e.x, e.y);
        x.blend = p.blend && !p.logic_op;
        x.logic_op = p.logic_op;
        x.color_mask = p.color_mask;
        if (x.logic_op) {
            out = logic_op_rgba8(p.logic_op_mode, out, x.destination);
        } else if (x.blend) {
            const RGBA8 d = p.dst_has_alpha ? x.destination : RGBA8{x.destination.r, x.destination.g, x.destination.b, 255};
            for (int k = 0; k < 4; ++k) {
                x.source_factor[k] = blend_factor8(k == 3 ? p.src_alpha : p.src_rgb, x.source, d, p.blend_color, k);
                x.destination_factor[k] = blend_factor8(k == 3 ? p.dst_alpha : p.dst_rgb, x.source, d, p.blend_color, k);
            }
            out = blend_rgba8(p, out, x.destination);
        }
        out = masked_color(out, x.destination, p.color_mask);
    }
    e.rgba8 = out;
}

namespace {

/// The colour pixel (x, y) has after the first `count` commands.
RGBA8 pixel_after(const Scene& scene, const RenderOptions& options, std::size_t count, int x, int y) {
    Scene prefix = scene;
    prefix.commands.resize(std::min(count, scene.commands.size()));
    return render(prefix, options).at(x, y);
}

bool covers(const Framebuffer& fb, bool scissor_test, const Viewport& box, int x, int y) {
    const PixelRect r = scissored_rect(fb, scissor_test, box);
    return x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1;
}

}  // namespace

void explain_later_writes(const Scene& scene, const RenderOptions& options, PixelExplanation& e) {
    // A one-pixel framebuffer runs the renderer's own clear and glAccum arithmetic.
    Framebuffer px(1, 1);
    px.accum.assign(4, 0);
    Framebuffer bounds;
    bounds.width = scene.width;
    bounds.height = scene.height;
    const std::size_t first = e.source.drawn ? std::size_t{e.source.command} + 1 : 0;
    RGBA8 color = e.source.drawn ? e.rgba8 : RGBA8{};
    for (std::size_t k = 0; k < scene.commands.size(); ++k) {
        const Command& cmd = scene.commands[k];
        if (cmd.kind == Command::Kind::clear && cmd.index < scene.clears.size()) {
            const ClearOp& op = scene.clears[cmd.index];
            if (!covers(bounds, op.scissor_test, op.scissor_box, e.x, e.y)) continue;
            if (op.accum)
                px.accum = {accum_clear_value(op.clear_accum.r), accum_clear_value(op.clear_accum.g),
                            accum_clear_value(op.clear_accum.b), accum_clear_value(op.clear_accum.a)};
            if (k < first || !op.color || op.color_mask == 0) continue;
            color = masked_color(to_rgba8(op.clear_color), color, op.color_mask);
            if (op.color_mask == 0xF) {
                e.cleared = true;
                e.clear_color = op.clear_color;
            } else {
                ++e.masked_clears;
            }
        } else if (cmd.kind == Command::Kind::accum && cmd.index < scene.accum_ops.size()) {
            AccumCommand op = scene.accum_ops[cmd.index];
            if (!covers(bounds, op.scissor_test, op.scissor_box, e.x, e.y)) continue;
            const bool reads = op.op == AccumOp::load || op.op == AccumOp::accum;
            if (op.op == AccumOp::return_ && k < first) continue;  // an earlier RETURN: the fragment overwrote it
            px.color[0] = reads ? pixel_after(scene, options, k, e.x, e.y) : color;
            op.scissor_test = false;
            accumulate_rows(px, op, 0, 1);
            AccumStep step{static_cast<std::uint32_t>(k), op.op, op.value, px.color[0], {}};
            std::copy(px.accum.begin(), px.accum.end(), step.accum);
            e.accum_steps.push_back(step);
            if (op.op == AccumOp::return_) color = px.color[0];
        }
    }
    if (!e.source.drawn) e.final_color = clamp01(e.clear_color);
    e.rgba8 = color;
    if (!scene.buffers.alpha) e.rgba8.a = 255;  // no alpha bits: alpha reads back as 1
    // Only a RETURN after the fragment makes the history part of the explanation.
    const bool returned = std::any_of(e.accum_steps.begin(), e.accum_steps.end(),
                                      [](const AccumStep& s) { return s.op == AccumOp::return_; });
    if (!returned) e.accum_steps.clear();
}

}  // namespace glim::render
