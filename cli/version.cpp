#include "cli/version.hpp"

#include <boost/version.hpp>
#include <glm/glm.hpp>

#include "cli/version_config.hpp"

#if defined(GLIM_PNG_LIBDEFLATE)
#include <libdeflate.h>
#elif defined(GLIM_PNG_ZLIB)
#include <zlib.h>
#endif

namespace glim::cli {

namespace {

std::string compiler_version() {
#if defined(__clang__)
    return "Clang " __clang_version__;
#elif defined(__GNUC__)
    return "GCC " __VERSION__;
#else
    return "unknown";
#endif
}

std::string png_deflate_version() {
#if defined(GLIM_PNG_LIBDEFLATE)
    return "libdeflate " LIBDEFLATE_VERSION_STRING;
#elif defined(GLIM_PNG_ZLIB)
    return "zlib " ZLIB_VERSION;
#else
    return "stb_image_write's own deflate";
#endif
}

}  // namespace

std::string version_text() {
    const std::string describe = GLIM_GIT_DESCRIBE;
    std::string text = "glim " GLIM_PROJECT_VERSION;
    if (!describe.empty()) text += " (git " + describe + ")";
    text += "\nbuilt with:\n";
    text += "  compiler  " + compiler_version() + "\n";
    text += "  Boost     " + std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) +
            "." + std::to_string(BOOST_VERSION % 100) + "\n";
    text += "  GLM       " + std::to_string(GLM_VERSION_MAJOR) + "." + std::to_string(GLM_VERSION_MINOR) + "." +
            std::to_string(GLM_VERSION_PATCH) + "." + std::to_string(GLM_VERSION_REVISION) + "\n";
    text += "  tinygltf  " GLIM_TINYGLTF_VERSION "\n";
    text += "  PNG       " + png_deflate_version() + "\n";
    return text;
}

}  // namespace glim::cli
