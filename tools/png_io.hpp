// Reading PNG files back (stb_image), for tests and benchmarks that compare
// images. Writing belongs to the renderer (render::encode_png).
#pragma once

#include <optional>
#include <string>

#include "tools/sphere_reference.hpp"

namespace glim::tools {

/// RGBA8, top row first; nullopt if the file is missing or not a PNG.
std::optional<Image> read_png(const std::string& path);

}  // namespace glim::tools
