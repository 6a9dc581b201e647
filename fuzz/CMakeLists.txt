# libFuzzer targets (GLIM_FUZZ=ON; clang only, since libFuzzer is clang's):
#   CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DGLIM_FUZZ=ON
#   cmake --build build-fuzz --target glim_fuzz_script glim_fuzz_gltf
#   tools/run_fuzzers.sh build-fuzz 600
# Every glim library is instrumented for coverage and built with ASan and
# UBSan; the entry points (fuzz_entry_*.cpp) are the same ones the gcc build's
# stress_fuzz_regressions test replays fuzz/regressions/* through.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GLIM_FUZZ=ON needs clang (libFuzzer), e.g. CC=clang-14 CXX=clang++-14; "
                      "the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()

set(GLIM_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer -g)
foreach(lib glim_grammar glim_interp glim_gl glim_geometry glim_gltf glim_render)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE ${GLIM_FUZZ_FLAGS})
  endif()
endforeach()

# One entry library per target, so the glTF fuzzer builds without the
# script pipeline.
add_library(glim_fuzz_entry_script STATIC fuzz_entry_script.cpp)
target_link_libraries(glim_fuzz_entry_script PUBLIC glim_grammar glim_interp glim_render)
add_library(glim_fuzz_entry_gltf STATIC fuzz_entry_gltf.cpp)
target_link_libraries(glim_fuzz_entry_gltf PUBLIC glim_gltf)

foreach(name script gltf)
  target_include_directories(glim_fuzz_entry_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(glim_fuzz_entry_${name} PRIVATE ${GLIM_WARNINGS} ${GLIM_FUZZ_FLAGS})
  add_executable(glim_fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(glim_fuzz_${name} PRIVATE glim_fuzz_entry_${name})
  target_compile_options(glim_fuzz_${name} PRIVATE ${GLIM_WARNINGS} ${GLIM_FUZZ_FLAGS})
  target_link_options(glim_fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(glim_fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
