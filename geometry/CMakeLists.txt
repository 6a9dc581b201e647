# glim_geometry: the meshes GL programs ask for by name and the vertex normals
# computed for them: GLU quadrics and matrices and the GLUT solids, emitted
# through geometry::GlSink exactly as libGLU 9.0.2 and freeglut 3.4 emit them,
# and vertex normals from face normals (glimVertexNormals, the glTF loader).
# Depends on GLM only.
add_library(glim_geometry STATIC
  glu_quadric.cpp
  glu_matrix.cpp
  glut_polyhedra.cpp
  glut_round.cpp
  glut_teapot.cpp
  vertex_normals.cpp)
target_include_directories(glim_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_geometry PUBLIC glim_deps)
target_compile_options(glim_geometry PRIVATE ${GLIM_WARNINGS})
