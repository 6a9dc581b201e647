# Benchmarks: built with the project, run by hand (see README), never timed in ctest.

# interpreter: 1,000,000 glVertex3f calls from nested loops (target <= 0.3 s)
add_executable(interp_bench interp_bench.cpp)
target_link_libraries(interp_bench PRIVATE glim_interp)
target_compile_options(interp_bench PRIVATE ${GLIM_WARNINGS})

# glim against llvmpipe, the skip ratios and run time against error (lead).
if(TARGET glim AND COMMAND glim_mesa_reference)
  glim_mesa_reference(glim_bench_ref_heavy_grid ${CMAKE_CURRENT_SOURCE_DIR}/scenes/heavy_grid.glim)
  glim_mesa_reference(glim_bench_ref_heavy_grid_wire ${CMAKE_CURRENT_SOURCE_DIR}/scenes/heavy_grid_wire.glim)
  glim_mesa_reference(glim_bench_ref_heavy_grid_fog ${CMAKE_CURRENT_SOURCE_DIR}/scenes/heavy_grid_fog.glim)
  glim_mesa_reference(glim_bench_ref_heavy_grid_blend ${CMAKE_CURRENT_SOURCE_DIR}/scenes/heavy_grid_blend.glim)
  add_executable(render_bench render_bench.cpp skip_scenes.cpp host_probe.cpp)
  target_include_directories(render_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(render_bench PRIVATE glim_sphere_reference)
  target_compile_options(render_bench PRIVATE ${GLIM_WARNINGS})
  target_compile_definitions(render_bench PRIVATE GLIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLIM_BINARY_DIR="${PROJECT_BINARY_DIR}" GLIM_REF_BIN_DIR="${GLIM_REF_BIN_DIR}")
  add_dependencies(render_bench glim glim_bench_ref_heavy_grid glim_bench_ref_heavy_grid_wire
    glim_bench_ref_heavy_grid_fog glim_bench_ref_heavy_grid_blend)
endif()

# The deferred walk of small Phong triangles on its own: ns per row and per
# triangle at several row pitches (what a layer of overdraw costs).
add_executable(walk_bench walk_bench.cpp)
target_include_directories(walk_bench PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(walk_bench PRIVATE glim_render)
target_compile_options(walk_bench PRIVATE ${GLIM_WARNINGS})
