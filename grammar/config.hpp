#pragma once
// The one iterator type, skipper and context of every X3 rule: rules are instantiated for
// exactly this context in their own .cpp files, and parse.cpp builds exactly this context.

#include <boost/spirit/home/x3.hpp>

#include "grammar/parse_state.hpp"

// A failed expectation names what was expected with x3::what(). For a semantic action or a
// sequence that would be a mangled type name; name them after their (first) subject instead,
// so `> rule[action]` reports the rule's readable name.
namespace boost::spirit::x3 {
template <class Subject, class Action>
struct get_info<action<Subject, Action>> {
    using result_type = std::string;
    std::string operator()(const action<Subject, Action>& p) const { return what(p.subject); }
};
template <class Left, class Right>
struct get_info<sequence<Left, Right>> {
    using result_type = std::string;
    std::string operator()(const sequence<Left, Right>& p) const { return what(p.left); }
};
}  // namespace boost::spirit::x3

namespace glim::grammar {

namespace x3 = boost::spirit::x3;

using iterator_type = const char*;

// Whitespace and comments. Preprocessor lines are not skipped: the program rule parses them
// as tokens of the top level. Unterminated comments never reach here (the lexer rejects them).
inline const auto skipper = x3::ascii::space
                           | (x3::lit("//") >> *(x3::char_ - x3::eol))
                           | (x3::lit("/*") >> *(x3::char_ - x3::lit("*/")) >> x3::lit("*/"));
using skipper_type = std::remove_cv_t<decltype(skipper)>;

using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using context_type = x3::context<state_tag, std::reference_wrapper<ParseState>, phrase_context_type>;

}  // namespace glim::grammar
