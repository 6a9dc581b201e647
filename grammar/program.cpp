// Instantiates the program rule.
#include "grammar/program_def.hpp"

namespace glim::grammar {

BOOST_SPIRIT_INSTANTIATE(program_type, iterator_type, context_type)

}  // namespace glim::grammar
