#include "grammar/ast_printer.hpp"

#include <charconv>
#include <cstdio>

namespace glim::ast {

namespace {

const char* scalar_short_name(Scalar s) {
    switch (s) {
        case Scalar::void_: return "void";
        case Scalar::char_: return "char";
        case Scalar::schar: return "schar";
        case Scalar::uchar: return "uchar";
        case Scalar::short_: return "short";
        case Scalar::ushort: return "ushort";
        case Scalar::int_: return "int";
        case Scalar::uint_: return "uint";
        case Scalar::long_: return "long";
        case Scalar::ulong: return "ulong";
        case Scalar::longlong: return "llong";
        case Scalar::ulonglong: return "ullong";
        case Scalar::float_: return "float";
        case Scalar::double_: return "double";
        case Scalar::quadric: return "quadric";
        case Scalar::va_list_: return "va_list";
        case Scalar::file_: return "FILE";
    }
    return "?";
}

std::string expr_text(const Expression& e);

std::string enum_text(const EnumSpec& e) {
    std::string out = "(enum" + (e.tag.empty() ? std::string() : " " + e.tag);
    if (e.has_body) {
        for (const Enumerator& v : e.enumerators)
            out += " " + (v.value ? "(" + v.name.name + " " + expr_text(*v.value) + ")" : v.name.name);
    }
    return out + ")";
}

std::string declaration_text(const Declaration& d);

std::string struct_text(const StructSpec& e) {
    std::string out = std::string(e.is_union ? "(union" : "(struct") + (e.tag.empty() ? std::string() : " " + e.tag);
    if (e.has_body) {
        out += " {";
        for (const Declaration& m : e.members) out += " " + declaration_text(m);
        out += " }";
    }
    return out + ")";
}

std::string type_text(const TypeSpec& t) {
    std::string out;
    if (t.is_typedef) out += "typedef ";
    if (t.is_static) out += "static ";
    if (t.is_const) out += "const ";
    if (t.enum_spec) return out + enum_text(*t.enum_spec);
    if (t.struct_spec) return out + struct_text(*t.struct_spec);
    if (!t.typedef_name.empty()) return out + "(typedef-name " + t.typedef_name + ")";
    out += t.spelling;
    const char* resolved = scalar_short_name(t.scalar);
    if (t.spelling != resolved) out += std::string(":") + resolved;
    return out;
}

std::string stars(std::uint8_t n) { return std::string(n, '*'); }

const char* int_suffix(IntType t) {
    switch (t) {
        case IntType::int_: return "";
        case IntType::uint_: return "u";
        case IntType::long_: return "l";
        case IntType::ulong: return "ul";
        case IntType::longlong: return "ll";
        case IntType::ulonglong: return "ull";
    }
    return "";
}

// Shortest text that reads back as the same float or double.
std::string float_text(double value, bool is_float) {
    char buffer[64];
    auto result = is_float ? std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(value))
                           : std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string out(buffer, result.ptr);
    if (out.find_first_of(".eEn") == std::string::npos) out += ".0";
    if (is_float) out += "f";
    return out;
}

std::string escaped(std::string_view bytes) {
    std::string out;
    for (char c : bytes) {
        switch (c) {
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            case '\r': out += "\\r"; break;
            case '\\': out += "\\\\"; break;
            case '"': out += "\\\""; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof buffer, "\\x%02x", static_cast<unsigned char>(c));
                    out += buffer;
                } else {
                    out.push_back(c);
                }
        }
    }
    return out;
}

const char* unary_name(UnaryOp op) {
    switch (op) {
        case UnaryOp::negate: return "neg";
        case UnaryOp::plus: return "pos";
        case UnaryOp::logical_not: return "not";
        case UnaryOp::bit_not: return "bitnot";
        case UnaryOp::pre_inc: return "pre++";
        case UnaryOp::pre_dec: return "pre--";
        case UnaryOp::post_inc: return "post++";
        case UnaryOp::post_dec: return "post--";
        case UnaryOp::deref: return "deref";
        case UnaryOp::address_of: return "addr";
    }
    return "?";
}

std::string expr_text(const Expression& e);

struct ExprPrinter {
    std::string operator()(const Member& n) const {
        return std::string(n.arrow ? "(-> " : "(. ") + expr_text(n.base) + " " + n.member.name + ")";
    }
    std::string operator()(const IntLiteral& n) const { return std::to_string(n.value) + int_suffix(n.type); }
    std::string operator()(const FloatLiteral& n) const { return float_text(n.value, n.is_float); }
    std::string operator()(const CharLiteral& n) const { return n.spelling + "=" + std::to_string(n.value); }
    std::string operator()(const StringLiteral& n) const { return "\"" + escaped(n.value) + "\""; }
    std::string operator()(const Identifier& n) const { return n.name; }
    std::string operator()(const Unary& n) const {
        return std::string("(") + unary_name(n.op) + " " + expr_text(n.operand) + ")";
    }
    std::string operator()(const Cast& n) const {
        std::string t = type_text(n.type.spec) + stars(n.type.pointer_depth);
        if (n.type.function_pointer) {
            t += "(*)(";
            for (std::size_t i = 0; i < n.type.function_params.size(); ++i) {
                if (i) t += ',';
                t += type_text(n.type.function_params[i].spec);
                t += stars(n.type.function_params[i].pointer_depth);
            }
            t += ")";
        }
        return "(cast " + t + " " + expr_text(n.operand) + ")";
    }
    std::string operator()(const Binary& n) const {
        return std::string("(") + binary_op_spelling(n.op) + " " + expr_text(n.lhs) + " " + expr_text(n.rhs) + ")";
    }
    std::string operator()(const Conditional& n) const {
        return "(?: " + expr_text(n.cond) + " " + expr_text(n.then_expr) + " " + expr_text(n.else_expr) + ")";
    }
    std::string operator()(const Assign& n) const {
        return std::string("(") + assign_op_spelling(n.op) + " " + expr_text(n.lhs) + " " + expr_text(n.rhs) + ")";
    }
    std::string operator()(const Call& n) const {
        std::string out = "(call " + n.callee.name;
        for (const Expression& a : n.args) out += " " + expr_text(a);
        return out + ")";
    }
    std::string operator()(const Index& n) const {
        return "(index " + expr_text(n.base) + " " + expr_text(n.index) + ")";
    }
    std::string operator()(const VaArg& n) const {
        return "(va_arg " + expr_text(n.list) + " " + type_text(n.type.spec) + stars(n.type.pointer_depth) + ")";
    }
    std::string operator()(const SizeOf& n) const {
        if (n.type) return "(sizeof-type " + type_text(n.type->spec) + stars(n.type->pointer_depth) + ")";
        return "(sizeof " + expr_text(*n.operand) + ")";
    }
};

std::string expr_text(const Expression& e) { return visit(ExprPrinter{}, e); }

std::string dims_text(const std::vector<std::optional<Expression>>& dims) {
    std::string out;
    for (const auto& d : dims) out += "[" + (d ? expr_text(*d) : std::string()) + "]";
    return out;
}

std::string init_text(const Initializer& init);

struct InitPrinter {
    std::string operator()(const Expression& e) const { return expr_text(e); }
    std::string operator()(const InitList& list) const {
        std::string out = "{";
        for (std::size_t i = 0; i < list.items.size(); ++i) {
            if (i) out += " ";
            out += init_text(list.items[i]);
        }
        return out + "}";
    }
};

std::string init_text(const Initializer& init) { return visit(InitPrinter{}, init); }

std::string declaration_text(const Declaration& d) {
    std::string out = "(decl " + type_text(d.type);
    for (const Declarator& v : d.declarators) {
        const std::string name = v.pointer_to_array ? "(*" + v.name + ")" : v.name;
        out += " (var " + stars(v.pointer_depth) + name + dims_text(v.array_sizes);
        if (v.init) out += " = " + init_text(*v.init);
        out += ")";
    }
    return out + ")";
}

std::string opt_text(const std::optional<Expression>& e) { return e ? expr_text(*e) : std::string("-"); }

class StmtPrinter {
public:
    explicit StmtPrinter(std::string& out, int indent) : out_(out), indent_(indent) {}

    void operator()(const ExprStmt& s) const { line("(expr " + expr_text(s.expr) + ")"); }
    void operator()(const Declaration& d) const { line(declaration_text(d)); }
    void operator()(const Block& b) const {
        if (b.statements.empty()) {
            line("(block)");
            return;
        }
        line("(block");
        children(b.statements);
        out_ += ")";
    }
    void operator()(const If& s) const {
        line("(if " + expr_text(s.cond));
        child(s.then_branch);
        if (s.else_branch) child(*s.else_branch);
        out_ += ")";
    }
    void operator()(const For& s) const {
        std::string init = s.init_decl ? declaration_text(*s.init_decl) : opt_text(s.init_expr);
        line("(for " + init + " " + opt_text(s.cond) + " " + opt_text(s.step));
        child(s.body);
        out_ += ")";
    }
    void operator()(const While& s) const {
        line("(while " + expr_text(s.cond));
        child(s.body);
        out_ += ")";
    }
    void operator()(const DoWhile& s) const {
        line("(do-while " + expr_text(s.cond));
        child(s.body);
        out_ += ")";
    }
    void operator()(const Break&) const { line("(break)"); }
    void operator()(const Continue&) const { line("(continue)"); }
    void operator()(const Return& s) const { line(s.value ? "(return " + expr_text(*s.value) + ")" : "(return)"); }
    void operator()(const Empty&) const { line("(empty)"); }
    void operator()(const Switch& s) const {
        line("(switch " + expr_text(s.value));
        child(s.body);
        out_ += ")";
    }
    void operator()(const Case& s) const { line("(case " + expr_text(s.value) + ")"); }
    void operator()(const Default&) const { line("(default)"); }

    void line(const std::string& text) const {
        if (!out_.empty() && out_.back() != '\n') out_ += "\n";
        out_ += std::string(static_cast<std::size_t>(indent_), ' ') + text;
    }
    void child(const Statement& s) const { visit(StmtPrinter(out_, indent_ + 2), s); }
    void children(const std::vector<Statement>& list) const {
        for (const Statement& s : list) child(s);
    }

private:
    std::string& out_;
    int indent_;
};

std::string param_text(const Param& p) {
    if (p.ellipsis) return "...";
    std::string out = "(param " + type_text(p.type) + stars(p.pointer_depth);
    if (!p.name.empty() || !p.array_sizes.empty()) out += " " + p.name + dims_text(p.array_sizes);
    return out + ")";
}

struct TopPrinter {
    std::string& out;

    void operator()(const FunctionDef& f) const {
        std::string head = std::string(f.body ? "(function " : "(prototype ") + type_text(f.return_type) +
                           stars(f.return_pointer_depth) + " " + f.name.name + " (";
        for (std::size_t i = 0; i < f.params.size(); ++i) {
            if (i) head += " ";
            head += param_text(f.params[i]);
        }
        head += ")";
        out += head;
        if (f.body) StmtPrinter(out, 0).child(Statement(*f.body));
        out += ")\n";
    }
    void operator()(const Declaration& d) const { out += "(global " + declaration_text(d) + ")\n"; }
    void operator()(const Statement& s) const {
        std::string text;
        visit(StmtPrinter(text, 2), s);
        out += "(top\n" + text + ")\n";
    }
    void operator()(const Include& i) const {
        out += "(include " + std::string(i.angled ? "<" : "\"") + i.header + (i.angled ? ">" : "\"") + ")\n";
    }
    void operator()(const Define& d) const {
        out += "(define " + d.name.name + (d.value ? " " + expr_text(*d.value) : std::string()) + ")\n";
    }
    void operator()(const Pragma& p) const { out += "(pragma \"" + escaped(p.text) + "\")\n"; }
};

}  // namespace

std::string print_program(const Program& program) {
    std::string out;
    for (const TopLevel& item : program.items) visit(TopPrinter{out}, item);
    return out;
}

std::string print_expression(const Expression& expr) { return expr_text(expr); }

std::string print_statement(const Statement& stmt) {
    std::string out;
    visit(StmtPrinter(out, 0), stmt);
    return out;
}

}  // namespace glim::ast
