#pragma once
// on_error for the top rule: records which expectation failed and where. The rule names are
// the readable names ("';' after expression", "')'"); parse.cpp turns the record into a
// Diagnostic with the right caret position. Nothing is printed here (x3::error_handler is not
// used: it has no columns and rescans the file for every message).

#include "grammar/parser_support.hpp"

namespace glim::grammar {

struct error_handler_base {
    template <class Iterator, class Exception, class Context>
    x3::error_handler_result on_error(Iterator&, const Iterator&, const Exception& failure, const Context& ctx) const {
        ParseState& st = state_of(ctx);
        if (!st.failed) {
            st.failed = true;
            st.failure_where = st.offset(failure.where());
            st.failure_which = failure.which();
        }
        return x3::error_handler_result::fail;
    }
};

}  // namespace glim::grammar
