// Parser tests for syntax errors: messages and line:col, recovery so several unrelated errors
// are all reported, and malformed inputs (empty, binary garbage, 10,000 nested parentheses,
// unterminated everything...) that must give diagnostics and never crash or hang.
#include "parse_helpers.hpp"

#include <random>

namespace roopc::parse::test {
namespace {

TEST(Errors, ThreeUnrelatedErrorsAllReported) {
  Parsed p("program Three;\n"
           "var x: integer;\n"
           "    y: ;\n" // 3: missing type
           "begin\n"
           "  x := 1 +;\n" // 5: missing operand
           "  x := 2;\n"
           "  if x > 1 then x := 3 x := 4;\n" // 7: missing ';'
           "  x := 5\n"
           "end.\n");
  EXPECT_EQ(p.Diags(), "3:8: expected a type, found ';'\n"
                       "5:11: expected an expression, found ';'\n"
                       "7:24: expected ';', found 'x'\n");
}

TEST(Errors, MissingSemicolonBetweenStatementsOnTwoLinesIsAWarning) {
  // TP rejects it; roopc warns (the paper's Fig. 5 is printed so) and parses on
  Parsed p("program p;\nbegin\n  a := 1\n  b := 2\nend.");
  EXPECT_EQ(p.Diags(), "4:3: missing ';' between statements; Turbo Pascal requires one\n");
  EXPECT_EQ(p.ErrorLines(), "");
  ASSERT_EQ(p.de.diagnostics().size(), 1u);
  EXPECT_EQ(p.de.diagnostics()[0].severity, diag::Severity::Warning);
  EXPECT_EQ(p.Stmt(0), "(AssignStmt (NameExpr a) (IntLiteral 1))");
  EXPECT_EQ(p.Stmt(1), "(AssignStmt (NameExpr b) (IntLiteral 2))");
}

TEST(Errors, MissingSemicolonAfterEndOnTheNextLineIsAWarning) {
  Parsed p("program p;\nbegin\n  if a then begin b end { note }\n  c;\n  d\nend.");
  EXPECT_EQ(p.Diags(), "4:3: missing ';' between statements; Turbo Pascal requires one\n");
  EXPECT_EQ(p.Stmt(1), "(CallStmt (NameExpr c))");
}

TEST(Errors, MissingSemicolonOnOneLineStaysAnError) {
  Parsed p("program p;\nbegin\n  a := 1 b := 2\nend.");
  EXPECT_EQ(p.Diags(), "3:10: expected ';', found 'b'\n");
  EXPECT_EQ(p.Stmt(1), "(AssignStmt (NameExpr b) (IntLiteral 2))");
}

TEST(Errors, BrokenStatementBeforeTheNextLineGetsNoWarning) {
  // the statement before had an error: no "missing ';'" warning on top of it
  Parsed p("program p;\nbegin\n  a := \n  b := 2\nend.");
  EXPECT_EQ(p.ErrorLines(), "4");
  EXPECT_EQ(p.Diags().find("missing ';'"), std::string::npos);
}

TEST(Errors, SemicolonBeforeElse) {
  Parsed p("program p;\nbegin\n  if a then b;\n  else c\nend.");
  EXPECT_EQ(p.Diags(), "3:14: ';' is not allowed before 'else'\n");
  EXPECT_EQ(p.Stmt(0), "(IfStmt (NameExpr a) (CallStmt (NameExpr b)) (CallStmt (NameExpr c)))");
}

TEST(Errors, EqualsForAssignment) {
  Parsed p("program p;\nbegin\n  x = 1;\nend.");
  EXPECT_EQ(p.Diags(), "3:5: expected ':=' in an assignment, found '='\n");
}

TEST(Errors, MissingThenDoOf) {
  Parsed p("program p;\nbegin\n  if a b := 1;\n  while c d;\n  case e 1: ; end;\n"
           "  for i := 1 10 do ;\nend.");
  EXPECT_EQ(p.Diags(), "3:8: expected 'then', found 'b'\n"
                       "4:11: expected 'do', found 'd'\n"
                       "5:10: expected 'of', found '1'\n"
                       "6:14: expected 'to', found '10'\n");
}

TEST(Errors, ReservedWordAsName) {
  Parsed p("program p;\nvar\n  x: integer;\n  begin: integer;\nbegin\n  x := 1;\nend.");
  EXPECT_EQ(p.Diags(), "4:3: 'begin' is a reserved word and cannot be used as a name\n");
}

TEST(Errors, BadDeclarationsRecover) {
  Parsed p("program p;\nvar x integer;\nconst = 5;\ntype T = ;\nvar ok: integer;\nbegin\n"
           "  ok := 1\nend.");
  EXPECT_EQ(p.ErrorLines(), "2 3 4");
  EXPECT_EQ(p.module->block.body->stmts.size(), 1u);
}

TEST(Errors, ErrorsInRoutinesDoNotLoseTheRest) {
  Parsed p("program p;\nprocedure A;\nbegin\n  x := ;\nend;\nprocedure B(a: );\nbegin end;\n"
           "function C: integer;\nbegin C := 1 end;\nbegin\n  A; B(1); y := C\nend.");
  EXPECT_EQ(p.ErrorLines(), "4 6");
  EXPECT_EQ(p.module->block.decls.size(), 3u);
  EXPECT_EQ(p.module->block.body->stmts.size(), 3u);
}

TEST(Errors, ObjectErrors) {
  Parsed p("program p;\ntype T = object\n  procedure M;\n  x: integer;\n  42;\nend;\nbegin "
           "end.");
  EXPECT_EQ(p.Diags(), "4:3: fields must come before methods in an object type\n"
                       "5:3: expected a field, method or 'end' in an object type, found '42'\n");
}

TEST(Errors, VirtualOutsideObject) {
  Parsed p("program p;\nprocedure P; virtual;\nbegin end;\nbegin end.");
  EXPECT_EQ(p.Diags(), "2:14: 'virtual' is only allowed for object methods\n");
}

TEST(Errors, MissingFinalDotAndTextAfterEnd) {
  EXPECT_EQ(Parsed("program p;\nbegin\nend").Diags(), "3:4: expected '.', found end of file\n");
  // TP read nothing after the final `end.`: no diagnostic, whatever follows
  Parsed q("program p;\nbegin\nend.\nthis isn't { read");
  EXPECT_EQ(q.Diags(), "");
}

TEST(Errors, UnclosedAtEndOfFileNotesTheOpener) {
  Parsed p("program p;\nbegin\n  if a then\n  begin\n    x := 1;\n");
  EXPECT_EQ(p.Diags(), "6:1: expected 'end', found end of file\n"
                       "4:3: this 'begin' is not closed by 'end'\n");
  Parsed q("program p;\ntype R = record\n  a: integer;\n");
  EXPECT_EQ(q.Diags(), "4:1: expected 'end', found end of file\n"
                       "2:10: this 'record' is not closed by 'end'\n");
}

TEST(Errors, BodyInTheInterface) {
  Parsed p("unit U;\ninterface\nprocedure P;\nbegin end;\nconst C = 1;\nimplementation\nend.");
  EXPECT_EQ(p.Diags(), "4:1: a routine in the interface part cannot have a body\n");
  EXPECT_EQ(p.module->interface_decls.size(), 2u);
}

TEST(Errors, UnitStructure) {
  Parsed p("unit U;\nprocedure P;\nimplementation\nend.");
  EXPECT_EQ(p.Diags(), "2:1: expected 'interface', found 'procedure'\n");
}

TEST(Errors, LabelOutOfRange) {
  Parsed p("program p;\nlabel 10000;\nbegin end.");
  EXPECT_EQ(p.Diags(), "2:7: label 10000 is out of range (0..9999)\n");
}

// ---- malformed inputs: diagnostics, never a crash or a hang ----------------------------------

struct Nasty {
  const char *name;
  std::string text;
};

std::vector<Nasty> NastyInputs() {
  std::vector<Nasty> v;
  v.push_back({"empty", ""});
  v.push_back({"only_whitespace", "   \r\n\t\n"});
  v.push_back({"only_comment", "{ nothing here }"});
  v.push_back({"ctrl_z_only", "\x1A"});
  using namespace std::string_literals;
  v.push_back({"nul_bytes", "program p;\0\0\0 begin\0:=\0end."s}); // #0 is a blank
  v.push_back({"parens_10000", "program p; begin x := " + std::string(10000, '(') + "1" +
                                   std::string(10000, ')') + " end."});
  v.push_back({"open_parens_10000", "program p; begin x := " + std::string(10000, '(') + " end."});
  v.push_back({"begins_20000", [] {
                 std::string s = "program p;\n";
                 for (int i = 0; i < 20000; ++i)
                   s += "begin ";
                 return s;
               }()});
  v.push_back({"ifs_5000", [] {
                 std::string s = "program p; begin ";
                 for (int i = 0; i < 5000; ++i)
                   s += "if a then ";
                 return s + "x := 1 end.";
               }()});
  v.push_back({"brackets_10000", "program p; begin x := " + std::string(10000, '[') + " end."});
  v.push_back({"nested_records_3000", [] {
                 std::string s = "program p; type T = ";
                 for (int i = 0; i < 3000; ++i)
                   s += "record a: ";
                 return s + "integer";
               }()});
  v.push_back({"unary_minus_10000", "program p; begin x := " + std::string(10000, '-') + "1 end."});
  v.push_back({"nots_10000", [] {
                 std::string s = "program p; begin x := ";
                 for (int i = 0; i < 10000; ++i)
                   s += "not ";
                 return s + "a end.";
               }()});
  v.push_back({"unterminated_string", "program p; begin s := 'abc"});
  v.push_back({"unterminated_comment", "program p; { begin end."});
  v.push_back({"unterminated_paren_comment", "program p; (* begin end."});
  v.push_back({"unterminated_directive", "program p; {$IFDEF X begin end."});
  v.push_back({"unterminated_ifdef", "program p; {$IFDEF NOPE} begin end."});
  v.push_back({"unterminated_everything",
               "unit u; interface type T = object(P procedure M(a: array of ; var"});
  v.push_back({"only_end", "end."});
  v.push_back({"only_dots", std::string(1000, '.')});
  v.push_back({"semicolons", std::string(5000, ';')});
  v.push_back({"keywords_soup", "begin end if then else case of var type const record object "
                                "procedure function while do repeat until for to downto with "
                                "goto label asm inline inherited nil not and or div mod"});
  v.push_back({"case_without_end", "program p; begin case x of 1: case y of 2: "});
  v.push_back({"hash_soup", "#####$$$$'''''^^^^@@@@"});
  v.push_back({"huge_number", "program p; const c = 999999999999999999999999999999; begin end."});
  v.push_back({"cp437_identifiers", "program p\x82t\xE9; var \x8E: integer; begin end."});
  v.push_back({"asm_never_ends", "program p; begin asm mov ax, bx"});
  v.push_back({"include_missing", "program p; {$I nowhere.inc} begin end."});
  v.push_back({"self_referencing_types", "program p; type A = B; B = A; C = ^C; begin end."});
  return v;
}

// Keeps gtest from printing the inputs byte by byte in test names and failures.
void PrintTo(const Nasty &n, std::ostream *os) { *os << n.name; }

class MalformedInput : public ::testing::TestWithParam<Nasty> {};

TEST_P(MalformedInput, DiagnosesWithoutCrashing) {
  const Nasty &n = GetParam();
  Parsed p(n.text);
  ASSERT_NE(p.module, nullptr);
  if (std::string(n.name) != "self_referencing_types") {
    EXPECT_TRUE(p.de.HasErrors()) << n.name;
  }
  // Every diagnostic has a valid position inside the file.
  for (const auto &d : p.de.diagnostics()) {
    LineCol lc = p.sm.GetLineCol(d.loc);
    EXPECT_GE(lc.line, 1u) << n.name << ": " << d.message;
  }
  // The dump walks every node: proves the tree is well formed (no null required child).
  EXPECT_FALSE(p.Dump().empty());
}

INSTANTIATE_TEST_SUITE_P(Parser, MalformedInput, ::testing::ValuesIn(NastyInputs()),
                         [](const auto &info) { return std::string(info.param.name); });

TEST(Malformed, RandomBytesNeverCrash) {
  std::mt19937 rng(12345);
  for (int round = 0; round < 200; ++round) {
    std::string text(static_cast<std::size_t>(rng() % 400), '\0');
    for (char &c : text)
      c = static_cast<char>(rng() % 256);
    Parsed p(text);
    ASSERT_NE(p.module, nullptr);
    EXPECT_FALSE(p.Dump().empty());
  }
}

TEST(Malformed, RandomTokenSoupNeverCrashes) {
  const char *pieces[] = {
      "begin ",     "end ",  "; ",    "if ",  "then ", "else ",     "x ",     ":= ",     "1 ",
      "( ",         ") ",    "[ ",    "] ",   "case ", "of ",       ": ",     "record ", "object ",
      "procedure ", "var ",  "type ", "= ",   "^ ",    ". ",        ", ",     "'s' ",    "repeat ",
      "until ",     "with ", "do ",   "for ", "to ",   "function ", "const ", "array ",  "..",
      "inherited ", "@",     "not ",  "+ ",   "* "};
  std::mt19937 rng(777);
  for (int round = 0; round < 300; ++round) {
    std::string text = round % 2 ? "program p; " : "";
    std::size_t n = rng() % 300;
    for (std::size_t i = 0; i < n; ++i)
      text += pieces[rng() % (sizeof(pieces) / sizeof(pieces[0]))];
    Parsed p(text);
    ASSERT_NE(p.module, nullptr);
    EXPECT_FALSE(p.Dump().empty());
  }
}

TEST(Malformed, ErrorFloodStopsAtTheLimit) {
  std::string text = "program p; begin ";
  for (int i = 0; i < 5000; ++i)
    text += "x := ; ";
  Parsed p(text + "end.");
  EXPECT_TRUE(p.de.LimitReached());
  EXPECT_LE(p.de.diagnostics().size(), 101u);
}

TEST(Malformed, NestingLimitIsReportedOnce) {
  Parsed p("program p; begin x := " + std::string(10000, '(') + "1" + std::string(10000, ')') +
           " end.");
  // Each parenthesis costs two levels (expression and factor).
  EXPECT_EQ(p.Diags(), "1:272: nested too deeply (more than 500 levels)\n");
}

} // namespace
} // namespace roopc::parse::test
