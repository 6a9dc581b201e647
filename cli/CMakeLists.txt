# The command-line tool: thin, it only wires the stages together.
# Option parsing and file handling need none of the stages, so they are tested alone.
add_library(glim_cli_support STATIC options.cpp file_io.cpp teach_options.cpp)
target_include_directories(glim_cli_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_cli_support PUBLIC glim_deps)
target_compile_options(glim_cli_support PRIVATE ${GLIM_WARNINGS})

if(NOT (TARGET glim_grammar AND TARGET glim_interp AND TARGET glim_render))
  message(STATUS "glim CLI: waiting for the grammar, interpreter and renderer libraries")
  return()
endif()

add_executable(glim main.cpp commands.cpp export_command.cpp version.cpp
  teach_outputs.cpp teach_explain.cpp teach_watch.cpp teach_diff.cpp)  # the teaching tools
target_link_libraries(glim PRIVATE glim_cli_support glim_grammar glim_interp glim_render glim_gltf)

# glim --version (cli/version.cpp): the versions go into a generated header so
# that a new `git describe` recompiles one file, not the whole tool.
include(${PROJECT_SOURCE_DIR}/cmake/Version.cmake)
find_package(TinyGLTF CONFIG QUIET)  # gltf/ found it in its own scope; here for TinyGLTF_VERSION
get_target_property(glim_render_definitions glim_render COMPILE_DEFINITIONS)
if("GLIM_HAVE_LIBDEFLATE" IN_LIST glim_render_definitions)
  set(GLIM_PNG_LIBDEFLATE ON)
  set(glim_png_include_dir ${LIBDEFLATE_INCLUDE_DIR})
elseif("GLIM_HAVE_ZLIB" IN_LIST glim_render_definitions)
  set(GLIM_PNG_ZLIB ON)
  set(glim_png_include_dir ${ZLIB_INCLUDE_DIR})
endif()
# -I/usr/include would break the C++ headers' #include_next.
if(glim_png_include_dir AND NOT glim_png_include_dir IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)
  set_property(SOURCE version.cpp APPEND PROPERTY INCLUDE_DIRECTORIES ${glim_png_include_dir})
endif()
configure_file(version_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/cli/version_config.hpp)
target_include_directories(glim PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(glim PRIVATE ${GLIM_WARNINGS})
set_target_properties(glim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
