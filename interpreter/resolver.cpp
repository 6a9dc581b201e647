#include "interpreter/resolver.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "grammar/source_map.hpp"
#include "interpreter/builtins.hpp"

namespace glim::interp {

namespace {

namespace x3 = boost::spirit::x3;

/// What kind of node an expression resolved to.
enum class Cat : std::uint8_t {
    rvalue,    // node evaluates to a value of `type`
    lvalue,    // node is an LValue (a scalar, pointer or handle object)
    region,    // node is a Region (an array, or a computed pointer)
    function,  // a user function's name: no node
};

struct RExpr {
    const Expr* node = nullptr;
    Type type;
    Cat cat = Cat::rvalue;
    bool constant = false;
    const std::string* text = nullptr;
    int function = -1;
    SourceRange range;
};

/// What a name in a scope stands for: an object, a typedef's type, an enumerator (an int
/// constant), or an enum tag (kept under the key "enum <tag>", which no identifier can be).
enum class SymbolKind : std::uint8_t { object, type, constant, tag };

struct Symbol {
    bool poisoned = false;  // its declaration failed: uses are silent errors, not cascades
    bool global = false;
    Type type;
    std::uint32_t slot = 0;
    const std::string* name = nullptr;
    SymbolKind kind = SymbolKind::object;
    Value value{};  // an enumerator's
};

ScalarKind kind_of_ast(ast::Scalar s) {
    switch (s) {
        case ast::Scalar::char_:
        case ast::Scalar::schar: return ScalarKind::i8;
        case ast::Scalar::uchar: return ScalarKind::u8;
        case ast::Scalar::short_: return ScalarKind::i16;
        case ast::Scalar::ushort: return ScalarKind::u16;
        case ast::Scalar::int_: return ScalarKind::i32;
        case ast::Scalar::uint_: return ScalarKind::u32;
        case ast::Scalar::long_:
        case ast::Scalar::longlong: return ScalarKind::i64;
        case ast::Scalar::ulong:
        case ast::Scalar::ulonglong: return ScalarKind::u64;
        case ast::Scalar::float_: return ScalarKind::f32;
        case ast::Scalar::double_: return ScalarKind::f64;
        default: return ScalarKind::i32;
    }
}

/// The C type a builtin parameter character stands for, as a glim Type.
Type builtin_param_as_type(char c) {
    switch (c) {
        case 'f': return Type::scalar(ScalarKind::f32);
        case 'd': return Type::scalar(ScalarKind::f64);
        case 'i': return Type::scalar(ScalarKind::i32);
        case 'l': return Type::scalar(ScalarKind::i64);
        case 'u':
        case 'e': return Type::scalar(ScalarKind::u32);
        case 'b': return Type::scalar(ScalarKind::u8);
        case 'F': return Type::pointer(ScalarKind::f32, 0, true);
        case 'D': return Type::pointer(ScalarKind::f64, 0, true);
        case 'I': return Type::pointer(ScalarKind::i32, 0, true);
        case 'B': return Type::pointer(ScalarKind::u8, 0, true);
        case 'G': return Type::pointer(ScalarKind::f32);
        case 'W': return Type::pointer(ScalarKind::f64);
        case 'H': return Type::pointer(ScalarKind::i32);
        case 'K': return Type::pointer(ScalarKind::u8);
        case 'q': return Type::opaque(Type::Shape::quadric);
        case 'v': return Type::opaque(Type::Shape::argv);
        case 'z': return Type::scalar(ScalarKind::u64);
        case 's': return Type::pointer(ScalarKind::i8, 0, true);
        case 'c':
        case 'C': return Type::pointer(ScalarKind::i8);
        default: return Type::void_type();
    }
}

Type builtin_return_type(char c) {
    if (c == 'v') return Type::void_type();
    return builtin_param_as_type(c);
}

/// Whether a value of type `t` can be passed as `const char *`: an array of char or a
/// pointer to char (signed or unsigned char, as C passes them with a cast).
bool is_string_type(const Type& t) {
    if (!t.is_indexable() || t.record) return false;
    const Type d = t.decayed();
    return d.rank == 0 && (d.elem == ScalarKind::i8 || d.elem == ScalarKind::u8);
}

/// A one-dimensional array of characters, which a string literal may initialize.
bool is_char_array(const Type& t) {
    return t.is_array() && t.rank == 1 && !t.record &&
           (t.elem == ScalarKind::i8 || t.elem == ScalarKind::u8);
}

/// The string literal an initializer is (`"abc"` or `{"abc"}`, C99 6.7.8p14), or null.
const ast::StringLiteral* string_initializer(const ast::Initializer& item) {
    if (item.get().which() == 1) {
        const auto& inner = ast::unwrap(boost::get<x3::forward_ast<ast::InitList>>(item.get()));
        if (inner.items.size() != 1 || inner.items[0].get().which() != 0) return nullptr;
        return ast::get_if<ast::StringLiteral>(boost::get<ast::Expression>(inner.items[0].get()));
    }
    return ast::get_if<ast::StringLiteral>(boost::get<ast::Expression>(item.get()));
}

class Resolver {
  public:
    Resolver(const RunOptions& options, Machine& m, DiagnosticSink& sink, ResolvedProgram& out)
        : options_(options), m_(m), sink_(sink), out_(out), arena_(out.arena) {
        scopes_.emplace_back();
    }

    bool run(const ast::Program& program);

  private:
    const RunOptions& options_;
    Machine& m_;
    DiagnosticSink& sink_;
    ResolvedProgram& out_;
    NodeArena& arena_;
    bool failed_ = false;

    std::vector<std::unordered_map<std::string, Symbol>> scopes_;  // [0]: globals
    std::unordered_map<std::string, const ast::Define*> defines_;
    std::unordered_set<std::string> active_defines_;
    // Constant #define values, resolved once: a chain of defines each using the
    // previous one twice would otherwise expand exponentially.
    std::unordered_map<std::string, RExpr> define_constants_;
    std::uint64_t define_expansions_ = 0;
    std::unordered_map<std::string, int> function_index_;
    // The definition whose body each function runs: the first one whose signature matched.
    std::unordered_map<const Function*, const ast::FunctionDef*> definitions_;

    // The function (or the top-level script) whose body is being resolved.
    Function* function_ = nullptr;
    std::uint32_t* frame_ = nullptr;
    int loop_depth_ = 0;
    int switch_depth_ = 0;  // break may leave a switch as well as a loop

    void report(const RuntimeError& e) {
        // An empty message is a use of a name whose declaration already failed.
        if (!e.message.empty()) sink_.error(e.range, e.message, e.hint);
        failed_ = true;
    }
    /// Declares a name whose declaration failed, so later uses do not cascade.
    void poison(const std::string& name) {
        if (!scopes_.back().count(name)) {
            Symbol s;
            s.poisoned = true;
            scopes_.back()[name] = s;
        }
    }

    // --- declarations ---------------------------------------------------------------
    void declare_functions(const ast::Program& program);
    void declare_file_scope_types(const ast::TopLevel& item);
    void define_macro(const ast::Define& d);
    Function* signature(const ast::FunctionDef& def);
    void resolve_function(const ast::FunctionDef& def);
    struct BaseType {
        Type type;                    // void_ for void
        bool quadric_object = false;  // GLUquadric: only behind a pointer
    };
    BaseType base_type(const ast::TypeSpec& spec, SourceRange where);
    void check_dims(const Type& t, SourceRange where);
    Type array_type(const Type& elem, const std::vector<std::optional<ast::Expression>>& sizes,
                    const ast::Initializer* init, SourceRange where);
    Type derive(const BaseType& b, std::uint8_t pointer_depth, const std::vector<std::optional<ast::Expression>>& sizes,
                const ast::Initializer* init, SourceRange where);
    const Symbol* lookup(const std::string& name) const;
    void declare_enum(const ast::EnumSpec& e);
    void typedef_declaration(const ast::Declaration& d);
    void declare_tags(const ast::Declaration& d);
    std::unordered_set<const ast::EnumSpec*> declared_enums_;
    Type object_type(const ast::TypeSpec& spec, std::uint8_t pointer_depth,
                     const std::vector<std::optional<ast::Expression>>& sizes, const ast::Initializer* init,
                     SourceRange where);
    Type param_type(const ast::Param& p);
    Type pointer_to_array_type(const ast::TypeSpec& spec, const ast::Declarator& d);
    std::uint32_t array_dimension(const ast::Expression& e);
    const Stmt* declaration(const ast::Declaration& d, bool global);
    const Stmt* declarator(const ast::TypeSpec& spec, const ast::Declarator& d, bool global);
    void check_redefinition(const std::string& name, SourceRange where);
    struct InitItems {
        std::vector<std::uint32_t> offsets;  // cells from the object's start
        std::vector<const ast::Expression*> exprs;  // null: the character chars[i] of a string
        std::vector<Type> types;  // each value's target: a scalar, pointer or handle
        std::vector<std::int32_t> chars;
    };
    void string_chars(const ast::StringLiteral& lit, const Type& t, std::uint64_t base, InitItems& out);
    RExpr string_object(const std::string* text, SourceRange r, bool readonly);
    std::unordered_map<std::string, std::uint32_t> literal_addr_;
    RExpr argv0_;
    void prepare_error_strings(SourceRange r);
    std::uint64_t flatten_init(const ast::InitList& list, const Type& t, InitItems& out);
    std::uint64_t init_array(const ast::InitList& list, std::size_t& pos, const Type& t, std::uint64_t base, bool whole,
                             InitItems& out);
    void init_item(const ast::InitList& list, std::size_t& pos, const Type& elem, std::uint64_t base, InitItems& out);
    const Record* declare_struct(const ast::StructSpec& s);
    void layout_member(Record& r, const ast::Declaration& d);
    RExpr member(const ast::Member& m);
    std::unordered_map<const ast::StructSpec*, const Record*> declared_structs_;
    bool allow_incomplete_ = false;  // a typedef may name an incomplete struct
    bool in_member_ = false;         // deriving a struct member's type
    const ast::Expression* scalar_item(const ast::Initializer& item);

    // --- statements -----------------------------------------------------------------
    const Stmt* statement(const ast::Statement& s);
    const Stmt* guarded(const ast::Statement& s);
    const Stmt* block(const ast::Block& b, bool new_scope);
    const Stmt* substatement(const ast::Statement& s);
    const Stmt* switch_statement(const ast::Switch& s);
    Value case_value(const ast::Case& c, ScalarKind k);
    RExpr scalar_or_void(const ast::Expression& e);

    // --- expressions ----------------------------------------------------------------
    RExpr expr(const ast::Expression& e);
    RExpr identifier(const ast::Identifier& id);
    RExpr unary(const ast::Unary& u);
    RExpr cast(const ast::Cast& c);
    RExpr pointer_cast(const RExpr& a, const Type& to, const ast::Cast& c);
    RExpr binary(const ast::Binary& b);
    RExpr conditional(const ast::Conditional& c);
    RExpr assign(const ast::Assign& a);
    RExpr call(const ast::Call& c);
    RExpr variadic_call(const ast::Call& c, const Function& fn);
    RExpr builtin_call(const ast::Call& c, const BuiltinInfo& b);
    RExpr index(const ast::Index& ix);
    RExpr element(const RExpr& base, const RExpr& idx, SourceRange where);
    RExpr argv_element(const RExpr& idx, SourceRange where);
    RExpr size_of(const ast::SizeOf& s);
    RExpr va_arg(const ast::VaArg& v);
    RExpr stdarg_call(const ast::Call& c);
    const LValue* va_list_operand(const ast::Expression& e, const char* what);
    const Region* record_operand(const RExpr& e, const Type& to, const char* context);

    const Expr* convert(const RExpr& e, ScalarKind to);
    const Expr* convert_for(const RExpr& e, const Type& to, const char* context, SourceRange where);
    const Region* as_region(const RExpr& e);
    const Expr* truth(const RExpr& e);
    const Expr* fold(const Expr* node);
    RExpr constant(Value v, ScalarKind k, SourceRange r);
    RExpr arith(ArithOp op, const RExpr& l, const RExpr& r, SourceRange where, SourceRange op_range,
                const char* spelling);
    void check_printf(const BuiltinCall& call, const ast::Call& c, const std::vector<RExpr>& args, std::size_t format);
    bool is_null_constant(const RExpr& e);
    RExpr stream(const ast::Expression& e, const BuiltinInfo& b);
    [[noreturn]] void undeclared(const std::string& name, SourceRange where);
    std::string replacement_text(const ast::Define& d) const;

    template <class T>
    T* make(SourceRange r) {
        T* n = arena_.make<T>();
        n->range = r;
        return n;
    }
};

// ---------------------------------------------------------------------------------------------
// Helpers

const Expr* Resolver::fold(const Expr* node) {
    // A constant expression that fails (1 / 0) is an error only if it runs, as in C
    // outside constant contexts: keep it unfolded.
    Value v;
    try {
        v = node->eval(m_);
    } catch (const RuntimeError&) {
        return node;
    }
    auto* c = make<Constant>(node->range);
    c->value = v;
    return c;
}

RExpr Resolver::constant(Value v, ScalarKind k, SourceRange r) {
    auto* c = make<Constant>(r);
    c->value = v;
    RExpr e;
    e.node = c;
    e.type = Type::scalar(k);
    e.constant = true;
    e.range = r;
    return e;
}

const Expr* Resolver::convert(const RExpr& e, ScalarKind to) {
    ScalarKind from = e.type.elem;
    if (from == to) return e.node;
    // A wider kind with the same register form needs no work (char -> int); a
    // narrower one must truncate (int -> char).
    if (rep_of(from) == rep_of(to) && kind_of(rep_of(to)) == to) return e.node;
    const Expr* n = make_convert(arena_, from, to, e.node, e.range);
    if (e.constant) return fold(n);
    return n;
}

const Expr* Resolver::truth(const RExpr& e) {
    if (e.type.is_indexable()) {
        auto* t = make<PointerTruth>(e.range);
        t->operand = as_region(e);
        return t;
    }
    if (!e.type.is_scalar())
        throw_error(e.range, "value of type '" + type_name(e.type) + "' used where a number is required");
    // Every consumer of a truth value tests an int for nonzero, so ints pass as they are.
    if (rep_of(e.type.elem) == Rep::i32) return e.node;
    Expr* n = nullptr;
    switch (rep_of(e.type.elem)) {
        case Rep::i32: break;
        case Rep::u32: { auto* t = make<Truth<Rep::u32>>(e.range); t->operand = e.node; n = t; break; }
        case Rep::i64: { auto* t = make<Truth<Rep::i64>>(e.range); t->operand = e.node; n = t; break; }
        case Rep::u64: { auto* t = make<Truth<Rep::u64>>(e.range); t->operand = e.node; n = t; break; }
        case Rep::f32: { auto* t = make<Truth<Rep::f32>>(e.range); t->operand = e.node; n = t; break; }
        case Rep::f64: { auto* t = make<Truth<Rep::f64>>(e.range); t->operand = e.node; n = t; break; }
    }
    if (e.constant) return fold(n);
    return n;
}

const Region* Resolver::as_region(const RExpr& e) {
    if (e.cat == Cat::region) return static_cast<const Region*>(e.node);
    if (e.cat != Cat::lvalue) {
        // A computed pointer value (`p = q` used as a value, `(i++, p)`).
        auto* v = make<PointerValue>(e.range);
        v->value = e.node;
        return v;
    }
    // A pointer object: what it points to is its value.
    auto* t = make<PointerTarget>(e.range);
    t->pointer = static_cast<const LValue*>(e.node);
    return t;
}

/// Whether a value of type `from` may initialise a pointer of type `to` (C's
/// assignment rules for pointers: same element type and row length, and no const dropped).
bool pointer_compatible(const Type& from, const Type& to) {
    if (!from.is_indexable() || !to.is_pointer()) return false;
    Type f = from.decayed();
    if (f.is_const && !to.is_const) return false;
    f.is_const = to.is_const;
    return same_type(f, to);
}

/// Implicit conversion as for assignment, initialisation, argument passing and return.
const Expr* Resolver::convert_for(const RExpr& e, const Type& to, const char* context, SourceRange where) {
    if (to.is_scalar()) {
        if (!e.type.is_scalar())
            throw_error(e.range, std::string(context) + " '" + type_name(to) + "' from incompatible type '" +
                                     type_name(e.type) + "'");
        return convert(e, to.elem);
    }
    if (to.is_pointer()) {
        if (is_null_constant(e)) return make<NullPointer>(e.range);
        if (!pointer_compatible(e.type, to)) {
            std::string hint;
            if (e.type.is_indexable() && e.type.is_const && !to.is_const && e.type.elem == to.elem)
                hint = "the argument is const; declare the parameter 'const' too";
            throw_error(e.range, std::string(context) + " '" + type_name(to) + "' from incompatible type '" +
                                     type_name(e.type) + "'",
                        hint);
        }
        return as_region(e);
    }
    if (to.shape == Type::Shape::quadric) {
        if (e.type.shape != Type::Shape::quadric)
            throw_error(e.range, std::string(context) + " 'GLUquadric *' from incompatible type '" +
                                     type_name(e.type) + "'");
        return e.node;
    }
    if (to.shape == Type::Shape::valist) {
        if (e.type.shape != Type::Shape::valist)
            throw_error(e.range, std::string(context) + " 'va_list' from incompatible type '" + type_name(e.type) + "'");
        return e.node;
    }
    if (to.shape == Type::Shape::argv) {
        if (e.type.shape != Type::Shape::argv)
            throw_error(e.range, std::string(context) + " 'char **' from incompatible type '" + type_name(e.type) + "'");
        return e.node;
    }
    throw_error(where, std::string(context) + " '" + type_name(to) + "' is not supported");
}

void Resolver::undeclared(const std::string& name, SourceRange where) {
    NearestName nearest(name);
    for (const auto& scope : scopes_)
        for (const auto& [n, s] : scope)
            if (s.kind != SymbolKind::tag) nearest.consider(n);
    for (const auto& [n, d] : defines_) nearest.consider(n);
    if (const auto& map = m_.file.map())  // the preprocessor's macros, which expand before this
        for (const std::string& n : map->script_macros) nearest.consider(n);
    for (const auto& [n, i] : function_index_) nearest.consider(n);
    for (std::string_view n : all_constant_names()) nearest.consider(n);
    for (const BuiltinInfo* b : all_builtins()) nearest.consider(b->name);
    std::string hint;
    if (auto best = nearest.best()) hint = "did you mean " + *best + "?";
    throw_error(where, "use of undeclared identifier '" + name + "'", hint);
}

// ---------------------------------------------------------------------------------------------
// Types and declarations

std::uint32_t Resolver::array_dimension(const ast::Expression& e) {
    RExpr r = expr(e);
    if (!r.type.is_scalar() || !is_integer(r.type.elem) || !r.constant)
        throw_error(r.range, "array size must be an integer constant expression");
    // Array sizes are a constant context: a failing constant is an error here.
    Value v = convert(r, ScalarKind::i64)->eval(m_);
    if (v.l <= 0) throw_error(r.range, "array size must be positive, got " + std::to_string(v.l));
    if (static_cast<std::uint64_t>(v.l) > options_.max_array_elements)
        throw_error(r.range, "array size " + std::to_string(v.l) + " exceeds the limit of " +
                                 std::to_string(options_.max_array_elements) + " elements");
    return static_cast<std::uint32_t>(v.l);
}

// The type the specifiers give before any declarator: a scalar, void, the GLUquadric object
// (only behind a pointer), an enum (int), or a typedef's type, qualified by the specifiers'
// const.
Resolver::BaseType Resolver::base_type(const ast::TypeSpec& spec, SourceRange where) {
    BaseType b;
    if (spec.struct_spec) {
        b.type = Type::of_record(declare_struct(*spec.struct_spec), spec.is_const);
        return b;
    }
    if (spec.enum_spec) {
        declare_enum(*spec.enum_spec);
        b.type = Type::scalar(ScalarKind::i32, spec.is_const);
        return b;
    }
    if (!spec.typedef_name.empty()) {
        const Symbol* sym = lookup(spec.typedef_name);
        if (!sym || sym->kind != SymbolKind::type) {
            if (sym && sym->poisoned) throw_error(where, "");
            throw_error(spec.range, "unknown type name '" + spec.typedef_name + "'");
        }
        b.type = sym->type;
        b.type.is_const = b.type.is_const || spec.is_const;
        return b;
    }
    if (spec.scalar == ast::Scalar::quadric) {
        b.quadric_object = true;
        return b;
    }
    if (spec.scalar == ast::Scalar::void_) return b;
    if (spec.scalar == ast::Scalar::file_)
        throw_error(spec.range, "'FILE' streams are not supported by glim yet",
                    "glim reads no files; stdout and stderr may be passed directly to fprintf, fputs and fflush");
    if (spec.scalar == ast::Scalar::va_list_) {
        b.type = Type::opaque(Type::Shape::valist);
        return b;
    }
    b.type = Type::scalar(kind_of_ast(spec.scalar), spec.is_const);
    return b;
}

void Resolver::check_dims(const Type& t, SourceRange where) {
    std::uint64_t cells = 1;
    for (int i = t.rank - 1; i >= 0; --i) {
        cells *= t.dims[i] ? t.dims[i] : 1;
        if (cells > options_.max_array_elements)
            throw_error(where, "array size " + std::to_string(cells) + " exceeds the limit of " +
                                   std::to_string(options_.max_array_elements) + " elements");
    }
}

// The array `sizes` of elements of type `elem` (a scalar or an array, whose dimensions follow
// the declarator's); a missing first size comes from the initializer.
Type Resolver::array_type(const Type& elem, const std::vector<std::optional<ast::Expression>>& sizes,
                          const ast::Initializer* init, SourceRange where) {
    const std::size_t rank = sizes.size() + (elem.is_array() ? elem.rank : 0);
    if (rank > static_cast<std::size_t>(max_rank))
        throw_error(where, "arrays of more than " + std::to_string(max_rank) + " dimensions are not supported by glim");
    Type t = elem;
    t.shape = Type::Shape::array;
    t.rank = static_cast<std::uint8_t>(rank);
    for (std::size_t i = 0; i < max_rank; ++i) t.dims[i] = 0;
    if (elem.is_array())
        for (int i = 0; i < elem.rank; ++i) t.dims[sizes.size() + i] = elem.dims[i];
    for (std::size_t i = 1; i < sizes.size(); ++i) {
        if (!sizes[i]) throw_error(where, "only the first array dimension may be left out");
        t.dims[i] = array_dimension(*sizes[i]);
    }
    check_dims(t, where);
    if (sizes[0]) {
        t.dims[0] = array_dimension(*sizes[0]);
    } else {
        const ast::InitList* list = nullptr;
        if (const ast::StringLiteral* lit = init && is_char_array(t) ? string_initializer(*init) : nullptr) {
            t.dims[0] = static_cast<std::uint32_t>(std::min<std::size_t>(lit->value.size() + 1, 0xffffffffu));
            check_dims(t, where);
            return t;
        }
        if (init && init->get().which() == 1) list = &ast::unwrap(boost::get<x3::forward_ast<ast::InitList>>(init->get()));
        if (!list) throw_error(where, "array size missing: give a size or an initializer list");
        // The initializer decides the size: run the brace elision once to count the elements.
        InitItems counted;
        const std::uint64_t n = flatten_init(*list, t, counted);
        if (n == 0) throw_error(where, "zero-size arrays are not allowed");
        if (n > options_.max_array_elements)
            throw_error(where, "array size " + std::to_string(n) + " exceeds the limit of " +
                                   std::to_string(options_.max_array_elements) + " elements");
        t.dims[0] = static_cast<std::uint32_t>(n);
    }
    if (t.cell_count() > options_.max_array_elements)
        throw_error(where, "array size " + std::to_string(t.cell_count()) + " exceeds the limit of " +
                               std::to_string(options_.max_array_elements) + " elements");
    return t;
}

/// The cells a pointer to the scalar member at `cell` reaches: that member and the members of
/// the same type that follow it without padding, which C lays out as an array would be, so
/// `glVertex2fv(&p->x)` of `struct { GLfloat x, y; }` reads x and y as the C program does.
std::uint32_t scalar_run(const Record& r, std::uint32_t cell) {
    std::uint32_t len = 0;
    const Member* prev = nullptr;
    for (const Member& m : r.members) {
        if (!len && m.cell != cell) continue;
        if (!m.type.is_scalar()) break;
        if (prev && (m.type.elem != prev->type.elem ||
                     m.byte_offset != prev->byte_offset + scalar_bytes(prev->type.elem)))
            break;
        ++len;
        prev = &m;
    }
    return len ? len : 1;
}

/// A pointer to objects of type `t` (a scalar, an array or a struct).
Type pointer_to(const Type& t) {
    Type p = t;
    p.shape = Type::Shape::pointer;
    return p;
}

// A declarator applied to the base type: `*p`, `v[3]`, `m[][4]` (with an initializer).
Type Resolver::derive(const BaseType& b, std::uint8_t pointer_depth,
                      const std::vector<std::optional<ast::Expression>>& sizes, const ast::Initializer* init,
                      SourceRange where) {
    if (b.quadric_object) {
        if (pointer_depth != 1 || !sizes.empty())
            throw_error(where, "GLUquadric objects exist only behind a pointer: declare 'GLUquadric *q'");
        return Type::opaque(Type::Shape::quadric);
    }
    const Type& t = b.type;
    if (t.is_void()) throw_error(where, "variable has incomplete type 'void'");
    if (t.shape == Type::Shape::valist && (pointer_depth > 0 || !sizes.empty()))
        throw_error(where, "pointers to va_list and arrays of va_list are not supported by glim");
    const bool handle = t.is_pointer() || t.shape == Type::Shape::quadric;
    if (pointer_depth > 1 || (pointer_depth == 1 && handle)) throw_error(where, "pointers to pointers are not supported");
    if (pointer_depth == 1) {
        if (!sizes.empty()) throw_error(where, "arrays of pointers are not supported");
        return pointer_to(t);
    }
    if (t.record && !t.record->complete && !(allow_incomplete_ && sizes.empty()))
        throw_error(where, std::string(in_member_ ? "field" : "variable") + " has incomplete type '" +
                               type_name(Type::of_record(t.record)) + "'",
                    in_member_ ? "a struct can hold a pointer to itself, not itself"
                               : "only a pointer to a struct may be declared before the struct's members are");
    if (sizes.empty()) return t;
    if (handle) throw_error(where, "arrays of pointers are not supported");
    return array_type(t, sizes, init, where);
}

Type Resolver::object_type(const ast::TypeSpec& spec, std::uint8_t pointer_depth,
                           const std::vector<std::optional<ast::Expression>>& sizes, const ast::Initializer* init,
                           SourceRange where) {
    return derive(base_type(spec, where), pointer_depth, sizes, init, where);
}

// `float (*p)[4]`: every size is given, and the element type is a scalar or an array.
Type Resolver::pointer_to_array_type(const ast::TypeSpec& spec, const ast::Declarator& d) {
    const BaseType b = base_type(spec, d.name_range);
    if (b.quadric_object || b.type.is_void() || !(b.type.is_scalar() || b.type.is_array()) || d.pointer_depth > 0)
        throw_error(d.name_range, "pointers to arrays of '" + spec.spelling + std::string(d.pointer_depth, '*') +
                                      "' are not supported by glim");
    if (d.array_sizes.empty()) throw_error(d.name_range, "parenthesized pointer declarators are supported only for pointers to arrays",
                                           "declare '*" + d.name + "' without the parentheses");
    for (const auto& size : d.array_sizes)
        if (!size) throw_error(d.name_range, "the array a pointer points to must have every size given");
    return pointer_to(array_type(b.type, d.array_sizes, nullptr, d.name_range));
}

Type Resolver::param_type(const ast::Param& p) {
    const BaseType b = base_type(p.type, p.range);
    if (b.quadric_object) {
        if (p.pointer_depth != 1 || !p.array_sizes.empty())
            throw_error(p.range, "GLUquadric parameters must be 'GLUquadric *'");
        return Type::opaque(Type::Shape::quadric);
    }
    if (b.type.is_void()) throw_error(p.range, "parameter has incomplete type 'void'");
    const int depth = p.pointer_depth + static_cast<int>(p.array_sizes.size() > 0 && p.pointer_depth > 0 ? 1 : 0);
    // char **argv and char *argv[] are main's argument vector.
    if (b.type.is_scalar() && b.type.elem == ScalarKind::i8 && depth == 2) return Type::opaque(Type::Shape::argv);
    if (p.array_sizes.empty()) {
        // An array typedef as a parameter's type decays too: `void f(Vec3 v)` takes a float *.
        const Type t = derive(b, p.pointer_depth, p.array_sizes, nullptr, p.range);
        if (t.is_record())
            throw_error(p.range, "passing structs by value is not supported by glim yet",
                        "pass a pointer: '" + type_name(t) + " *'");
        return t.is_array() ? t.decayed() : t;
    }
    // An array parameter is a pointer to its first element (C99 6.7.5.3): `float m[][4][4]`
    // is `float (*m)[4][4]`.
    if (p.pointer_depth > 0 || b.type.is_pointer() || b.type.shape == Type::Shape::quadric)
        throw_error(p.range, "pointers to pointers are not supported");
    const std::vector<std::optional<ast::Expression>> inner(p.array_sizes.begin() + 1, p.array_sizes.end());
    const Type elem = inner.empty() ? b.type : array_type(b.type, inner, nullptr, p.range);
    if (elem.is_array() && elem.rank + 1 > max_rank)
        throw_error(p.range, "arrays of more than " + std::to_string(max_rank) + " dimensions are not supported by glim");
    if (p.array_sizes[0]) array_dimension(*p.array_sizes[0]);  // checked, then decays
    return pointer_to(elem);
}

Function* Resolver::signature(const ast::FunctionDef& def) {
    auto f = std::make_unique<Function>();
    f->name = def.name.name;
    f->range = def.name.range;
    const BaseType rt = base_type(def.return_type, def.name.range);
    if (rt.quadric_object || rt.type.shape == Type::Shape::quadric)
        throw_error(def.name.range, "functions returning GLUquadric are not supported");
    if (def.return_pointer_depth > 0) {
        // `const char *name(int k)`: the pointer's const is its pointee's and stays.
        f->return_type = derive(rt, def.return_pointer_depth, {}, nullptr, def.name.range);
        for (const ast::Param& p : def.params) {
            if (p.ellipsis) {
                f->variadic = true;
                break;
            }
            f->params.push_back(param_type(p));
        }
        f->is_main = f->name == "main";
        if (f->is_main) throw_error(def.name.range, "main must return int");
        if (def.body) f->end_range = {def.body->range.end - 1, def.body->range.end};
        return f.release();
    }
    if (rt.type.is_array())
        throw_error(def.name.range, "function cannot return array type '" + type_name(rt.type) + "'");
    if (rt.type.is_record())
        throw_error(def.name.range, "functions returning structs are not supported by glim yet",
                    "fill a struct the caller passes by pointer");
    f->return_type = rt.type;
    f->return_type.is_const = false;  // a qualifier on a returned value has no effect (C99 6.7.3p4)
    for (const ast::Param& p : def.params) {
        if (p.ellipsis) {
            if (def.params.size() == 1)
                throw_error(p.range, "a variadic function needs a named parameter before '...'",
                            "C99 6.7.5.3: va_start starts after the last named parameter");
            f->variadic = true;
            break;
        }
        f->params.push_back(param_type(p));
    }
    f->is_main = f->name == "main";
    if (def.body) f->end_range = {def.body->range.end - 1, def.body->range.end};
    return f.release();
}

bool same_signature(const Function& a, const Function& b) {
    if (a.params.size() != b.params.size() || a.variadic != b.variadic) return false;
    if (type_name(a.return_type) != type_name(b.return_type)) return false;
    for (std::size_t i = 0; i < a.params.size(); ++i) {
        Type x = a.params[i], y = b.params[i];
        x.is_const = y.is_const = false;  // top-level qualifiers do not change a function's type
        if (a.params[i].is_pointer()) x.is_const = a.params[i].is_const;
        if (b.params[i].is_pointer()) y.is_const = b.params[i].is_const;
        if (type_name(x) != type_name(y)) return false;
    }
    return true;
}

// The file-scope names a function's signature may use, in source order: macros, typedefs,
// enums; then the function itself.
void Resolver::declare_file_scope_types(const ast::TopLevel& item) {
    try {
        if (item.get().which() == 4) {
            define_macro(boost::get<ast::Define>(item.get()));
            return;
        }
        if (item.get().which() != 1) return;
        const auto& d = boost::get<ast::Declaration>(item.get());
        if (d.type.is_typedef) typedef_declaration(d);
        else if (d.declarators.empty()) declare_tags(d);
        else if (d.type.enum_spec) base_type(d.type, d.range);
    } catch (const RuntimeError& e) {
        report(e);
    }
}

void Resolver::define_macro(const ast::Define& d) {
    if (const auto it = defines_.find(d.name.name); it != defines_.end()) {
        // C99 6.10.3p2: a redefinition must repeat the replacement list exactly.
        if (replacement_text(*it->second) == replacement_text(d)) return;
        throw_error(d.name.range, "'" + d.name.name + "' macro redefined",
                    "a macro may be defined again only with the same replacement list");
    }
    defines_[d.name.name] = &d;
}

void Resolver::declare_functions(const ast::Program& program) {
    for (const ast::TopLevel& item : program.items) {
        if (item.get().which() != 0) {
            declare_file_scope_types(item);
            continue;
        }
        const auto& def = boost::get<ast::FunctionDef>(item.get());
        try {
            std::unique_ptr<Function> f(signature(def));
            if (find_builtin(f->name))
                throw_error(def.name.range, "redefinition of builtin function '" + f->name + "'");
            auto it = function_index_.find(f->name);
            if (it == function_index_.end()) {
                f->defined = def.body.has_value();
                if (f->defined) definitions_[f.get()] = &def;
                function_index_[f->name] = static_cast<int>(out_.functions.size());
                out_.functions.push_back(std::move(f));
                continue;
            }
            Function& prev = *out_.functions[it->second];
            if (!same_signature(prev, *f))
                throw_error(def.name.range, "conflicting types for '" + f->name + "'",
                            "the other declaration is at line " + std::to_string(m_.file.loc_of(prev.range.begin).line));
            if (def.body) {
                if (prev.defined) throw_error(def.name.range, "redefinition of '" + f->name + "'");
                prev.defined = true;
                definitions_[&prev] = &def;
                prev.range = f->range;
                prev.end_range = f->end_range;
                prev.params = f->params;  // the definition's parameter names and qualifiers win
            }
        } catch (const RuntimeError& e) {
            report(e);
        }
    }
}

const Symbol* Resolver::lookup(const std::string& name) const {
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
        if (auto it = s->find(name); it != s->end()) return &it->second;
    return nullptr;
}

// C99 6.7.2.2: each enumerator is an int constant, the previous one plus 1 unless given; an
// enum with a body declares its tag in the current scope; one without names a declared enum.
void Resolver::declare_enum(const ast::EnumSpec& e) {
    if (!declared_enums_.insert(&e).second) return;
    const std::string key = "enum " + e.tag;
    if (!e.has_body) {
        const Symbol* tag = lookup(key);
        if (!tag) throw_error(e.tag_range, "enum '" + e.tag + "' is not declared", "declare it with its enumerators first");
        return;
    }
    if (!e.tag.empty()) {
        if (scopes_.back().count(key)) throw_error(e.tag_range, "redefinition of 'enum " + e.tag + "'");
        Symbol tag;
        tag.kind = SymbolKind::tag;
        scopes_.back()[key] = tag;
    }
    std::int64_t next = 0;
    for (const ast::Enumerator& en : e.enumerators) {
        if (en.value) {
            const RExpr v = expr(*en.value);
            if (!v.constant || !v.type.is_scalar() || !is_integer(v.type.elem))
                throw_error(v.range, "enumerator value for '" + en.name.name + "' is not an integer constant");
            const auto* folded = dynamic_cast<const Constant*>(convert(v, ScalarKind::i64));
            if (!folded) throw_error(v.range, "enumerator value for '" + en.name.name + "' is not an integer constant");
            next = v.type.elem == ScalarKind::u64 && folded->value.l < 0 ? INT64_MAX : folded->value.l;
            if (next < INT32_MIN || next > INT32_MAX)
                throw_error(v.range, "enumerator value " + value_text(folded->value, v.type.elem) +
                                         " is not representable in 'int'");
        } else if (next > INT32_MAX) {
            throw_error(en.name.range, "overflow in enumeration values: '" + en.name.name + "' would be 2147483648");
        }
        check_redefinition(en.name.name, en.name.range);
        Symbol c;
        c.kind = SymbolKind::constant;
        c.type = Type::scalar(ScalarKind::i32);
        c.value = make_int(static_cast<std::int32_t>(next));
        scopes_.back()[en.name.name] = c;
        ++next;
    }
}

// A struct's tag is declared in the current scope: by its body, or by `struct tag` naming a
// struct not yet declared (an incomplete type, completed by a later body in the same scope).
const Record* Resolver::declare_struct(const ast::StructSpec& s) {
    if (auto it = declared_structs_.find(&s); it != declared_structs_.end()) return it->second;
    if (s.is_union)
        throw_error(s.range.begin == s.tag_range.begin ? s.range : SourceRange{s.range.begin, s.range.begin + 5},
                    "unions are not supported by glim",
                    "glim's memory holds typed values, so members sharing storage cannot be represented exactly");
    const std::string key = "struct " + s.tag;
    Record* r = nullptr;
    if (!s.tag.empty()) {
        if (auto it = scopes_.back().find(key); it != scopes_.back().end()) {
            r = const_cast<Record*>(it->second.type.record);
            if (s.has_body && r->complete) throw_error(s.tag_range, "redefinition of 'struct " + s.tag + "'");
        } else if (!s.has_body) {
            if (const Symbol* outer = lookup(key)) r = const_cast<Record*>(outer->type.record);
        }
    }
    if (!r) {
        out_.records.push_back(std::make_unique<Record>());
        r = out_.records.back().get();
        r->tag = s.tag;
        if (!s.tag.empty()) {
            Symbol tag;
            tag.kind = SymbolKind::tag;
            tag.type = Type::of_record(r);
            scopes_.back()[key] = tag;
        }
    }
    declared_structs_[&s] = r;
    if (!s.has_body) return r;
    if (s.members.empty()) throw_error(s.range, "a struct must have at least one member");
    for (const ast::Declaration& d : s.members) layout_member(*r, d);
    // C's LP64 layout: each member at its alignment, the size a multiple of the largest one.
    r->bytes = (r->bytes + r->align - 1) / r->align * r->align;
    r->complete = true;
    return r;
}

void Resolver::layout_member(Record& r, const ast::Declaration& d) {
    if (d.type.is_typedef || d.type.is_static)
        throw_error(d.type.range, std::string("'") + (d.type.is_typedef ? "typedef" : "static") +
                                      "' is not allowed on a struct member");
    if (d.declarators.empty()) {
        base_type(d.type, d.range);  // a nested struct or enum declared for its own sake
        if (!(d.type.struct_spec && !d.type.struct_spec->tag.empty()) && !d.type.enum_spec)
            throw_error(d.range, "anonymous struct members are not supported by glim", "give the member a name");
        return;
    }
    for (const ast::Declarator& dd : d.declarators) {
        if (dd.init) throw_error(dd.name_range, "a struct member cannot have an initializer");
        if (r.find(dd.name)) throw_error(dd.name_range, "duplicate member '" + dd.name + "'");
        in_member_ = true;
        Type t;
        try {
            t = dd.pointer_to_array ? pointer_to_array_type(d.type, dd)
                                    : object_type(d.type, dd.pointer_depth, dd.array_sizes, nullptr, dd.name_range);
        } catch (...) {
            in_member_ = false;
            throw;
        }
        in_member_ = false;
        if (r.cells + t.cell_count() > options_.max_array_elements)
            throw_error(dd.name_range, "struct size exceeds the limit of " + std::to_string(options_.max_array_elements) + " cells");
        Member m;
        m.name = dd.name;
        m.type = t;
        m.cell = r.cells;
        const std::uint64_t align = byte_align(t);
        m.byte_offset = (r.bytes + align - 1) / align * align;
        r.bytes = m.byte_offset + byte_size(t);
        r.align = std::max(r.align, align);
        // Where the pointers are, so that a struct copy can check them as pointer stores.
        if (t.is_pointer()) r.pointer_cells.push_back(r.cells);
        if (t.record && !t.is_pointer()) {
            const std::uint64_t n = t.cell_count() / t.record->cells;
            for (std::uint64_t k = 0; k < n; ++k)
                for (std::uint32_t c : t.record->pointer_cells)
                    r.pointer_cells.push_back(r.cells + static_cast<std::uint32_t>(k * t.record->cells) + c);
        }
        r.cells += static_cast<std::uint32_t>(t.cell_count());
        r.members.push_back(std::move(m));
    }
}

// `typedef float Vec3[3], *FloatPtr;`: each declarator names its type in the current scope.
// A typedef may be repeated with the same type (C11 6.7p3, which gcc accepts in C99 too).
void Resolver::typedef_declaration(const ast::Declaration& d) {
    base_type(d.type, d.range);  // declares an enum in the specifiers even without declarators
    for (const ast::Declarator& dd : d.declarators) {
        try {
            if (dd.init) throw_error(dd.name_range, "illegal initializer: '" + dd.name + "' is a typedef, not a variable");
            allow_incomplete_ = true;
            Type t;
            try {
                t = dd.pointer_to_array ? pointer_to_array_type(d.type, dd)
                                        : object_type(d.type, dd.pointer_depth, dd.array_sizes, nullptr, dd.name_range);
            } catch (...) {
                allow_incomplete_ = false;
                throw;
            }
            allow_incomplete_ = false;
            if (auto it = scopes_.back().find(dd.name); it != scopes_.back().end()) {
                const Symbol& prev = it->second;
                if (prev.kind == SymbolKind::type && same_type(prev.type, t)) continue;
                if (prev.kind == SymbolKind::type)
                    throw_error(dd.name_range, "typedef redefinition with different types ('" + type_name(t) + "' vs '" +
                                                   type_name(prev.type) + "')");
            }
            check_redefinition(dd.name, dd.name_range);
            Symbol sym;
            sym.kind = SymbolKind::type;
            sym.type = t;
            sym.name = &dd.name;
            scopes_.back()[dd.name] = sym;
        } catch (const RuntimeError& e) {
            report(e);
            poison(dd.name);
        }
    }
}

// `enum color { RED, GREEN };`: a declaration with no declarator must declare a tag or enumerators.
void Resolver::declare_tags(const ast::Declaration& d) {
    if (const auto& st = d.type.struct_spec) {
        // `struct point { ... };` or `struct node;` (a forward declaration, which C has for structs).
        if (st->tag.empty() && st->has_body) throw_error(d.range, "declaration does not declare anything",
                                                         "an anonymous struct needs a variable or a typedef");
        if (!st->has_body) {
            if (!scopes_.back().count("struct " + st->tag)) {
                out_.records.push_back(std::make_unique<Record>());
                Record* r = out_.records.back().get();
                r->tag = st->tag;
                Symbol tag;
                tag.kind = SymbolKind::tag;
                tag.type = Type::of_record(r);
                scopes_.back()["struct " + st->tag] = tag;
                declared_structs_[st.get()] = r;
            }
            return;
        }
        base_type(d.type, d.range);
        return;
    }
    if (!d.type.enum_spec || (!d.type.enum_spec->has_body && d.type.enum_spec->tag.empty()))
        throw_error(d.range, "declaration does not declare anything");
    if (!d.type.enum_spec->has_body) {
        // `enum tag;` alone: a forward declaration, which C does not have for enums.
        throw_error(d.type.enum_spec->tag_range, "forward declarations of enums are not supported",
                    "declare the enum with its enumerators");
    }
    base_type(d.type, d.range);
}

void Resolver::check_redefinition(const std::string& name, SourceRange where) {
    if (scopes_.back().count(name)) throw_error(where, "redefinition of '" + name + "'");
    if (scopes_.size() == 1 && function_index_.count(name))
        throw_error(where, "redefinition of '" + name + "' as a different kind of symbol");
}

// C99 6.7.8p14: the characters of a string literal, and its NUL if there is room, initialize
// a char array; an array of unknown size (dims[0] 0) gets the NUL too.
void Resolver::string_chars(const ast::StringLiteral& lit, const Type& t, std::uint64_t base, InitItems& out) {
    const std::size_t n = lit.value.size();
    if (t.dims[0] && n > t.dims[0])
        throw_error(lit.range, "initializer-string for char array is too long",
                    "the array '" + type_name(t) + "' holds " + std::to_string(t.dims[0]) + " characters; the string has " +
                        std::to_string(n) + " and its terminating NUL");
    const std::size_t count = t.dims[0] ? std::min<std::size_t>(n + 1, t.dims[0]) : n + 1;
    Type c = Type::scalar(t.elem);
    for (std::size_t i = 0; i < count; ++i) {
        out.offsets.push_back(static_cast<std::uint32_t>(base + i));
        out.exprs.push_back(nullptr);
        out.types.push_back(c);
        out.chars.resize(out.exprs.size());
        out.chars.back() = i < n ? static_cast<signed char>(lit.value[i]) : 0;
    }
}

SourceRange initializer_range(const ast::Initializer& item) {
    if (item.get().which() == 0) return ast::range_of(boost::get<ast::Expression>(item.get()));
    return ast::unwrap(boost::get<x3::forward_ast<ast::InitList>>(item.get())).range;
}

// One element or member of type `elem` at cell `base` from list.items[pos...].
void Resolver::init_item(const ast::InitList& list, std::size_t& pos, const Type& elem, std::uint64_t base,
                         InitItems& out) {
    const ast::Initializer& item = list.items[pos];
    if (const ast::StringLiteral* lit = is_char_array(elem) ? string_initializer(item) : nullptr) {
        string_chars(*lit, elem, base, out);
        ++pos;
    } else if (!elem.is_array() && !elem.is_record()) {
        out.offsets.push_back(static_cast<std::uint32_t>(base));
        out.exprs.push_back(scalar_item(item));
        out.types.push_back(elem);
        ++pos;
    } else if (item.get().which() == 1) {
        const auto& inner = ast::unwrap(boost::get<x3::forward_ast<ast::InitList>>(item.get()));
        std::size_t inner_pos = 0;
        init_array(inner, inner_pos, elem, base, true, out);
        ++pos;
    } else {
        init_array(list, pos, elem, base, false, out);
    }
}

// C99 6.7.8p17-22: the items of a braced list initialize the array's elements (the struct's
// members) in order; one that is itself an array or a struct takes a braced list of its own,
// or, with the braces elided, as many of the enclosing list's items as it has scalars.
std::uint64_t Resolver::init_array(const ast::InitList& list, std::size_t& pos, const Type& t, std::uint64_t base,
                                   bool whole, InitItems& out) {
    std::uint64_t k = 0;
    if (t.is_record()) {
        if (!t.record->complete) throw_error(list.range, "initializing an object of incomplete type '" + type_name(t) + "'");
        for (; k < t.record->members.size() && pos < list.items.size(); ++k) {
            const Member& mem = t.record->members[k];
            Type mt = mem.type;
            mt.is_const = mt.is_const || t.is_const;
            init_item(list, pos, mt, base + mem.cell, out);
        }
        if (whole && pos < list.items.size())
            throw_error(initializer_range(list.items[pos]), "excess elements in struct initializer",
                        "'" + type_name(t) + "' has " + std::to_string(t.record->members.size()) +
                            (t.record->members.size() == 1 ? " member" : " members"));
        return k;
    }
    const Type elem = t.element();
    const std::uint64_t stride = elem.cell_count();
    const bool unsized = t.dims[0] == 0;
    for (; (unsized || k < t.dims[0]) && pos < list.items.size(); ++k) {
        init_item(list, pos, elem, base + k * stride, out);
        if (unsized && k >= options_.max_array_elements) break;
    }
    if (whole && pos < list.items.size())
        throw_error(initializer_range(list.items[pos]), "excess elements in array initializer",
                    "the array '" + type_name(t) + "' has " + std::to_string(t.dims[0]) +
                        (t.dims[0] == 1 ? " element" : " elements") + " here");
    return k;
}

std::uint64_t Resolver::flatten_init(const ast::InitList& list, const Type& t, InitItems& out) {
    std::size_t pos = 0;
    return init_array(list, pos, t, 0, true, out);
}

const ast::Expression* Resolver::scalar_item(const ast::Initializer& item) {
    if (item.get().which() == 0) return &boost::get<ast::Expression>(item.get());
    const auto& inner = ast::unwrap(boost::get<x3::forward_ast<ast::InitList>>(item.get()));
    if (inner.items.size() != 1 || inner.items[0].get().which() != 0)
        throw_error(inner.range, "braces around a scalar initializer must hold exactly one value");
    return &boost::get<ast::Expression>(inner.items[0].get());
}

const Stmt* Resolver::declarator(const ast::TypeSpec& spec, const ast::Declarator& d, bool global) {
    const ast::Initializer* init = d.init ? &*d.init : nullptr;
    Type t = d.pointer_to_array ? pointer_to_array_type(spec, d) : object_type(spec, d.pointer_depth, d.array_sizes, init, d.name_range);
    check_redefinition(d.name, d.name_range);
    const bool is_static = spec.is_static && !global;
    const bool in_global_memory = global || is_static;
    const std::uint64_t cells = t.cell_count();
    std::uint32_t slot;
    if (in_global_memory) {
        if (out_.global_cells + cells > options_.max_memory_cells)
            throw_error(d.name_range, "out of memory: globals exceed " + std::to_string(options_.max_memory_cells) + " cells");
        slot = out_.global_cells;
        out_.global_cells += static_cast<std::uint32_t>(cells);
    } else {
        if (*frame_ + cells > options_.max_memory_cells)
            throw_error(d.name_range, "out of memory: locals exceed " + std::to_string(options_.max_memory_cells) + " cells");
        slot = *frame_;
        *frame_ += static_cast<std::uint32_t>(cells);
    }
    // The name is in scope from its declarator on (C99 6.2.1), so `int x = x;` reads
    // the new, unwritten x, as in C.
    scopes_.back()[d.name] = Symbol{false, in_global_memory, t, slot, &d.name};

    const bool local = !in_global_memory;
    if (t.is_record() && init && init->get().which() == 0) {
        // `struct P q = p;`: a copy of another struct of the same type.
        RExpr r = expr(boost::get<ast::Expression>(init->get()));
        if (is_static && !r.constant) throw_error(r.range, "initializer of a static variable must be constant");
        auto* s = make<InitCopy>(d.range);
        s->local = local;
        s->base = slot;
        s->value = record_operand(r, t, "initializing");
        s->len = static_cast<std::uint32_t>(cells);
        return s;
    }
    if (t.is_array() || t.is_record()) {
        auto* s = make<InitObject>(d.range);
        s->local = local;
        s->base = slot;
        s->len = static_cast<std::uint32_t>(cells);
        if (!init) {
            if (in_global_memory) return s;  // static storage starts zeroed
            auto* c = make<ClearLocal>(d.range);
            c->slot = slot;
            c->len = static_cast<std::uint32_t>(cells);
            return c;
        }
        InitItems items;
        if (const ast::StringLiteral* lit = is_char_array(t) ? string_initializer(*init) : nullptr) {
            string_chars(*lit, t, 0, items);
        } else {
            if (init->get().which() != 1) throw_error(d.range, "array initializer must be an initializer list");
            flatten_init(ast::unwrap(boost::get<x3::forward_ast<ast::InitList>>(init->get())), t, items);
        }
        s->offsets = std::move(items.offsets);
        for (std::size_t i = 0; i < items.exprs.size(); ++i) {
            RExpr r = items.exprs[i] ? expr(*items.exprs[i])
                                     : constant(make_int(items.chars[i]), ScalarKind::i32, d.name_range);
            if (is_static && !r.constant)
                throw_error(r.range, "initializer of a static variable must be constant");
            Type target = items.types[i];
            target.is_const = false;  // initializing is not assigning
            s->values.push_back(convert_for(r, target, "initializing", r.range));
        }
        return s;
    }
    // Scalars, pointers and handles: one cell.
    if (!init) {
        if (in_global_memory) {
            // A null pointer or handle: reading it is an error until assigned.
            if (t.is_pointer() || t.shape == Type::Shape::quadric) return make<Nop>(d.range);
            auto* s = make<InitObject>(d.range);
            s->local = false;
            s->base = slot;
            s->len = 1;
            return s;
        }
        auto* c = make<ClearLocal>(d.range);
        c->slot = slot;
        c->len = 1;
        return c;
    }
    const ast::Expression* e = nullptr;
    if (init->get().which() == 0) {
        e = &boost::get<ast::Expression>(init->get());
    } else {
        const auto& list = ast::unwrap(boost::get<x3::forward_ast<ast::InitList>>(init->get()));
        if (list.items.size() != 1 || list.items[0].get().which() != 0)
            throw_error(list.range, "scalar initializer must be a single value");
        e = &boost::get<ast::Expression>(list.items[0].get());
    }
    RExpr r = expr(*e);
    if (is_static && !r.constant) throw_error(r.range, "initializer of a static variable must be constant");
    auto* s = make<InitScalar>(d.range);
    s->local = local;
    s->addr = slot;
    s->value = convert_for(r, t, "initializing", r.range);
    return s;
}

const Stmt* Resolver::declaration(const ast::Declaration& d, bool global) {
    auto* seq = make<Sequence>(d.range);
    if (d.type.is_typedef) {
        typedef_declaration(d);
        return seq;
    }
    if (d.declarators.empty()) {
        declare_tags(d);
        return seq;
    }
    for (const ast::Declarator& dd : d.declarators) {
        const Stmt* s = nullptr;
        try {
            s = declarator(d.type, dd, global);
        } catch (const RuntimeError& e) {
            report(e);
            poison(dd.name);
            continue;
        }
        if (d.type.is_static && !global) {
            // A static local is initialised once, before the program starts.
            out_.prelude.push_back({s, true});
            continue;
        }
        seq->body.push_back(s);
    }
    return seq;
}

// ---------------------------------------------------------------------------------------------
// Statements

const Stmt* Resolver::guarded(const ast::Statement& s) {
    // Panic mode: one error per statement, then carry on with the next one.
    try {
        return statement(s);
    } catch (const RuntimeError& e) {
        report(e);
        return make<Nop>(ast::range_of(s));
    }
}

const Stmt* Resolver::block(const ast::Block& b, bool new_scope) {
    if (new_scope) scopes_.emplace_back();
    auto* blk = make<Block>(b.range);
    for (const ast::Statement& s : b.statements) blk->body.push_back(guarded(s));
    if (new_scope) scopes_.pop_back();
    return blk;
}

const Stmt* Resolver::statement(const ast::Statement& st) {
    struct Visitor {
        Resolver& r;
        const Stmt* operator()(const ast::ExprStmt& s) {
            RExpr e = r.expr(s.expr);
            if (e.cat == Cat::function)
                throw_error(e.range, "expression result unused");
            auto* n = r.make<ExprStmt>(s.range);
            n->expr = e.node;
            return n;
        }
        const Stmt* operator()(const ast::Declaration& d) {
            const Stmt* s = r.declaration(d, false);
            return s;
        }
        const Stmt* operator()(const ast::Block& b) { return r.block(b, true); }
        const Stmt* operator()(const ast::If& s) {
            auto* n = r.make<If>(s.range);
            n->cond = r.truth(r.expr(s.cond));
            n->then_branch = r.substatement(s.then_branch);
            if (s.else_branch) n->else_branch = r.substatement(*s.else_branch);
            return n;
        }
        const Stmt* operator()(const ast::For& s) {
            r.scopes_.emplace_back();
            auto* n = r.make<Loop>(s.range);
            if (s.init_decl) n->init = r.declaration(*s.init_decl, false);
            if (s.init_expr) {
                auto* es = r.make<ExprStmt>(range_of(*s.init_expr));
                es->expr = r.scalar_or_void(*s.init_expr).node;
                n->init = es;
            }
            if (s.cond) n->cond = r.truth(r.expr(*s.cond));
            if (s.step) n->step = r.scalar_or_void(*s.step).node;
            ++r.loop_depth_;
            n->body = r.substatement(s.body);
            --r.loop_depth_;
            r.scopes_.pop_back();
            return n;
        }
        const Stmt* operator()(const ast::While& s) {
            auto* n = r.make<Loop>(s.range);
            n->cond = r.truth(r.expr(s.cond));
            ++r.loop_depth_;
            n->body = r.substatement(s.body);
            --r.loop_depth_;
            return n;
        }
        const Stmt* operator()(const ast::DoWhile& s) {
            auto* n = r.make<Loop>(s.range);
            n->test_first = false;
            ++r.loop_depth_;
            n->body = r.substatement(s.body);
            --r.loop_depth_;
            n->cond = r.truth(r.expr(s.cond));
            return n;
        }
        const Stmt* operator()(const ast::Break& s) {
            if (r.loop_depth_ == 0 && r.switch_depth_ == 0)
                throw_error(s.range, "'break' statement not in loop or switch statement");
            auto* n = r.make<Jump>(s.range);
            n->flow = Flow::break_;
            return n;
        }
        const Stmt* operator()(const ast::Continue& s) {
            if (r.loop_depth_ == 0) throw_error(s.range, "'continue' statement not in loop statement");
            auto* n = r.make<Jump>(s.range);
            n->flow = Flow::continue_;
            return n;
        }
        const Stmt* operator()(const ast::Return& s) {
            auto* n = r.make<Return>(s.range);
            Function* f = r.function_;
            const bool is_void = !f || f->return_type.is_void();
            const std::string fname = f ? f->name : std::string("the top-level script");
            if (s.value) {
                RExpr e = r.expr(*s.value);
                if (is_void) {
                    if (!e.type.is_void())
                        throw_error(e.range, "void function '" + fname + "' should not return a value");
                    n->value = nullptr;
                    // `return f();` with f void: still evaluate the call.
                    auto* es = r.make<ExprStmt>(e.range);
                    es->expr = e.node;
                    auto* blk = r.make<Block>(s.range);
                    blk->body = {es, n};
                    return blk;
                }
                n->value = r.convert_for(e, f->return_type, "returning", e.range);
                if (f->return_type.is_pointer()) {
                    auto* rp = r.make<ReturnPointer>(s.range);
                    rp->value = n->value;
                    return rp;
                }
            } else if (!is_void) {
                throw_error(s.range, "non-void function '" + fname + "' should return a value");
            }
            return n;
        }
        const Stmt* operator()(const ast::Empty& s) { return r.make<Nop>(s.range); }
        const Stmt* operator()(const ast::Switch& s) { return r.switch_statement(s); }
        // The labels directly in a switch's braces are taken by switch_statement; any other
        // is misplaced.
        const Stmt* operator()(const ast::Case& s) { misplaced_label(s.range, "case"); }
        const Stmt* operator()(const ast::Default& s) { misplaced_label(s.range, "default"); }
        [[noreturn]] void misplaced_label(SourceRange where, const char* word) {
            if (r.switch_depth_ == 0)
                throw_error(where, std::string("'") + word + "' statement not in switch statement");
            throw_error(where, std::string("a '") + word + "' label inside a nested statement of the switch body is not supported by glim",
                        "put every case label directly inside the switch's braces");
        }
    };
    return ast::visit(Visitor{*this}, st);
}

// C99 6.8.4.2: the controlling expression is promoted and every case constant converted to
// its type; the labels must be distinct and there is at most one default.
const Stmt* Resolver::switch_statement(const ast::Switch& s) {
    const RExpr v = expr(s.value);
    if (!v.type.is_scalar() || !is_integer(v.type.elem))
        throw_error(v.range, "statement requires expression of integer type ('" + type_name(v.type) + "' invalid)");
    if (s.body.get().which() != 2)
        throw_error(range_of(s.body), "a switch body that is not a block is not supported by glim",
                    "put the switch's statements in braces");
    const ast::Block& b = ast::unwrap(boost::get<x3::forward_ast<ast::Block>>(s.body.get()));
    const ScalarKind k = promote(v.type.elem);
    auto* n = make<Switch>(s.range);
    n->value = convert(v, k);
    n->rep = rep_of(k);
    scopes_.emplace_back();
    ++switch_depth_;
    for (std::size_t i = 0; i < b.statements.size(); ++i) {
        const ast::Statement& st = b.statements[i];
        const auto index = static_cast<std::uint32_t>(i);
        try {
            if (st.get().which() == 12) {
                const auto& c = boost::get<ast::Case>(st.get());
                const Value value = case_value(c, k);
                for (const Switch::Label& other : n->cases)
                    if (same_integer(other.value, value, n->rep))
                        throw_error(range_of(c.value), "duplicate case value '" + value_text(value, k) + "'");
                n->cases.push_back({value, index});
                n->body.push_back(make<Nop>(c.range));
                continue;
            }
            if (st.get().which() == 13) {
                const auto& d = boost::get<ast::Default>(st.get());
                if (n->default_index != Switch::none)
                    throw_error(d.range, "multiple default labels in one switch");
                n->default_index = index;
                n->body.push_back(make<Nop>(d.range));
                continue;
            }
        } catch (const RuntimeError& e) {
            report(e);
            n->body.push_back(make<Nop>(range_of(st)));
            continue;
        }
        n->body.push_back(guarded(st));
    }
    --switch_depth_;
    scopes_.pop_back();
    return n;
}

Value Resolver::case_value(const ast::Case& c, ScalarKind k) {
    const RExpr e = expr(c.value);
    if (!e.constant || !e.type.is_scalar() || !is_integer(e.type.elem))
        throw_error(e.range, "expression is not an integer constant expression");
    const auto* folded = dynamic_cast<const Constant*>(convert(e, k));
    if (!folded) throw_error(e.range, "expression is not an integer constant expression");
    return folded->value;
}

const Stmt* Resolver::substatement(const ast::Statement& s) {
    // Each substatement of if/for/while is a block of its own (C99 6.8.4, 6.8.5).
    scopes_.emplace_back();
    const Stmt* r = guarded(s);
    scopes_.pop_back();
    return r;
}

// ---------------------------------------------------------------------------------------------
// Expressions

RExpr Resolver::scalar_or_void(const ast::Expression& e) {
    RExpr r = expr(e);
    if (r.cat == Cat::function) throw_error(r.range, "expression result unused");
    return r;
}

RExpr Resolver::expr(const ast::Expression& e) {
    struct Visitor {
        Resolver& r;
        RExpr operator()(const ast::IntLiteral& x) {
            Value v{};
            ScalarKind k = ScalarKind::i32;
            switch (x.type) {
                case ast::IntType::int_: k = ScalarKind::i32; v.i = static_cast<std::int32_t>(x.value); break;
                case ast::IntType::uint_: k = ScalarKind::u32; v.u = static_cast<std::uint32_t>(x.value); break;
                case ast::IntType::long_:
                case ast::IntType::longlong: k = ScalarKind::i64; v.l = static_cast<std::int64_t>(x.value); break;
                case ast::IntType::ulong:
                case ast::IntType::ulonglong: k = ScalarKind::u64; v.ul = x.value; break;
            }
            return r.constant(v, k, x.range);
        }
        RExpr operator()(const ast::FloatLiteral& x) {
            Value v{};
            if (x.is_float) {
                v.f = static_cast<float>(x.value);
                return r.constant(v, ScalarKind::f32, x.range);
            }
            v.d = x.value;
            return r.constant(v, ScalarKind::f64, x.range);
        }
        RExpr operator()(const ast::CharLiteral& x) { return r.constant(make_int(x.value), ScalarKind::i32, x.range); }
        RExpr operator()(const ast::StringLiteral& x) { return r.string_object(&x.value, x.range, true); }
        RExpr operator()(const ast::Identifier& x) { return r.identifier(x); }
        RExpr operator()(const ast::Unary& x) { return r.unary(x); }
        RExpr operator()(const ast::Cast& x) { return r.cast(x); }
        RExpr operator()(const ast::Binary& x) { return r.binary(x); }
        RExpr operator()(const ast::Conditional& x) { return r.conditional(x); }
        RExpr operator()(const ast::Assign& x) { return r.assign(x); }
        RExpr operator()(const ast::Call& x) { return r.call(x); }
        RExpr operator()(const ast::Index& x) { return r.index(x); }
        RExpr operator()(const ast::SizeOf& x) { return r.size_of(x); }
        RExpr operator()(const ast::Member& x) { return r.member(x); }
        RExpr operator()(const ast::VaArg& x) { return r.va_arg(x); }
    };
    RExpr r = ast::visit(Visitor{*this}, e);
    r.range = ast::range_of(e);
    return r;
}

RExpr Resolver::identifier(const ast::Identifier& id) {
    const std::string& name = id.name;
    if (auto d = defines_.find(name); d != defines_.end()) {
        const ast::Define& def = *d->second;
        if (!def.value) throw_error(id.range, "macro '" + name + "' has no value");
        if (auto c = define_constants_.find(name); c != define_constants_.end()) {
            RExpr r = c->second;
            r.range = id.range;
            return r;
        }
        if (active_defines_.count(name)) throw_error(id.range, "macro '" + name + "' refers to itself");
        if (++define_expansions_ > 100'000 || active_defines_.size() >= 64)
            throw_error(id.range, "macro '" + name + "' expands too deeply or too often");
        // A named constant is evaluated where it is used, as C's macro expansion would.
        active_defines_.insert(name);
        RExpr r;
        try {
            r = expr(*def.value);
        } catch (...) {
            active_defines_.erase(name);
            throw;
        }
        active_defines_.erase(name);
        if (r.constant) define_constants_[name] = r;
        return r;
    }
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s) {
        auto it = s->find(name);
        if (it == s->end()) continue;
        const Symbol& sym = it->second;
        if (sym.poisoned) throw_error(id.range, "");
        if (sym.kind == SymbolKind::constant) return constant(sym.value, ScalarKind::i32, id.range);
        if (sym.kind == SymbolKind::type)
            throw_error(id.range, "unexpected type name '" + name + "': expected an expression");
        RExpr r;
        r.type = sym.type;
        r.range = id.range;
        if (sym.type.is_array() || sym.type.is_record()) {
            const std::uint32_t len = static_cast<std::uint32_t>(sym.type.cell_count());
            if (sym.global) {
                auto* n = make<GlobalArray>(id.range);
                n->addr = sym.slot;
                n->len = len;
                r.node = n;
            } else {
                auto* n = make<LocalArray>(id.range);
                n->slot = sym.slot;
                n->len = len;
                r.node = n;
            }
            r.cat = Cat::region;
            return r;
        }
        if (sym.global) {
            auto* n = make<GlobalVar>(id.range);
            n->addr = sym.slot;
            n->name = sym.name;
            r.node = n;
        } else {
            auto* n = make<LocalVar>(id.range);
            n->slot = sym.slot;
            n->name = sym.name;
            r.node = n;
        }
        r.cat = Cat::lvalue;
        return r;
    }
    if (auto f = function_index_.find(name); f != function_index_.end()) {
        RExpr r;
        r.cat = Cat::function;
        r.type = Type::opaque(Type::Shape::function);
        r.function = f->second;
        r.range = id.range;
        return r;
    }
    if (auto c = find_constant(name)) return constant(c->value, c->kind, id.range);
    if (find_builtin(name))
        throw_error(id.range, "builtin function '" + name + "' can only be called");
    undeclared(name, id.range);
}

RExpr Resolver::unary(const ast::Unary& u) {
    using ast::UnaryOp;
    switch (u.op) {
        case UnaryOp::negate:
        case UnaryOp::plus:
        case UnaryOp::bit_not: {
            RExpr a = expr(u.operand);
            if (!a.type.is_scalar() || (u.op == UnaryOp::bit_not && !is_integer(a.type.elem)))
                throw_error(u.range, std::string("invalid argument type '") + type_name(a.type) +
                                         "' to unary expression '" + ast::unary_op_spelling(u.op) + "'");
            const ScalarKind k = promote(a.type.elem);
            RExpr r;
            r.type = Type::scalar(k);
            r.range = u.range;
            r.constant = a.constant;
            const Expr* operand = convert(a, k);
            if (u.op == UnaryOp::plus) {
                r.node = operand;
                return r;
            }
            auto* n = make<UnaryNode>(u.range);
            n->operand = operand;
            n->fn = u.op == UnaryOp::negate ? negate_fn(rep_of(k)) : bit_not_fn(rep_of(k));
            r.node = a.constant ? fold(n) : n;
            return r;
        }
        case UnaryOp::logical_not: {
            RExpr a = expr(u.operand);
            auto* n = make<LogicalNot>(u.range);
            n->operand = truth(a);
            RExpr r;
            r.type = Type::scalar(ScalarKind::i32);
            r.range = u.range;
            r.constant = a.constant;
            r.node = a.constant ? fold(n) : n;
            return r;
        }
        case UnaryOp::pre_inc:
        case UnaryOp::pre_dec:
        case UnaryOp::post_inc:
        case UnaryOp::post_dec: {
            RExpr a = expr(u.operand);
            const char* sp = ast::unary_op_spelling(u.op);
            if (a.cat == Cat::lvalue && a.type.is_pointer()) {
                if (u.op == UnaryOp::pre_dec || u.op == UnaryOp::post_dec)
                    throw_error(u.range, std::string("moving a pointer backwards ('") + sp + "') is not supported by glim",
                                "glim pointers cannot move before where they point; keep an index instead");
                auto* n = make<PointerStep>(u.range);
                n->target = static_cast<const LValue*>(a.node);
                n->stride = static_cast<std::uint32_t>(a.type.stride());
                n->yields_old = u.op == UnaryOp::post_inc;
                RExpr r;
                r.node = n;
                r.type = a.type;
                r.type.is_const = false;
                r.range = u.range;
                return r;
            }
            if (a.cat != Cat::lvalue || !a.type.is_scalar())
                throw_error(u.range, std::string("expression is not assignable (operand of '") + sp + "')");
            if (a.type.is_const)
                throw_error(u.range, "cannot modify '" + (static_cast<const LValue*>(a.node)->name
                                                              ? *static_cast<const LValue*>(a.node)->name
                                                              : std::string("element")) +
                                         "' with const-qualified type '" + type_name(a.type) + "'");
            const ScalarKind k = a.type.elem;
            const bool inc = u.op == UnaryOp::pre_inc || u.op == UnaryOp::post_inc;
            const bool post = u.op == UnaryOp::post_inc || u.op == UnaryOp::post_dec;
            if (auto* local = dynamic_cast<const LocalVar*>(a.node); local && k == ScalarKind::i32) {
                auto* n = make<IncLocalInt>(u.range);
                n->target = local;
                n->delta = inc ? 1 : -1;
                n->yields_old = post;
                RExpr r;
                r.node = n;
                r.type = Type::scalar(k);
                r.range = u.range;
                return r;
            }
            const ScalarKind common = usual_arithmetic(k, ScalarKind::i32);
            auto* n = make<CompoundAssign>(u.range);
            n->target = static_cast<const LValue*>(a.node);
            n->value = convert(constant(make_int(1), ScalarKind::i32, u.range), common);
            n->to_common = convert_fn(k, common);
            n->op = binary_fn(inc ? ArithOp::add : ArithOp::sub, rep_of(common));
            n->to_target = convert_fn(common, k);
            n->yields_old = post;
            RExpr r;
            r.node = n;
            r.type = Type::scalar(k);
            r.range = u.range;
            return r;
        }
        case UnaryOp::deref: {
            RExpr a = expr(u.operand);
            if (!a.type.is_indexable())
                throw_error(u.range, "indirection requires a pointer or array operand, not '" + type_name(a.type) + "'");
            RExpr zero = constant(Value{}, ScalarKind::i64, u.range);
            return element(a, zero, u.range);
        }
        case UnaryOp::address_of: {
            RExpr a = expr(u.operand);
            if (a.cat == Cat::function) return a;  // &f is f (C99 6.5.3.2p3 with 6.3.2.1p4)
            if (a.cat == Cat::region && (a.type.is_array() || a.type.is_record()) && a.node) {
                // &array, &m[i]: a pointer to the whole array, at the same cells.
                RExpr r;
                r.type = a.type;
                r.type.shape = Type::Shape::pointer;
                r.range = u.range;
                r.cat = Cat::region;
                r.node = a.node;
                return r;
            }
            if (a.cat != Cat::lvalue || !a.type.is_scalar())
                throw_error(u.range, "cannot take the address of this expression (only of a variable or an element)");
            RExpr r;
            r.type = Type::pointer(a.type.elem, 0, a.type.is_const);
            r.range = u.range;
            r.cat = Cat::region;
            if (auto* el = dynamic_cast<const IndexElement*>(a.node)) {
                // &a[i] points into the array: it may index up to the array's end.
                auto* n = make<AddressOfElement>(u.range);
                n->element = el;
                r.node = n;
            } else {
                auto* n = make<AddressOf>(u.range);
                n->target = static_cast<const LValue*>(a.node);
                if (auto* mem = dynamic_cast<const MemberLValue*>(a.node)) n->len = scalar_run(*mem->record, mem->offset);
                r.node = n;
            }
            return r;
        }
    }
    throw_error(u.range, "unsupported unary operator");
}

RExpr Resolver::element(const RExpr& base, const RExpr& idx, SourceRange where) {
    if (!idx.type.is_scalar() || !is_integer(idx.type.elem))
        throw_error(idx.range, "array subscript is not an integer");
    const Expr* i = convert(idx, ScalarKind::i64);
    const Region* b = as_region(base);
    const std::uint32_t count = base.type.is_array() ? base.type.dims[0] : 0;
    if (const auto* c = dynamic_cast<const Constant*>(i); c && count) {
        // Out of bounds with a constant index: caught before running.
        const std::int64_t k = c->value.l;
        if (k < 0 || static_cast<std::uint64_t>(k) >= count) index_out_of_bounds(idx.range, k, count);
    }
    RExpr r;
    r.range = where;
    r.type = base.type.element();
    if (r.type.record && !r.type.record->complete)
        throw_error(where, "subscript of a pointer to incomplete type '" + type_name(r.type) + "'");
    if (r.type.is_array() || r.type.is_record()) {
        auto* n = make<IndexRow>(where);
        n->base = b;
        n->index = i;
        n->stride = static_cast<std::uint32_t>(r.type.cell_count());
        n->count = count;
        r.node = n;
        r.cat = Cat::region;
        return r;
    }
    auto* n = make<IndexElement>(where);
    n->base = b;
    n->index = i;
    n->count = count;
    r.node = n;
    r.cat = Cat::lvalue;
    return r;
}

// A #define's replacement list with each run of white space as one space (C99 6.10.3p1:
// two lists are identical when their tokens and the presence of white space between them are).
std::string Resolver::replacement_text(const ast::Define& d) const {
    // Everything after the macro's name on its line; comments count as white space.
    const std::string_view text =
        m_.file.text().substr(d.name.range.end, d.range.end > d.name.range.end ? d.range.end - d.name.range.end : 0);
    std::string out;
    auto space = [&] {
        if (!out.empty() && out.back() != ' ') out += ' ';
    };
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
            const std::size_t close = text.find("*/", i + 2);
            i = close == std::string_view::npos ? text.size() : close + 1;
            space();
        } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
            break;
        } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' || c == '\\') {
            space();
        } else {
            out += c;
        }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    if (!out.empty() && out.front() == ' ') out.erase(0, 1);
    return out;
}

// The right operand of a struct assignment or copy: an object of the same struct type.
const Region* Resolver::record_operand(const RExpr& e, const Type& to, const char* context) {
    Type from = e.type, target = to;
    from.is_const = target.is_const = false;
    if (!e.type.is_record() || e.cat != Cat::region || !same_type(from, target))
        throw_error(e.range, std::string(context) + " '" + type_name(to) + "' from incompatible type '" +
                                 type_name(e.type) + "'");
    return static_cast<const Region*>(e.node);
}

RExpr Resolver::member(const ast::Member& m) {
    RExpr base = expr(m.base);
    const Record* rec = nullptr;
    if (m.arrow) {
        if (!(base.type.is_pointer() && base.type.rank == 0 && base.type.record)) {
            std::string hint;
            if (base.type.is_record()) hint = "did you mean to use '.'?";
            throw_error(m.op_range, "member reference type '" + type_name(base.type) + "' is not a pointer to a struct",
                        hint);
        }
        rec = base.type.record;
    } else {
        if (!base.type.is_record()) {
            std::string hint;
            if (base.type.is_pointer() && base.type.rank == 0 && base.type.record) hint = "did you mean to use '->'?";
            throw_error(m.op_range, "member reference base type '" + type_name(base.type) + "' is not a struct", hint);
        }
        rec = base.type.record;
    }
    const std::string rec_name = type_name(Type::of_record(rec));
    if (!rec->complete) throw_error(m.op_range, "incomplete definition of type '" + rec_name + "'");
    const Member* mem = rec->find(m.member.name);
    if (!mem) {
        NearestName nearest(m.member.name);
        for (const Member& other : rec->members) nearest.consider(other.name);
        std::string hint;
        if (auto best = nearest.best()) hint = "did you mean '" + *best + "'?";
        throw_error(m.member.range, "no member named '" + m.member.name + "' in '" + rec_name + "'", hint);
    }
    const Region* b = as_region(base);
    const std::uint32_t need = m.arrow ? rec->cells : 0;
    RExpr r;
    r.range = m.range;
    r.type = mem->type;
    r.type.is_const = r.type.is_const || (m.arrow ? base.type.is_const : base.type.is_const);
    if (mem->type.is_array() || mem->type.is_record()) {
        auto* n = make<MemberRegion>(m.range);
        n->base = b;
        n->offset = mem->cell;
        n->cells = static_cast<std::uint32_t>(mem->type.cell_count());
        n->need = need;
        n->record = rec;
        r.node = n;
        r.cat = Cat::region;
        return r;
    }
    auto* n = make<MemberLValue>(m.range);
    n->base = b;
    n->offset = mem->cell;
    n->need = need;
    n->record = rec;
    n->name = &mem->name;
    r.node = n;
    r.cat = Cat::lvalue;
    return r;
}

RExpr Resolver::index(const ast::Index& ix) {
    RExpr base = expr(ix.base);
    if (base.type.shape == Type::Shape::argv) return argv_element(expr(ix.index), ix.range);
    if (!base.type.is_indexable())
        throw_error(range_of(ix.base), "subscripted value of type '" + type_name(base.type) + "' is not an array or pointer");
    RExpr i = expr(ix.index);
    return element(base, i, ix.range);
}

// argv[0] is a string like a literal (glutCreateWindow(argv[0]) names the window after the
// script); any other index is checked when it runs, since `if (argc > 1) ... argv[1]` is
// valid C that never reads it.
RExpr Resolver::argv_element(const RExpr& idx, SourceRange where) {
    if (!idx.type.is_scalar() || !is_integer(idx.type.elem))
        throw_error(idx.range, "array subscript is not an integer");
    if (out_.argv0.empty()) {
        out_.argv0 = m_.file.name();
        argv0_ = string_object(&out_.argv0, where, false);
    }
    RExpr e = argv0_;
    e.range = where;
    e.type = e.type.decayed();
    const auto* folded = idx.constant ? dynamic_cast<const Constant*>(convert(idx, ScalarKind::i64)) : nullptr;
    if (folded && folded->value.l == 0) return e;
    auto* n = make<ArgvElement>(where);
    n->index = convert(idx, ScalarKind::i64);
    n->argv0 = static_cast<const Region*>(argv0_.node)->region(m_);
    e.node = n;
    e.text = nullptr;
    return e;
}

// A string literal is an array of char in static storage (C99 6.4.5p5), read-only; equal
// literals share one object, as gcc merges them. `text` keeps the characters for the builtins
// that need a string known before the program runs (printf's format).
// gluErrorString returns a pointer to a string of libGLU's: the strings are objects in global
// memory like literals, made once when a program calls it.
void Resolver::prepare_error_strings(SourceRange r) {
    static const std::pair<std::uint32_t, std::string> table[] = {
        {0x0000, "no error"},           {0x0500, "invalid enumerant"},      {0x0501, "invalid value"},
        {0x0502, "invalid operation"},  {0x0503, "stack overflow"},         {0x0504, "stack underflow"},
        {0x0505, "out of memory"},      {0x8031, "table too large"},        {0x0506, "invalid framebuffer operation"},
        {100900, "invalid enumerant"},  {100901, "invalid value"},          {100902, "out of memory"},
        {100903, "incompatible gl version"}, {100904, "invalid operation"},
    };
    for (const auto& [code, text] : table) {
        const RExpr e = string_object(&text, r, true);
        m_.glu_error_strings.push_back({code, static_cast<const Region*>(e.node)->region(m_)});
    }
}

RExpr Resolver::string_object(const std::string* text, SourceRange r, bool readonly) {
    const std::uint64_t cells = text->size() + 1;
    std::uint32_t addr = 0;
    auto known = readonly ? literal_addr_.find(*text) : literal_addr_.end();
    if (known != literal_addr_.end()) {
        addr = known->second;
    } else {
        if (out_.global_cells + cells > options_.max_memory_cells)
            throw_error(r, "out of memory: globals exceed " + std::to_string(options_.max_memory_cells) + " cells");
        addr = out_.global_cells;
        out_.global_cells += static_cast<std::uint32_t>(cells);
        out_.strings.push_back({addr, text, readonly});
        if (readonly) literal_addr_.emplace(*text, addr);
    }
    auto* n = make<GlobalArray>(r);
    n->addr = addr;
    n->len = static_cast<std::uint32_t>(cells);
    RExpr e;
    e.node = n;
    e.cat = Cat::region;
    e.type.shape = Type::Shape::array;
    e.type.elem = ScalarKind::i8;
    e.type.rank = 1;
    e.type.dims[0] = static_cast<std::uint32_t>(cells);
    e.text = text;
    e.range = r;
    return e;
}

RExpr Resolver::cast(const ast::Cast& c) {
    RExpr a = expr(c.operand);
    const ast::TypeName& tn = c.type;
    if (tn.function_pointer) {
        // `(GLvoid (*)())errorCallback`: C programs cast callbacks to the type a GLU prototype
        // names. The function stays what it is; whoever calls it (gluQuadricCallback's GLU)
        // checks it against the type it calls it with, as the C program relies on.
        if (is_null_constant(a)) return a;
        if (a.cat != Cat::function)
            throw_error(c.range, "only a function's name can be cast to a function pointer type in glim",
                        "glim has no function pointer variables yet");
        a.range = c.range;
        return a;
    }
    const BaseType b = base_type(tn.spec, c.range);
    if (tn.pointer_depth == 1 && !b.quadric_object && !b.type.is_void() && !b.type.is_pointer() &&
        b.type.shape != Type::Shape::quadric)
        return pointer_cast(a, pointer_to(b.type), c);
    if (tn.pointer_depth > 0 || b.quadric_object || b.type.is_pointer() || b.type.shape == Type::Shape::quadric)
        throw_error(c.range, "casts to pointer types other than 'T *' for an object type T are not supported");
    if (b.type.is_array()) throw_error(c.range, "cast to array type '" + type_name(b.type) + "'");
    RExpr r;
    r.range = c.range;
    if (b.type.is_void()) {
        // (void)x evaluates x and discards it.
        if (a.cat == Cat::function) throw_error(a.range, "expression result unused");
        r.node = a.node;
        r.type = Type::void_type();
        return r;
    }
    if (!a.type.is_scalar())
        throw_error(c.range, "cannot cast '" + type_name(a.type) + "' to '" + tn.spec.spelling + "'");
    const ScalarKind k = b.type.elem;
    r.type = Type::scalar(k);
    r.constant = a.constant;
    r.node = convert(a, k);
    if (r.node == a.node && a.cat == Cat::lvalue) {
        // A cast is never an lvalue, even when no conversion happens.
        auto* n = make<ConvertNode>(c.range);
        n->operand = a.node;
        n->fn = convert_fn(a.type.elem, k);
        r.node = n;
    }
    return r;
}

// (T *)p: glim's memory holds typed values, so a pointer may be converted only to a pointer to
// objects laid out as the ones it points to: the same type (a cast adding or removing const,
// `(GLuint *)buffer` of a GLuint array), or between char and signed char, which are one type
// here. Anything else would read a float cell as an int, which C defines by bytes and glim
// cannot; it is an error naming both types.
RExpr Resolver::pointer_cast(const RExpr& a, const Type& to, const ast::Cast& c) {
    RExpr r;
    r.range = c.range;
    r.type = to;
    if (is_null_constant(a)) {
        r.node = make<NullPointer>(c.range);
        r.cat = Cat::region;
        r.constant = true;
        return r;
    }
    if (!a.type.is_indexable())
        throw_error(c.range, "cannot cast '" + type_name(a.type) + "' to '" + type_name(to) + "'",
                    "glim converts only pointers (and the null pointer constant 0) to pointer types");
    Type from = a.type.decayed();
    from.is_const = to.is_const;
    if (!same_type(from, to))
        throw_error(c.range, "casting '" + type_name(a.type.decayed()) + "' to '" + type_name(to) + "' is not supported",
                    "glim's memory holds typed values, so a pointer may be cast only to a pointer to the same type "
                    "(const aside); reading the objects as another type has no exact meaning here");
    r.node = as_region(a);
    r.cat = Cat::region;
    return r;
}

RExpr Resolver::arith(ArithOp op, const RExpr& l, const RExpr& r, SourceRange where, SourceRange op_range,
                      const char* spelling) {
    // Pointer arithmetic: array/pointer +- integer, integer + array/pointer.
    auto is_int = [](const RExpr& e) { return e.type.is_scalar() && is_integer(e.type.elem); };
    const bool ptr_left = l.type.is_indexable() && is_int(r) && (op == ArithOp::add || op == ArithOp::sub);
    const bool ptr_right = r.type.is_indexable() && is_int(l) && op == ArithOp::add;
    if (ptr_left || ptr_right) {
        const RExpr& p = ptr_left ? l : r;
        const RExpr& k = ptr_left ? r : l;
        auto* n = make<PointerOffset>(where);
        n->base = as_region(p);
        n->offset = convert(k, ScalarKind::i64);
        n->stride = static_cast<std::uint32_t>(p.type.stride());
        n->subtract = op == ArithOp::sub;
        RExpr out;
        out.node = n;
        out.cat = Cat::region;
        out.type = p.type.decayed();
        out.range = where;
        return out;
    }
    const bool comparison = op == ArithOp::lt || op == ArithOp::gt || op == ArithOp::le || op == ArithOp::ge ||
                            op == ArithOp::eq || op == ArithOp::ne;
    const bool equality = op == ArithOp::eq || op == ArithOp::ne;
    if ((l.type.is_indexable() || r.type.is_indexable()) && (comparison || op == ArithOp::sub)) {
        // Pointers of one type (qualifiers aside) compare and subtract; a pointer compares
        // equal or unequal to the null pointer constant.
        Type a = l.type.decayed(), b = r.type.decayed();
        a.is_const = b.is_const = false;
        const bool l_null = !l.type.is_indexable() && is_null_constant(l);
        const bool r_null = !r.type.is_indexable() && is_null_constant(r);
        const bool same = l.type.is_indexable() && r.type.is_indexable() && same_type(a, b);
        if (same || (equality && (l_null || r_null))) {
            const Region* lr = l_null ? make<NullPointer>(l.range) : as_region(l);
            const Region* rr = r_null ? make<NullPointer>(r.range) : as_region(r);
            RExpr out;
            out.range = where;
            if (op == ArithOp::sub) {
                auto* n = make<PointerDiff>(where);
                n->lhs = lr;
                n->rhs = rr;
                n->stride = static_cast<std::uint32_t>(std::max<std::uint64_t>(1, l.type.stride()));
                out.node = n;
                out.type = Type::scalar(ScalarKind::i64);  // ptrdiff_t
                return out;
            }
            auto* n = make<PointerCompare>(where);
            n->lhs = lr;
            n->rhs = rr;
            n->op = op;
            out.node = n;
            out.type = Type::scalar(ScalarKind::i32);
            return out;
        }
        if (l.type.is_indexable() && r.type.is_indexable())
            throw_error(op_range, "comparison of distinct pointer types ('" + type_name(a) + "' and '" + type_name(b) + "')");
    }
    if (!l.type.is_scalar() || !r.type.is_scalar())
        throw_error(op_range, "invalid operands to binary expression ('" + type_name(l.type) + "' and '" +
                                  type_name(r.type) + "')");
    const bool integer_only = op == ArithOp::mod || op == ArithOp::shl || op == ArithOp::shr ||
                              op == ArithOp::bit_and || op == ArithOp::bit_or || op == ArithOp::bit_xor;
    if (integer_only && (!is_integer(l.type.elem) || !is_integer(r.type.elem)))
        throw_error(op_range, std::string("invalid operands to binary expression '") + spelling + "' ('" +
                                  type_name(l.type) + "' and '" + type_name(r.type) + "'): integers required");
    const Expr* n = nullptr;
    RExpr out;
    out.range = where;
    out.constant = l.constant && r.constant;
    if (op == ArithOp::shl || op == ArithOp::shr) {
        // The count is converted on its own (C99 6.5.7); as a long, a huge unsigned
        // count stays out of range instead of wrapping into range.
        const ScalarKind k = promote(l.type.elem);
        const Expr* count = convert(r, ScalarKind::i64);
        n = make_binary(arena_, op, rep_of(k), convert(l, k), count, where);
        out.type = Type::scalar(k);
    } else {
        const ScalarKind k = usual_arithmetic(l.type.elem, r.type.elem);
        n = make_binary(arena_, op, rep_of(k), convert(l, k), convert(r, k), where);
        out.type = Type::scalar(comparison ? ScalarKind::i32 : k);
    }
    out.node = out.constant ? fold(n) : n;
    return out;
}

ArithOp arith_op_of(ast::BinaryOp op) {
    using ast::BinaryOp;
    switch (op) {
        case BinaryOp::mul: return ArithOp::mul;
        case BinaryOp::div: return ArithOp::div;
        case BinaryOp::mod: return ArithOp::mod;
        case BinaryOp::add: return ArithOp::add;
        case BinaryOp::sub: return ArithOp::sub;
        case BinaryOp::shl: return ArithOp::shl;
        case BinaryOp::shr: return ArithOp::shr;
        case BinaryOp::less: return ArithOp::lt;
        case BinaryOp::greater: return ArithOp::gt;
        case BinaryOp::less_equal: return ArithOp::le;
        case BinaryOp::greater_equal: return ArithOp::ge;
        case BinaryOp::equal: return ArithOp::eq;
        case BinaryOp::not_equal: return ArithOp::ne;
        case BinaryOp::bit_and: return ArithOp::bit_and;
        case BinaryOp::bit_xor: return ArithOp::bit_xor;
        case BinaryOp::bit_or: return ArithOp::bit_or;
        default: return ArithOp::add;
    }
}

RExpr Resolver::binary(const ast::Binary& b) {
    using ast::BinaryOp;
    if (b.op == BinaryOp::logical_and || b.op == BinaryOp::logical_or) {
        RExpr l = expr(b.lhs), r = expr(b.rhs);
        const Expr* lt = truth(l);
        const Expr* rt = truth(r);
        RExpr out;
        out.type = Type::scalar(ScalarKind::i32);
        out.range = b.range;
        out.constant = l.constant && r.constant;
        if (b.op == BinaryOp::logical_and) {
            auto* n = make<LogicalAnd>(b.range);
            n->lhs = lt;
            n->rhs = rt;
            out.node = out.constant ? fold(n) : n;
        } else {
            auto* n = make<LogicalOr>(b.range);
            n->lhs = lt;
            n->rhs = rt;
            out.node = out.constant ? fold(n) : n;
        }
        return out;
    }
    if (b.op == BinaryOp::comma) {
        RExpr l = scalar_or_void(b.lhs), r = scalar_or_void(b.rhs);
        if (!r.type.is_scalar() && !r.type.is_void() && !r.type.is_pointer())
            throw_error(r.range, "the right operand of ',' must be a number or a pointer here");
        auto* n = make<Comma>(b.range);
        n->lhs = l.node;
        n->rhs = r.node;
        RExpr out;
        out.node = n;
        out.type = r.type;
        out.range = b.range;
        return out;
    }
    RExpr l = expr(b.lhs), r = expr(b.rhs);
    return arith(arith_op_of(b.op), l, r, b.range, b.op_range, ast::binary_op_spelling(b.op));
}

RExpr Resolver::conditional(const ast::Conditional& c) {
    RExpr cond = expr(c.cond);
    RExpr a = expr(c.then_expr), b = expr(c.else_expr);
    auto* n = make<Conditional>(c.range);
    n->cond = truth(cond);
    RExpr out;
    out.range = c.range;
    if (a.type.is_scalar() && b.type.is_scalar()) {
        const ScalarKind k = usual_arithmetic(a.type.elem, b.type.elem);
        n->then_expr = convert(a, k);
        n->else_expr = convert(b, k);
        out.type = Type::scalar(k);
        out.constant = cond.constant && a.constant && b.constant;
        out.node = out.constant ? fold(n) : n;
        return out;
    }
    if (a.type.is_indexable() && b.type.is_indexable()) {
        // Both decay to pointers (C99 6.5.15p6): of the same type, or one more qualified.
        Type ta = a.type.decayed(), tb = b.type.decayed();
        const bool is_const = ta.is_const || tb.is_const;
        ta.is_const = tb.is_const = is_const;
        if (!same_type(ta, tb))
            throw_error(c.range, "pointer type mismatch ('" + type_name(a.type.decayed()) + "' and '" + type_name(b.type.decayed()) + "')");
        auto* rn = make<ConditionalRegion>(c.range);
        rn->cond = n->cond;
        rn->then_region = as_region(a);
        rn->else_region = as_region(b);
        out.node = rn;
        out.cat = Cat::region;
        out.type = ta;
        return out;
    }
    if (a.type.is_void() && b.type.is_void()) {
        n->then_expr = a.node;
        n->else_expr = b.node;
        out.node = n;
        out.type = Type::void_type();
        return out;
    }
    throw_error(c.range, "incompatible operand types ('" + type_name(a.type) + "' and '" + type_name(b.type) + "')");
}

RExpr Resolver::assign(const ast::Assign& a) {
    RExpr lhs = expr(a.lhs);
    if (lhs.type.is_array()) throw_error(a.op_range, "array type '" + type_name(lhs.type) + "' is not assignable");
    if (lhs.type.is_record() && lhs.cat == Cat::region) {
        if (a.op != ast::AssignOp::assign)
            throw_error(a.op_range, std::string("invalid operands to '") + ast::assign_op_spelling(a.op) + "' ('" +
                                        type_name(lhs.type) + "')");
        if (lhs.type.is_const)
            throw_error(range_of(a.lhs), "cannot assign to an object of const-qualified type '" + type_name(lhs.type) + "'");
        RExpr rhs = expr(a.rhs);
        auto* n = make<AssignRecord>(a.range);
        n->target = static_cast<const Region*>(lhs.node);
        n->value = record_operand(rhs, lhs.type, "assigning to");
        n->cells = static_cast<std::uint32_t>(lhs.type.cell_count());
        n->pointer_cells = &lhs.type.record->pointer_cells;
        RExpr out;
        out.node = n;
        out.type = Type::void_type();  // glim does not chain struct assignments
        out.range = a.range;
        return out;
    }
    if (lhs.cat != Cat::lvalue) throw_error(range_of(a.lhs), "expression is not assignable");
    const auto* target = static_cast<const LValue*>(lhs.node);
    if (lhs.type.is_const && (lhs.type.is_scalar())) {
        if (target->name)
            throw_error(range_of(a.lhs), "cannot assign to variable '" + *target->name + "' with const-qualified type '" +
                                             type_name(lhs.type) + "'");
        throw_error(range_of(a.lhs), "cannot assign to an element of a const array");
    }
    RExpr rhs = expr(a.rhs);
    RExpr out;
    out.range = a.range;
    out.type = lhs.type;
    out.type.is_const = false;
    if (a.op == ast::AssignOp::assign) {
        if (lhs.type.is_pointer()) {
            auto* n = make<AssignPointer>(a.range);
            n->target = target;
            n->value = static_cast<const Region*>(convert_for(rhs, lhs.type, "assigning to", a.range));
            out.node = n;
            return out;
        }
        auto* n = make<Assign>(a.range);
        n->target = target;
        n->value = convert_for(rhs, lhs.type, "assigning to", a.range);
        out.node = n;
        return out;
    }
    const ast::BinaryOp bop = *ast::compound_binary_op(a.op);
    const ArithOp op = arith_op_of(bop);
    if (lhs.type.is_pointer() && (op == ArithOp::add || op == ArithOp::sub) && rhs.type.is_scalar() &&
        is_integer(rhs.type.elem)) {
        // p += k is p = p + k: forward only, within what p reaches.
        auto* step = make<PointerOffset>(a.range);
        step->base = as_region(lhs);
        step->offset = convert(rhs, ScalarKind::i64);
        step->stride = static_cast<std::uint32_t>(lhs.type.stride());
        step->subtract = op == ArithOp::sub;
        auto* n = make<AssignPointer>(a.range);
        n->target = target;
        n->value = step;
        out.node = n;
        return out;
    }
    if (!lhs.type.is_scalar() || !rhs.type.is_scalar())
        throw_error(a.op_range, std::string("invalid operands to '") + ast::assign_op_spelling(a.op) + "' ('" +
                                    type_name(lhs.type) + "' and '" + type_name(rhs.type) + "')");
    const bool integer_only = op == ArithOp::mod || op == ArithOp::shl || op == ArithOp::shr ||
                              op == ArithOp::bit_and || op == ArithOp::bit_or || op == ArithOp::bit_xor;
    if (integer_only && (!is_integer(lhs.type.elem) || !is_integer(rhs.type.elem)))
        throw_error(a.op_range, std::string("invalid operands to '") + ast::assign_op_spelling(a.op) + "' ('" +
                                    type_name(lhs.type) + "' and '" + type_name(rhs.type) + "'): integers required");
    const ScalarKind k = lhs.type.elem;
    auto* n = make<CompoundAssign>(a.range);
    n->target = target;
    ScalarKind common;
    if (op == ArithOp::shl || op == ArithOp::shr) {
        common = promote(k);
        n->value = convert(rhs, ScalarKind::i64);
    } else {
        common = usual_arithmetic(k, rhs.type.elem);
        n->value = convert(rhs, common);
    }
    n->to_common = convert_fn(k, common);
    n->op = binary_fn(op, rep_of(common));
    n->to_target = convert_fn(common, k);
    out.node = n;
    return out;
}

RExpr Resolver::size_of(const ast::SizeOf& s) {
    std::uint64_t size = 0;
    if (s.type) {
        const ast::TypeName& tn = *s.type;
        const BaseType b = base_type(tn.spec, s.range);
        if (tn.pointer_depth > 0 || b.type.is_pointer() || b.type.shape == Type::Shape::quadric) size = 8;
        else if (b.type.is_void() || b.quadric_object)
            throw_error(s.range, "invalid application of 'sizeof' to an incomplete type");
        else if (b.type.record && !b.type.record->complete)
            throw_error(s.range, "invalid application of 'sizeof' to an incomplete type '" + type_name(b.type) + "'");
        else size = byte_size(b.type);
    } else {
        // The operand is resolved for its type only; it is never evaluated.
        RExpr e = expr(*s.operand);
        if (e.type.is_scalar() || e.type.is_array() || e.type.is_record()) size = byte_size(e.type);
        else if (e.type.is_pointer() || e.type.shape == Type::Shape::quadric || e.type.shape == Type::Shape::argv) size = 8;
        else throw_error(s.range, "invalid application of 'sizeof' to '" + type_name(e.type) + "'");
    }
    Value v{};
    v.ul = size;
    return constant(v, ScalarKind::u64, s.range);
}

RExpr Resolver::call(const ast::Call& c) {
    const std::string& name = c.callee.name;
    if (name == "va_start" || name == "va_end" || name == "va_copy") return stdarg_call(c);
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
        if (s->count(name)) throw_error(c.callee.range, "called object '" + name + "' is not a function");
    if (defines_.count(name)) throw_error(c.callee.range, "'" + name + "' is a #define constant, not a function");
    if (auto f = function_index_.find(name); f != function_index_.end()) {
        const Function& fn = *out_.functions[f->second];
        if (fn.variadic) return variadic_call(c, fn);
        if (c.args.size() != fn.params.size())
            throw_error(c.range, "function '" + name + "' expects " + std::to_string(fn.params.size()) +
                                     (fn.params.size() == 1 ? " argument, got " : " arguments, got ") +
                                     std::to_string(c.args.size()));
        if (!fn.defined) throw_error(c.callee.range, "function '" + name + "' is declared but never defined");
        auto* n = make<UserCall>(c.range);
        n->function = &fn;
        for (std::size_t i = 0; i < c.args.size(); ++i) {
            RExpr a = expr(c.args[i]);
            n->args.push_back(convert_for(a, fn.params[i], "passing argument to parameter of type", a.range));
        }
        RExpr r;
        r.node = n;
        r.type = fn.return_type;
        r.range = c.range;
        if (r.type.is_pointer()) {
            auto* v = make<PointerValue>(c.range);
            v->value = n;
            r.node = v;
            r.cat = Cat::region;
        }
        return r;
    }
    if (const BuiltinInfo* b = find_builtin(name)) return builtin_call(c, *b);
    undeclared(name, c.callee.range);
}

// A call of a variadic function: the named parameters as for any call, the rest with C's
// default argument promotions (6.5.2.2p7). glim passes numbers and strings this way.
RExpr Resolver::variadic_call(const ast::Call& c, const Function& fn) {
    const std::string& name = c.callee.name;
    if (c.args.size() < fn.params.size())
        throw_error(c.range, "function '" + name + "' expects at least " + std::to_string(fn.params.size()) +
                                 (fn.params.size() == 1 ? " argument, got " : " arguments, got ") + std::to_string(c.args.size()));
    if (c.args.size() > 16 + fn.params.size() || fn.params.size() > 16)
        throw_error(c.range, "glim passes at most 16 named and 16 variable arguments to a variadic function");
    if (!fn.defined) throw_error(c.callee.range, "function '" + name + "' is declared but never defined");
    auto* n = make<VariadicCall>(c.range);
    n->function = &fn;
    for (std::size_t i = 0; i < c.args.size(); ++i) {
        RExpr a = expr(c.args[i]);
        if (i < fn.params.size()) {
            n->args.push_back(convert_for(a, fn.params[i], "passing argument to parameter of type", a.range));
            continue;
        }
        if (is_string_type(a.type)) {
            n->extra.push_back(as_region(a));
            n->extra_kinds.push_back(ScalarKind::i8);  // no promoted number has kind char: it marks strings
            continue;
        }
        if (!a.type.is_scalar())
            throw_error(a.range, "passing '" + type_name(a.type) + "' as a variable argument is not supported by glim",
                        "glim passes numbers and strings to '...'");
        const ScalarKind k = a.type.elem == ScalarKind::f32 ? ScalarKind::f64 : promote(a.type.elem);
        n->extra.push_back(convert(a, k));
        n->extra_kinds.push_back(k);
    }
    RExpr r;
    r.node = n;
    r.type = fn.return_type;
    r.range = c.range;
    if (r.type.is_pointer()) {
        auto* v = make<PointerValue>(c.range);
        v->value = n;
        r.node = v;
        r.cat = Cat::region;
    }
    return r;
}

const LValue* Resolver::va_list_operand(const ast::Expression& e, const char* what) {
    RExpr r = expr(e);
    if (r.cat != Cat::lvalue || r.type.shape != Type::Shape::valist)
        throw_error(r.range, std::string(what) + " expects a va_list variable, not '" + type_name(r.type) + "'");
    return static_cast<const LValue*>(r.node);
}

// va_start, va_end and va_copy are <stdarg.h>'s macros; glim knows them by name.
RExpr Resolver::stdarg_call(const ast::Call& c) {
    const std::string& name = c.callee.name;
    const std::size_t want = name == "va_end" ? 1 : 2;
    if (c.args.size() != want)
        throw_error(c.range, name + " expects " + std::to_string(want) + (want == 1 ? " argument" : " arguments") + ", got " +
                                 std::to_string(c.args.size()));
    RExpr r;
    r.type = Type::void_type();
    r.range = c.range;
    if (name == "va_start") {
        if (!function_ || !function_->variadic)
            throw_error(c.callee.range, "va_start used in a function that is not variadic",
                        "declare the function with '...' after its last parameter");
        auto* n = make<VaStart>(c.range);
        n->list = va_list_operand(c.args[0], "va_start");
        const auto* id = ast::get_if<ast::Identifier>(c.args[1]);
        const Symbol* sym = id ? lookup(id->name) : nullptr;
        if (!sym || sym->global || sym->kind != SymbolKind::object || function_->params.empty() ||
            sym->slot != function_->params.size() - 1)
            throw_error(ast::range_of(c.args[1]), "the second argument of va_start must be the function's last named parameter");
        r.node = n;
        return r;
    }
    if (name == "va_end") {
        auto* n = make<VaEnd>(c.range);
        n->list = va_list_operand(c.args[0], "va_end");
        r.node = n;
        return r;
    }
    auto* n = make<Assign>(c.range);  // va_copy(dst, src): dst reads from where src is
    n->target = va_list_operand(c.args[0], "va_copy");
    n->value = va_list_operand(c.args[1], "va_copy");
    r.node = n;
    return r;
}

// va_arg(ap, T) for the promoted types a variable argument can have: int, unsigned, long,
// unsigned long, double, and char pointers (strings).
RExpr Resolver::va_arg(const ast::VaArg& v) {
    auto* n = make<VaArgRead>(v.range);
    n->list = va_list_operand(v.list, "va_arg");
    const BaseType b = base_type(v.type.spec, v.range);
    n->type_spelling = v.type.spec.spelling.c_str();
    RExpr r;
    r.range = v.range;
    r.node = n;
    if (v.type.pointer_depth == 1 && !v.type.function_pointer && b.type.is_scalar() &&
        (b.type.elem == ScalarKind::i8 || b.type.elem == ScalarKind::u8)) {
        n->kind = ScalarKind::i8;
        auto* p = make<PointerValue>(v.range);
        p->value = n;
        r.node = p;
        r.cat = Cat::region;
        r.type = Type::pointer(b.type.elem, 0, b.type.is_const);
        return r;
    }
    if (v.type.pointer_depth != 0 || v.type.function_pointer || !b.type.is_scalar())
        throw_error(v.range, "va_arg of type '" + v.type.spec.spelling + std::string(v.type.pointer_depth, '*') +
                                 "' is not supported by glim", "glim passes numbers and strings to '...'");
    const ScalarKind k = b.type.elem;
    if (k == ScalarKind::f32 || promote(k) != k)
        throw_error(v.range, "va_arg(..., " + v.type.spec.spelling + ") is undefined in C: the argument was promoted to '" +
                                 scalar_name(k == ScalarKind::f32 ? ScalarKind::f64 : promote(k)) + "'",
                    std::string("read it as ") + (k == ScalarKind::f32 ? "double" : "int") + " and convert");
    n->kind = k;
    r.type = Type::scalar(k);
    return r;
}

bool Resolver::is_null_constant(const RExpr& e) {
    if (!e.constant || !e.type.is_scalar() || !is_integer(e.type.elem)) return false;
    const auto* v = dynamic_cast<const Constant*>(fold(convert(e, ScalarKind::i64)));
    return v && v->value.l == 0;
}

RExpr Resolver::stream(const ast::Expression& e, const BuiltinInfo& b) {
    // stdio's streams are not objects in glim: the names stdout and stderr stand for them.
    if (e.get().which() == 4) {
        const auto& id = boost::get<ast::Identifier>(e.get());
        if (id.name == "stdout" || id.name == "stderr")
            return constant(make_int(id.name == "stdout" ? 1 : 2), ScalarKind::i32, id.range);
        if (id.name == "stdin")
            throw_error(id.range, std::string(b.name) + " writes only to stdout or stderr in glim (there is no stdin)",
                        builtin_prototype(b));
    }
    const RExpr a = expr(e);
    throw_error(a.range, std::string(b.name) + " writes only to stdout or stderr in glim", builtin_prototype(b));
}

RExpr Resolver::builtin_call(const ast::Call& c, const BuiltinInfo& b) {
    const std::string_view params = b.params;
    const bool variadic = !params.empty() && params.back() == '.';
    const std::size_t fixed = variadic ? params.size() - 1 : params.size();
    if (c.args.size() < fixed || (!variadic && c.args.size() > fixed)) {
        std::string expected = std::to_string(fixed) + (variadic ? " or more" : "");
        throw_error(c.range, std::string(b.name) + " expects " + expected +
                                 (fixed == 1 && !variadic ? " argument, got " : " arguments, got ") +
                                 std::to_string(c.args.size()),
                    builtin_prototype(b));
    }
    if (c.args.size() > 16) throw_error(c.range, std::string(b.name) + " takes at most 16 arguments in glim");
    if (std::string_view(b.name) == "gluErrorString" && m_.glu_error_strings.empty()) prepare_error_strings(c.range);
    auto* n = make<BuiltinCall>(c.range);
    n->fn = b.fn;
    n->name = b.name;
    n->loc = m_.file.loc_of(c.range.begin);
    std::vector<RExpr> args;
    for (std::size_t i = 0; i < c.args.size(); ++i) {
        const char p = i < fixed ? params[i] : '.';
        RExpr a = p == 'S' ? stream(c.args[i], b) : expr(c.args[i]);
        auto mismatch = [&]() {
            throw_error(a.range, "passing '" + type_name(a.type) + "' to parameter " + std::to_string(i + 1) +
                                     " of type '" + builtin_param_type(p) + "' of " + b.name,
                        builtin_prototype(b));
        };
        const Expr* node = nullptr;
        ScalarKind kind = a.type.elem;
        switch (p) {
            case 'f': case 'd': case 'i': case 'l': case 'u': case 'e': case 'b': {
                if (!a.type.is_scalar()) mismatch();
                Type t = builtin_param_as_type(p);
                node = convert(a, t.elem);
                kind = t.elem;
                break;
            }
            case 'V': {
                // const GLvoid *: any array of scalars, read by the builtin by its element kind;
                // NULL passes the null pointer (len 0: glTexImage's "no image").
                if (!a.type.is_indexable() && is_null_constant(a)) {
                    node = make<NullPointer>(a.range);
                    kind = ScalarKind::u8;
                    break;
                }
                if (!a.type.is_indexable()) mismatch();
                if (a.type.record) {
                    // Only memset and memcpy read a struct's bytes; GL reads arrays of scalars.
                    if (!std::string_view(b.name).starts_with("mem"))
                        throw_error(a.range, std::string(b.name) + " reads argument " + std::to_string(i + 1) +
                                                 " by its bytes, and glim passes only arrays of scalars there",
                                    "put the values in an array of GLfloat (or another scalar type)");
                    n->records.resize(c.args.size(), nullptr);
                    n->records[i] = a.type.record;
                }
                node = as_region(a);
                break;
            }
            case 'F': case 'D': case 'I': case 'B': case 'G': case 'W': case 'H': case 'K': {
                Type t = builtin_param_as_type(p);
                // Rows of 2-D arrays and pointers to rows pass their scalars in order, as in C
                // after a cast; glim accepts them only where the element type matches.
                // Arrays of any rank and pointers to arrays pass their scalars in order: C's
                // layout is flat, and GL reads `&ctrl[0][0][0]` or `image` as one run of values.
                const Type& at = a.type;
                if (!at.is_indexable() || at.record || at.elem != t.elem) mismatch();
                if (at.is_const && !t.is_const) mismatch();
                node = as_region(a);
                break;
            }
            case 's':
                if (!is_string_type(a.type)) mismatch();
                n->texts.resize(c.args.size(), nullptr);
                n->texts[i] = a.text;  // null: read from memory when the call runs
                node = as_region(a);
                break;
            case 'c':
                // char *: a buffer the builtin writes; a string literal is read-only.
                if (!is_string_type(a.type)) mismatch();
                if (a.type.is_const)
                    throw_error(a.range, std::string(b.name) + " writes to argument " + std::to_string(i + 1) +
                                             ", which is const", builtin_prototype(b));
                node = as_region(a);
                break;
            case 'P':
                // void *: any object the builtin writes (memset, memcpy).
                if (!a.type.is_indexable()) mismatch();
                if (a.type.is_const)
                    throw_error(a.range, std::string(b.name) + " writes to argument " + std::to_string(i + 1) +
                                             ", which is const", builtin_prototype(b));
                if (a.type.record) {
                    n->records.resize(c.args.size(), nullptr);
                    n->records[i] = a.type.record;
                }
                node = as_region(a);
                break;
            case 'z': {
                if (!a.type.is_scalar()) mismatch();
                node = convert(a, ScalarKind::u64);
                kind = ScalarKind::u64;
                break;
            }
            case 'A':
                if (a.type.shape != Type::Shape::valist) mismatch();
                node = a.node;
                break;
            case 'T':
                if (!is_null_constant(a))
                    throw_error(a.range, std::string(b.name) + " accepts only NULL for parameter " + std::to_string(i + 1) +
                                             " in glim", builtin_prototype(b));
                node = make<Constant>(a.range);
                break;
            case 'q':
                if (a.type.shape != Type::Shape::quadric) mismatch();
                node = a.node;
                break;
            case 'v':
                if (a.type.shape != Type::Shape::argv) mismatch();
                node = a.node;
                break;
            case 'S':
                node = a.node;
                kind = ScalarKind::i32;
                break;
            case 'n':
                // strtol's and strtod's char **endptr: glim has no char * objects yet, so only NULL.
                if (!is_null_constant(a))
                    throw_error(a.range, std::string(b.name) + " accepts only NULL for parameter " +
                                             std::to_string(i + 1) + " in glim (there are no char * variables yet)",
                                builtin_prototype(b));
                node = make<Constant>(a.range);
                break;
            case '.': {
                if (is_string_type(a.type)) {
                    // A string: a pointer to its first character.
                    n->texts.resize(c.args.size(), nullptr);
                    n->texts[i] = a.text;
                    node = as_region(a);
                    kind = ScalarKind::i8;  // no promoted argument has kind char: it marks strings
                    break;
                }
                if (!a.type.is_scalar())
                    throw_error(a.range, "passing '" + type_name(a.type) + "' to " + b.name + " is not supported");
                // The default argument promotions (C99 6.5.2.2): float to double, small integers to int.
                kind = a.type.elem == ScalarKind::f32 ? ScalarKind::f64 : promote(a.type.elem);
                node = convert(a, kind);
                break;
            }
            default: {
                const CallbackType* cb = builtin_callback_type(p);
                if (!cb) mismatch();
                node = make<Constant>(a.range);
                if (a.cat != Cat::function) {
                    // NULL unregisters a callback, as GLUT allows; function_arg stays -1.
                    if (!is_null_constant(a))
                        throw_error(a.range, std::string(b.name) + " expects the name of a function",
                                    std::string("a function 'void f(") + cb->params_spelling + ")', or NULL");
                    break;
                }
                const Function& f = *out_.functions[a.function];
                // C's compatible function types: same parameter types (qualifiers aside), void result.
                bool same = f.return_type.is_void() && f.params.size() == cb->params.size();
                for (std::size_t k = 0; same && k < f.params.size(); ++k)
                    same = f.params[k].is_scalar() && f.params[k].elem == cb->params[k];
                if (!same) {
                    std::string declared = type_name(f.return_type) + " " + f.name + "(";
                    for (std::size_t k = 0; k < f.params.size(); ++k)
                        declared += (k ? ", " : "") + type_name(f.params[k]);
                    declared += f.params.empty() ? "void)" : ")";
                    throw_error(a.range, std::string(b.name) + " expects a function 'void " + f.name + "(" +
                                             cb->params_spelling + ")'",
                                "'" + f.name + "' is declared as '" + declared + "'");
                }
                if (!f.defined) throw_error(a.range, "function '" + f.name + "' is declared but never defined");
                n->function_arg = a.function;
                break;
            }
        }
        n->args.push_back(node);
        n->arg_kinds.push_back(kind);
        args.push_back(a);
    }
    if (variadic && fixed >= 1 && params[fixed - 1] == 's') check_printf(*n, c, args, fixed - 1);
    RExpr r;
    r.node = n;
    r.type = builtin_return_type(b.ret);
    r.range = c.range;
    if (r.type.is_pointer()) {
        // strcpy, strchr, ...: a pointer into an argument's object, or null.
        auto* v = make<PointerValue>(c.range);
        v->value = n;
        r.node = v;
        r.cat = Cat::region;
    }
    return r;
}

void Resolver::check_printf(const BuiltinCall& call, const ast::Call& c, const std::vector<RExpr>& args,
                            std::size_t format) {
    const SourceRange fr = args[format].range;
    if (format >= call.texts.size() || !call.texts[format])
        throw_error(fr, std::string("the format of ") + call.name + " must be a string literal in glim",
                    "glim checks the format against the arguments before the program runs");
    const std::string& fmt = *call.texts[format];
    std::size_t next = format + 1;
    for (std::size_t i = 0; i < fmt.size(); ++i) {
        if (fmt[i] != '%') continue;
        ++i;
        if (i < fmt.size() && fmt[i] == '%') continue;
        while (i < fmt.size() && std::strchr("-+ #0", fmt[i])) ++i;
        auto number = [&]() {
            std::size_t start = i;
            while (i < fmt.size() && std::isdigit(static_cast<unsigned char>(fmt[i]))) ++i;
            // C allows any width; glim caps it so one printf cannot allocate gigabytes.
            if (i - start > 4 || (i > start && std::stoi(fmt.substr(start, i - start)) > 4096))
                throw_error(fr, "printf widths and precisions above 4096 are not supported");
        };
        number();
        if (i < fmt.size() && fmt[i] == '.') {
            ++i;
            number();
        }
        if (i < fmt.size() && fmt[i] == '*') throw_error(fr, "'*' widths and precisions are not supported in printf formats");
        int longs = 0;
        while (i < fmt.size() && fmt[i] == 'l') {
            ++longs;
            ++i;
        }
        if (i >= fmt.size()) throw_error(fr, "incomplete conversion specifier at the end of the format string");
        const char conv = fmt[i];
        if (!std::strchr("diuxXocfFeEgGs", conv))
            throw_error(fr, std::string("invalid conversion specifier '") + conv + "'",
                        "glim's printf knows %d %i %u %x %X %o %c %f %e %g %s and %%");
        if (next >= args.size()) throw_error(c.range, std::string("more '%' conversions than data arguments"));
        const ScalarKind k = call.arg_kinds[next];
        const bool is_text = k == ScalarKind::i8;
        const SourceRange ar = args[next].range;
        ++next;
        if (conv == 's') {
            if (!is_text) throw_error(ar, "format specifies type 'char *' but the argument is not a string");
            continue;
        }
        if (is_text) throw_error(ar, std::string("format '%") + conv + "' expects a number, but the argument is a string");
        if (std::strchr("fFeEgG", conv)) {
            if (k != ScalarKind::f64)
                throw_error(ar, std::string("format specifies type 'double' but the argument has type '") +
                                    scalar_name(args[next - 1].type.elem) + "'",
                            "convert it: (double)x, or use %d");
        } else {
            const bool wide = k == ScalarKind::i64 || k == ScalarKind::u64;
            if (!is_integer(k) || (conv == 'c' && longs) || (longs > 0) != wide)
                throw_error(ar, std::string("format specifies type '") + (longs ? "long" : "int") +
                                    "' but the argument has type '" + scalar_name(args[next - 1].type.elem) + "'",
                            is_floating(k) ? "convert it: (int)x, or use %f" : "use %ld for long values");
        }
    }
    if (next < args.size()) throw_error(args[next].range, "data argument not used by format string");
}

// ---------------------------------------------------------------------------------------------
// Functions and the program

void Resolver::resolve_function(const ast::FunctionDef& def) {
    Function& f = *out_.functions[function_index_.at(def.name.name)];
    // Only the accepted definition: a redefinition or a conflicting one was reported.
    if (auto it = definitions_.find(&f); it == definitions_.end() || it->second != &def) return;
    function_ = &f;
    std::uint32_t frame = 0;
    frame_ = &frame;
    loop_depth_ = 0;
    scopes_.emplace_back();
    for (std::size_t i = 0; i < def.params.size(); ++i) {
        const ast::Param& p = def.params[i];
        if (p.ellipsis) break;
        if (p.name.empty()) {
            ++frame;
            continue;
        }
        try {
            check_redefinition(p.name, p.name_range);
        } catch (const RuntimeError& e) {
            report(e);
        }
        scopes_.back()[p.name] = Symbol{false, false, f.params[i], frame++, &p.name};
    }
    // The parameters and the body's outermost declarations share one scope (C99 6.2.1).
    const Stmt* body = block(*def.body, false);
    scopes_.pop_back();
    f.body = body;
    f.frame_size = frame;
    function_ = nullptr;
    frame_ = nullptr;
}

bool Resolver::run(const ast::Program& program) {
    declare_functions(program);
    std::uint32_t script_frame = 0;
    for (const ast::TopLevel& item : program.items) {
        try {
            switch (item.get().which()) {
                case 0: {
                    const auto& def = boost::get<ast::FunctionDef>(item.get());
                    if (def.body && function_index_.count(def.name.name)) resolve_function(def);
                    break;
                }
                case 1: {
                    const auto& d = boost::get<ast::Declaration>(item.get());
                    if (d.type.is_typedef || d.declarators.empty()) break;  // declared with the functions
                    function_ = nullptr;
                    frame_ = &script_frame;
                    // Each global's initializer runs in order with the top-level statements.
                    for (const ast::Declarator& dd : d.declarators) {
                        try {
                            out_.prelude.push_back({declarator(d.type, dd, true), true});
                        } catch (const RuntimeError& e) {
                            report(e);
                            poison(dd.name);
                        }
                    }
                    break;
                }
                case 2: {
                    function_ = nullptr;
                    frame_ = &script_frame;
                    loop_depth_ = 0;
                    out_.has_top_level_statements = true;
                    out_.prelude.push_back({guarded(boost::get<ast::Statement>(item.get())), false});
                    break;
                }
                case 4: break;  // defines were registered with the declarations
                default: break;  // #include and #pragma: GL, GLU, GLUT and math are built in
            }
        } catch (const RuntimeError& e) {
            report(e);
        }
    }
    out_.script_frame_cells = script_frame;
    auto entry = [&](const char* name) -> const Function* {
        auto it = function_index_.find(name);
        if (it == function_index_.end()) return nullptr;
        const Function* f = out_.functions[it->second].get();
        return f->defined ? f : nullptr;
    };
    out_.main = entry("main");
    out_.init = entry("init");
    out_.display = entry("display");
    try {
        if (out_.main) {
            const Function& f = *out_.main;
            const bool no_args = f.params.empty();
            const bool argc_argv = f.params.size() == 2 && f.params[0].is_scalar() && is_integer(f.params[0].elem) &&
                                   f.params[1].shape == Type::Shape::argv;
            if (!no_args && !argc_argv)
                throw_error(f.range, "main must be 'int main(void)' or 'int main(int argc, char **argv)'");
        }
        for (const Function* f : {out_.init, out_.display})
            if (f && !out_.main && (!f->params.empty()))
                throw_error(f->range, "'" + f->name + "' must take no parameters to be an entry point");
    } catch (const RuntimeError& e) {
        report(e);
    }
    return !failed_;
}

}  // namespace

bool resolve_program(const ast::Program& program, const RunOptions& options, Machine& m, DiagnosticSink& sink,
                     ResolvedProgram& out) {
    Resolver r(options, m, sink, out);
    return r.run(program);
}

}  // namespace glim::interp
