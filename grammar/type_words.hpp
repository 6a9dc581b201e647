#pragma once
// The words of glim's type specifiers and reserved words (no Spirit here).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/ast.hpp"

namespace glim::grammar {

struct TypeWord {
    std::string word;
    SourceRange range;
    std::shared_ptr<const ast::EnumSpec> enum_spec = nullptr;  ///< for "enum"
    std::shared_ptr<const ast::StructSpec> struct_spec = nullptr;  ///< for "struct" and "union"
};

/// A word that can appear in a declaration's specifiers: const, static, the C type keywords,
/// the GL typedefs, GLUquadric(Obj), and the storage classes glim rejects (extern, ...).
bool is_type_word(std::string_view word);
/// A word that names a base type (not a qualifier or storage class): int, GLfloat, ...
bool is_base_type_word(std::string_view word);
/// Combines specifier words as C does (`unsigned long int`, `const GLfloat`); a word that is
/// none of C's or GL's is one of the script's typedef names (the grammar accepts only those).
/// Throws SyntaxError for invalid or unsupported combinations.
ast::TypeSpec resolve_type_words(const std::vector<TypeWord>& words);

/// C99 keywords and glim's type names: never identifiers.
bool is_reserved_word(std::string_view word);
/// For C keywords glim does not support as statements or declarations (switch, struct, ...),
/// the error message; nullptr otherwise.
const char* unsupported_keyword_message(std::string_view word);
/// A hint that goes with unsupported_keyword_message.
const char* unsupported_keyword_hint(std::string_view word);

}  // namespace glim::grammar
