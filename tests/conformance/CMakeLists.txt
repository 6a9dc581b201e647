# Conformance against Mesa: every C-compatible scene in tests/scenes/ and
# examples/ is compiled as a C program against OSMesa (llvmpipe) and libGLU,
# rendered by both Mesa and glim at the same size, and compared
# (tests/scenes/README.md defines the metrics and the scene markers).
#
# Per scene <name>:
#   target glim_ref_<name>      the Mesa reference renderer of that scene
#   ctest  conformance.<name>   glim vs Mesa (when the glim CLI target exists)
#   ctest  conformance_reference.<name>   Mesa only, when it does not
#   ctest  conformance_phong.<name>   glim --shading phong vs the GLSL Phong
#          reference (scenes that do not use GL_PHONG_WIN themselves)
#   ctest  conformance_mesa_deviation.<name>   for "reference glsl" scenes:
#          the self-check must fail (the Mesa bug is still there)
#   ctest  conformance_flat.<name>    the same with --shading flat
#   ctest  conformance_selfcheck.<name>   the harness's GLSL lighting vs Mesa's
#          fixed function (scenes without GL_PHONG_WIN / GLIM_REFLECTION)
# Images go to ${CMAKE_CURRENT_BINARY_DIR}/images/<name>.{mesa,glim,diff}.png
# (<name>.phong.* and <name>.selfcheck.{mesa,glsl,diff}.png for the variants).

# Cached (internal) so glim_mesa_reference works from any directory.
set(GLIM_REF_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/reference CACHE INTERNAL "")
set(GLIM_REF_BIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/bin CACHE INTERNAL "")
set(GLIM_REF_UNIT_DIR ${CMAKE_CURRENT_BINARY_DIR}/scene_units CACHE INTERNAL "")
set(GLIM_CONF_IMAGES ${CMAKE_CURRENT_BINARY_DIR}/images)
file(MAKE_DIRECTORY ${GLIM_CONF_IMAGES})

# The harness around a scene: driver, call hooks and GLSL programs, compiled once.
add_library(glim_ref_harness OBJECT
  reference/ref_driver.c
  reference/ref_hooks.c
  reference/ref_shaders.c
  reference/ref_normals.c
  reference/ref_image.c)
set_target_properties(glim_ref_harness PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
target_include_directories(glim_ref_harness PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(glim_ref_harness SYSTEM PRIVATE ${STB_INCLUDE_DIR} ${OSMESA_INCLUDE_DIRS})
target_compile_options(glim_ref_harness PRIVATE -Wall -Wextra -Wno-unused-parameter)

# Image comparison (shared by the comparison tool and its unit test).
add_library(glim_conformance_images STATIC compare/image_compare.cpp compare/stb_impl.cpp)
target_include_directories(glim_conformance_images PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_conformance_images PUBLIC glim_deps)
target_compile_options(glim_conformance_images PRIVATE ${GLIM_WARNINGS})

add_executable(glim_conformance_compare compare/conformance_compare.cpp)
target_link_libraries(glim_conformance_compare PRIVATE glim_conformance_images)
target_compile_options(glim_conformance_compare PRIVATE ${GLIM_WARNINGS})

glim_add_test(conformance_metrics_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/compare/conformance_metrics_test.cpp
  LIBS glim_conformance_images)

# ---- scene discovery ----
file(GLOB GLIM_CONF_OWN_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/scenes/*.glim)
file(GLOB_RECURSE GLIM_CONF_EXAMPLE_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.glim)

# glim_mesa_reference(TARGET FILE): the Mesa reference renderer of one
# C-compatible scene, an executable at <build>/tests/conformance/bin/TARGET
# (usage in reference/ref_driver.c: -o OUT.png --size WxH --repeat N
# --threads N). Global, so bench/ uses it for its llvmpipe timings.
function(glim_mesa_reference target file)
  set(unit ${GLIM_REF_UNIT_DIR}/${target}.c)
  # The scene as one C translation unit, after the prelude; #line keeps
  # compiler messages pointing at the scene file.
  file(GENERATE OUTPUT ${unit} CONTENT
    "/* generated: ${file} compiled against Mesa */\n#include \"ref_prelude.h\"\n#line 1 \"${file}\"\n#include \"${file}\"\n")
  add_executable(${target} ${unit} $<TARGET_OBJECTS:glim_ref_harness>)
  set_source_files_properties(${unit} PROPERTIES OBJECT_DEPENDS ${file})
  set_target_properties(${target} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF
    RUNTIME_OUTPUT_DIRECTORY ${GLIM_REF_BIN_DIR})
  target_include_directories(${target} PRIVATE ${GLIM_REF_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  target_include_directories(${target} SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS} ${GLU_INCLUDE_DIRS})
  # Scenes must be valid C: undeclared functions are errors, style warnings are not ours.
  target_compile_options(${target} PRIVATE -w -Werror=implicit-function-declaration -Werror=implicit-int
    -Werror=incompatible-pointer-types -Werror=int-conversion)
  # OSMesa comes first so that libGLU's and freeglut's GL calls bind to it,
  # not to the GLX libGL they were linked against.
  target_link_libraries(${target} PRIVATE ${OSMESA_LINK_LIBRARIES} ${GLU_LINK_LIBRARIES} glut m ${CMAKE_DL_LIBS})
endfunction()

# glim_conformance_scene(FILE NAME): one reference target and its tests.
function(glim_conformance_scene file name)
  # Markers (first 4 KiB): "// glim: not-c" skips the file; "// glim: size WxH"
  # sets the image size (default 256x256).
  file(READ ${file} head LIMIT 4096)
  if(head MATCHES "^[ \t\r\n]*//[ \t]*glim:[ \t]*not-c")
    return()
  endif()
  # "// glim: reference glsl": Mesa's fixed function is wrong for this scene
  # (see tests/scenes/README.md); light the reference with the harness's
  # GLSL program, which the self-checks validate on every other scene.
  set(reference_glsl)
  if(head MATCHES "//[ \t]*glim:[ \t]*reference[ \t]+glsl")
    set(reference_glsl --reference-glsl)
  endif()
  set(size 256x256)
  if(head MATCHES "//[ \t]*glim:[ \t]*size[ \t]+([0-9]+x[0-9]+)")
    set(size ${CMAKE_MATCH_1})
  endif()

  string(REPLACE "." "_" target_suffix ${name})
  set(target glim_ref_${target_suffix})
  glim_mesa_reference(${target} ${file})

  set(command glim_conformance_compare --name ${name} --scene ${file} --size ${size}
              --reference $<TARGET_FILE:${target}> --out ${GLIM_CONF_IMAGES} ${reference_glsl})
  if(TARGET glim)
    set(test conformance.${name})
    list(APPEND command --glim $<TARGET_FILE:glim>)
  else()
    set(test conformance_reference.${name})
  endif()
  set_property(GLOBAL APPEND PROPERTY GLIM_CONF_REFERENCE_TARGETS ${target})
  add_test(NAME ${test} COMMAND ${command})
  set_tests_properties(${test} PROPERTIES SKIP_RETURN_CODE 77 LABELS conformance)

  # The same scene with glim's --shading phong override against the GLSL
  # per-fragment reference (scenes that do not use Phong themselves).
  file(READ ${file} text)
  if(TARGET glim AND NOT text MATCHES "GL_PHONG_WIN")
    add_test(NAME conformance_phong.${name}
      COMMAND glim_conformance_compare --name ${name}.phong --scene ${file} --size ${size}
              --reference $<TARGET_FILE:${target}> --out ${GLIM_CONF_IMAGES} --glim $<TARGET_FILE:glim>
              --shading phong)
    set_tests_properties(conformance_phong.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS conformance_phong)
  endif()

  # And with --shading flat: every scene's lighting at the provoking vertex.
  if(TARGET glim)
    add_test(NAME conformance_flat.${name}
      COMMAND glim_conformance_compare --name ${name}.flat --scene ${file} --size ${size}
              --reference $<TARGET_FILE:${target}> --out ${GLIM_CONF_IMAGES} --glim $<TARGET_FILE:glim>
              --shading flat ${reference_glsl})
    set_tests_properties(conformance_flat.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS conformance_flat)
  endif()

  # For scenes marked "reference glsl", the self-check is expected to fail:
  # it shows the Mesa deviation is still there (and that the comparison
  # catches a lighting difference of a few units). If Mesa is fixed, this
  # test fails and the marker can go.
  if(reference_glsl)
    add_test(NAME conformance_mesa_deviation.${name}
      COMMAND glim_conformance_compare --name ${name}.selfcheck --scene ${file} --size ${size}
              --reference $<TARGET_FILE:${target}> --out ${GLIM_CONF_IMAGES} --self-check)
    set_tests_properties(conformance_mesa_deviation.${name} PROPERTIES WILL_FAIL TRUE LABELS conformance_selfcheck)
  endif()

  # The harness's GLSL lighting against Mesa's fixed function, on scenes
  # where fixed function is the reference (not Phong, not glim's R.V).
  if(NOT text MATCHES "GL_PHONG_WIN|GLIM_REFLECTION" AND NOT reference_glsl)
    add_test(NAME conformance_selfcheck.${name}
      COMMAND glim_conformance_compare --name ${name}.selfcheck --scene ${file} --size ${size}
              --reference $<TARGET_FILE:${target}> --out ${GLIM_CONF_IMAGES} --self-check)
    set_tests_properties(conformance_selfcheck.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS conformance_selfcheck)
  endif()
endfunction()

foreach(file ${GLIM_CONF_OWN_SCENES})
  get_filename_component(stem ${file} NAME_WE)
  glim_conformance_scene(${file} ${stem})
endforeach()
foreach(file ${GLIM_CONF_EXAMPLE_SCENES})
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/examples ${file})
  string(REGEX REPLACE "\\.glim$" "" rel ${rel})
  string(REPLACE "/" "." rel ${rel})
  glim_conformance_scene(${file} examples.${rel})
endforeach()

# GL scripts whose first line is "// mesa-reference": their "// expect:" lines (queries,
# glGetError after GL errors) are checked against the same file run as C on Mesa, as
# tests/scripts/gcc_reference.sh checks the C-semantics scripts against gcc.
file(GLOB_RECURSE GLIM_MESA_SCRIPTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/scripts/*.glim)
foreach(file ${GLIM_MESA_SCRIPTS})
  file(READ ${file} head LIMIT 64)
  if(NOT head MATCHES "^// mesa-reference")
    continue()
  endif()
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/tests/scripts ${file})
  string(REGEX REPLACE "\\.glim$" "" rel ${rel})
  string(REPLACE "/" "_" rel ${rel})
  glim_mesa_reference(glim_ref_script_${rel} ${file})
  set_property(GLOBAL APPEND PROPERTY GLIM_CONF_REFERENCE_TARGETS glim_ref_script_${rel})
  add_test(NAME interpreter_mesa_reference.${rel}
    COMMAND sh ${PROJECT_SOURCE_DIR}/tests/scripts/mesa_reference.sh $<TARGET_FILE:glim_ref_script_${rel}> ${file}
            ${CMAKE_CURRENT_BINARY_DIR}/mesa_reference)
endforeach()

# `--target conformance_references`: every Mesa reference and the tools;
# `--target conformance`: those and the glim CLI, all that ctest -L conformance runs.
get_property(GLIM_CONF_REFERENCE_TARGETS GLOBAL PROPERTY GLIM_CONF_REFERENCE_TARGETS)
add_custom_target(conformance_references
  DEPENDS glim_conformance_compare conformance_metrics_test ${GLIM_CONF_REFERENCE_TARGETS})
add_custom_target(conformance DEPENDS conformance_references)
if(TARGET glim)
  add_dependencies(conformance glim)
endif()

# Mesa deviations that a scene cannot show through the harness (which works around them):
# each program draws with raw OSMesa and passes while Mesa still deviates from the
# specification, so that docs/accuracy.md is revisited when Mesa changes.
foreach(deviation color_material_enable pop_attrib_light_enable)
  add_executable(glim_mesa_deviation_${deviation} deviations/${deviation}.c)
  set_target_properties(glim_mesa_deviation_${deviation} PROPERTIES C_STANDARD 99 C_EXTENSIONS OFF)
  target_include_directories(glim_mesa_deviation_${deviation} SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_link_libraries(glim_mesa_deviation_${deviation} PRIVATE ${OSMESA_LINK_LIBRARIES})
  add_test(NAME conformance_mesa_deviation.${deviation} COMMAND glim_mesa_deviation_${deviation})
  set_tests_properties(conformance_mesa_deviation.${deviation} PROPERTIES SKIP_RETURN_CODE 77
                       LABELS conformance_selfcheck)
endforeach()

