# The GL state machine (owned by the lead): its own library so the GL state
# tests need neither the grammar nor the evaluator. glim_interp links it.
add_library(glim_glcontext STATIC
  ${CMAKE_CURRENT_LIST_DIR}/gl_context.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gl_context_normals.cpp)
target_include_directories(glim_glcontext PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_glcontext PUBLIC glim_deps glim_vertex_normals)
target_compile_options(glim_glcontext PRIVATE ${GLIM_WARNINGS})
