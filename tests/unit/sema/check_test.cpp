// Unit tests of sema::Check on parsed Pascal: expression types under TP's integer rules,
// constant folding, scopes and nested routines, function results, forward declarations and
// the diagnostics (text and recovery).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "parse/parse.hpp"
#include "sema/check.hpp"

using namespace roopc;
using namespace roopc::sema;

namespace {

struct Checked {
  SourceManager sources;
  diag::DiagnosticEngine diags;
  std::unique_ptr<ast::Module> module;
  CheckedProgram program;

  std::vector<std::string> messages() const {
    std::vector<std::string> m;
    for (const diag::Diagnostic &d : diags.diagnostics())
      m.push_back(std::to_string(sources.GetLineCol(d.loc).line) + ": " + d.message);
    return m;
  }
  // The symbol a name resolves to at program level.
  Symbol *global(const std::string &name) const { return program.globalScope->lookup(name); }
};

std::unique_ptr<Checked> CheckSource(const std::string &src) {
  auto c = std::make_unique<Checked>();
  FileId f = c->sources.AddBuffer("t.pas", src);
  c->module = parse::ParseFile(c->sources, f, c->diags);
  c->program = Check(*c->module, c->sources, c->diags);
  return c;
}

// Checks `program T; var <vars>; const K = <expr>; begin end.` style snippets: the type of the
// constant K whose value is `expr`.
const Type *ConstType(Checked &c, const std::string &name) {
  Symbol *s = c.global(name);
  EXPECT_NE(s, nullptr) << name;
  return s ? s->type : nullptr;
}

std::string ValueTypeOf(const std::string &vars, const std::string &expr) {
  auto c = CheckSource("program T; var " + vars + "; x: real; begin x := 0; x := " + expr + " end.");
  EXPECT_TRUE(c->messages().empty()) << (c->messages().empty() ? "" : c->messages()[0]);
  const auto &stmts = c->module->block.body->stmts;
  const auto *a = ast::As<ast::AssignStmt>(stmts[1].get());
  return PascalName(c->program.info(*a->value).type);
}

} // namespace

TEST(Check, IntegerCommonTypes) {
  EXPECT_EQ(ValueTypeOf("i, j: integer", "i * j"), "integer");
  EXPECT_EQ(ValueTypeOf("i: integer; w: word", "i + w"), "longint");
  EXPECT_EQ(ValueTypeOf("a, b: byte", "a + b"), "integer");
  EXPECT_EQ(ValueTypeOf("w, v: word", "w * v"), "word");
  EXPECT_EQ(ValueTypeOf("l: longint; b: byte", "l - b"), "longint");
  EXPECT_EQ(ValueTypeOf("i, j: integer", "i / j"), "real");
  EXPECT_EQ(ValueTypeOf("i: integer; r: real", "i * r"), "real");
  EXPECT_EQ(ValueTypeOf("i: shortint", "-i"), "integer");
  EXPECT_EQ(ValueTypeOf("c: char", "Ord(c)"), "longint");
  EXPECT_EQ(ValueTypeOf("r: real", "Round(r)"), "longint");
}

TEST(Check, ConstantFoldingWrapsAtSixteenBits) {
  auto c = CheckSource("program T; const A = 20000 * 2; B = 7 div -2; C = -7 mod 2; D = 1 shl 15;\n"
               "  E = 'ab' + 'c'; F = Chr(65); G = Ord('A') + 1; H = 60000 + 60000; I = -32768;\n"
               "  J = (3 > 2) and not False; K = 10 / 4;\n"
               "begin end.");
  ASSERT_TRUE(c->messages().empty()) << c->messages()[0];
  EXPECT_EQ(c->global("A")->value.ord, -25536);
  EXPECT_EQ(c->global("B")->value.ord, -3);
  EXPECT_EQ(c->global("C")->value.ord, -1);
  EXPECT_EQ(c->global("D")->value.ord, -32768);
  EXPECT_EQ(c->global("E")->value.str, "abc");
  EXPECT_EQ(c->global("F")->value.ord, 65);
  EXPECT_EQ(PascalName(ConstType(*c, "F")), "char");
  EXPECT_EQ(c->global("G")->value.ord, 66);
  EXPECT_EQ(c->global("H")->value.ord, 54464); // word + word wraps at 65536
  EXPECT_EQ(c->global("I")->value.ord, -32768);
  EXPECT_EQ(PascalName(ConstType(*c, "I")), "integer");
  EXPECT_EQ(c->global("J")->value.ord, 1);
  EXPECT_DOUBLE_EQ(c->global("K")->value.real, 2.5);
}

TEST(Check, TypesOfDeclarations) {
  auto c = CheckSource("program T; type Color = (Red, Green, Blue); Digit = 0..9;\n"
               "  Row = array[Color] of Digit; Name = string[20];\n"
               "  Pt = record x, y: real end;\n"
               "var r: Row; n: Name; p: Pt; ch: 'a'..'z';\n"
               "begin end.");
  ASSERT_TRUE(c->messages().empty()) << c->messages()[0];
  const Type *row = c->global("r")->type;
  ASSERT_EQ(row->kind, TypeKind::Array);
  EXPECT_EQ(OrdLow(row->index), 0);
  EXPECT_EQ(OrdHigh(row->index), 2);
  EXPECT_EQ(row->base->kind, TypeKind::Subrange);
  EXPECT_EQ(c->global("n")->type->maxLen, 20);
  EXPECT_EQ(c->global("p")->type->fields.size(), 2u);
  EXPECT_TRUE(IsCharLike(c->global("ch")->type));
  EXPECT_EQ(c->global("Green")->value.ord, 1);
}

TEST(Check, NestedRoutinesSeeOuterLocalsAndTheFunctionResult) {
  auto c = CheckSource("program T;\n"
               "function F(n: integer): integer;\n"
               "var total: integer;\n"
               "  procedure Add(x: integer);\n"
               "  begin total := total + x; F := total end;\n"
               "  function Down(k: integer): integer;\n"
               "  begin if k > 0 then Down := Down(k - 1) else Down := 0 end;\n"
               "begin total := n; Add(1); F := F + 0 end;\n"
               "begin end.");
  auto m = c->messages();
  // `F + 0` calls F without its argument: TP rejects it, and so does sema
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0], "8: 'F' expects 1 argument, got 0");
  bool sawDown = false;
  for (const auto &[id, r] : c->program.routines) {
    if (r->name == "Down") {
      sawDown = true;
      EXPECT_TRUE(r->calledBeforeDefined); // recursive nested routine: std::function form
      EXPECT_EQ(r->level, 2);
    }
    if (r->name == "Add") {
      EXPECT_FALSE(r->calledBeforeDefined);
    }
  }
  EXPECT_TRUE(sawDown);
}

TEST(Check, ForwardDeclarations) {
  auto ok = CheckSource("program T; procedure B(x: integer); forward;\n"
                "procedure A; begin B(1) end;\n"
                "procedure B; begin A end;\n"
                "begin A end.");
  EXPECT_TRUE(ok->messages().empty()) << ok->messages()[0];
  auto missing = CheckSource("program T; procedure B; forward; begin B end.");
  ASSERT_EQ(missing->messages().size(), 1u);
  EXPECT_EQ(missing->messages()[0], "1: 'B' is declared forward but never defined");
  auto mismatch = CheckSource("program T; procedure B(x: integer); forward;\n"
                      "procedure B(x: real); begin end; begin end.");
  ASSERT_EQ(mismatch->messages().size(), 1u);
  EXPECT_EQ(mismatch->messages()[0], "2: heading of 'B' does not match its forward declaration");
}

TEST(Check, DiagnosticsInPascalTerms) {
  auto c = CheckSource("program T;\n"
               "var i: integer; s: string; b: boolean;\n"
               "begin\n"
               "  i := 'abc';\n"
               "  foo := 1;\n"
               "  b := i + s;\n"
               "  Inc(3);\n"
               "  Writeln(Sqrt(s));\n"
               "  if i then;\n"
               "  i := 100000\n"
               "end.");
  auto m = c->messages();
  ASSERT_EQ(m.size(), 7u);
  EXPECT_EQ(m[0], "4: type mismatch: expected 'integer', got 'string'");
  EXPECT_EQ(m[1], "5: unknown identifier 'foo'");
  EXPECT_EQ(m[2], "6: operator '+' cannot be applied to 'integer' and 'string'");
  EXPECT_EQ(m[3], "7: argument 1 of 'Inc' must be a variable");
  EXPECT_EQ(m[4], "8: type mismatch: expected 'real', got 'string'");
  EXPECT_EQ(m[5], "9: type mismatch: expected 'boolean', got 'integer'");
  EXPECT_EQ(m[6], "10: constant 100000 is out of range for 'integer'");
}

TEST(Check, UnsupportedConstructsGetACleanDiagnostic) {
  // (file types, object types and procedural types, once here, are supported now)
  auto c = CheckSource("program T; type O = object procedure P; virtual 10; end;\n"
                       "procedure O.P; begin end; begin end.");
  auto m = c->messages();
  ASSERT_GE(m.size(), 1u);
  for (const std::string &msg : m)
    EXPECT_NE(msg.find("not supported yet"), std::string::npos) << msg;
}

TEST(Check, ForLoopVariableHasAFixedAddress) {
  // TP 7: a variable of the routine or a global one (typed constants too), or a field of one,
  // or an element at a constant index; not a var parameter, a variable of the enclosing
  // routine, a pointer's target or an element at a variable index.
  auto c = CheckSource("program T; type TRec = record n: integer end; var r: real; i: integer;\n"
               "g: TRec; a: array[1..2] of integer; pr: ^TRec; const k: byte = 0;\n"
               "procedure P(v: integer; var w: integer); var o: integer;\n"
               "  procedure Q; begin for o := 1 to 2 do end;\n"
               "begin for i := 1 to 2 do; for k := 1 to 2 do; for v := 1 to 2 do;\n"
               "  for w := 1 to 2 do; for o := 1 to 2 do end;\n"
               "begin for r := 1 to 2 do; for i := 1 to 2 do; for g.n := 1 to 2 do;\n"
               "  for a[1] := 1 to 2 do; with g do for n := 1 to 2 do;\n"
               "  for a[i] := 1 to 2 do; for pr^.n := 1 to 2 do; with pr^ do for n := 1 to 2 do end.");
  auto m = c->messages();
  ASSERT_EQ(m.size(), 6u);
  const std::string bad = ": invalid for control variable: it must be a variable of this routine, "
                          "a value parameter or a global variable (or a field of one, or an "
                          "element at a constant index)";
  EXPECT_EQ(m[0], "4" + bad); // o belongs to P, the loop is in Q
  EXPECT_EQ(m[1], "6" + bad); // w is a var parameter
  EXPECT_EQ(m[2], "7: expected an ordinal type, got 'real'");
  EXPECT_EQ(m[3], "9" + bad); // a variable index
  EXPECT_EQ(m[4], "9" + bad); // a pointer's target
  EXPECT_EQ(m[5], "9" + bad); // a field of a pointer's target through with
}

TEST(Check, WithResolvesFieldsFirst) {
  auto c = CheckSource("program T; type Rec = record a, x: integer end; var r: Rec; x: integer;\n"
               "begin with r do x := a; x := 1 end.");
  ASSERT_TRUE(c->messages().empty()) << c->messages()[0];
  const auto &stmts = c->module->block.body->stmts;
  const auto *w = ast::As<ast::WithStmt>(stmts[0].get());
  ASSERT_NE(w, nullptr);
  const auto *a = ast::As<ast::AssignStmt>(w->body.get());
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(c->program.info(*a->target).ref, RefKind::WithField);
  const auto *a2 = ast::As<ast::AssignStmt>(stmts[1].get());
  EXPECT_EQ(c->program.info(*a2->target).ref, RefKind::Variable);
}

TEST(Check, ErroneousTreesDoNotCascade) {
  auto c = CheckSource("program T; var i: integer;\n"
               "begin i := (1 + ; i := nosuch * 2 + nosuch; i := i end.");
  auto m = c->messages();
  // one syntax error, one unknown identifier per use, nothing about the error-typed values
  ASSERT_EQ(m.size(), 3u) << m[0];
  EXPECT_EQ(m[1], "2: unknown identifier 'nosuch'");
}

namespace roopc::sema {
namespace {

// TP stores an enumeration of more than 256 values in a word (Dos Navigator's command list);
// the C++ enum gets std::uint16_t and SizeOf folds to 2.
TEST(Check, LargeEnumerationsTakeAWord) {
  std::string values;
  for (int i = 0; i < 300; ++i)
    values += (i ? ", e" : "e") + std::to_string(i);
  auto c = CheckSource("program T; type Small = (a, b); Big = (" + values +
                       ");\nconst SB = SizeOf(Big); SS = SizeOf(Small); begin end.");
  ASSERT_TRUE(c->messages().empty()) << c->messages()[0];
  EXPECT_EQ(c->global("SB")->value.ord, 2);
  EXPECT_EQ(c->global("SS")->value.ord, 1);
}

} // namespace
} // namespace roopc::sema
