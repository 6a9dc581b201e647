// Instantiates the expression rules; the operator tables and the precedence fold.
#include "grammar/expression_def.hpp"

namespace glim::grammar {

namespace expr_rules {

using ast::AssignOp;
using ast::BinaryOp;
using ast::UnaryOp;

std::optional<BinaryOp> binary_op_of(std::string_view t) {
    static constexpr std::pair<std::string_view, BinaryOp> table[] = {
        {"*", BinaryOp::mul},        {"/", BinaryOp::div},          {"%", BinaryOp::mod},
        {"+", BinaryOp::add},        {"-", BinaryOp::sub},          {"<<", BinaryOp::shl},
        {">>", BinaryOp::shr},       {"<", BinaryOp::less},         {">", BinaryOp::greater},
        {"<=", BinaryOp::less_equal}, {">=", BinaryOp::greater_equal}, {"==", BinaryOp::equal},
        {"!=", BinaryOp::not_equal}, {"&", BinaryOp::bit_and},      {"^", BinaryOp::bit_xor},
        {"|", BinaryOp::bit_or},     {"&&", BinaryOp::logical_and}, {"||", BinaryOp::logical_or},
    };
    for (const auto& [text, op] : table) {
        if (text == t) return op;
    }
    return std::nullopt;
}

std::optional<AssignOp> assign_op_of(std::string_view t) {
    static constexpr std::pair<std::string_view, AssignOp> table[] = {
        {"=", AssignOp::assign},  {"*=", AssignOp::mul},       {"/=", AssignOp::div},     {"%=", AssignOp::mod},
        {"+=", AssignOp::add},    {"-=", AssignOp::sub},       {"<<=", AssignOp::shl},    {">>=", AssignOp::shr},
        {"&=", AssignOp::bit_and}, {"^=", AssignOp::bit_xor}, {"|=", AssignOp::bit_or},
    };
    for (const auto& [text, op] : table) {
        if (text == t) return op;
    }
    return std::nullopt;
}

std::optional<UnaryOp> prefix_op_of(std::string_view t) {
    static constexpr std::pair<std::string_view, UnaryOp> table[] = {
        {"-", UnaryOp::negate},  {"+", UnaryOp::plus},    {"!", UnaryOp::logical_not}, {"~", UnaryOp::bit_not},
        {"++", UnaryOp::pre_inc}, {"--", UnaryOp::pre_dec}, {"*", UnaryOp::deref},      {"&", UnaryOp::address_of},
    };
    for (const auto& [text, op] : table) {
        if (text == t) return op;
    }
    return std::nullopt;
}

namespace {

// C's binding strength of the binary operators (higher binds tighter); all left-associative.
int precedence(BinaryOp op) {
    switch (op) {
        case BinaryOp::mul:
        case BinaryOp::div:
        case BinaryOp::mod: return 10;
        case BinaryOp::add:
        case BinaryOp::sub: return 9;
        case BinaryOp::shl:
        case BinaryOp::shr: return 8;
        case BinaryOp::less:
        case BinaryOp::greater:
        case BinaryOp::less_equal:
        case BinaryOp::greater_equal: return 7;
        case BinaryOp::equal:
        case BinaryOp::not_equal: return 6;
        case BinaryOp::bit_and: return 5;
        case BinaryOp::bit_xor: return 4;
        case BinaryOp::bit_or: return 3;
        case BinaryOp::logical_and: return 2;
        case BinaryOp::logical_or: return 1;
        case BinaryOp::comma: return 0;
    }
    return 0;
}

struct PendingOp {
    BinaryOp op;
    SourceRange range;
};

void reduce(std::vector<ast::Expression>& operands, std::vector<PendingOp>& ops) {
    ast::Binary node;
    node.op = ops.back().op;
    node.op_range = ops.back().range;
    ops.pop_back();
    node.rhs = std::move(operands.back());
    operands.pop_back();
    node.lhs = std::move(operands.back());
    operands.pop_back();
    node.range = {ast::range_of(node.lhs).begin, ast::range_of(node.rhs).end};
    operands.emplace_back(std::move(node));
}

}  // namespace

// Operator-precedence (shunting-yard) fold of `first op1 e1 op2 e2 ...`: an operator waiting
// on the stack is applied before a new one of equal or lower precedence, which gives left
// associativity within a level.
ast::Expression fold_binary_chain(ast::Expression first, std::vector<BinaryTail>& rest) {
    if (rest.empty()) return first;
    std::vector<ast::Expression> operands;
    std::vector<PendingOp> ops;
    operands.reserve(rest.size() + 1);
    operands.push_back(std::move(first));
    for (BinaryTail& tail : rest) {
        BinaryOp op = *binary_op_of(tail.op.text);
        while (!ops.empty() && precedence(ops.back().op) >= precedence(op)) reduce(operands, ops);
        ops.push_back({op, tail.op.range});
        operands.push_back(std::move(tail.operand));
    }
    while (!ops.empty()) reduce(operands, ops);
    return std::move(operands.back());
}

}  // namespace expr_rules

BOOST_SPIRIT_INSTANTIATE(expression_type, iterator_type, context_type)
BOOST_SPIRIT_INSTANTIATE(assignment_type, iterator_type, context_type)

}  // namespace glim::grammar
