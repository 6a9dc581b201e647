# interpreter library. The GL state machine is glim_glcontext (gl_context.cmake,
# the lead's); the GLU/GLUT geometry is glim_geometry (geometry.cmake, the
# geometry module's). glim_interp is the evaluator and the builtins on top.
include(${CMAKE_CURRENT_LIST_DIR}/vertex_normals.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/gl_context.cmake)
if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/geometry.cmake)
  include(${CMAKE_CURRENT_LIST_DIR}/geometry.cmake)
endif()

add_library(glim_interp STATIC
  types.cpp
  machine.cpp
  nodes.cpp
  resolver.cpp
  builtins.cpp
  builtins_math.cpp
  builtins_printf.cpp
  builtins_gl.cpp
  builtins_glu_glut.cpp
  builtins_glim.cpp
  gl_sink_adapter.cpp
  run.cpp
)
target_include_directories(glim_interp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_interp PUBLIC glim_grammar glim_glcontext glim_vertex_normals glim_gltf glim_deps)
if(TARGET glim_geometry)
  target_link_libraries(glim_interp PUBLIC glim_geometry)
endif()
target_compile_options(glim_interp PRIVATE ${GLIM_WARNINGS})
