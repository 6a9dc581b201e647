# Benchmarks: built with the project, run by hand (see README), never timed in ctest.

# interpreter: 1,000,000 glVertex3f calls from nested loops (target <= 0.3 s)
add_executable(interp_bench interp_bench.cpp)
target_link_libraries(interp_bench PRIVATE glim_interp)
target_compile_options(interp_bench PRIVATE ${GLIM_WARNINGS})
