# Vertex normals from face normals (glTF engineer): shared by glimVertexNormals
# in GlContext and by the glTF loader, so it depends on GLM only.
add_library(glim_vertex_normals STATIC
  ${CMAKE_CURRENT_LIST_DIR}/vertex_normals.cpp)
target_include_directories(glim_vertex_normals PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_vertex_normals PUBLIC glim_deps)
target_compile_options(glim_vertex_normals PRIVATE ${GLIM_WARNINGS})
