# glim_geometry: GLU quadrics and matrix helpers and GLUT solids, emitting
# through interp::GlSink exactly what libGLU 9.0.2 and freeglut 3.4 emit.
# Included from interpreter/CMakeLists.txt; owned by the geometry module.
add_library(glim_geometry STATIC
  ${CMAKE_CURRENT_LIST_DIR}/glu_quadric.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glu_matrix.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glut_polyhedra.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glut_round.cpp
  ${CMAKE_CURRENT_LIST_DIR}/glut_teapot.cpp
)
target_include_directories(glim_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_geometry PUBLIC glim_deps)
target_compile_options(glim_geometry PRIVATE ${GLIM_WARNINGS})
