# Tools shared by tests and benchmarks: the analytic sphere reference and PNG reading.
add_library(glim_sphere_reference STATIC sphere_reference.cpp png_io.cpp)
target_include_directories(glim_sphere_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_sphere_reference PUBLIC glim_deps)
target_compile_options(glim_sphere_reference PRIVATE ${GLIM_WARNINGS})
