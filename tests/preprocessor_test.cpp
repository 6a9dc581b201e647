// The preprocessor's translation unit and its source map: what the grammar parses, and how
// each of its bytes goes back to the text it was spelled in.
#include <catch2/catch.hpp>

#include <string>

#include "grammar/diagnostics.hpp"
#include "grammar/preprocessor.hpp"
#include "grammar/source_map.hpp"

using namespace glim;

namespace {

grammar::Preprocessed preprocess(const std::string& text, DiagnosticSink& sink) {
    SourceFile file("t.glim", text);
    std::optional<grammar::Preprocessed> pp = grammar::preprocess(file, ".", sink);
    REQUIRE(pp);
    return std::move(*pp);
}

// The text with each run of white space as one space (where the white space between the
// tokens of a macro call goes is not specified).
std::string one_space(const std::string& text) {
    std::string out;
    for (char c : text) {
        const bool space = c == ' ' || c == '\n';
        if (space && (out.empty() || out.back() == ' ')) continue;
        out += space ? ' ' : c;
    }
    return out;
}

}  // namespace

TEST_CASE("a script without macros is its own translation unit, directives blanked", "[preprocessor]") {
    DiagnosticSink sink;
    const std::string text = "/* c */ int x = 1;\n#if 0\nnot C at all 'x\n#endif\n  float y; // end\n";
    const grammar::Preprocessed pp = preprocess(text, sink);
    CHECK(sink.diagnostics().empty());
    REQUIRE(pp.text.size() == text.size());
    CHECK(pp.text == "/* c */ int x = 1;\n     \n               \n      \n  float y; // end\n");
    // One piece: every offset is the same offset of the script.
    REQUIRE(pp.map->pieces.size() == 1);
    for (std::uint32_t i = 0; i < text.size(); i += 7) CHECK(pp.map->origin_of(i) == Origin{0, i, 0});
}

TEST_CASE("macro expansions map back to the definition and the call", "[preprocessor]") {
    DiagnosticSink sink;
    const std::string text = "#define TWICE(v) ((v) + (v))\nint a = TWICE(b) * 3;\n";
    const grammar::Preprocessed pp = preprocess(text, sink);
    const std::size_t plus = pp.text.find('+');
    REQUIRE(plus != std::string::npos);
    // The '+' is spelled in the definition, reached through expansion 1 (TWICE at its call).
    const Origin o = pp.map->origin_of(static_cast<std::uint32_t>(plus));
    CHECK(o.file == 0);
    CHECK(o.offset == text.find('+'));
    CHECK(o.expansion == 1);
    const Expansion& x = pp.map->expansions.at(0);
    CHECK(pp.map->macro_names.at(x.macro) == "TWICE");
    CHECK(x.call.offset == text.find("TWICE(b)"));
    CHECK(x.definition.offset == text.find("TWICE"));
    // An argument token keeps the call's own text.
    const std::size_t b = pp.text.find('b');
    CHECK(pp.map->origin_of(static_cast<std::uint32_t>(b)) == Origin{0, static_cast<std::uint32_t>(text.find("(b)") + 1), 0});
    // Text after the call is the script's again, at its own offset.
    const std::size_t three = pp.text.find('3');
    CHECK(pp.map->origin_of(static_cast<std::uint32_t>(three)).offset == text.find('3'));
    CHECK(pp.map->script_loc(static_cast<std::uint32_t>(plus)).line == 2);
}

TEST_CASE("a diagnostic in an expansion is translated with gcc's notes", "[preprocessor][diagnostics]") {
    DiagnosticSink sink;
    const std::string text = "#define INNER(v) (v / 0)\n#define OUTER(v) INNER(v)\nint a = OUTER(2);\n";
    const grammar::Preprocessed pp = preprocess(text, sink);
    sink.set_source_map(pp.map);
    const auto zero = static_cast<std::uint32_t>(pp.text.find('0', pp.text.find('/')));
    sink.error({zero, zero + 1}, "division by zero");
    const SourceFile script("t.glim", text);
    CHECK(format_diagnostics(sink, script) ==
          "t.glim:1:23: error: division by zero\n"
          "    #define INNER(v) (v / 0)\n"
          "                          ^\n"
          "t.glim:2:18: note: in expansion of macro 'INNER'\n"
          "    #define OUTER(v) INNER(v)\n"
          "                     ^~~~~\n"
          "t.glim:3:9: note: in expansion of macro 'OUTER'\n"
          "    int a = OUTER(2);\n"
          "            ^~~~~\n");
    CHECK(sink.error_count() == 1);
}

TEST_CASE("rescanning and the no-recursion rule give gcc's tokens", "[preprocessor]") {
    // Programs in the manner of C99 6.10.3.5; the expected tokens are gcc -E's.
    DiagnosticSink sink;
    const std::string text = R"(#define k 5
#define q(a) q(k + (a))
#undef k
#define k 7
#define r q
#define arr arr[1]
#define open r(-
#define apply(a) a(pair)
#define pair 8,9
#define id(a) a
q(n*2) - q(q(arr)) / id(id(r)(4) - id)(6);
r(k*(1,2)+pair) ^ open 3) | apply
(q)&apply(apply);
)";
    grammar::Preprocessed pp = preprocess(text, sink);
    std::string squeezed;
    for (char c : pp.text)
        if (c != ' ' && c != '\n') squeezed += c;
    CHECK(squeezed == "q(7+(n*2))-q(7+(q(7+(arr[1]))))/q(7+(4))-id(6);"
                      "q(7+(7*(1,2)+8,9))^q(7+(-3))|q(7+(8,9))&apply(8,9);");
}

TEST_CASE("stringizing and pasting give gcc's tokens", "[preprocessor]") {
    DiagnosticSink sink;
    const std::string text = R"(#define str(s) # s
#define show(a, b) report("v" # a " is %d, v" # b " is %s", v ## a, v ## b)
show(7, 8);
str( memcmp("xy\0z", "xy", '\\3') != 1 );
#define hh # ## #
#define mk(a) # a
#define mid(a) mk(a)
#define cat2(c, d) mid(c hh d)
char s[] = cat2(p, q);
)";
    const std::string out = one_space(preprocess(text, sink).text);
    INFO(out);
    CHECK(out.find(R"(report("v" "7" " is %d, v" "8" " is %s", v7, v8);)") != std::string::npos);
    CHECK(out.find(R"("memcmp(\"xy\\0z\", \"xy\", '\\\\3') != 1";)") != std::string::npos);
    CHECK(out.find(R"(char s[] = "p ## q";)") != std::string::npos);
}
