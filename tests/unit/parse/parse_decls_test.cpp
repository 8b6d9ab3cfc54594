// Parser tests for programs, units and declarations: headings, uses, label/const/type/var
// sections, typed constants, every type form, routines with parameters and directives, nested
// routines, objects and method implementations, comments attached to declarations.
#include "parse_helpers.hpp"

namespace roopc::parse::test {
namespace {

TEST(Program, HeadingUsesAndBody) {
  Parsed p("program Hello(input, output);\nuses Crt, Dos;\nbegin\n  Writeln('hi')\nend.\n");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Dump(), "(Module program Hello (params input output) (uses Crt Dos) (decls) "
                      "(CompoundStmt (CallStmt (CallExpr (NameExpr Writeln) "
                      "(StringLiteral 'hi')))))");
}

TEST(Program, HeadingIsOptional) {
  Parsed p("begin end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Dump(), "(Module program - (uses) (decls) (CompoundStmt (EmptyStmt)))");
}

TEST(Program, NodeIdsAreDense) {
  Parsed p("program p; var x: integer; begin x := 1 + 2 end.");
  EXPECT_GT(p.module->node_count, 5u);
  const auto &assign = ast::Cast<ast::AssignStmt>(*p.module->block.body->stmts[0]);
  EXPECT_LT(assign.id, p.module->node_count);
  EXPECT_NE(assign.id, assign.value->id);
}

TEST(Unit, InterfaceImplementationInitialization) {
  Parsed p("unit Cell;\ninterface\nuses Crt;\nconst Max = 10;\n"
           "procedure Show(x: integer);\nfunction Get: integer;\n"
           "implementation\nuses Dos;\nvar Count: integer;\n"
           "procedure Show(x: integer); begin Writeln(x) end;\n"
           "function Get; begin Get := Count end;\n"
           "begin\n  Count := 0\nend.\n");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Dump(),
            "(Module unit Cell (uses Crt) (interface (ConstDecl Max (IntLiteral 10)) "
            "(RoutineDecl procedure Show (param x (NamedType integer))) "
            "(RoutineDecl function Get (result (NamedType integer)))) "
            "(implementation-uses Dos) (decls (VarDecl Count (NamedType integer)) "
            "(RoutineDecl procedure Show (param x (NamedType integer)) (decls) (CompoundStmt "
            "(CallStmt (CallExpr (NameExpr Writeln) (NameExpr x))))) "
            "(RoutineDecl function Get (decls) (CompoundStmt (AssignStmt (NameExpr Get) "
            "(NameExpr Count))))) (CompoundStmt (AssignStmt (NameExpr Count) (IntLiteral 0))))");
  EXPECT_EQ(p.module->module_kind, ast::ModuleKind::Unit);
}

TEST(Unit, WithoutInitialization) {
  Parsed p("unit U; interface implementation end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.module->block.body, nullptr);
}

TEST(Decls, LabelsConstsVars) {
  Parsed p("program p;\nlabel 10, Done;\nconst N = 10; Greeting = 'Hi'; Neg = -N * 2;\n"
           "var i, j: integer; s: string[20]; t: string;\nbegin end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Decl(0), "(LabelDecl 10 Done)");
  EXPECT_EQ(p.Decl(1), "(ConstDecl N (IntLiteral 10))");
  EXPECT_EQ(p.Decl(2), "(ConstDecl Greeting (StringLiteral 'Hi'))");
  EXPECT_EQ(p.Decl(3), "(ConstDecl Neg (UnaryExpr - (BinaryExpr * (NameExpr N) (IntLiteral 2))))");
  EXPECT_EQ(p.Decl(4), "(VarDecl i j (NamedType integer))");
  EXPECT_EQ(p.Decl(5), "(VarDecl s (StringType (IntLiteral 20)))");
  EXPECT_EQ(p.Decl(6), "(VarDecl t (StringType))");
}

TEST(Decls, TypedConstants) {
  Parsed p("program p; const\n"
           "  A: array[1..3] of integer = (1, 2, 3);\n"
           "  M: array[1..2, 1..2] of real = ((1.0, 0.0), (0.0, 1.0));\n"
           "  R: TPoint = (x: 1; y: -2);\n"
           "  S: set of char = ['a'..'z', '_'];\n"
           "  P: integer = (1 + 2) * 3;\n"
           "  Q: integer = 5;\n"
           "begin end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Decl(0), "(ConstDecl A (ArrayType (index (SubrangeType (IntLiteral 1) "
                       "(IntLiteral 3))) (NamedType integer)) (ArrayInit (IntLiteral 1) "
                       "(IntLiteral 2) (IntLiteral 3)))");
  EXPECT_NE(p.Decl(1).find("(ArrayInit (ArrayInit (RealLiteral 1.0) (RealLiteral 0.0)) "
                           "(ArrayInit (RealLiteral 0.0) (RealLiteral 1.0)))"),
            std::string::npos);
  EXPECT_EQ(p.Decl(2), "(ConstDecl R (NamedType TPoint) (RecordInit x: (IntLiteral 1) y: "
                       "(UnaryExpr - (IntLiteral 2))))");
  EXPECT_EQ(p.Decl(3), "(ConstDecl S (SetType (NamedType char)) (SetExpr (.. (StringLiteral "
                       "'a') (StringLiteral 'z')) (StringLiteral '_')))");
  EXPECT_EQ(p.Decl(4), "(ConstDecl P (NamedType integer) (BinaryExpr * (ParenExpr "
                       "(BinaryExpr + (IntLiteral 1) (IntLiteral 2))) (IntLiteral 3)))");
  EXPECT_EQ(p.Decl(5), "(ConstDecl Q (NamedType integer) (IntLiteral 5))");
}

TEST(Types, AliasSubrangeEnum) {
  EXPECT_EQ(TypeDump("integer"), "(NamedType integer)");
  EXPECT_EQ(TypeDump("Dos.DateTime"), "(NamedType Dos.DateTime)");
  EXPECT_EQ(TypeDump("1..10"), "(SubrangeType (IntLiteral 1) (IntLiteral 10))");
  EXPECT_EQ(TypeDump("'a'..'z'"), "(SubrangeType (StringLiteral 'a') (StringLiteral 'z'))");
  EXPECT_EQ(TypeDump("-5..Max - 1"), "(SubrangeType (UnaryExpr - (IntLiteral 5)) (BinaryExpr - "
                                     "(NameExpr Max) (IntLiteral 1)))");
  EXPECT_EQ(TypeDump("Red..Blue"), "(SubrangeType (NameExpr Red) (NameExpr Blue))");
  EXPECT_EQ(TypeDump("(Red, Green, Blue)"), "(EnumType Red Green Blue)");
}

TEST(Types, Arrays) {
  EXPECT_EQ(TypeDump("array[1..4, 1..4] of real"),
            "(ArrayType (index (SubrangeType (IntLiteral 1) (IntLiteral 4)) (SubrangeType "
            "(IntLiteral 1) (IntLiteral 4))) (NamedType real))");
  EXPECT_EQ(TypeDump("array[char] of boolean"),
            "(ArrayType (index (NamedType char)) (NamedType boolean))");
  EXPECT_EQ(TypeDump("packed array[Color] of array[Boolean] of byte"),
            "(ArrayType packed (index (NamedType Color)) (ArrayType (index (NamedType "
            "Boolean)) (NamedType byte)))");
  EXPECT_EQ(TypeDump("array(.1..2.) of integer"),
            "(ArrayType (index (SubrangeType (IntLiteral 1) (IntLiteral 2))) (NamedType "
            "integer))");
}

TEST(Types, RecordsWithVariants) {
  EXPECT_EQ(TypeDump("record x, y: integer; end"), "(RecordType (field x y (NamedType integer)))");
  EXPECT_EQ(TypeDump("record end"), "(RecordType)");
  EXPECT_EQ(TypeDump("record name: string[10]; case kind: byte of 0: (r: real); "
                     "1, 2: (a, b: integer; case boolean of true: (c: char)); 3: () end"),
            "(RecordType (field name (StringType (IntLiteral 10))) (case kind (NamedType byte) "
            "(variant (labels (IntLiteral 0)) (field r (NamedType real))) (variant (labels "
            "(IntLiteral 1) (IntLiteral 2)) (field a b (NamedType integer)) (case (NamedType "
            "boolean) (variant (labels (NameExpr true)) (field c (NamedType char))))) (variant "
            "(labels (IntLiteral 3)))))");
}

TEST(Types, SetFilePointerProcedural) {
  EXPECT_EQ(TypeDump("set of 0..255"), "(SetType (SubrangeType (IntLiteral 0) (IntLiteral 255)))");
  EXPECT_EQ(TypeDump("file of TRec"), "(FileType (NamedType TRec))");
  EXPECT_EQ(TypeDump("file"), "(FileType)");
  EXPECT_EQ(TypeDump("text"), "(NamedType text)");
  EXPECT_EQ(TypeDump("^TNode"), "(PointerType (NamedType TNode))");
  EXPECT_EQ(TypeDump("procedure(x: integer; var y: real)"),
            "(ProcedureType procedure (param x (NamedType integer)) (var y (NamedType real)))");
  EXPECT_EQ(TypeDump("function(a, b: real): real"),
            "(ProcedureType function (param a b (NamedType real)) (result (NamedType real)))");
  EXPECT_EQ(TypeDump("procedure"), "(ProcedureType procedure)");
}

TEST(Types, Objects) {
  EXPECT_EQ(TypeDump("object(TFrame)\n  x, y: real;\n  constructor Init(a: real);\n"
                     "  destructor Done; virtual;\n  function Area: real; virtual;\n"
                     "  procedure Move(dx: real); virtual 10;\nprivate\n  secret: integer;\n"
                     "  procedure Hidden;\npublic\n  procedure Shown;\nend"),
            "(ObjectType (TFrame) (field x y (NamedType real)) (private-field secret "
            "(NamedType integer)) (method constructor Init (param a (NamedType real))) (method "
            "destructor Done virtual) (method function Area (result (NamedType real)) "
            "virtual) (method procedure Move (param dx (NamedType real)) virtual (IntLiteral "
            "10)) (private-method procedure Hidden) (method procedure Shown))");
  EXPECT_EQ(TypeDump("object end"), "(ObjectType)");
}

TEST(Routines, ParametersOfEveryKind) {
  Parsed p("program p;\nprocedure P(a, b: integer; var c: real; const s: string; var u; "
           "const v; w: array of real; x: array of const; f: file);\nbegin end;\nbegin end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Decl(0),
            "(RoutineDecl procedure P (param a b (NamedType integer)) (var c (NamedType real)) "
            "(const s (StringType)) (var u -) (const v -) (param w (OpenArrayType (NamedType "
            "real))) (param x (OpenArrayType const)) (param f (FileType)) (decls) "
            "(CompoundStmt (EmptyStmt)))");
}

TEST(Routines, DirectivesAndForward) {
  Parsed p("program p;\nprocedure A; forward;\nfunction B(x: integer): longint; far; forward;\n"
           "procedure C; external 'LIB';\nprocedure D; near;\nbegin end;\n"
           "procedure A; begin end;\nfunction B; begin B := 1 end;\nbegin end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Decl(0), "(RoutineDecl procedure A forward)");
  EXPECT_EQ(p.Decl(1), "(RoutineDecl function B (param x (NamedType integer)) (result "
                       "(NamedType longint)) forward far)");
  EXPECT_EQ(p.Decl(2), "(RoutineDecl procedure C external (StringLiteral 'LIB'))");
  EXPECT_EQ(p.Decl(3), "(RoutineDecl procedure D near (decls) (CompoundStmt (EmptyStmt)))");
  EXPECT_EQ(p.Decl(5), "(RoutineDecl function B (decls) (CompoundStmt (AssignStmt (NameExpr "
                       "B) (IntLiteral 1))))");
}

TEST(Routines, NestedToAnyDepth) {
  Parsed p("program p;\nprocedure Outer(n: integer);\n  var a: integer;\n"
           "  procedure Mid;\n    procedure Inner; begin a := n end;\n  begin Inner end;\n"
           "begin Mid end;\nbegin Outer(1) end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Decl(0),
            "(RoutineDecl procedure Outer (param n (NamedType integer)) (decls (VarDecl a "
            "(NamedType integer)) (RoutineDecl procedure Mid (decls (RoutineDecl procedure "
            "Inner (decls) (CompoundStmt (AssignStmt (NameExpr a) (NameExpr n))))) "
            "(CompoundStmt (CallStmt (NameExpr Inner))))) (CompoundStmt (CallStmt (NameExpr "
            "Mid))))");
}

TEST(Routines, MethodImplementations) {
  Parsed p("program p;\nconstructor TFrame.Init(a: real);\nbegin inherited Init; Self.x := "
           "a end;\ndestructor TFrame.Done; begin end;\nbegin end.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Decl(0), "(RoutineDecl constructor TFrame.Init (param a (NamedType real)) "
                       "(decls) (CompoundStmt (CallStmt (InheritedExpr Init)) (AssignStmt "
                       "(FieldExpr (NameExpr Self) x) (NameExpr a))))");
  const auto &d = ast::Cast<ast::RoutineDecl>(*p.module->block.decls[0]);
  EXPECT_EQ(d.heading.object_name.name, "TFrame");
  EXPECT_EQ(d.heading.name.name, "Init");
}

TEST(Routines, UnsupportedDirectivesAreReported) {
  Parsed p("program p;\nprocedure I; interrupt;\nbegin end;\n"
           "procedure M; inline($90/$90);\nprocedure A; assembler;\nasm\n  mov ax, 1\nend;\n"
           "var x: integer absolute $40:$17;\nbegin end.");
  EXPECT_EQ(p.Diags(), "4:14: an 'inline' routine (machine code) is not supported\n"
                       "5:14: an 'assembler' routine (inline assembler) is not supported\n");
  const auto &i = ast::Cast<ast::RoutineDecl>(*p.module->block.decls[0]);
  EXPECT_TRUE(i.heading.directives.interrupt);
  EXPECT_EQ(p.Decl(3), "(VarDecl x (NamedType integer) (absolute (IntLiteral 64) : (IntLiteral 23)))");
  const auto &a = ast::Cast<ast::RoutineDecl>(*p.module->block.decls[2]);
  ASSERT_NE(a.body, nullptr);
  ASSERT_NE(a.body->asm_body, nullptr);
  EXPECT_NE(a.body->asm_body->text.find("mov ax, 1"), std::string::npos);
}

TEST(Comments, AttachedToDeclarationsAndStatements) {
  Parsed p("{ file header }\nprogram p;\n{ the counter }\nvar i: integer; { trailing }\n"
           "(* the main *) procedure P; begin end;\nbegin\n  { set it }\n  i := 1;\n"
           "  { before end }\nend.\n{ after }");
  EXPECT_EQ(p.Diags(), "");
  ASSERT_EQ(p.module->leading_comments.size(), 1u);
  EXPECT_EQ(p.module->leading_comments[0].text, " file header ");
  const auto &var = *p.module->block.decls[0];
  ASSERT_EQ(var.leading_comments.size(), 1u);
  EXPECT_EQ(var.leading_comments[0].text, " the counter ");
  const auto &proc = *p.module->block.decls[1];
  ASSERT_EQ(proc.leading_comments.size(), 2u);
  EXPECT_EQ(proc.leading_comments[0].text, " trailing ");
  EXPECT_TRUE(proc.leading_comments[0].same_line);
  EXPECT_FALSE(proc.leading_comments[1].same_line);
  EXPECT_EQ(proc.leading_comments[1].style, ast::Comment::Style::ParenStar);
  const auto &body = *p.module->block.body;
  ASSERT_EQ(body.stmts[0]->leading_comments.size(), 1u);
  EXPECT_EQ(body.stmts[0]->leading_comments[0].text, " set it ");
  ASSERT_EQ(body.end_comments.size(), 1u);
  EXPECT_EQ(body.end_comments[0].text, " before end ");
  // nothing after the final `end.` is read, comments included (as in TP)
  EXPECT_TRUE(p.module->trailing_comments.empty());
  // The comment's location is its first byte.
  EXPECT_EQ(p.sm.GetLineCol(body.stmts[0]->leading_comments[0].loc).line, 7u);
}

TEST(Directives, CollectedInOrderWithSwitchListsSplit) {
  Parsed p("{$R+,Q-}\nprogram p;\n{$I-}\nbegin\n{$M 16384,0,655360}\nend.");
  EXPECT_EQ(p.Diags(), "");
  ASSERT_EQ(p.module->directives.size(), 4u);
  EXPECT_EQ(p.module->directives[0].name, "R");
  EXPECT_EQ(p.module->directives[0].argument, "+");
  EXPECT_EQ(p.module->directives[1].name, "Q");
  EXPECT_EQ(p.module->directives[1].argument, "-");
  EXPECT_EQ(p.module->directives[2].name, "I");
  EXPECT_EQ(p.module->directives[3].name, "M");
  EXPECT_EQ(p.module->directives[3].argument, "16384,0,655360");
}

TEST(Directives, ConditionalCompilationReachesTheParser) {
  Parsed p("program p;\n{$DEFINE Fast}\nbegin\n{$IFDEF Fast}\n  a := 1\n{$ELSE}\n  b := 2\n"
           "{$ENDIF}\nend.");
  EXPECT_EQ(p.Diags(), "");
  EXPECT_EQ(p.Stmt(0), "(AssignStmt (NameExpr a) (IntLiteral 1))");
}

} // namespace
} // namespace roopc::parse::test
