// Parser tests for every statement: assignment, calls, compound, if/else (dangling else),
// case with lists, ranges and else, while, repeat, for to/downto, with, goto and labels,
// empty statements, asm and inline blocks.
#include "parse_helpers.hpp"

namespace roopc::parse::test {
namespace {

TEST(Statements, AssignmentAndCalls) {
  EXPECT_EQ(StmtDump("x := 1"), "(AssignStmt (NameExpr x) (IntLiteral 1))");
  EXPECT_EQ(StmtDump("a[i, j]^.f := b"),
            "(AssignStmt (FieldExpr (DerefExpr (IndexExpr (NameExpr a) (NameExpr i) (NameExpr "
            "j))) f) (NameExpr b))");
  EXPECT_EQ(StmtDump("Writeln"), "(CallStmt (NameExpr Writeln))");
  EXPECT_EQ(StmtDump("Writeln()"), "(CallStmt (CallExpr (NameExpr Writeln)))");
  EXPECT_EQ(StmtDump("Frame.Invert"), "(CallStmt (FieldExpr (NameExpr Frame) Invert))");
  EXPECT_EQ(StmtDump("p^.Show(1, 'a')"),
            "(CallStmt (CallExpr (FieldExpr (DerefExpr (NameExpr p)) Show) (IntLiteral 1) "
            "(StringLiteral 'a')))");
  EXPECT_EQ(StmtDump("inherited Init(x)"),
            "(CallStmt (CallExpr (InheritedExpr Init) (NameExpr x)))");
  EXPECT_EQ(StmtDump("New(P, Init(1, 2))"),
            "(CallStmt (CallExpr (NameExpr New) (NameExpr P) (CallExpr (NameExpr Init) "
            "(IntLiteral 1) (IntLiteral 2))))");
  EXPECT_EQ(StmtDump("Writeln(x:5, r:8:3)"),
            "(CallStmt (CallExpr (NameExpr Writeln) (FormatExpr (NameExpr x) (IntLiteral 5)) "
            "(FormatExpr (NameExpr r) (IntLiteral 8) (IntLiteral 3))))");
  EXPECT_EQ(StmtDump("Exit"), "(CallStmt (NameExpr Exit))");
  EXPECT_EQ(StmtDump("Halt(3)"), "(CallStmt (CallExpr (NameExpr Halt) (IntLiteral 3)))");
}

TEST(Statements, CompoundAndEmpty) {
  EXPECT_EQ(StmtDump("begin a; ; b; end"),
            "(CompoundStmt (CallStmt (NameExpr a)) (EmptyStmt) (CallStmt (NameExpr b)) "
            "(EmptyStmt))");
  EXPECT_EQ(StmtDump("begin end"), "(CompoundStmt (EmptyStmt))");
}

TEST(Statements, IfAndDanglingElse) {
  EXPECT_EQ(StmtDump("if a then b"), "(IfStmt (NameExpr a) (CallStmt (NameExpr b)))");
  EXPECT_EQ(StmtDump("if a then if b then c else d"),
            "(IfStmt (NameExpr a) (IfStmt (NameExpr b) (CallStmt (NameExpr c)) (CallStmt "
            "(NameExpr d))))");
  EXPECT_EQ(StmtDump("if a then else b"),
            "(IfStmt (NameExpr a) (EmptyStmt) (CallStmt (NameExpr b)))");
}

TEST(Statements, Case) {
  EXPECT_EQ(StmtDump("case c of\n  'a', 'b': x := 1;\n  '0'..'9', '_': ;\n  else x := 2; y "
                     "\nend"),
            "(CaseStmt (NameExpr c) (arm (labels (StringLiteral 'a') (StringLiteral 'b')) "
            "(AssignStmt (NameExpr x) (IntLiteral 1))) (arm (labels (.. (StringLiteral '0') "
            "(StringLiteral '9')) (StringLiteral '_')) (EmptyStmt)) (else (AssignStmt "
            "(NameExpr x) (IntLiteral 2)) (CallStmt (NameExpr y))))");
  EXPECT_EQ(StmtDump("case i of 1: a; 2: b; end"),
            "(CaseStmt (NameExpr i) (arm (labels (IntLiteral 1)) (CallStmt (NameExpr a))) (arm "
            "(labels (IntLiteral 2)) (CallStmt (NameExpr b))))");
}

TEST(Statements, CaseArmIfWithSemicolonElseIsTheCaseElse) {
  EXPECT_EQ(StmtDump("case i of 1: if a then b; else c end"),
            "(CaseStmt (NameExpr i) (arm (labels (IntLiteral 1)) (IfStmt (NameExpr a) "
            "(CallStmt (NameExpr b)))) (else (CallStmt (NameExpr c))))");
  EXPECT_EQ(StmtDump("case i of 1: if a then b else c end"),
            "(CaseStmt (NameExpr i) (arm (labels (IntLiteral 1)) (IfStmt (NameExpr a) "
            "(CallStmt (NameExpr b)) (CallStmt (NameExpr c)))))");
}

TEST(Statements, Loops) {
  EXPECT_EQ(StmtDump("while i < 10 do Inc(i)"),
            "(WhileStmt (BinaryExpr < (NameExpr i) (IntLiteral 10)) (CallStmt (CallExpr "
            "(NameExpr Inc) (NameExpr i))))");
  EXPECT_EQ(StmtDump("repeat a; b until done"),
            "(RepeatStmt (body (CallStmt (NameExpr a)) (CallStmt (NameExpr b))) (NameExpr "
            "done))");
  EXPECT_EQ(StmtDump("for i := 1 to n do s := s + i"),
            "(ForStmt (NameExpr i) (IntLiteral 1) to (NameExpr n) (AssignStmt (NameExpr s) "
            "(BinaryExpr + (NameExpr s) (NameExpr i))))");
  EXPECT_EQ(StmtDump("for c := 'z' downto 'a' do ;"),
            "(ForStmt (NameExpr c) (StringLiteral 'z') downto (StringLiteral 'a') (EmptyStmt))");
}

TEST(Statements, WithSeveralRecords) {
  EXPECT_EQ(StmtDump("with a, b^.c do x := y"),
            "(WithStmt (records (NameExpr a) (FieldExpr (DerefExpr (NameExpr b)) c)) "
            "(AssignStmt (NameExpr x) (NameExpr y)))");
}

TEST(Statements, GotoAndLabels) {
  Parsed p("program p; label 10, Done;\nbegin\n10: i := i + 1;\nif i < 5 then goto 10;\n"
           "goto Done;\nDone:\nend.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Stmt(0), "(LabeledStmt 10 (AssignStmt (NameExpr i) (BinaryExpr + (NameExpr i) "
                       "(IntLiteral 1))))");
  EXPECT_EQ(p.Stmt(1), "(IfStmt (BinaryExpr < (NameExpr i) (IntLiteral 5)) (GotoStmt 10))");
  EXPECT_EQ(p.Stmt(2), "(GotoStmt Done)");
  EXPECT_EQ(p.Stmt(3), "(LabeledStmt Done (EmptyStmt))");
}

TEST(Statements, AsmAndInlineAreNodesWithDiagnostics) {
  Parsed p("program p;\nbegin\n  asm\n    mov ax, 1\n  end;\n  inline($90/$90);\n  x := 1\n"
           "end.");
  EXPECT_EQ(p.Diags(), "3:3: inline assembler ('asm') is not supported\n"
                       "6:3: an 'inline' statement (machine code) is not supported\n");
  EXPECT_EQ(p.Stmt(0), "(AsmStmt)");
  EXPECT_EQ(p.Stmt(1), "(AsmStmt inline)");
  EXPECT_EQ(p.Stmt(2), "(AssignStmt (NameExpr x) (IntLiteral 1))");
}

// Mem[segment:offset]: the index is the segment, `offset` the offset (sema checks the base)
TEST(Statements, MemSegmentOffset) {
  Parsed p("program p;\nbegin\n  Mem[$B800:0] := 65;\n  x := MemW[$40:$17]\nend.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Stmt(0), "(AssignStmt (IndexExpr (NameExpr Mem) (IntLiteral 47104) : (IntLiteral 0)) "
                       "(IntLiteral 65))");
}

TEST(Statements, LocationsAreTheFirstToken) {
  Parsed p("program p;\nbegin\n  x := 1;\n    if a then\n  b\nend.");
  const auto &stmts = p.module->block.body->stmts;
  LineCol a = p.sm.GetLineCol(stmts[0]->loc);
  LineCol b = p.sm.GetLineCol(stmts[1]->loc);
  EXPECT_EQ(a.line, 3u);
  EXPECT_EQ(a.column, 3u);
  EXPECT_EQ(b.line, 4u);
  EXPECT_EQ(b.column, 5u);
}

} // namespace
} // namespace roopc::parse::test
