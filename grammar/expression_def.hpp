#pragma once
// Expression rules. C precedence, lowest first:
//   comma < assignment (right) < conditional (right) < || < && < | < ^ < & < == != < relational
//   < shifts < + - < * / % < prefix unary and casts < postfix ([] ++ --) < primary.
// The binary levels are parsed as one flat chain `unary (op unary)*` and folded by precedence
// (all left-associative), which keeps the grammar small and the compile time short.

#include <vector>

#include "grammar/ast_adapted.hpp"
#include "grammar/common.hpp"
#include "grammar/expression.hpp"
#include "grammar/parser_support.hpp"

namespace glim::grammar {

struct expression_class {};
struct assignment_class {};

namespace expr_rules {

struct conditional_class {};
struct binary_class {};
struct binary_tail_class {};
struct binary_op_class {};
struct assign_op_class {};
struct prefix_op_class {};
struct postfix_op_class {};
struct unary_class {};
struct cast_class {};
struct sizeof_class {};
struct postfix_class {};
struct primary_class {};
struct call_class {};
struct args_class {};
struct paren_class {};
struct close_paren_class {};
struct close_bracket_class {};
struct colon_class {};

const x3::rule<conditional_class, ast::Expression> conditional = "expression";
const x3::rule<binary_class, ast::Expression> binary = "expression";
const x3::rule<binary_tail_class, BinaryTail> binary_tail = "expression";
const x3::rule<binary_op_class, OpToken> binary_op = "binary operator";
const x3::rule<assign_op_class, OpToken> assign_op = "assignment operator";
const x3::rule<prefix_op_class, OpToken> prefix_op = "unary operator";
const x3::rule<postfix_op_class, OpToken> postfix_op = "'++' or '--'";
const x3::rule<unary_class, ast::Expression> unary = "expression";
const x3::rule<cast_class, ast::Expression> cast = "cast";
const x3::rule<sizeof_class, ast::Expression> sizeof_expr = "sizeof";
struct va_arg_class {};
const x3::rule<va_arg_class, ast::Expression> va_arg_expr = "va_arg";
const x3::rule<postfix_class, ast::Expression> postfix = "expression";
struct member_name_class {};
const x3::rule<member_name_class, ast::Identifier> member_name = "member name";
const x3::rule<primary_class, ast::Expression> primary = "expression";
const x3::rule<call_class, ast::Expression> call = "call";
const x3::rule<args_class, std::vector<ast::Expression>> args = "argument";
const x3::rule<paren_class, ast::Expression> paren = "expression";
const x3::rule<close_paren_class> close_paren = "')'";
const x3::rule<close_bracket_class> close_bracket = "']'";
const x3::rule<colon_class> colon = "':' in conditional expression";

std::optional<ast::BinaryOp> binary_op_of(std::string_view text);
std::optional<ast::AssignOp> assign_op_of(std::string_view text);
std::optional<ast::UnaryOp> prefix_op_of(std::string_view text);
ast::Expression fold_binary_chain(ast::Expression first, std::vector<BinaryTail>& rest);

template <class Context>
void count_node(const Context& ctx, SourceRange at) {
    ParseState& st = state_of(ctx);
    if (++st.expression_nodes > st.max_expression_nodes) {
        throw SyntaxError{at, "expression too complex (more than " + std::to_string(st.max_expression_nodes) + " operators)",
                          "split it into several statements"};
    }
}

namespace actions {

inline auto set = [](auto& ctx) { x3::_val(ctx) = ast::Expression(std::move(x3::_attr(ctx))); };

// An operator token accepted only if `lookup` knows its text; otherwise the match is undone.
template <class Lookup>
auto op_token(Lookup lookup) {
    return [lookup](auto& ctx) {
        const auto& raw = x3::_attr(ctx);
        std::string_view text(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin()));
        if (!lookup(text)) {
            x3::_pass(ctx) = false;
            return;
        }
        x3::_val(ctx) = OpToken{std::string(text), range_of_raw(ctx, raw)};
    };
}

inline auto make_comma = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    auto& comma = boost::fusion::at_c<0>(attr);
    auto& rhs = boost::fusion::at_c<1>(attr);
    auto& val = x3::_val(ctx);
    SourceRange op_range = range_of_raw(ctx, comma);
    count_node(ctx, op_range);
    ast::Binary node;
    node.op = ast::BinaryOp::comma;
    node.range = {ast::range_of(val).begin, ast::range_of(rhs).end};
    node.op_range = op_range;
    node.lhs = std::move(val);
    node.rhs = std::move(rhs);
    val = ast::Expression(std::move(node));
};

inline auto make_assign = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    auto& op = boost::fusion::at_c<0>(attr);
    auto& rhs = boost::fusion::at_c<1>(attr);
    auto& val = x3::_val(ctx);
    count_node(ctx, op.range);
    ast::Assign node;
    node.op = *assign_op_of(op.text);
    node.op_range = op.range;
    node.range = {ast::range_of(val).begin, ast::range_of(rhs).end};
    node.lhs = std::move(val);
    node.rhs = std::move(rhs);
    val = ast::Expression(std::move(node));
};

inline auto make_conditional = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    auto& val = x3::_val(ctx);
    ast::Conditional node;
    node.then_expr = std::move(boost::fusion::at_c<0>(attr));
    node.else_expr = std::move(boost::fusion::at_c<1>(attr));
    node.range = {ast::range_of(val).begin, ast::range_of(node.else_expr).end};
    count_node(ctx, node.range);
    node.cond = std::move(val);
    val = ast::Expression(std::move(node));
};

inline auto make_binary = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    auto& rest = boost::fusion::at_c<1>(attr);
    for (const auto& tail : rest) count_node(ctx, tail.op.range);
    x3::_val(ctx) = fold_binary_chain(std::move(boost::fusion::at_c<0>(attr)), rest);
};

inline auto make_prefix = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    auto& op = boost::fusion::at_c<0>(attr);
    count_node(ctx, op.range);
    ast::Unary node;
    node.op = *prefix_op_of(op.text);
    node.op_range = op.range;
    node.operand = std::move(boost::fusion::at_c<1>(attr));
    node.range = {op.range.begin, ast::range_of(node.operand).end};
    x3::_val(ctx) = ast::Expression(std::move(node));
};

inline auto make_cast = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    ast::Cast node;
    node.type = std::move(boost::fusion::at_c<1>(attr));
    node.operand = std::move(boost::fusion::at_c<2>(attr));
    node.range = {range_of_raw(ctx, boost::fusion::at_c<0>(attr)).begin, ast::range_of(node.operand).end};
    count_node(ctx, node.range);
    x3::_val(ctx) = ast::Expression(std::move(node));
};

inline auto make_sizeof_type = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    ast::SizeOf node;
    node.type = std::move(boost::fusion::at_c<1>(attr));
    node.range = {range_of_raw(ctx, boost::fusion::at_c<0>(attr)).begin, end_of_match(ctx)};
    count_node(ctx, node.range);
    x3::_val(ctx) = ast::Expression(std::move(node));
};

inline auto make_sizeof_expr = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    ast::SizeOf node;
    node.operand = std::move(boost::fusion::at_c<1>(attr));
    node.range = {range_of_raw(ctx, boost::fusion::at_c<0>(attr)).begin, ast::range_of(*node.operand).end};
    count_node(ctx, node.range);
    x3::_val(ctx) = ast::Expression(std::move(node));
};

inline auto make_va_arg = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    ast::VaArg node;
    node.list = std::move(boost::fusion::at_c<1>(attr));
    node.type = std::move(boost::fusion::at_c<2>(attr));
    node.range = {range_of_raw(ctx, boost::fusion::at_c<0>(attr)).begin, end_of_match(ctx)};
    count_node(ctx, node.range);
    x3::_val(ctx) = ast::Expression(std::move(node));
};

inline auto make_index = [](auto& ctx) {
    auto& val = x3::_val(ctx);
    ast::Index node;
    node.range = {ast::range_of(val).begin, end_of_match(ctx)};
    count_node(ctx, node.range);
    node.base = std::move(val);
    node.index = std::move(x3::_attr(ctx));
    val = ast::Expression(std::move(node));
};

// s.x and p->x: the attribute is the operator's text range and the member's name.
inline auto make_member = [](auto& ctx) {
    auto& val = x3::_val(ctx);
    auto& attr = x3::_attr(ctx);
    ast::Member node;
    const auto& op = boost::fusion::at_c<0>(attr);
    node.op_range = range_of_raw(ctx, op);
    node.arrow = op.end() - op.begin() == 2;
    node.member = std::move(boost::fusion::at_c<1>(attr));
    node.range = {ast::range_of(val).begin, node.member.range.end};
    count_node(ctx, node.range);
    node.base = std::move(val);
    val = ast::Expression(std::move(node));
};

inline auto make_postfix = [](auto& ctx) {
    auto& val = x3::_val(ctx);
    const OpToken& op = x3::_attr(ctx);
    count_node(ctx, op.range);
    ast::Unary node;
    node.op = op.text == "++" ? ast::UnaryOp::post_inc : ast::UnaryOp::post_dec;
    node.op_range = op.range;
    node.range = {ast::range_of(val).begin, op.range.end};
    node.operand = std::move(val);
    val = ast::Expression(std::move(node));
};

inline auto make_call = [](auto& ctx) {
    auto& attr = x3::_attr(ctx);
    ast::Call node;
    node.callee = std::move(boost::fusion::at_c<0>(attr));
    if (auto& a = boost::fusion::at_c<1>(attr)) node.args = std::move(*a);
    node.range = {node.callee.range.begin, end_of_match(ctx)};
    count_node(ctx, node.range);
    x3::_val(ctx) = ast::Expression(std::move(node));
};

inline auto push_arg = [](auto& ctx) { x3::_val(ctx).push_back(std::move(x3::_attr(ctx))); };

}  // namespace actions

inline bool is_binary_op(std::string_view t) { return binary_op_of(t).has_value(); }
inline bool is_assign_op(std::string_view t) { return assign_op_of(t).has_value(); }
inline bool is_prefix_op(std::string_view t) { return prefix_op_of(t).has_value(); }
inline bool is_postfix_op(std::string_view t) { return t == "++" || t == "--"; }

const auto close_paren_def = x3::lit(')');
const auto member_name_def = identifier;
const auto close_bracket_def = x3::lit(']');
const auto colon_def = x3::lit(':');

const auto binary_op_def = x3::raw[punctuator][actions::op_token(is_binary_op)];
const auto assign_op_def = x3::raw[punctuator][actions::op_token(is_assign_op)];
const auto prefix_op_def = x3::raw[punctuator][actions::op_token(is_prefix_op)];
const auto postfix_op_def = x3::raw[punctuator][actions::op_token(is_postfix_op)];

const auto expression_def =
    assignment[actions::set] >> *((raw_as<struct comma_tok>("','", x3::lit(',')) >> assignment)[actions::make_comma]);

const auto assignment_def =
    conditional[actions::set] >> -((assign_op > deep[assignment])[actions::make_assign]);

const auto conditional_def =
    binary[actions::set] >> -((x3::lit('?') > deep[expression] > colon > deep[conditional])[actions::make_conditional]);

const auto binary_tail_def = binary_op > unary;
const auto binary_def = (unary >> *binary_tail)[actions::make_binary];

const auto unary_def = (prefix_op > deep[unary])[actions::make_prefix]
                     | cast[actions::set]
                     | sizeof_expr[actions::set]
                     | postfix[actions::set];

const auto cast_def = (raw_as<struct open_paren_tok>("'('", x3::lit('(')) >> type_name > close_paren > deep[unary])[actions::make_cast];

const auto sizeof_keyword = raw_as<struct sizeof_tok>("'sizeof'", keyword("sizeof"));
const auto sizeof_expr_def = (sizeof_keyword >> x3::lit('(') >> type_name > close_paren)[actions::make_sizeof_type]
                           | (sizeof_keyword > deep[unary])[actions::make_sizeof_expr];

const auto postfix_def = primary[actions::set] >>
    *((x3::lit('[') > deep[expression] > close_bracket)[actions::make_index] |
      (raw_as<struct member_op_tok>("'.' or '->'", x3::lit("->") | (x3::lit('.') >> !x3::ascii::digit)) >
       member_name)[actions::make_member] |
      postfix_op[actions::make_postfix]);

const auto args_def = assignment[actions::push_arg] >> *(x3::lit(',') > assignment[actions::push_arg]);
const auto call_def = (identifier >> x3::lit('(') >> -args > close_paren)[actions::make_call];
const auto paren_def = x3::lit('(') > deep[expression] > close_paren;
// va_arg(ap, T) is a macro of <stdarg.h> taking a type: an expression of its own.
const auto va_arg_keyword = raw_as<struct va_arg_tok>("'va_arg'", keyword("va_arg"));
const auto va_arg_expr_def = (va_arg_keyword >> x3::lit('(') > assignment > x3::lit(',') > type_name > close_paren)[actions::make_va_arg];

const auto primary_def = number[actions::set]
                       | char_literal[actions::set]
                       | string_literal[actions::set]
                       | va_arg_expr[actions::set]
                       | call[actions::set]
                       | identifier[actions::set]
                       | paren[actions::set];

BOOST_SPIRIT_DEFINE(member_name, conditional, binary, binary_tail, binary_op, assign_op, prefix_op, postfix_op, unary, cast,
                    sizeof_expr, postfix, primary, call, args, paren, close_paren, close_bracket, colon, va_arg_expr)

}  // namespace expr_rules

const auto expression_def = expr_rules::expression_def;
const auto assignment_def = expr_rules::assignment_def;
BOOST_SPIRIT_DEFINE(expression, assignment)

}  // namespace glim::grammar
