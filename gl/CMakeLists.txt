# glim_gl: the GL 1.x context. It turns GL calls into a render::Scene: matrix
# stacks, lights moved to eye space when specified, materials, the current
# vertex attributes and the per-batch render state. Needs neither the grammar
# nor the language, so the GL state tests and the glTF loader use it alone.
add_library(glim_gl STATIC
  client_arrays.cpp
  display_list.cpp
  evaluator.cpp
  gl_context.cpp
  gl_context_arrays.cpp
  gl_context_attrib.cpp
  gl_context_fragment.cpp
  gl_context_clip.cpp
  gl_context_eval.cpp
  gl_context_lists.cpp
  gl_context_normals.cpp
  gl_context_texture.cpp
  glu_mipmap.cpp
  image_file.cpp
  pixel_unpack.cpp
  gl_sink_adapter.cpp)
target_include_directories(glim_gl PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_gl PUBLIC glim_geometry glim_deps)
target_compile_options(glim_gl PRIVATE ${GLIM_WARNINGS})
