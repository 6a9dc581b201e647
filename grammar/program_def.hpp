#pragma once
// Program rules. A preprocessor line is one token (delimited by the lexer); its text is taken
// apart by hand, and a #define value is parsed with the expression rule over just that line.

#include "grammar/common.hpp"
#include "grammar/directive.hpp"
#include "grammar/error_handler.hpp"
#include "grammar/expression.hpp"
#include "grammar/parser_support.hpp"
#include "grammar/program.hpp"
#include "grammar/statement.hpp"
#include "grammar/type_words.hpp"

namespace glim::grammar {

struct program_class : error_handler_base {};

namespace program_rules {

struct top_item_class {};
struct directive_class {};
struct function_class {};
struct params_class {};
struct param_class {};
struct param_array_size_class {};
struct function_body_class {};
struct close_paren_class {};
struct close_bracket_class {};
struct unsupported_top_class {};
struct prototypes_class {};
struct prototype_head_class {};
struct prototype_tail_class {};
struct semi_after_prototypes_class {};

const x3::rule<top_item_class, ast::TopLevel> top_item = "declaration or statement";
const x3::rule<directive_class, ast::TopLevel> directive = "preprocessor directive";
const x3::rule<function_class, ast::FunctionDef> function_def = "function definition";
const x3::rule<params_class, std::vector<ast::Param>> params = "parameter declaration";
const x3::rule<param_class, ast::Param> param = "parameter declaration";
const x3::rule<param_array_size_class, std::optional<ast::Expression>> param_array_size = "array size";
const x3::rule<function_body_class, std::optional<ast::Block>> function_body = "function body";
const x3::rule<close_paren_class> close_paren = "')'";
const x3::rule<close_bracket_class> close_bracket = "']'";
const x3::rule<unsupported_top_class> unsupported_top = "declaration";
const x3::rule<prototypes_class, std::vector<ast::FunctionDef>> prototypes = "function prototypes";
const x3::rule<prototype_head_class, ast::FunctionDef> prototype_head = "function prototype";
const x3::rule<prototype_tail_class, ast::FunctionDef> prototype_tail = "function prototype";
const x3::rule<semi_after_prototypes_class> semi_after_prototypes = "';' after the prototypes";

namespace actions {

template <auto Member>
inline auto assign = [](auto& ctx) { x3::_val(ctx).*Member = std::move(x3::_attr(ctx)); };
template <auto Member>
inline auto push = [](auto& ctx) { (x3::_val(ctx).*Member).push_back(std::move(x3::_attr(ctx))); };

inline auto set = [](auto& ctx) { x3::_val(ctx) = std::move(x3::_attr(ctx)); };
inline auto reset_expression_budget = [](auto& ctx) { state_of(ctx).expression_nodes = 0; };
inline auto set_top = [](auto& ctx) { x3::_val(ctx) = ast::TopLevel(std::move(x3::_attr(ctx))); };
inline auto push_item = [](auto& ctx) { x3::_val(ctx).items.push_back(std::move(x3::_attr(ctx))); };

inline auto push_param = [](auto& ctx) { x3::_val(ctx).push_back(std::move(x3::_attr(ctx))); };

inline auto set_param_name = [](auto& ctx) {
    ast::Identifier& id = x3::_attr(ctx);
    x3::_val(ctx).name = std::move(id.name);
    x3::_val(ctx).name_range = id.range;
};

/// The signature of `type *name(params)` from the first four attributes of its sequence.
template <class Attr>
void set_signature(ast::FunctionDef& fn, Attr& attr) {
    fn.return_type = std::move(boost::fusion::at_c<0>(attr));
    fn.return_pointer_depth = boost::fusion::at_c<1>(attr);
    fn.name = std::move(boost::fusion::at_c<2>(attr));
    fn.params = std::move(boost::fusion::at_c<3>(attr));
}

inline auto make_function = [](auto& ctx) {
    set_signature(x3::_val(ctx), x3::_attr(ctx));
    x3::_val(ctx).body = std::move(boost::fusion::at_c<4>(x3::_attr(ctx)));
};

inline auto make_prototype = [](auto& ctx) { set_signature(x3::_val(ctx), x3::_attr(ctx)); };

inline auto make_prototype_tail = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    auto& fn = x3::_val(ctx);
    fn.return_pointer_depth = boost::fusion::at_c<0>(attr);
    fn.name = std::move(boost::fusion::at_c<1>(attr));
    fn.params = std::move(boost::fusion::at_c<2>(attr));
};

// Every prototype of a list shares the first one's type specifiers (static, the return type).
inline auto push_prototype = [](auto& ctx) {
    auto& list = x3::_val(ctx);
    ast::FunctionDef fn = std::move(x3::_attr(ctx));
    if (!list.empty()) fn.return_type = list.front().return_type;
    list.push_back(std::move(fn));
};

inline auto push_prototypes = [](auto& ctx) {
    for (ast::FunctionDef& fn : x3::_attr(ctx)) x3::_val(ctx).items.push_back(ast::TopLevel(std::move(fn)));
};

inline auto make_directive = [](auto& ctx) {
    ParseState& st = state_of(ctx);
    const auto& raw = x3::_attr(ctx);
    // A #define value is parsed with the expression rule in exactly the parse's context type.
    auto parse_value = [&st](const char* first, const char* last, ast::Expression& value) {
        bool ok = x3::phrase_parse(first, last, x3::with<state_tag>(std::ref(st))[expression], skipper, value);
        return std::pair<bool, const char*>{ok, first};
    };
    x3::_val(ctx) = parse_directive(st, raw.begin(), raw.end(), parse_value);
};

inline auto reject_unsupported = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    std::string_view text(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin()));
    if (const char* message = unsupported_keyword_message(text)) {
        throw SyntaxError{range_of_raw(ctx, raw), message, unsupported_keyword_hint(text)};
    }
    x3::_pass(ctx) = false;
};

}  // namespace actions

const auto close_paren_def = x3::lit(')');
const auto close_bracket_def = x3::lit(']');

const auto directive_def = x3::raw[directive_token][actions::make_directive];
const auto unsupported_top_def = x3::raw[word][actions::reject_unsupported];

const auto param_array_size_def = x3::lit('[') >> -expression[actions::set] > close_bracket;

// `, ...` after the last parameter: a variadic function (C99 6.7.5.3).
inline auto make_ellipsis = [](auto& ctx) {
    ast::Param p;
    p.ellipsis = true;
    p.range = range_of_raw(ctx, x3::_attr(ctx));
    p.type.scalar = ast::Scalar::void_;
    x3::_val(ctx) = std::move(p);
};
struct ranged_ellipsis_class {};
const x3::rule<ranged_ellipsis_class, ast::Param> ranged_ellipsis = "'...'";
const auto ranged_ellipsis_def = x3::raw[x3::lit("...")][make_ellipsis];

const auto param_def = ranged[type_spec[actions::assign<&ast::Param::type>] >>
                       stars[actions::assign<&ast::Param::pointer_depth>] >>
                       -identifier[actions::set_param_name] >>
                       *param_array_size[actions::push<&ast::Param::array_sizes>]];

// `f(void)` and `f()` have no parameters.
const auto params_def = (keyword("void") >> &x3::lit(')'))
                      | &x3::lit(')')
                      | ((x3::eps > param[actions::push_param]) >>
                         *(x3::lit(',') >> !x3::lit("...") > param[actions::push_param]) >>
                         -(x3::lit(',') >> ranged_ellipsis[actions::push_param]));

const auto function_body_def = block[actions::set] | x3::lit(';');

const auto function_def_def =
    ranged[(type_spec >> stars >> identifier >> x3::lit('(') > params > close_paren > function_body)[actions::make_function]];

// `static void a(void), b(int);`: a declaration of several functions is a list of prototypes.
// The head backtracks until its ',' so that a lone prototype or a definition is function_def's.
const auto semi_after_prototypes_def = x3::lit(';');
const auto prototype_head_def =
    ranged[(type_spec >> stars >> identifier >> x3::lit('(') >> params >> close_paren)[actions::make_prototype]];
const auto prototype_tail_def =
    ranged[(stars >> identifier >> x3::lit('(') > params > close_paren)[actions::make_prototype_tail]];
const auto prototypes_def = prototype_head[actions::push_prototype] >> x3::lit(',') >
                            prototype_tail[actions::push_prototype] >>
                            *(x3::lit(',') > prototype_tail[actions::push_prototype]) > semi_after_prototypes;

// Order matters: a line starting with a type word followed by `name (` is a function; other
// type-word lines are global declarations; everything else is a top-level statement.
const auto top_item_def = x3::eps[actions::reset_expression_budget] >> (directive[actions::set]
                        | unsupported_top
                        | function_def[actions::set_top]
                        | declaration[actions::set_top]
                        | statement[actions::set_top]);

const auto program_def =
    *((!x3::eoi) > (prototypes[actions::push_prototypes] | top_item[actions::push_item]));

BOOST_SPIRIT_DEFINE(top_item, directive, function_def, params, param, ranged_ellipsis, param_array_size, function_body, close_paren,
                    close_bracket, unsupported_top, prototypes, prototype_head, prototype_tail,
                    semi_after_prototypes)

}  // namespace program_rules

const auto program_def = program_rules::program_def;
BOOST_SPIRIT_DEFINE(program)

}  // namespace glim::grammar
