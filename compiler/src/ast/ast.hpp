// The abstract syntax tree of a Turbo Pascal 7 program or unit, as the parser builds it and sema
// and the emitter read it. It covers the whole TP7 grammar (objects, units, variant records,
// procedural types, typed constants, asm blocks...) even where sema does not support a construct
// yet, so later work never needs to reshape the tree.
//
// Design:
// - Every node has a NodeKind (node_kinds.def), a SourceLoc (its first token), a module-unique
//   id (dense, from 0; handy for side tables, which sema keeps beside the tree instead of
//   rewriting it) and the comments that precede it in the source.
// - Children are owned through ast::Ptr (a std::unique_ptr whose deleter runs the destructor):
//   the nodes themselves live in their module's Arena (source/arena.hpp), made by ast::New,
//   and the arena frees their memory at once when the module goes. Required children are never null: where the
//   source had an error the parser puts an ErrorExpr / ErrorType / EmptyStmt there (the
//   diagnostic has already been reported). Optional children are null when absent; the
//   comment on each field says which.
// - Names keep their source spelling; Pascal compares them case-insensitively (SameName).
// - The parser does not resolve names: `a.b` may be a field, a unit-qualified name or a method;
//   `T(x)` may be a call or a typecast; `Writeln` alone is a NameExpr. Sema decides.
// - Downcast with ast::As<T>(node) (null if the kind differs) or ast::Cast<T>(node) (asserts).
#pragma once

#include "source/arena.hpp"
#include "source/source_loc.hpp"

#include <cassert>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace roopc::ast {

enum class NodeKind : std::uint8_t {
#define ROOPC_AST_NODE(Kind, Category) Kind,
#include "ast/node_kinds.def"
};

// The spelling of a kind ("AssignStmt").
std::string_view KindName(NodeKind kind);
bool IsDecl(NodeKind kind);
bool IsType(NodeKind kind);
bool IsStmt(NodeKind kind);
bool IsExpr(NodeKind kind);

// Case-insensitive comparison of Pascal identifiers (ASCII letters only, as TP does).
bool SameName(std::string_view a, std::string_view b);

// A comment (or compiler directive) from the source, kept so the emitter can carry it into the
// C++. `text` is the comment's content without its delimiters.
struct Comment {
  enum class Style : std::uint8_t { Brace, ParenStar };
  SourceLoc loc;
  Style style = Style::Brace;
  std::string text;
  bool is_directive = false; // {$...} or (*$...*): text starts with '$'
  // The comment starts on the line where the previous token ends (`x := 1; { note }`): the
  // emitter may put it at the end of the previous line instead of above this node.
  bool same_line = false;
};

// The comments before a node. Most nodes have none, so the list is one pointer (null when
// empty) rather than a std::vector in every node: a third of the bytes of a small node
// (bench/NOTES.md). It reads like a const std::vector<Comment> (and converts to one).
class CommentList {
public:
  using const_iterator = std::vector<Comment>::const_iterator;
  CommentList() = default;
  CommentList(std::vector<Comment> comments) { *this = std::move(comments); }
  CommentList(const CommentList &other)
      : list_(other.list_ ? std::make_unique<std::vector<Comment>>(*other.list_) : nullptr) {}
  CommentList(CommentList &&) noexcept = default;
  CommentList &operator=(const CommentList &other) {
    if (this != &other)
      list_ = other.list_ ? std::make_unique<std::vector<Comment>>(*other.list_) : nullptr;
    return *this;
  }
  CommentList &operator=(CommentList &&) noexcept = default;
  CommentList &operator=(std::vector<Comment> comments) {
    list_ = comments.empty() ? nullptr
                             : std::make_unique<std::vector<Comment>>(std::move(comments));
    return *this;
  }

  const std::vector<Comment> &vec() const { return list_ ? *list_ : Empty(); }
  operator const std::vector<Comment> &() const { return vec(); }
  bool empty() const { return !list_ || list_->empty(); }
  std::size_t size() const { return list_ ? list_->size() : 0; }
  const Comment &operator[](std::size_t i) const { return (*list_)[i]; }
  Comment &operator[](std::size_t i) { return (*list_)[i]; }
  const Comment &front() const { return list_->front(); }
  const Comment &back() const { return list_->back(); }
  const_iterator begin() const { return vec().begin(); }
  const_iterator end() const { return vec().end(); }

  void push_back(Comment c) { own().push_back(std::move(c)); }
  template <class It> void insert(const_iterator pos, It first, It last) {
    if (first == last)
      return;
    const auto at = pos - vec().begin();
    std::vector<Comment> &v = own();
    v.insert(v.begin() + at, first, last);
  }
  void clear() { list_.reset(); }

private:
  static const std::vector<Comment> &Empty() {
    static const std::vector<Comment> kEmpty;
    return kEmpty;
  }
  std::vector<Comment> &own() {
    if (!list_)
      list_ = std::make_unique<std::vector<Comment>>();
    return *list_;
  }
  std::unique_ptr<std::vector<Comment>> list_;
};

// An identifier occurrence: spelling as written and where.
struct Ident {
  std::string name;
  SourceLoc loc;
  bool empty() const { return name.empty(); }
};

struct Node {
  Node(NodeKind kind, SourceLoc loc) : kind(kind), loc(loc) {}
  Node(const Node &) = delete;
  Node &operator=(const Node &) = delete;
  virtual ~Node() = default;

  const NodeKind kind;
  SourceLoc loc;
  std::uint32_t id = 0;        // unique within its Module, assigned by the parser
  CommentList leading_comments; // comments between the previous token and this node
};

struct Decl : Node {
  using Node::Node;
};
struct TypeNode : Node {
  using Node::Node;
};
struct Stmt : Node {
  using Node::Node;
};
struct Expr : Node {
  using Node::Node;
};

// Deleting a node runs its destructor (its vectors and strings own heap memory); its own
// memory belongs to the module's arena. In the arena's plain mode (AddressSanitizer) each node
// is an ordinary heap object, deleted as one, so the sanitizer sees every node's lifetime.
struct NodeDeleter {
  void operator()(Node *node) const noexcept {
    if constexpr (Arena::kPlain)
      delete node;
    else
      node->~Node();
  }
};
template <class T> using Ptr = std::unique_ptr<T, NodeDeleter>;

// Makes a node in `arena` (the one place nodes are made: the parser's Make<T> calls it).
template <class T, class... Args> Ptr<T> New(Arena &arena, Args &&...args) {
  if constexpr (Arena::kPlain)
    return Ptr<T>(new T(std::forward<Args>(args)...));
  else
    return Ptr<T>(arena.New<T>(std::forward<Args>(args)...));
}

using DeclPtr = Ptr<Decl>;
using TypePtr = Ptr<TypeNode>;
using StmtPtr = Ptr<Stmt>;
using ExprPtr = Ptr<Expr>;

template <class T> T *As(Node *node) {
  return node != nullptr && node->kind == T::kKind ? static_cast<T *>(node) : nullptr;
}
template <class T> const T *As(const Node *node) {
  return node != nullptr && node->kind == T::kKind ? static_cast<const T *>(node) : nullptr;
}
template <class T> T &Cast(Node &node) {
  assert(node.kind == T::kKind && "ast::Cast to the wrong node kind");
  return static_cast<T &>(node);
}
template <class T> const T &Cast(const Node &node) {
  assert(node.kind == T::kKind && "ast::Cast to the wrong node kind");
  return static_cast<const T &>(node);
}

#define ROOPC_AST_KIND(K)                                                                          \
  static constexpr NodeKind kKind = NodeKind::K;                                                   \
  explicit K(SourceLoc loc) : Base(kKind, loc) {}

// ---------------------------------------------------------------------------------------------
// Expressions
// ---------------------------------------------------------------------------------------------

// An identifier used as an expression: a variable, constant, function, type (in a typecast),
// unit, `Self`, `True`, `Writeln`... whatever sema resolves it to.
struct NameExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(NameExpr)
  Ident name;
};

// 123 or $FF. `value` is exact (TP's largest literal is $FFFFFFFF / 2147483647).
struct IntLiteral : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(IntLiteral)
  std::uint64_t value = 0;
  bool hex = false;
  std::string spelling;
};

// 1.5, 1e10, 2.5E-3. `spelling` is the source text (for exact TP conversion if sema wants it).
struct RealLiteral : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(RealLiteral)
  double value = 0;
  std::string spelling;
};

// 'text', 'it''s', #13, #$0D, ^M, 'a'#13#10'b': the decoded bytes (code page 437, unchanged).
// A literal of exactly one byte may be a char or a string; sema decides by context.
struct StringLiteral : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(StringLiteral)
  std::string value;
  std::string spelling; // the source text
};

struct NilLiteral : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(NilLiteral)
};

// ( inner ): kept so the emitted C++ can keep the writer's parentheses.
struct ParenExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(ParenExpr)
  ExprPtr inner;
};

enum class UnaryOp : std::uint8_t { Plus, Minus, Not, AddressOf };
std::string_view Spelling(UnaryOp op);

struct UnaryExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(UnaryExpr)
  UnaryOp op = UnaryOp::Plus;
  ExprPtr operand;
};

// Pascal's four precedence levels, highest first:
//   not @ (unary) | * / div mod and shl shr | + - or xor | = <> < > <= >= in
enum class BinaryOp : std::uint8_t {
  Mul,
  RealDiv,
  Div,
  Mod,
  And,
  Shl,
  Shr, // multiplying operators
  Add,
  Sub,
  Or,
  Xor, // adding operators
  Eq,
  Ne,
  Lt,
  Gt,
  Le,
  Ge,
  In, // relational operators
};
std::string_view Spelling(BinaryOp op); // "*", "div", "<>", ...
int Precedence(BinaryOp op);            // 3 multiplying, 2 adding, 1 relational

struct BinaryExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(BinaryExpr)
  BinaryOp op = BinaryOp::Add;
  SourceLoc op_loc;
  ExprPtr lhs;
  ExprPtr rhs;
};

// operand^
struct DerefExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(DerefExpr)
  ExprPtr operand;
};

// base.field: a record field, an object field or method, or a unit-qualified name (crt.Delay).
struct FieldExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(FieldExpr)
  ExprPtr base;
  Ident field;
};

// base[i, j]: `a[i, j]` and `a[i][j]` are the same to TP; the parser keeps what was written.
struct IndexExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(IndexExpr)
  ExprPtr base;
  std::vector<ExprPtr> indices;
  ExprPtr offset; // Mem[Seg:Ofs]: indices holds Seg, this Ofs
};

// callee(args): a routine call, a method call (callee is a FieldExpr), a typecast `Byte(c)`,
// `string(x)` (callee is a NameExpr named "string"), New(P, Init(1)), inherited Init(x)
// (callee is an InheritedExpr). A call without parentheses is just the callee expression.
struct CallExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(CallExpr)
  ExprPtr callee;
  std::vector<ExprPtr> args;
};

// value:width or value:width:decimals, only as an argument of Write/Writeln/Str.
struct FormatExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(FormatExpr)
  ExprPtr value;
  ExprPtr width;
  ExprPtr decimals; // optional
};

// [a, b..c]
struct SetElement {
  ExprPtr low;
  ExprPtr high; // optional: present for a range low..high
};
struct SetExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(SetExpr)
  std::vector<SetElement> elements;
};

// `inherited Name` (the method of the nearest ancestor). Called: CallExpr{InheritedExpr}.
struct InheritedExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(InheritedExpr)
  Ident method;
};

// Typed-constant initialisers: (1, 2, 3) for arrays, nested for multi-dimensional ones.
// A one-element list `(5)` cannot be told from a parenthesised value, so the parser gives a
// ParenExpr; for an array (or record) type sema should read it as a one-element list.
struct ArrayInit : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(ArrayInit)
  std::vector<ExprPtr> elements;
};

// (x: 1; y: 2) for records (and objects without virtual methods).
struct FieldInit {
  Ident field;
  ExprPtr value;
};
struct RecordInit : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(RecordInit)
  std::vector<FieldInit> fields;
};

// Stands where an expression could not be parsed (an error was reported).
struct ErrorExpr : Expr {
  using Base = Expr;
  ROOPC_AST_KIND(ErrorExpr)
};

// ---------------------------------------------------------------------------------------------
// Types
// ---------------------------------------------------------------------------------------------

// A type identifier, optionally unit-qualified: integer, TFrame, Dos.DateTime, text.
struct NamedType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(NamedType)
  Ident unit; // optional (empty)
  Ident name;
};

// string or string[N]
struct StringType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(StringType)
  ExprPtr capacity; // optional: absent for plain `string` (255)
};

// low..high (constant expressions; may be chars or enum constants)
struct SubrangeType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(SubrangeType)
  ExprPtr low;
  ExprPtr high;
};

// (Red, Green, Blue)
struct EnumType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(EnumType)
  std::vector<Ident> values;
};

// [packed] array[I1, I2] of T. Each index type is an ordinal type denoter (a SubrangeType, a
// NamedType such as char or boolean, an EnumType).
struct ArrayType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(ArrayType)
  bool packed = false;
  std::vector<TypePtr> index_types; // at least one
  TypePtr element;
};

// `array of T` as a parameter type (open array); `array of const` has a null element.
struct OpenArrayType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(OpenArrayType)
  TypePtr element; // null for `array of const`
};

// a, b: T  (in records and objects)
struct FieldGroup {
  SourceLoc loc;
  std::vector<Comment> leading_comments;
  std::vector<Ident> names;
  TypePtr type;
};

// A case label: a value or a range low..high (case statements and variant records).
struct CaseLabel {
  ExprPtr low;
  ExprPtr high; // optional
};

struct VariantPart;

// The fields of a record (or of one variant): fixed part, then an optional variant part.
struct FieldList {
  std::vector<FieldGroup> fields;
  std::unique_ptr<VariantPart> variant; // optional
};

// One variant: `1, 2: (a: integer; b: real)`
struct Variant {
  SourceLoc loc;
  std::vector<CaseLabel> labels;
  FieldList fields;
};

// case [tag:] TagType of variants
struct VariantPart {
  SourceLoc loc;
  Ident tag_name; // optional (empty): `case integer of` has no tag field
  TypePtr tag_type;
  std::vector<Variant> variants;
};

struct RecordType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(RecordType)
  bool packed = false;
  FieldList body;
};

// set of T
struct SetType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(SetType)
  bool packed = false;
  TypePtr element;
};

// file of T, or plain `file` (untyped). `text` is a NamedType (it is a predeclared identifier).
struct FileType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(FileType)
  bool packed = false;
  TypePtr element; // null for an untyped file
};

// ^T (T is normally a NamedType, possibly declared later in the same type section)
struct PointerType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(PointerType)
  TypePtr target;
};

// ---- routine headings (shared by declarations, procedural types and object methods) --------

enum class RoutineKind : std::uint8_t { Procedure, Function, Constructor, Destructor };
enum class ParamMode : std::uint8_t { Value, Var, Const };

// [var|const] a, b: T   -- `var x` / `const x` without a type are untyped parameters.
struct ParamGroup {
  SourceLoc loc;
  ParamMode mode = ParamMode::Value;
  std::vector<Ident> names;
  TypePtr type; // null for an untyped var/const parameter; OpenArrayType for `array of T`
};

// The directives after a heading. The parser reports "not supported" for inline and
// assembler, but records them anyway.
struct RoutineDirectives {
  bool forward = false;
  bool external = false;
  bool far = false;
  bool near = false;
  bool assembler = false;
  bool inline_ = false; // procedure P; inline($90);
  bool interrupt = false;
  bool virtual_ = false;
  bool export_ = false;
  ExprPtr virtual_index; // optional: virtual 10 (dynamic method index)
  ExprPtr external_name; // optional: external 'LIB' [index/name ...]
};

struct RoutineHeading {
  SourceLoc loc; // the `procedure` / `function` / ... keyword
  RoutineKind kind = RoutineKind::Procedure;
  Ident object_name; // optional: `procedure TFrame.Invert;` in an implementation
  Ident name;
  std::vector<ParamGroup> params;
  TypePtr result; // functions only (optional in a repeated heading of a forward function)
  RoutineDirectives directives;
};

// procedure(x: integer) / function(a, b: real): real, as a type.
struct ProcedureType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(ProcedureType)
  RoutineHeading heading; // name is empty
};

// ---- objects -----------------------------------------------------------------------------

enum class Visibility : std::uint8_t { Public, Private };

struct ObjectField {
  Visibility visibility = Visibility::Public;
  FieldGroup group;
};

struct ObjectMethod {
  SourceLoc loc;
  std::vector<Comment> leading_comments;
  Visibility visibility = Visibility::Public;
  RoutineHeading heading; // directives.virtual_ for virtual methods
};

// object(Parent) fields; methods; private ...; end
struct ObjectType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(ObjectType)
  Ident parent;                      // optional
  std::vector<ObjectField> fields;   // in source order
  std::vector<ObjectMethod> methods; // in source order
  std::vector<Comment> end_comments; // comments before `end`
};

// Stands where a type could not be parsed (an error was reported).
struct ErrorType : TypeNode {
  using Base = TypeNode;
  ROOPC_AST_KIND(ErrorType)
};

// ---------------------------------------------------------------------------------------------
// Statements
// ---------------------------------------------------------------------------------------------

struct EmptyStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(EmptyStmt)
};

// label: stmt  (label is a digit sequence such as "10" or an identifier)
struct LabeledStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(LabeledStmt)
  Ident label;
  StmtPtr stmt;
};

// target := value   (target may be a function's name, for its result)
struct AssignStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(AssignStmt)
  ExprPtr target;
  ExprPtr value;
};

// A procedure call, method call, `inherited Done`, or bare name such as `Writeln` / `Exit`.
// `call` is a CallExpr, a NameExpr, a FieldExpr or an InheritedExpr.
struct CallStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(CallStmt)
  ExprPtr call;
};

// begin stmts end
struct CompoundStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(CompoundStmt)
  std::vector<StmtPtr> stmts;
  SourceLoc end_loc;                 // the `end` keyword
  std::vector<Comment> end_comments; // comments before `end`
};

struct IfStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(IfStmt)
  ExprPtr cond;
  StmtPtr then_stmt;
  StmtPtr else_stmt; // optional
};

struct CaseArm {
  SourceLoc loc;
  std::vector<Comment> leading_comments;
  std::vector<CaseLabel> labels;
  StmtPtr stmt;
};

// case selector of arms [else stmts] end
struct CaseStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(CaseStmt)
  ExprPtr selector;
  std::vector<CaseArm> arms;
  bool has_else = false;
  SourceLoc else_loc;
  std::vector<StmtPtr> else_stmts; // TP allows a statement sequence after else
};

struct WhileStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(WhileStmt)
  ExprPtr cond;
  StmtPtr body;
};

// repeat stmts until cond
struct RepeatStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(RepeatStmt)
  std::vector<StmtPtr> stmts;
  SourceLoc until_loc;
  ExprPtr cond;
};

// for var := start to|downto stop do body   (var is a NameExpr in valid TP)
struct ForStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(ForStmt)
  ExprPtr var;
  ExprPtr start;
  bool downto = false;
  ExprPtr stop;
  StmtPtr body;
};

// with r1, r2 do body  (same as nested withs, r1 outermost)
struct WithStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(WithStmt)
  std::vector<ExprPtr> records;
  StmtPtr body;
};

struct GotoStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(GotoStmt)
  Ident label;
};

// asm ... end, or an inline(...) statement: not supported (the parser reports it); the raw
// source text is kept.
struct AsmStmt : Stmt {
  using Base = Stmt;
  ROOPC_AST_KIND(AsmStmt)
  bool is_inline = false;
  std::string text;
};

// ---------------------------------------------------------------------------------------------
// Declarations
// ---------------------------------------------------------------------------------------------

// label 10, Done;
struct LabelDecl : Decl {
  using Base = Decl;
  ROOPC_AST_KIND(LabelDecl)
  std::vector<Ident> labels;
};

// const N = 10;  (type null)   or typed constant  const T: integer = 5;  (type set).
// A typed constant's value may be an ArrayInit / RecordInit / SetExpr.
struct ConstDecl : Decl {
  using Base = Decl;
  ROOPC_AST_KIND(ConstDecl)
  Ident name;
  TypePtr type; // optional
  ExprPtr value;
};

// type T = ...;
struct TypeDecl : Decl {
  using Base = Decl;
  ROOPC_AST_KIND(TypeDecl)
  Ident name;
  TypePtr type;
};

// var a, b: T [absolute x];
struct VarDecl : Decl {
  using Base = Decl;
  ROOPC_AST_KIND(VarDecl)
  std::vector<Ident> names;
  TypePtr type;
  // `absolute X` (the variable X) or `absolute Seg:Ofs` (absolute is Seg, absolute_offset Ofs)
  ExprPtr absolute;
  ExprPtr absolute_offset;
};

struct RoutineDecl;

// Declarations and statement part of a program, routine body or (implementation) unit.
struct Block {
  std::vector<DeclPtr> decls; // in source order; sections are flattened
  Ptr<CompoundStmt> body;     // null only for an `assembler` routine (body is then asm_body)
  Ptr<AsmStmt> asm_body;      // optional: the asm ... end of an assembler routine
};

// A procedure, function, constructor or destructor. `body` is null for a forward or external
// declaration and for a heading in a unit's interface or an object type.
struct RoutineDecl : Decl {
  using Base = Decl;
  ROOPC_AST_KIND(RoutineDecl)
  RoutineHeading heading;
  std::unique_ptr<Block> body; // optional
};

// ---------------------------------------------------------------------------------------------
// The module
// ---------------------------------------------------------------------------------------------

struct UsedUnit {
  Ident name;
  std::string in_file; // optional: uses Foo in 'foo.pas' (Borland Pascal/Delphi form)
};

enum class ModuleKind : std::uint8_t { Program, Unit };

// A compiler switch or directive as it appeared ({$R+}, {$I-}, {$DEFINE X}, {$M 16384,0,0}).
// Sema derives the switch state at any location from these (they are in source order).
struct Directive {
  SourceLoc loc;
  std::string name;     // upper case: "R", "I", "DEFINE", "M", ...
  std::string argument; // the rest, trimmed: "+", "-", "X", "16384,0,0", "file.inc"
};

struct Module : Node {
  static constexpr NodeKind kKind = NodeKind::Module;
  Module(SourceLoc loc, std::shared_ptr<Arena> nodeArena)
      : Node(kKind, loc), arena(std::move(nodeArena)) {}

  // Where this module's nodes live (declared first, so it is destroyed after every node).
  // Several modules of one translation may share one arena.
  std::shared_ptr<Arena> arena;
  // Where sema puts its side tables for this module: parse::ParseFile hands over the arena
  // its tokens were in, reset (its pages are faulted in already). Null: `arena`.
  std::shared_ptr<Arena> table_arena;
  const std::shared_ptr<Arena> &TableArena() const { return table_arena ? table_arena : arena; }

  ModuleKind module_kind = ModuleKind::Program;
  FileId file = SourceLoc::kNoFile;
  Ident name;                        // optional for a program without a heading
  std::vector<Ident> program_params; // program P(input, output);

  // Program: `uses` and the whole block.
  // Unit: `uses` of the interface; the interface declarations in `interface_decls`; the
  // implementation's own uses in `implementation_uses`; its declarations in `block.decls`;
  // the initialization part (begin ... end. or initialization ... end.) in `block.body`, null
  // when the unit ends with a bare `end.`.
  std::vector<UsedUnit> uses;
  std::vector<DeclPtr> interface_decls;
  std::vector<UsedUnit> implementation_uses;
  Block block;

  std::vector<Comment> trailing_comments; // after the final `end.`
  std::vector<Directive> directives;      // every switch/directive seen, in source order
  std::uint32_t node_count = 0;           // ids are 0 .. node_count-1
};

#undef ROOPC_AST_KIND

} // namespace roopc::ast
