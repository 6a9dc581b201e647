#pragma once
// Statement and declaration rules. A statement that begins with a type word (a C type
// keyword, const/static, or a GL typedef) is a declaration; anything else that is not a
// keyword statement is an expression statement.

#include "grammar/common.hpp"
#include "grammar/expression.hpp"
#include "grammar/parser_support.hpp"
#include "grammar/statement.hpp"
#include "grammar/type_words.hpp"

namespace glim::grammar {

struct statement_class {};
struct block_class {};
struct declaration_class {};

namespace stmt_rules {

struct declarator_class {};
struct array_size_class {};
struct initializer_class {};
struct init_list_class {};
struct expr_stmt_class {};
struct if_class {};
struct for_class {};
struct while_class {};
struct do_class {};
struct break_class {};
struct continue_class {};
struct return_class {};
struct empty_class {};
struct switch_class {};
struct case_class {};
struct default_class {};
struct unsupported_class {};
struct misplaced_directive_class {};
struct stray_else_class {};
template <int N> struct punct_class {};

const x3::rule<declarator_class, ast::Declarator> declarator = "variable name";
struct declarators_class {};
const x3::rule<declarators_class, std::vector<ast::Declarator>> declarators = "variable name";
const x3::rule<array_size_class, std::optional<ast::Expression>> array_size = "array size";
const x3::rule<initializer_class, ast::Initializer> initializer = "initializer";
const x3::rule<init_list_class, ast::InitList> init_list = "initializer list";
const x3::rule<expr_stmt_class, ast::ExprStmt> expr_stmt = "expression statement";
const x3::rule<if_class, ast::If> if_stmt = "if statement";
const x3::rule<for_class, ast::For> for_stmt = "for statement";
const x3::rule<while_class, ast::While> while_stmt = "while statement";
const x3::rule<do_class, ast::DoWhile> do_stmt = "do statement";
const x3::rule<break_class, ast::Break> break_stmt = "break statement";
const x3::rule<continue_class, ast::Continue> continue_stmt = "continue statement";
const x3::rule<return_class, ast::Return> return_stmt = "return statement";
const x3::rule<empty_class, ast::Empty> empty_stmt = "';'";
const x3::rule<switch_class, ast::Switch> switch_stmt = "switch statement";
const x3::rule<case_class, ast::Case> case_label = "case label";
const x3::rule<default_class, ast::Default> default_label = "default label";
const x3::rule<unsupported_class> unsupported = "statement";
const x3::rule<misplaced_directive_class> misplaced_directive = "statement";
const x3::rule<stray_else_class> stray_else = "statement";

// Expectation targets, named for the messages "expected <name>".
const x3::rule<punct_class<0>> semi_after_expression = "';' after expression";
const x3::rule<punct_class<1>> semi_after_declaration = "';' at end of declaration";
const x3::rule<punct_class<2>> semi_after_return = "';' after return statement";
const x3::rule<punct_class<3>> semi_after_break = "';' after break statement";
const x3::rule<punct_class<4>> semi_after_continue = "';' after continue statement";
const x3::rule<punct_class<5>> semi_after_do = "';' after do/while statement";
const x3::rule<punct_class<6>> semi_in_for = "';' in 'for' statement specifier";
const x3::rule<punct_class<7>> open_after_if = "'(' after 'if'";
const x3::rule<punct_class<8>> open_after_while = "'(' after 'while'";
const x3::rule<punct_class<9>> open_after_for = "'(' after 'for'";
const x3::rule<punct_class<10>> close_paren = "')'";
const x3::rule<punct_class<11>> close_bracket = "']'";
const x3::rule<punct_class<12>> close_brace = "'}'";
const x3::rule<punct_class<13>> while_after_do = "'while' after do body";
const x3::rule<punct_class<14>> open_after_switch = "'(' after 'switch'";
const x3::rule<punct_class<15>> colon_after_case = "':' after 'case'";
const x3::rule<punct_class<16>> colon_after_default = "':' after 'default'";

namespace actions {

template <auto Member>
inline auto assign = [](auto& ctx) { x3::_val(ctx).*Member = std::move(x3::_attr(ctx)); };

template <auto Member>
inline auto push = [](auto& ctx) { (x3::_val(ctx).*Member).push_back(std::move(x3::_attr(ctx))); };

inline auto set = [](auto& ctx) { x3::_val(ctx) = std::move(x3::_attr(ctx)); };
inline auto set_statement = [](auto& ctx) { x3::_val(ctx) = ast::Statement(std::move(x3::_attr(ctx))); };
inline auto set_initializer = [](auto& ctx) { x3::_val(ctx) = ast::Initializer(std::move(x3::_attr(ctx))); };

inline auto set_name = [](auto& ctx) {
    ast::Identifier& id = x3::_attr(ctx);
    x3::_val(ctx).name = std::move(id.name);
    x3::_val(ctx).name_range = id.range;
};

inline auto set_pointer_to_array_name = [](auto& ctx) {
    set_name(ctx);
    x3::_val(ctx).pointer_to_array = true;
};

inline auto reject_function_pointer = [](auto& ctx) {
    throw SyntaxError{range_of_raw(ctx, x3::_attr(ctx)), "function pointer variables and typedefs are not supported by glim",
                      "pass the function's name directly where GLUT expects a callback"};
};

inline auto reset_expression_budget = [](auto& ctx) { state_of(ctx).expression_nodes = 0; };

inline auto reject_unsupported = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    std::string_view text(raw.begin(), static_cast<std::size_t>(raw.end() - raw.begin()));
    if (const char* message = unsupported_keyword_message(text)) {
        throw SyntaxError{range_of_raw(ctx, raw), message, unsupported_keyword_hint(text)};
    }
    x3::_pass(ctx) = false;
};

inline auto reject_directive = [](auto& ctx) {
    const auto& raw = x3::_attr(ctx);
    SourceRange range = range_of_raw(ctx, raw);
    throw SyntaxError{{range.begin, range.begin + 1}, "preprocessor directives are only supported at file scope",
                      "move the line outside of any function"};
};

inline auto reject_else = [](auto& ctx) {
    throw SyntaxError{range_of_raw(ctx, x3::_attr(ctx)), "'else' without a previous 'if'",
                      "check the braces and semicolons of the 'if' before it"};
};

inline auto push_declarator = [](auto& ctx) { x3::_val(ctx).push_back(std::move(x3::_attr(ctx))); };

// A typedef's names are type names from the end of their declaration to the end of the block.
inline auto declare_typedefs = [](auto& ctx) {
    const ast::Declaration& d = x3::_val(ctx);
    if (!d.type.is_typedef) return;
    ParseState& st = state_of(ctx);
    for (const ast::Declarator& v : d.declarators) st.typedef_names.emplace_back(v.name, st.block_depth);
};
inline auto enter_block = [](auto& ctx) { ++state_of(ctx).block_depth; };
inline auto leave_block = [](auto& ctx) { state_of(ctx).leave_block(); };

inline auto set_for_init_decl = [](auto& ctx) { x3::_val(ctx).init_decl = std::move(x3::_attr(ctx)); };
inline auto set_for_init_expr = [](auto& ctx) { x3::_val(ctx).init_expr = std::move(x3::_attr(ctx)); };

}  // namespace actions

using ast::Declarator;
using ast::DoWhile;
using ast::For;
using ast::If;
using ast::Return;
using ast::Switch;
using ast::While;

const auto semi_after_expression_def = x3::lit(';');
const auto semi_after_declaration_def = x3::lit(';');
const auto semi_after_return_def = x3::lit(';');
const auto semi_after_break_def = x3::lit(';');
const auto semi_after_continue_def = x3::lit(';');
const auto semi_after_do_def = x3::lit(';');
const auto semi_in_for_def = x3::lit(';');
const auto open_after_if_def = x3::lit('(');
const auto open_after_while_def = x3::lit('(');
const auto open_after_for_def = x3::lit('(');
const auto close_paren_def = x3::lit(')');
const auto close_bracket_def = x3::lit(']');
const auto close_brace_def = x3::lit('}');
const auto while_after_do_def = keyword("while");
const auto open_after_switch_def = x3::lit('(');
const auto colon_after_case_def = x3::lit(':');
const auto colon_after_default_def = x3::lit(':');

const auto kw_if = keyword("if");
const auto kw_else = keyword("else");
const auto kw_for = keyword("for");
const auto kw_while = keyword("while");
const auto kw_do = keyword("do");
const auto kw_break = keyword("break");
const auto kw_continue = keyword("continue");
const auto kw_return = keyword("return");
const auto kw_switch = keyword("switch");
const auto kw_case = keyword("case");
const auto kw_default = keyword("default");

const auto array_size_def = x3::lit('[') >> -expression[actions::set] > close_bracket;

// `(*name)` declares a pointer to the array type of the sizes that follow: `float (*row)[4]`.
const auto pointer_to_array_name = x3::lit('(') >> x3::lit('*') >> identifier[actions::set_pointer_to_array_name] >
                                   close_paren >> -x3::raw[x3::lit('(')][actions::reject_function_pointer];
const auto declarator_def = ranged[stars[actions::assign<&Declarator::pointer_depth>] >>
                            (identifier[actions::set_name] | pointer_to_array_name) >>
                            *array_size[actions::push<&Declarator::array_sizes>] >>
                            -(x3::lit('=') >> !x3::lit('=') > initializer[actions::assign<&Declarator::init>])];

// `enum color { RED, GREEN };` declares no object: the declarator list may be empty (the
// resolver rejects that when the specifiers declare nothing either).
const auto declarators_def = &x3::lit(';') | (declarator[actions::push_declarator] >>
                                              *(x3::lit(',') > declarator[actions::push_declarator]));

const auto declaration_def = ranged[type_spec[actions::assign<&ast::Declaration::type>] >
                             declarators[actions::assign<&ast::Declaration::declarators>] >
                             semi_after_declaration[actions::declare_typedefs]];

const auto initializer_def = x3::eps[actions::reset_expression_budget] >>
                             (init_list[actions::set_initializer] | assignment[actions::set_initializer]);

const auto init_list_def = ranged[x3::lit('{') >>
                           -(deep[initializer][actions::push<&ast::InitList::items>] >>
                             *(x3::lit(',') >> deep[initializer][actions::push<&ast::InitList::items>])) >>
                           -x3::lit(',') > close_brace];

const auto expr_stmt_def = ranged[expression[actions::assign<&ast::ExprStmt::expr>] > semi_after_expression];

const auto if_stmt_def = ranged[kw_if > open_after_if > expression[actions::assign<&If::cond>] > close_paren >
                         deep[statement][actions::assign<&If::then_branch>] >>
                         -(kw_else > deep[statement][actions::assign<&If::else_branch>])];

const auto for_stmt_def = ranged[kw_for > open_after_for >
                          (declaration[actions::set_for_init_decl] |
                           (-expression[actions::set_for_init_expr] > semi_in_for)) >
                          -expression[actions::assign<&For::cond>] > semi_in_for >
                          -expression[actions::assign<&For::step>] > close_paren >
                          deep[statement][actions::assign<&For::body>]];

const auto while_stmt_def = ranged[kw_while > open_after_while > expression[actions::assign<&While::cond>] > close_paren >
                            deep[statement][actions::assign<&While::body>]];

const auto do_stmt_def = ranged[kw_do > deep[statement][actions::assign<&DoWhile::body>] > while_after_do >
                         open_after_while > expression[actions::assign<&DoWhile::cond>] > close_paren >
                         semi_after_do];

const auto break_stmt_def = ranged[kw_break > semi_after_break];
const auto continue_stmt_def = ranged[kw_continue > semi_after_continue];
const auto return_stmt_def = ranged[kw_return >> -expression[actions::assign<&Return::value>] > semi_after_return];
const auto empty_stmt_def = ranged[x3::omit[x3::lit(';')]];
const auto switch_stmt_def = ranged[kw_switch > open_after_switch > expression[actions::assign<&Switch::value>] >
                             close_paren > deep[statement][actions::assign<&Switch::body>]];
// C's constant-expression is a conditional expression; the resolver checks that it is constant.
const auto case_label_def = ranged[kw_case > assignment[actions::assign<&ast::Case::value>] > colon_after_case];
const auto default_label_def = ranged[kw_default > x3::omit[colon_after_default]];

const auto unsupported_def = x3::raw[word][actions::reject_unsupported];
const auto misplaced_directive_def = x3::raw[directive_token][actions::reject_directive];
const auto stray_else_def = x3::raw[kw_else][actions::reject_else];

BOOST_SPIRIT_DEFINE(declarator, declarators, array_size, initializer, init_list, expr_stmt, if_stmt, for_stmt, while_stmt,
                    do_stmt, break_stmt, continue_stmt, return_stmt, empty_stmt, switch_stmt, case_label,
                    default_label, open_after_switch, colon_after_case, colon_after_default, unsupported,
                    misplaced_directive,
                    stray_else, semi_after_expression, semi_after_declaration, semi_after_return, semi_after_break,
                    semi_after_continue, semi_after_do, semi_in_for, open_after_if, open_after_while,
                    open_after_for, close_paren, close_bracket, close_brace, while_after_do)

}  // namespace stmt_rules

const auto block_def = ranged[x3::lit('{') >> x3::eps[stmt_rules::actions::enter_block] >>
                       *((!x3::lit('}')) > deep[statement][stmt_rules::actions::push<&ast::Block::statements>]) >
                       stmt_rules::close_brace[stmt_rules::actions::leave_block]];

const auto declaration_def = stmt_rules::declaration_def;

// Keyword statements first, so `if`/`for`/... never reach the expression statement; then
// declarations (a type word first), then expressions.
const auto statement_def = x3::eps[stmt_rules::actions::reset_expression_budget] >>
                           (stmt_rules::unsupported
                            | block[stmt_rules::actions::set_statement]
                            | stmt_rules::if_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::for_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::while_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::do_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::break_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::continue_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::return_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::switch_stmt[stmt_rules::actions::set_statement]
                            | stmt_rules::case_label[stmt_rules::actions::set_statement]
                            | stmt_rules::default_label[stmt_rules::actions::set_statement]
                            | stmt_rules::empty_stmt[stmt_rules::actions::set_statement]
                            | declaration[stmt_rules::actions::set_statement]
                            | stmt_rules::misplaced_directive
                            | stmt_rules::stray_else
                            | stmt_rules::expr_stmt[stmt_rules::actions::set_statement]);

BOOST_SPIRIT_DEFINE(statement, block, declaration)

}  // namespace glim::grammar
