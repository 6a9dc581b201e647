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

add_executable(glim main.cpp commands.cpp export_command.cpp
  teach_outputs.cpp teach_explain.cpp teach_watch.cpp)  # the teaching tools
target_link_libraries(glim PRIVATE glim_cli_support glim_grammar glim_interp glim_render glim_gltf)
target_compile_definitions(glim PRIVATE GLIM_VERSION="${PROJECT_VERSION}")
target_compile_options(glim PRIVATE ${GLIM_WARNINGS})
set_target_properties(glim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
