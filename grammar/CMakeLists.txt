# glim_grammar: source files, diagnostics, the AST and the Spirit X3 parser.
# Only the grammar's own .cpp files include Spirit X3; each rule group (common, expression,
# statement, program) is its own translation unit with explicit instantiation, as the X3
# examples do, so editing one group does not recompile the others. Everything outside
# grammar/ sees parse.hpp and ast.hpp only.
add_library(glim_grammar STATIC
  source.cpp
  diagnostics.cpp
  ast.cpp
  ast_printer.cpp
  lexer.cpp
  literals.cpp
  type_words.cpp
  common.cpp
  expression.cpp
  statement.cpp
  program.cpp
  source_map.cpp
  pp_lexer.cpp
  macro_table.cpp
  preprocessor.cpp
  if_expression.cpp
  directive.cpp
  parse.cpp
)
target_include_directories(glim_grammar PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(glim_grammar PUBLIC glim_deps)
target_compile_options(glim_grammar PRIVATE ${GLIM_WARNINGS})
