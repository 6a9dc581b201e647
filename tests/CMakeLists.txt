# Each module's tests are one Catch2 executable named after the module; ctest
# runs each of its test cases on its own as <executable>.<test case>. A test
# case that cannot run here prints "SKIPPED: why" (tests/skip.hpp) and ctest
# reports it skipped. Catch2's main is compiled once.
include(${Catch2_DIR}/Catch.cmake)
add_library(glim_catch_main OBJECT catch_main.cpp)
target_include_directories(glim_catch_main SYSTEM PUBLIC ${CATCH2_INCLUDE_DIR})

# glim_add_test(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2)
function(glim_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES} $<TARGET_OBJECTS:glim_catch_main>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_include_directories(${name} SYSTEM PRIVATE ${CATCH2_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE ${T_LIBS})
  target_compile_options(${name} PRIVATE ${GLIM_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    GLIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GLIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}." WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:" LABELS ${name})
endfunction()

# --- module tests below; each block is owned by the module's author ---

# GL state machine (lead)
glim_add_test(gl_state_test SOURCES gl_state_test.cpp LIBS glim_gl)
glim_add_test(display_list_test SOURCES display_list_test.cpp LIBS glim_gl)

# GLU and GLUT geometry (geometry engineer): compared call for call against
# libGLU and freeglut, whose GL calls the test executables interpose.
glim_add_test(glu_test SOURCES glu_test.cpp LIBS glim_geometry ${GLU_LINK_LIBRARIES})
target_include_directories(glu_test SYSTEM PRIVATE ${GLU_INCLUDE_DIRS})
# gluBuild*Mipmaps and gluScaleImage against libGLU's own texels (texturing engineer).
glim_add_test(glu_mipmap_test SOURCES glu_mipmap_test.cpp LIBS glim_gl ${GLU_LINK_LIBRARIES})
target_include_directories(glu_mipmap_test SYSTEM PRIVATE ${GLU_INCLUDE_DIRS})
# freeglut: libglut.so (no display needed, see glut_test.cpp).
glim_add_test(glut_test SOURCES glut_test.cpp LIBS glim_geometry glut)

# Command line (lead)
glim_add_test(cli_test SOURCES cli_test.cpp LIBS glim_cli_support)

# --- conformance against Mesa (owner: conformance) ---
add_subdirectory(conformance)

# The analytic sphere reference (lead); needs the whole tool.
if(TARGET glim)
  glim_add_test(analytic_sphere_test SOURCES analytic_sphere_test.cpp LIBS glim_sphere_reference)
  add_dependencies(analytic_sphere_test glim)
endif()

# Renderer (renderer engineer): hand-built Scenes; renderer_mesa_test replays
# the same scenes through OSMesa (llvmpipe) as the reference.
glim_add_test(renderer_raster_test SOURCES renderer_raster_test.cpp LIBS glim_render)
glim_add_test(renderer_raster_paths_test SOURCES renderer_raster_paths_test.cpp LIBS glim_render)
glim_add_test(renderer_bin_stage_test SOURCES renderer_bin_stage_test.cpp LIBS glim_render)
glim_add_test(renderer_position_lanes_test SOURCES renderer_position_lanes_test.cpp LIBS glim_render)
glim_add_test(renderer_lighting_test SOURCES renderer_lighting_test.cpp LIBS glim_render)
# SSE2 and AVX2 kernels and thread counts, bit for bit, on every script.
glim_add_test(renderer_simd_test SOURCES renderer_simd_test.cpp LIBS glim_interp glim_render)
glim_add_test(renderer_mesa_test SOURCES renderer_mesa_test.cpp LIBS glim_render ${OSMESA_LINK_LIBRARIES})
target_include_directories(renderer_mesa_test SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
# Texture sampling and environments against llvmpipe (texturing engineer).
glim_add_test(renderer_texture_test SOURCES renderer_texture_test.cpp LIBS glim_render ${OSMESA_LINK_LIBRARIES})
target_include_directories(renderer_texture_test SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})

# interpreter: inline-expectation scripts (tests/scripts) and golden diagnostics (tests/diagnostics)
glim_add_test(interpreter_test SOURCES interpreter_test.cpp LIBS glim_interp)
glim_add_test(diagnostics_test SOURCES diagnostics_test.cpp LIBS glim_interp)

# grammar: golden AST dumps and syntax errors (tests/grammar/*.glim + *.expect), diagnostics
# formatting, nearest_name, source ranges, robustness. GLIM_UPDATE_GOLDENS=1 rewrites the goldens.
glim_add_test(grammar_test SOURCES grammar_test.cpp LIBS glim_grammar)
glim_add_test(preprocessor_test SOURCES preprocessor_test.cpp LIBS glim_grammar)
# The C-semantics scripts' expectations, checked against the same files compiled as C by gcc.
find_program(GLIM_GCC gcc)
if(GLIM_GCC)
  add_test(NAME interpreter_gcc_reference
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/scripts/gcc_reference.sh ${PROJECT_SOURCE_DIR}/tests/scripts
            ${PROJECT_BINARY_DIR}/gcc_reference)
  set_tests_properties(interpreter_gcc_reference PROPERTIES ENVIRONMENT "CC=${GLIM_GCC}")
endif()

# glTF and vertex normals (glTF engineer): hand-computed normals, GlContext
# normal groups, the glTF loader against good and bad files, the material rule,
# and the export round trip rendered and compared.
glim_add_test(vertex_normals_test SOURCES vertex_normals_test.cpp LIBS glim_gl)
glim_add_test(gltf_load_test SOURCES gltf_load_test.cpp LIBS glim_gltf)
if(TARGET glim_conformance_images)
  find_package(TinyGLTF CONFIG REQUIRED)
  glim_add_test(gltf_roundtrip_test SOURCES gltf_roundtrip_test.cpp
    LIBS glim_interp glim_render glim_gltf glim_conformance_images TinyGLTF::TinyGLTF)
  if(TARGET glim)
    add_dependencies(gltf_roundtrip_test glim)  # it also runs `glim export`
  endif()
endif()

# Teaching tools (teaching engineer): glim explain against the render on every
# scene and shading mode, the lighting terms adding up to the render, what the
# lecture examples show, and the CLI options (--compare, --wireframe, --terms,
# explain, --watch) end to end.
glim_add_test(explain_test SOURCES explain_test.cpp LIBS glim_interp glim_render)
glim_add_test(teaching_terms_test SOURCES teaching_terms_test.cpp LIBS glim_interp glim_render)
glim_add_test(teaching_examples_test SOURCES teaching_examples_test.cpp LIBS glim_interp glim_render)
if(TARGET glim)
  glim_add_test(teaching_cli_test SOURCES teaching_cli_test.cpp LIBS glim_cli_support glim_sphere_reference)
  add_dependencies(teaching_cli_test glim)
  # --normals on the lecture's tent against hand-computed normals, pixel by pixel.
  glim_add_test(teaching_normals_test SOURCES teaching_normals_test.cpp
    LIBS glim_interp glim_render glim_cli_support glim_sphere_reference)
  add_dependencies(teaching_normals_test glim)
  # glim diff on pairs of scripts that differ in one thing, and the example class end to end.
  glim_add_test(teaching_diff_test SOURCES teaching_diff_test.cpp
    LIBS glim_interp glim_render glim_cli_support glim_sphere_reference)
  add_dependencies(teaching_diff_test glim)
  # explain --draw: the vectors at a pixel against the lecture's formulas, projected by hand.
  glim_add_test(teaching_draw_test SOURCES teaching_draw_test.cpp
    LIBS glim_interp glim_render glim_cli_support glim_sphere_reference)
  add_dependencies(teaching_draw_test glim)
  # The gallery: tools/render_gallery.sh against the committed docs/images, and docs/gallery.md's quotes.
  glim_add_test(teaching_gallery_test SOURCES teaching_gallery_test.cpp
    LIBS glim_interp glim_render glim_sphere_reference)
  add_dependencies(teaching_gallery_test glim)
endif()

# Robustness (robustness engineer): the numerical stress suite, watertight
# meshes, limits and I/O failure behaviour (with the real binary), and the
# fuzzers' found inputs replayed through the fuzz entry points
# (fuzz/regressions/, fuzz/fuzz_entry_*.cpp; the libFuzzer targets themselves
# need GLIM_FUZZ=ON and clang). tests/stress/*.glim also run end to end
# against Mesa through the conformance harness as conformance.stress.<name>.
foreach(t stress_numeric_test stress_watertight_test)
  glim_add_test(${t} SOURCES ${t}.cpp LIBS glim_interp glim_render ${OSMESA_LINK_LIBRARIES})
  target_include_directories(${t} SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
endforeach()
glim_add_test(stress_limits_test SOURCES stress_limits_test.cpp LIBS glim_interp glim_render)
if(TARGET glim)
  add_dependencies(stress_limits_test glim)  # it runs the binary
endif()
glim_add_test(stress_fuzz_regressions_test SOURCES stress_fuzz_regressions_test.cpp
  ${PROJECT_SOURCE_DIR}/fuzz/fuzz_entry_script.cpp ${PROJECT_SOURCE_DIR}/fuzz/fuzz_entry_gltf.cpp LIBS glim_interp glim_render glim_gltf)
if(COMMAND glim_conformance_scene)
  set(GLIM_CONF_IMAGES ${CMAKE_CURRENT_BINARY_DIR}/conformance/images)
  file(GLOB GLIM_STRESS_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/stress/*.glim)
  foreach(file ${GLIM_STRESS_SCENES})
    get_filename_component(stem ${file} NAME_WE)
    glim_conformance_scene(${file} stress.${stem})
  endforeach()
  get_property(GLIM_STRESS_REFERENCES GLOBAL PROPERTY GLIM_CONF_REFERENCE_TARGETS)
  add_dependencies(conformance_references ${GLIM_STRESS_REFERENCES})
endif()
