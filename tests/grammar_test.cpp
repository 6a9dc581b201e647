// Tests of glim_grammar: golden AST dumps and syntax errors, diagnostics formatting,
// nearest_name, source mapping, node ranges, literal types, and robustness on hostile input.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "grammar/ast_printer.hpp"
#include "grammar/diagnostics.hpp"
#include "grammar/parse.hpp"
#include "grammar/source.hpp"

namespace fs = std::filesystem;
using namespace glim;

namespace {

std::string read_file(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

struct ParseOutcome {
    std::optional<ast::Program> program;
    std::string output;  // diagnostics, then the AST dump when the parse succeeded
    DiagnosticSink sink;
};

ParseOutcome run(const std::string& name, const std::string& text) {
    ParseOutcome out;
    SourceFile file(name, text);
    out.program = parse_program(file, out.sink);
    out.output = format_diagnostics(out.sink, file);
    if (out.program) out.output += ast::print_program(*out.program);
    return out;
}

// The node of type T in a variant; fails the test (instead of crashing) when it is not there.
template <class T, class V>
const T& must(const V& variant) {
    const T* node = ast::get_if<T>(variant);
    REQUIRE(node != nullptr);
    return *node;
}

// Parses one statement at the top level and returns its expression statement's expression.
ast::Expression expr_of(const std::string& source) {
    DiagnosticSink sink;
    SourceFile file("t.glim", source);
    auto program = parse_program(file, sink);
    REQUIRE(program);
    REQUIRE(program->items.size() == 1);
    const auto& stmt = must<ast::Statement>(program->items[0]);
    return must<ast::ExprStmt>(stmt).expr;
}

std::string dump(const std::string& expression) { return ast::print_expression(expr_of(expression + ";")); }

std::string text_of(const std::string& source, SourceRange r) { return source.substr(r.begin, r.end - r.begin); }

}  // namespace

TEST_CASE("golden files: AST dumps and syntax errors", "[grammar][golden]") {
    fs::path dir = fs::path(GLIM_SOURCE_DIR) / "tests" / "grammar";
    std::vector<fs::path> inputs;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (entry.path().extension() == ".glim") inputs.push_back(entry.path());
    }
    std::sort(inputs.begin(), inputs.end());
    REQUIRE(inputs.size() >= 40);
    bool update = std::getenv("GLIM_UPDATE_GOLDENS") != nullptr;
    int errors = 0;
    for (const fs::path& input : inputs) {
        std::string name = input.filename().string();
        DYNAMIC_SECTION(name) {
            ParseOutcome outcome = run(name, read_file(input));
            bool expect_error = name.starts_with("err_");
            // An err_ file must fail with at least one error; every other file must parse.
            CHECK(outcome.program.has_value() == !expect_error);
            CHECK((outcome.sink.error_count() > 0) == expect_error);
            fs::path golden = input;
            golden.replace_extension(".expect");
            if (update) {
                std::ofstream(golden, std::ios::binary) << outcome.output;
            }
            REQUIRE(fs::exists(golden));
            CHECK(outcome.output == read_file(golden));
        }
        if (name.starts_with("err_")) ++errors;
    }
    CHECK(errors >= 12);
}

TEST_CASE("SourceFile maps offsets to lines and columns", "[grammar][source]") {
    SourceFile file("a.glim", "ab\ncd\r\nef\rg");
    CHECK(file.line_count() == 4);
    CHECK(file.loc_of(0).line == 1);
    CHECK(file.loc_of(0).column == 1);
    CHECK(file.loc_of(2).column == 3);  // the '\n' itself belongs to line 1
    CHECK(file.loc_of(3).line == 2);
    CHECK(file.loc_of(4).column == 2);
    CHECK(file.loc_of(7).line == 3);
    CHECK(file.loc_of(10).line == 4);
    CHECK(file.loc_of(1000).line == 4);  // clamped to the end
    CHECK(file.line_text(1) == "ab");
    CHECK(file.line_text(2) == "cd");
    CHECK(file.line_text(3) == "ef");
    CHECK(file.line_text(4) == "g");
    CHECK(file.line_text(5).empty());
    CHECK(file.line_text(0).empty());

    SourceFile empty("e.glim", "");
    CHECK(empty.line_count() == 1);
    CHECK(empty.loc_of(0).line == 1);
    CHECK(empty.loc_of(0).column == 1);
}

TEST_CASE("format_diagnostic: caret, underline, tabs, hints", "[grammar][diagnostics]") {
    SourceFile file("scene.glim", "void f() {\n    glLightfv(GL_LIGHT0, GL_POSITION);\n}\n");
    std::uint32_t call = static_cast<std::uint32_t>(file.text().find("glLightfv"));

    SECTION("range underlined with ~ after the caret") {
        Diagnostic d{Severity::error, {call, call + 9}, "glLightfv expects 3 arguments, got 2", ""};
        CHECK(format_diagnostic(d, file) ==
              "scene.glim:2:5: error: glLightfv expects 3 arguments, got 2\n"
              "        glLightfv(GL_LIGHT0, GL_POSITION);\n"
              "        ^~~~~~~~~\n");
    }
    SECTION("empty range: a lone caret; hint line; warning and note") {
        Diagnostic d{Severity::warning, {call, call}, "w", "try this"};
        CHECK(format_diagnostic(d, file) ==
              "scene.glim:2:5: warning: w\n"
              "        glLightfv(GL_LIGHT0, GL_POSITION);\n"
              "        ^\n"
              "hint: try this\n");
        d.severity = Severity::note;
        d.hint.clear();
        CHECK(format_diagnostic(d, file).starts_with("scene.glim:2:5: note: w\n"));
    }
    SECTION("a range spanning lines is underlined to the end of its first line") {
        std::uint32_t open = static_cast<std::uint32_t>(file.text().find('{'));
        Diagnostic d{Severity::error, {open - 9, static_cast<std::uint32_t>(file.size())}, "m", ""};
        CHECK(format_diagnostic(d, file) ==
              "scene.glim:1:1: error: m\n"
              "    void f() {\n"
              "    ^~~~~~~~~~\n");
    }
    SECTION("tabs are expanded so the caret lines up") {
        SourceFile tabs("t.glim", "\tx =\t1 +;\n");
        std::uint32_t semi = static_cast<std::uint32_t>(tabs.text().find(';'));
        Diagnostic d{Severity::error, {semi, semi + 1}, "m", ""};
        // '\t' -> 8 columns, "x =" -> 11, '\t' -> 16, "1 +" -> 19: the caret sits at column 19.
        CHECK(format_diagnostic(d, tabs) ==
              "t.glim:1:9: error: m\n"
              "            x =     1 +;\n"
              "                       ^\n");
        std::uint32_t x = 1;
        Diagnostic whole{Severity::error, {x, semi}, "m", ""};
        CHECK(format_diagnostic(whole, tabs).ends_with("            ^~~~~~~~~~~\n"));
    }
    SECTION("a caret at the end of the input") {
        SourceFile eof("e.glim", "x = 1");
        Diagnostic d{Severity::error, {5, 5}, "m", ""};
        CHECK(format_diagnostic(d, eof) == "e.glim:1:6: error: m\n    x = 1\n         ^\n");
    }
    SECTION("the sink counts by severity and keeps order") {
        DiagnosticSink sink;
        sink.error({0, 1}, "a");
        sink.warning({0, 1}, "b");
        sink.note({0, 1}, "c");
        sink.error({0, 1}, "d");
        CHECK(sink.error_count() == 2);
        CHECK(sink.warning_count() == 1);
        REQUIRE(sink.diagnostics().size() == 4);
        CHECK(sink.diagnostics()[3].message == "d");
        sink.clear();
        CHECK(sink.diagnostics().empty());
        CHECK(sink.error_count() == 0);
    }
}

TEST_CASE("nearest_name suggests plausible typos only", "[grammar][diagnostics]") {
    std::vector<std::string_view> gl = {"GL_LIGHT0", "GL_LIGHT1", "GL_LIGHTING", "GL_DEPTH_TEST", "glVertex3f",
                                        "glVertex3fv", "glNormal3f", "gluSphere"};
    CHECK(nearest_name("GL_LIHGT0", gl) == "GL_LIGHT0");     // transposition
    CHECK(nearest_name("GL_LIGHT", gl) == "GL_LIGHT0");      // ties go to the first in sort order
    CHECK(nearest_name("gl_light0", gl) == "GL_LIGHT0");     // case changes cost a quarter
    CHECK(nearest_name("glVertex3", gl) == "glVertex3f");
    CHECK(nearest_name("glVertx3fv", gl) == "glVertex3fv");  // deletion
    CHECK(nearest_name("GL_DEPTH_TSET", gl) == "GL_DEPTH_TEST");
    CHECK(nearest_name("gluSpher", gl) == "gluSphere");
    CHECK(nearest_name("glVertex3f", gl) == "glVertex3fv");  // an exact match is not a suggestion
    std::vector<std::string_view> only = {"glVertex3f"};
    CHECK_FALSE(nearest_name("glVertex3f", only));
    CHECK_FALSE(nearest_name("banana", gl));
    CHECK_FALSE(nearest_name("xyz", gl));
    CHECK_FALSE(nearest_name("", gl));
    std::vector<std::string> owned = {"radius", "angle"};
    CHECK(nearest_name("radus", owned) == "radius");
    CHECK(nearest_name("angel", owned) == "angle");
    CHECK_FALSE(nearest_name("q", owned));
    NearestName finder("spher");
    finder.consider("sphere");
    finder.consider("spear");
    CHECK(finder.best() == "sphere");
}

TEST_CASE("C precedence and associativity", "[grammar][expression]") {
    CHECK(dump("a + b * c") == "(+ a (* b c))");
    CHECK(dump("a - b - c") == "(- (- a b) c)");
    CHECK(dump("a / b * c % d") == "(% (* (/ a b) c) d)");
    CHECK(dump("a << b + c") == "(<< a (+ b c))");
    CHECK(dump("a < b == c < d") == "(== (< a b) (< c d))");
    CHECK(dump("a & b ^ c | d") == "(| (^ (& a b) c) d)");
    CHECK(dump("a | b && c | d") == "(&& (| a b) (| c d))");
    CHECK(dump("a && b || c && d") == "(|| (&& a b) (&& c d))");
    CHECK(dump("a ? b : c ? d : e") == "(?: a b (?: c d e))");
    CHECK(dump("a ? b = 1 : c") == "(?: a (= b 1) c)");
    CHECK(dump("a = b = c") == "(= a (= b c))");
    CHECK(dump("a = b ? c : d") == "(= a (?: b c d))");
    CHECK(dump("a, b = c, d") == "(, (, a (= b c)) d)");
    CHECK(dump("-a[0]++") == "(neg (post++ (index a 0)))");
    CHECK(dump("!a == b") == "(== (not a) b)");
    CHECK(dump("a+++b") == "(+ (post++ a) b)");
    CHECK(dump("a - - b") == "(- a (neg b))");
    CHECK(dump("a <<= b < c") == "(<<= a (< b c))");
    CHECK(dump("(float)a / b") == "(/ (cast float a) b)");
    CHECK(dump("(a) / b") == "(/ a b)");
    CHECK(dump("f(a, b)[1][2]") == "(index (index (call f a b) 1) 2)");
    CHECK(dump("GL_LIGHT0 + i") == "(+ GL_LIGHT0 i)");
}

TEST_CASE("integer and floating literal types follow C99", "[grammar][literal]") {
    auto int_type = [](const std::string& text) {
        ast::Expression e = expr_of(text + ";");
        return must<ast::IntLiteral>(e).type;
    };
    using ast::IntType;
    CHECK(int_type("2147483647") == IntType::int_);
    CHECK(int_type("2147483648") == IntType::long_);  // decimal: int, long, long long
    CHECK(int_type("0x80000000") == IntType::uint_);  // hex: int, unsigned, long, unsigned long
    CHECK(int_type("020000000000") == IntType::uint_);
    CHECK(int_type("0x100000000") == IntType::long_);
    CHECK(int_type("0xffffffffffffffff") == IntType::ulong);
    CHECK(int_type("4294967295u") == IntType::uint_);
    CHECK(int_type("4294967296u") == IntType::ulong);
    CHECK(int_type("1l") == IntType::long_);
    CHECK(int_type("1LL") == IntType::longlong);
    CHECK(int_type("1uLL") == IntType::ulonglong);
    auto float_of = [](const std::string& text) {
        ast::Expression e = expr_of(text + ";");
        return must<ast::FloatLiteral>(e);
    };
    CHECK(float_of("0.1f").is_float);
    CHECK(float_of("0.1f").value == static_cast<double>(0.1f));
    CHECK_FALSE(float_of("0.1").is_float);
    CHECK(float_of("0.1").value == 0.1);
    CHECK(float_of("1e-5f").value == static_cast<double>(1e-5f));
    // Rounded once, straight to float: 1.00000005960464477539 lies exactly halfway between
    // two floats only after rounding to double first, so (float)strtod would round it down.
    CHECK(float_of("1.000000059604644775390625000001f").value == static_cast<double>(1.00000011920928955078125f));
}

TEST_CASE("nodes carry the source range of what they came from", "[grammar][range]") {
    std::string src = "glVertex3f(x + 1.5f, -y, v[2]);\nif (a) b = c;\nfloat q = 2, r[3];\n";
    DiagnosticSink sink;
    SourceFile file("r.glim", src);
    auto program = parse_program(file, sink);
    REQUIRE(program);
    REQUIRE(program->items.size() == 3);

    const auto& s0 = must<ast::Statement>(program->items[0]);
    const auto& es = must<ast::ExprStmt>(s0);
    CHECK(text_of(src, es.range) == "glVertex3f(x + 1.5f, -y, v[2]);");
    const auto& call = must<ast::Call>(es.expr);
    CHECK(text_of(src, call.range) == "glVertex3f(x + 1.5f, -y, v[2])");
    CHECK(text_of(src, call.callee.range) == "glVertex3f");
    REQUIRE(call.args.size() == 3);
    CHECK(text_of(src, ast::range_of(call.args[0])) == "x + 1.5f");
    const auto& sum = must<ast::Binary>(call.args[0]);
    CHECK(text_of(src, sum.op_range) == "+");
    CHECK(text_of(src, ast::range_of(sum.rhs)) == "1.5f");
    CHECK(text_of(src, ast::range_of(call.args[1])) == "-y");
    CHECK(text_of(src, ast::range_of(call.args[2])) == "v[2]");

    const auto& s1 = must<ast::Statement>(program->items[1]);
    CHECK(text_of(src, ast::range_of(s1)) == "if (a) b = c;");
    const auto& if_stmt = must<ast::If>(s1);
    const auto& assign = must<ast::Assign>(
        must<ast::ExprStmt>(if_stmt.then_branch).expr);
    CHECK(text_of(src, assign.op_range) == "=");
    CHECK(text_of(src, assign.range) == "b = c");

    const auto& decl = must<ast::Declaration>(program->items[2]);
    CHECK(text_of(src, decl.range) == "float q = 2, r[3];");
    CHECK(text_of(src, decl.type.range) == "float");
    REQUIRE(decl.declarators.size() == 2);
    CHECK(text_of(src, decl.declarators[0].range) == "q = 2");
    CHECK(text_of(src, decl.declarators[1].name_range) == "r");
}

TEST_CASE("functions, parameters and top-level items", "[grammar][program]") {
    std::string src = "void f(void);\nfloat g(float m[][3], float *p, int n) { return m[n][0] * p[0]; }\n";
    DiagnosticSink sink;
    SourceFile file("f.glim", src);
    auto program = parse_program(file, sink);
    REQUIRE(program);
    REQUIRE(program->items.size() == 2);
    const auto& proto = must<ast::FunctionDef>(program->items[0]);
    CHECK_FALSE(proto.body);
    CHECK(proto.params.empty());
    CHECK(proto.return_type.scalar == ast::Scalar::void_);
    const auto& g = must<ast::FunctionDef>(program->items[1]);
    REQUIRE(g.body);
    REQUIRE(g.params.size() == 3);
    CHECK(g.params[0].name == "m");
    REQUIRE(g.params[0].array_sizes.size() == 2);
    CHECK_FALSE(g.params[0].array_sizes[0]);
    CHECK(g.params[0].array_sizes[1]);
    CHECK(g.params[1].pointer_depth == 1);
    CHECK(g.params[2].type.scalar == ast::Scalar::int_);
    CHECK(text_of(src, g.range) == "float g(float m[][3], float *p, int n) { return m[n][0] * p[0]; }");
    CHECK(g.name.slot == ast::unresolved);
}

TEST_CASE("hostile input: nesting limits and no crash", "[grammar][robustness]") {
    auto fails_with = [](const std::string& text, const std::string& message) {
        ParseOutcome out = run("s.glim", text);
        CHECK_FALSE(out.program);
        REQUIRE(out.sink.error_count() >= 1);
        CHECK_THAT(out.sink.diagnostics()[0].message, Catch::Matchers::Contains(message));
    };
    auto repeat = [](const std::string& s, int n) {
        std::string out;
        for (int i = 0; i < n; ++i) out += s;
        return out;
    };
    fails_with("x = " + repeat("(", 5000) + "1" + repeat(")", 5000) + ";", "nested too deeply");
    fails_with("x = " + repeat("-", 100000) + "1;", "nesting too deep");
    fails_with("x" + repeat(" = x", 100000) + ";", "nesting too deep");
    fails_with("x = " + repeat("a ? b : ", 100000) + "c;", "nesting too deep");
    fails_with("if (a) x;" + repeat(" else if (a) x;", 100000), "nesting too deep");
    fails_with("x = a" + repeat(" + a", 100000) + ";", "expression too complex");
    fails_with("x = a" + repeat("[0]", 100000) + ";", "expression too complex");
    fails_with("x = " + repeat("(float)", 100000) + "1;", "nesting too deep");
    fails_with("void f() " + repeat("{", 300) + repeat("}", 300), "nested too deeply");
    CHECK(run("s.glim", "x = " + repeat("(", 200) + "1" + repeat(")", 200) + ";").program);
    CHECK(run("s.glim", "x = a" + repeat(" + a", 1000) + ";").program);
    CHECK(run("s.glim", "float a[] = {" + repeat("1, ", 100000) + "1};").program);

    // Random token soup and random bytes: every outcome is either a program or at least one
    // error, and every diagnostic points inside the file.
    static const char* pieces[] = {"x", "f", "(", ")", "{", "}", "[", "]", ";", ",", "=", "+", "-", "*", "/",
                                   "?", ":", "1", "2.5f", "'a'", "\"s\"", "if", "else", "for", "while", "do",
                                   "return", "int", "float", "GLfloat", "#define N 1\n", "#include <a>\n",
                                   "/* c */", "// c\n", "\n", " ", "++", "&&", "<<=", "sizeof", "break", "\t"};
    std::mt19937 rng(12345);
    for (int iteration = 0; iteration < 3000; ++iteration) {
        std::string text;
        int n = static_cast<int>(rng() % 40);
        if (iteration % 3 == 2) {
            for (int i = 0; i < n; ++i) text.push_back(static_cast<char>(rng() % 256));
        } else {
            for (int i = 0; i < n; ++i) text += pieces[rng() % (sizeof pieces / sizeof pieces[0])];
        }
        ParseOutcome out = run("fuzz.glim", text);
        if (!out.program) REQUIRE(out.sink.error_count() >= 1);
        for (const Diagnostic& d : out.sink.diagnostics()) {
            REQUIRE(d.range.begin <= text.size());
            REQUIRE(d.range.end <= text.size());
        }
    }
}

namespace {

// Dumps every node with the exact source text of its range (and of its operator), so that a
// caret under any node is known to be in the right place.
class RangeDumper {
public:
    explicit RangeDumper(const std::string& text) : text_(text) {}

    std::string program(const ast::Program& p) {
        for (const auto& item : p.items) ast::visit([&](const auto& node) { top(node); }, item);
        return out_;
    }

private:
    void line(const std::string& what, SourceRange r) {
        out_ += std::string(static_cast<std::size_t>(depth_ * 2), ' ') + what + " \"" +
                text_.substr(r.begin, r.end - r.begin) + "\"\n";
    }
    struct Nest {
        int& d;
        explicit Nest(int& depth) : d(depth) { ++d; }
        ~Nest() { --d; }
    };

    void top(const ast::FunctionDef& f) {
        line("FunctionDef", f.range);
        Nest n(depth_);
        line("TypeSpec", f.return_type.range);
        line("Identifier", f.name.range);
        for (const auto& p : f.params) {
            line("Param", p.range);
            Nest m(depth_);
            line("name", p.name_range);
            for (const auto& d : p.array_sizes) if (d) expr(*d);
        }
        if (f.body) stmt(ast::Statement(*f.body));
    }
    void top(const ast::Declaration& d) { decl(d); }
    void top(const ast::Statement& s) { stmt(s); }
    void top(const ast::Include& i) { line("Include", i.range); }
    void top(const ast::Define& d) {
        line("Define", d.range);
        Nest n(depth_);
        line("Identifier", d.name.range);
        if (d.value) expr(*d.value);
    }
    void top(const ast::Pragma& p) { line("Pragma", p.range); }

    void decl(const ast::Declaration& d) {
        line("Declaration", d.range);
        Nest n(depth_);
        line("TypeSpec", d.type.range);
        for (const auto& v : d.declarators) {
            line("Declarator", v.range);
            Nest m(depth_);
            line("name", v.name_range);
            for (const auto& size : v.array_sizes) if (size) expr(*size);
            if (v.init) init(*v.init);
        }
    }
    void init(const ast::Initializer& i) {
        if (const auto* e = ast::get_if<ast::Expression>(i)) return expr(*e);
        const auto& list = *ast::get_if<ast::InitList>(i);
        line("InitList", list.range);
        Nest n(depth_);
        for (const auto& item : list.items) init(item);
    }
    void stmt(const ast::Statement& s) {
        ast::visit([&](const auto& node) { statement(node); }, s);
    }
    void statement(const ast::ExprStmt& s) { line("ExprStmt", s.range); Nest n(depth_); expr(s.expr); }
    void statement(const ast::Declaration& d) { decl(d); }
    void statement(const ast::Block& b) { line("Block", b.range); Nest n(depth_); for (const auto& s : b.statements) stmt(s); }
    void statement(const ast::Switch& s) { line("Switch", s.range); Nest n(depth_); expr(s.value); stmt(s.body); }
    void statement(const ast::Case& s) { line("Case", s.range); Nest n(depth_); expr(s.value); }
    void statement(const ast::Default& s) { line("Default", s.range); }
    void statement(const ast::If& s) {
        line("If", s.range);
        Nest n(depth_);
        expr(s.cond);
        stmt(s.then_branch);
        if (s.else_branch) stmt(*s.else_branch);
    }
    void statement(const ast::For& s) {
        line("For", s.range);
        Nest n(depth_);
        if (s.init_decl) decl(*s.init_decl);
        if (s.init_expr) expr(*s.init_expr);
        if (s.cond) expr(*s.cond);
        if (s.step) expr(*s.step);
        stmt(s.body);
    }
    void statement(const ast::While& s) { line("While", s.range); Nest n(depth_); expr(s.cond); stmt(s.body); }
    void statement(const ast::DoWhile& s) { line("DoWhile", s.range); Nest n(depth_); stmt(s.body); expr(s.cond); }
    void statement(const ast::Break& s) { line("Break", s.range); }
    void statement(const ast::Continue& s) { line("Continue", s.range); }
    void statement(const ast::Return& s) { line("Return", s.range); Nest n(depth_); if (s.value) expr(*s.value); }
    void statement(const ast::Empty& s) { line("Empty", s.range); }

    void expr(const ast::Expression& e) {
        ast::visit([&](const auto& node) { expression(node); }, e);
    }
    void expression(const ast::IntLiteral& n) { line("IntLiteral", n.range); }
    void expression(const ast::FloatLiteral& n) { line("FloatLiteral", n.range); }
    void expression(const ast::CharLiteral& n) { line("CharLiteral", n.range); }
    void expression(const ast::StringLiteral& n) { line("StringLiteral", n.range); }
    void expression(const ast::Identifier& n) { line("Identifier", n.range); }
    void expression(const ast::VaArg& n) {
        line("VaArg", n.range);
        Nest d(depth_);
        expr(n.list);
    }
    void expression(const ast::Member& n) {
        line("Member", n.range);
        Nest d(depth_);
        line("op", n.op_range);
        expr(n.base);
        line("name", n.member.range);
    }
    void expression(const ast::Unary& n) {
        line("Unary", n.range);
        Nest d(depth_);
        line("op", n.op_range);
        expr(n.operand);
    }
    void expression(const ast::Cast& n) { line("Cast", n.range); Nest d(depth_); line("TypeName", n.type.range); expr(n.operand); }
    void expression(const ast::Binary& n) {
        line("Binary", n.range);
        Nest d(depth_);
        line("op", n.op_range);
        expr(n.lhs);
        expr(n.rhs);
    }
    void expression(const ast::Conditional& n) {
        line("Conditional", n.range);
        Nest d(depth_);
        expr(n.cond);
        expr(n.then_expr);
        expr(n.else_expr);
    }
    void expression(const ast::Assign& n) {
        line("Assign", n.range);
        Nest d(depth_);
        line("op", n.op_range);
        expr(n.lhs);
        expr(n.rhs);
    }
    void expression(const ast::Call& n) {
        line("Call", n.range);
        Nest d(depth_);
        line("Identifier", n.callee.range);
        for (const auto& a : n.args) expr(a);
    }
    void expression(const ast::Index& n) { line("Index", n.range); Nest d(depth_); expr(n.base); expr(n.index); }
    void expression(const ast::SizeOf& n) {
        line("SizeOf", n.range);
        Nest d(depth_);
        if (n.type) line("TypeName", n.type->range);
        if (n.operand) expr(*n.operand);
    }

    const std::string& text_;
    std::string out_;
    int depth_ = 0;
};

}  // namespace

TEST_CASE("golden: the source range of every node kind", "[grammar][range][golden]") {
    fs::path input = fs::path(GLIM_SOURCE_DIR) / "tests" / "grammar" / "ranges" / "all_nodes.glim";
    fs::path golden = fs::path(input).replace_extension(".expect");
    std::string text = read_file(input);
    DiagnosticSink sink;
    SourceFile file("all_nodes.glim", text);
    auto program = parse_program(file, sink);
    REQUIRE(program);
    // Ranges index the preprocessor's output (the text with N expanded and directives blank).
    const std::string unit(program->unit->text());
    std::string dumped = RangeDumper(unit).program(*program);
    if (std::getenv("GLIM_UPDATE_GOLDENS") != nullptr) std::ofstream(golden, std::ios::binary) << dumped;
    CHECK(dumped == read_file(golden));
}
