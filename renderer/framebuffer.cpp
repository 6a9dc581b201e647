#include "renderer/framebuffer.hpp"

#include <algorithm>

namespace glim::render {

Framebuffer::Framebuffer(int w, int h) : width(std::max(w, 0)), height(std::max(h, 0)), pitch(plane_pitch(w)) {
    const auto n = static_cast<std::size_t>(pitch) * static_cast<std::size_t>(height);
    color.assign(n, RGBA8{});
    depth.assign(n, 1.0f);
}

}  // namespace glim::render
