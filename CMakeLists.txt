cmake_minimum_required(VERSION 3.20)
project(glim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(GLIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GLIM_FUZZ "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
# CTest's convention: a plain build makes the glim binary only; -DBUILD_TESTING=ON adds the
# tests and benchmarks, which need Catch2, OSMesa, libGLU and freeglut as references.
option(BUILD_TESTING "Build the test suite and benchmarks (needs Catch2, OSMesa, libGLU, freeglut)" OFF)
if(GLIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/Dependencies.cmake)

# Warnings for our own code only (third-party headers are included as SYSTEM).
set(GLIM_WARNINGS -Wall -Wextra -Wshadow=local -Wno-unused-parameter -Wno-psabi)

# One set of floating-point flags for every target, since every stage computes pixels: float
# arithmetic is rounded as written (no multiply-add contraction, as C and libGLU round it, and
# as llvmpipe's results are matched), and math functions never set errno, which nothing reads.
add_compile_options(-ffp-contract=off -fno-math-errno)

add_subdirectory(grammar)
add_subdirectory(renderer)
add_subdirectory(geometry)
add_subdirectory(gl)
add_subdirectory(gltf)
add_subdirectory(interpreter)
add_subdirectory(cli)
if(GLIM_FUZZ)
  add_subdirectory(fuzz)
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tools)  # the analytic sphere and PNG reading, for tests and benches only
  add_subdirectory(tests)
  add_subdirectory(bench)
endif()
include(cmake/Install.cmake)
