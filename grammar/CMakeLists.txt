# glim_grammar: source files, diagnostics, the AST and the Spirit X3 parser.
# Only the grammar's own .cpp files include Spirit X3 (explicit instantiation, as the X3
# examples do); everything else sees parse.hpp and ast.hpp.
add_library(glim_grammar STATIC
  source.cpp
  diagnostics.cpp
  ast.cpp
)
target_include_directories(glim_grammar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_grammar PUBLIC glim_deps)
target_compile_options(glim_grammar PRIVATE ${GLIM_WARNINGS})
