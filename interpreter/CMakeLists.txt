# glim_interp: the C language of scene scripts. Resolves the AST, evaluates it
# with C's semantics in a bounds-checked memory, and calls the GL context, the
# GLU/GLUT geometry and the glTF loader for the builtins.
add_library(glim_interp STATIC
  types.cpp
  machine.cpp
  nodes.cpp
  resolver.cpp
  builtins.cpp
  builtins_math.cpp
  builtins_printf.cpp
  builtins_string.cpp
  builtins_gl.cpp
  builtins_gl_lists.cpp
  builtins_gl_texture.cpp
  builtins_gl_attrib.cpp
  builtins_gl_fragment.cpp
  builtins_gl_arrays.cpp
  builtins_gl_clip.cpp
  builtins_gl_eval.cpp
  client_memory.cpp
  builtins_glu_glut.cpp
  builtins_glim.cpp
  run.cpp
  build_scene.cpp
)
target_include_directories(glim_interp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_interp PUBLIC glim_grammar glim_gl glim_geometry glim_gltf glim_deps)
target_compile_options(glim_interp PRIVATE ${GLIM_WARNINGS})
