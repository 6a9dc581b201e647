# glim_render: Scene -> Framebuffer (scanline rasterizer, GL 1.x lighting, Phong) and PNG encoding.
add_library(glim_render STATIC
  bin_stage.cpp
  framebuffer.cpp
  fragment_ops.cpp
  accumulation.cpp
  lighting.cpp
  png.cpp
  position_lanes.cpp
  deferred/small_walk.cpp
  render.cpp
  frame.cpp
  frame_primitives.cpp
  line_raster.cpp
  primitive_pass.cpp
  deferred/small_setup.cpp
  stages.cpp
  texture_sample.cpp
  thread_pool.cpp
  # Teaching tools (glim explain, --terms, --wireframe, --normals, --compare, glim diff):
  # built on the pipeline's public headers, with the same floating-point flags.
  explain.cpp
  explain_primitives.cpp
  explain_fragment.cpp
  explain_diff.cpp
  explain_diff_image.cpp
  explain_draw.cpp
  wireframe.cpp
  normals_overlay.cpp
  compose.cpp
)
target_include_directories(glim_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_render PUBLIC glim_deps Threads::Threads)
target_compile_options(glim_render PRIVATE ${GLIM_WARNINGS})

# PNG encoding (renderer/png.cpp) through libdeflate when present (Debian
# libdeflate-dev), else the system zlib (zlib1g-dev: ~6x fewer instructions
# than stb's own deflate), else stb's.
find_path(LIBDEFLATE_INCLUDE_DIR libdeflate.h)
find_library(LIBDEFLATE_LIBRARY deflate)
find_package(ZLIB QUIET)
if(LIBDEFLATE_INCLUDE_DIR AND LIBDEFLATE_LIBRARY)
  target_compile_definitions(glim_render PRIVATE GLIM_HAVE_LIBDEFLATE)
  target_include_directories(glim_render PRIVATE ${LIBDEFLATE_INCLUDE_DIR})
  target_link_libraries(glim_render PRIVATE ${LIBDEFLATE_LIBRARY})
elseif(ZLIB_FOUND)
  target_compile_definitions(glim_render PRIVATE GLIM_HAVE_ZLIB)
  target_link_libraries(glim_render PRIVATE ZLIB::ZLIB)
endif()

# Sanitizer builds do not force the kernels' inlining (see renderer/simd.hpp);
# only renderer sources use the kernel entry points, so the definition stays private.
if(GLIM_SANITIZE)
  target_compile_definitions(glim_render PRIVATE GLIM_NO_FLATTEN)
endif()
