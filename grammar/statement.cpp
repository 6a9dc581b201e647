// Instantiates the statement rules.
#include "grammar/statement_def.hpp"

namespace glim::grammar {

BOOST_SPIRIT_INSTANTIATE(statement_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(block_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(declaration_type, iterator_type, context_type)

}  // namespace glim::grammar
