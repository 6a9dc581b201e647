// Instantiates the shared rules (names, types, literals).
#include "grammar/common_def.hpp"

namespace glim::grammar {

BOOST_SPIRIT_INSTANTIATE(identifier_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(type_spec_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(type_name_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(stars_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(number_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(char_literal_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(string_literal_type, iterator_type, context_type)

}  // namespace glim::grammar
