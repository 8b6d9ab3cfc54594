// Declarations: the label/const/type/var sections, typed constants, procedure and function
// declarations with their parameters and directives, and blocks.
#include "parse/parser.hpp"

namespace roopc::parse {

using diag::DiagId;

// declarations = { label-section | const-section | type-section | var-section
//                | routine-declaration }
void Parser::ParseDeclarations(std::vector<ast::DeclPtr> &decls, DeclContext context) {
  while (!At(TokenKind::EndOfFile)) {
    std::size_t before = Pos();
    switch (Kind()) {
    case TokenKind::KwLabel:
      if (context == DeclContext::Interface) { // TP: labels belong to a block, not an interface
        ErrorHere(DiagId::expected_declaration, Found());
        Consume();
        SyncDeclaration();
        break;
      }
      ParseLabelSection(decls);
      break;
    case TokenKind::KwConst:
      ParseConstSection(decls);
      break;
    case TokenKind::KwType:
      ParseTypeSection(decls);
      break;
    case TokenKind::KwVar:
      ParseVarSection(decls);
      break;
    case TokenKind::KwProcedure:
    case TokenKind::KwFunction:
    case TokenKind::KwConstructor:
    case TokenKind::KwDestructor:
      decls.push_back(ParseRoutineDecl(context));
      break;
    case TokenKind::KwBegin:
    case TokenKind::KwImplementation:
    case TokenKind::KwAsm:
      return;
    case TokenKind::KwEnd:
      if (context == DeclContext::Implementation)
        return;
      [[fallthrough]];
    default:
      if (context == DeclContext::Interface && At(TokenKind::KwEnd))
        return;
      ErrorHere(DiagId::expected_declaration, Found());
      SyncDeclaration();
      break;
    }
    if (Pos() == before)
      Consume(); // never loop without progress
  }
}

// label-section = "label" label { "," label } ";"
void Parser::ParseLabelSection(std::vector<ast::DeclPtr> &decls) {
  std::size_t start = Pos();
  auto d = Make<ast::LabelDecl>(Consume().loc);
  do {
    if (At(TokenKind::IntLiteral)) {
      const Token &t = Consume();
      if (tokens_.IntValue(t) > 9999)
        Report(t.loc, DiagId::label_not_number, Spelling(t));
      d->labels.push_back(IdentFrom(t));
    } else if (At(TokenKind::Identifier)) {
      d->labels.push_back(IdentFrom(Consume()));
    } else {
      ErrorHere(DiagId::expected_label, Found());
      break;
    }
  } while (Accept(TokenKind::Comma));
  if (!Expect(TokenKind::Semicolon))
    SyncDeclaration();
  d->leading_comments = TakeComments(start);
  decls.push_back(std::move(d));
}

// const-section = "const" { ident ( "=" constant | ":" type "=" typed-constant ) ";" }
void Parser::ParseConstSection(std::vector<ast::DeclPtr> &decls) {
  std::size_t start = Pos();
  Consume(); // const
  if (!At(TokenKind::Identifier)) {
    ErrorHere(DiagId::expected_identifier, Found());
    SyncDeclaration();
    return;
  }
  while (AtDeclName({TokenKind::Equal, TokenKind::Colon})) {
    auto d = Make<ast::ConstDecl>(Loc());
    d->name = ParseDeclName();
    if (Accept(TokenKind::Colon)) {
      d->type = ParseType();
      if (Expect(TokenKind::Equal))
        d->value = ParseTypedConstValue();
      else
        d->value = Error_Expr(Loc());
    } else if (Expect(TokenKind::Equal)) {
      d->value = ParseExpr();
    } else {
      d->value = Error_Expr(Loc());
    }
    if (!Expect(TokenKind::Semicolon))
      SyncDeclaration();
    d->leading_comments = TakeComments(start);
    start = Pos();
    decls.push_back(std::move(d));
  }
}

// typed-constant = constant | "(" typed-constant { "," typed-constant } ")"
//                | "(" ident ":" typed-constant { ";" ident ":" typed-constant } [";"] ")"
//                | set-constructor
// A parenthesised single value is an ordinary (parenthesised) expression: `(1 + 2) * 3`.
ast::ExprPtr Parser::ParseTypedConstValue() {
  DepthGuard guard(*this);
  if (!guard.ok())
    return Error_Expr(Loc());
  if (!At(TokenKind::LParen))
    return ParseExpr();
  SourceLoc loc = Loc();
  if (Kind(1) == TokenKind::Identifier && Kind(2) == TokenKind::Colon) {
    Consume(); // (
    auto init = Make<ast::RecordInit>(loc);
    while (At(TokenKind::Identifier)) {
      ast::FieldInit f;
      f.field = IdentFrom(Consume());
      Expect(TokenKind::Colon);
      f.value = ParseTypedConstValue();
      init->fields.push_back(std::move(f));
      if (!Accept(TokenKind::Semicolon))
        break;
    }
    if (!Expect(TokenKind::RParen)) {
      SkipUntil({TokenKind::RParen, TokenKind::Semicolon});
      Accept(TokenKind::RParen);
    }
    return init;
  }
  Consume(); // (
  std::vector<ast::ExprPtr> elements;
  do {
    elements.push_back(ParseTypedConstValue());
  } while (Accept(TokenKind::Comma));
  if (!Expect(TokenKind::RParen)) {
    SkipUntil({TokenKind::RParen, TokenKind::Semicolon});
    Accept(TokenKind::RParen);
  }
  bool single_plain = elements.size() == 1 && !ast::As<ast::ArrayInit>(elements[0].get()) &&
                      !ast::As<ast::RecordInit>(elements[0].get());
  if (single_plain) {
    auto paren = Make<ast::ParenExpr>(loc);
    paren->inner = std::move(elements[0]);
    return ParseExpr(std::move(paren));
  }
  auto init = Make<ast::ArrayInit>(loc);
  init->elements = std::move(elements);
  return init;
}

// type-section = "type" { ident "=" type ";" }
void Parser::ParseTypeSection(std::vector<ast::DeclPtr> &decls) {
  std::size_t start = Pos();
  Consume(); // type
  if (!At(TokenKind::Identifier)) {
    ErrorHere(DiagId::expected_identifier, Found());
    SyncDeclaration();
    return;
  }
  while (AtDeclName({TokenKind::Equal})) {
    auto d = Make<ast::TypeDecl>(Loc());
    d->name = ParseDeclName();
    if (Expect(TokenKind::Equal))
      d->type = ParseType();
    else
      d->type = Make<ast::ErrorType>(Loc());
    if (!Expect(TokenKind::Semicolon))
      SyncDeclaration();
    d->leading_comments = TakeComments(start);
    start = Pos();
    decls.push_back(std::move(d));
  }
}

// var-section = "var" { ident { "," ident } ":" type [ "absolute" ( ident | const ":" const ) ]
//               ";" }
void Parser::ParseVarSection(std::vector<ast::DeclPtr> &decls) {
  std::size_t start = Pos();
  Consume(); // var
  if (!At(TokenKind::Identifier)) {
    ErrorHere(DiagId::expected_identifier, Found());
    SyncDeclaration();
    return;
  }
  while (AtDeclName({TokenKind::Colon, TokenKind::Comma})) {
    auto d = Make<ast::VarDecl>(Loc());
    do {
      d->names.push_back(ParseDeclName());
    } while (Accept(TokenKind::Comma));
    if (Expect(TokenKind::Colon))
      d->type = ParseType();
    else
      d->type = Make<ast::ErrorType>(Loc());
    // absolute-clause = "absolute" ( constant ":" constant | variable-identifier )
    if (AtIdent("absolute")) {
      Consume();
      d->absolute = ParseExpr();
      if (Accept(TokenKind::Colon))
        d->absolute_offset = ParseExpr();
    }
    if (At(TokenKind::Equal)) {
      // `var x: integer = 5;` is Delphi, not TP: TP spells it as a typed constant.
      ErrorHere(DiagId::expected_token,
                "';' (initialised variables are typed constants in "
                "Turbo Pascal)",
                Found());
    }
    if (!Expect(TokenKind::Semicolon))
      SyncDeclaration();
    d->leading_comments = TakeComments(start);
    start = Pos();
    decls.push_back(std::move(d));
  }
}

// routine-declaration = routine-heading ";" { directive ";" } [ block ";" ]
// routine-heading = ( "procedure" | "function" | "constructor" | "destructor" )
//                   ident [ "." ident ] [ parameters ] [ ":" result-type ]
ast::DeclPtr Parser::ParseRoutineDecl(DeclContext context) {
  std::size_t start = Pos();
  auto d = Make<ast::RoutineDecl>(Loc());
  d->heading = ParseRoutineHeading(context != DeclContext::Interface, false);
  if (!Expect(TokenKind::Semicolon))
    SyncDeclaration();
  ParseRoutineDirectives(d->heading, false);
  d->leading_comments = TakeComments(start);
  const ast::RoutineDirectives &dirs = d->heading.directives;
  bool has_body =
      context != DeclContext::Interface && !dirs.forward && !dirs.external && !dirs.inline_;
  if (context == DeclContext::Interface && At(TokenKind::KwBegin)) {
    ErrorHere(DiagId::interface_has_body);
    has_body = true; // parse it anyway, to go on after it
  }
  if (has_body) {
    d->body = ParseBlock(dirs.assembler);
    if (!Expect(TokenKind::Semicolon))
      SyncDeclaration();
  }
  return d;
}

ast::RoutineHeading Parser::ParseRoutineHeading(bool allow_qualified, bool anonymous) {
  ast::RoutineHeading h;
  h.loc = Loc();
  switch (Kind()) {
  case TokenKind::KwFunction:
    h.kind = ast::RoutineKind::Function;
    break;
  case TokenKind::KwConstructor:
    h.kind = ast::RoutineKind::Constructor;
    break;
  case TokenKind::KwDestructor:
    h.kind = ast::RoutineKind::Destructor;
    break;
  default:
    h.kind = ast::RoutineKind::Procedure;
    break;
  }
  Consume();
  if (!anonymous) {
    h.name = ParseIdent();
    if (At(TokenKind::Dot)) {
      if (!allow_qualified)
        ErrorHere(DiagId::expected_token, "'(', ':' or ';'", Found());
      Consume();
      h.object_name = std::move(h.name);
      h.name = ParseIdent();
    }
  }
  if (At(TokenKind::LParen))
    h.params = ParseParams();
  if (Accept(TokenKind::Colon)) {
    if (h.kind != ast::RoutineKind::Function)
      Error(Tok(0).loc, DiagId::expected_token, "';'", "':' (only functions have a result type)");
    h.result = ParseTypeIdent();
  } else if (h.kind == ast::RoutineKind::Function && anonymous) {
    ErrorHere(DiagId::expected_token, "':' and the result type", Found());
  }
  return h;
}

// parameters = "(" parameter-group { ";" parameter-group } ")"
// parameter-group = [ "var" | "const" ] ident { "," ident } [ ":" parameter-type ]
std::vector<ast::ParamGroup> Parser::ParseParams() {
  std::vector<ast::ParamGroup> params;
  Consume(); // (
  if (At(TokenKind::RParen)) {
    ErrorHere(DiagId::expected_identifier, Found());
    Consume();
    return params;
  }
  while (true) {
    ast::ParamGroup g;
    g.loc = Loc();
    if (Accept(TokenKind::KwVar))
      g.mode = ast::ParamMode::Var;
    else if (Accept(TokenKind::KwConst))
      g.mode = ast::ParamMode::Const;
    do {
      ast::Ident id = ParseIdent();
      if (id.empty())
        break;
      g.names.push_back(std::move(id));
    } while (Accept(TokenKind::Comma));
    if (Accept(TokenKind::Colon)) {
      g.type = ParseParamType();
    } else if (g.mode == ast::ParamMode::Value && !g.names.empty()) {
      ErrorHere(DiagId::expected_token, "':' and the parameter type", Found());
    }
    params.push_back(std::move(g));
    if (!Accept(TokenKind::Semicolon))
      break;
  }
  if (!Expect(TokenKind::RParen)) {
    SkipUntil({TokenKind::RParen, TokenKind::Semicolon, TokenKind::Colon});
    Accept(TokenKind::RParen);
  }
  return params;
}

// parameter-type = type-identifier | "string" | "file" | "array" "of" ( type-identifier | "const" )
ast::TypePtr Parser::ParseParamType() {
  if (At(TokenKind::KwArray)) {
    auto t = Make<ast::OpenArrayType>(Consume().loc);
    if (At(TokenKind::LBracket)) {
      ErrorHere(DiagId::expected_token, "'of' (a parameter type must be a type identifier)",
                Found());
      SkipUntil({TokenKind::KwOf, TokenKind::Semicolon, TokenKind::RParen});
    }
    if (Expect(TokenKind::KwOf)) {
      if (!Accept(TokenKind::KwConst))
        t->element = ParseTypeIdent();
    } else {
      t->element = Make<ast::ErrorType>(Loc());
    }
    return t;
  }
  if (At(TokenKind::KwFile)) {
    auto t = Make<ast::FileType>(Consume().loc);
    return t;
  }
  return ParseTypeIdent();
}

// directive = "forward" | "external" [ string-constant ] | "far" | "near" | "assembler"
//           | "interrupt" | "export" | "inline" "(" ... ")" | "virtual" [ constant ]
// Each directive is followed by ";".
void Parser::ParseRoutineDirectives(ast::RoutineHeading &h, bool in_object) {
  ast::RoutineDirectives &d = h.directives;
  while (true) {
    SourceLoc loc = Loc();
    if (AtIdent("forward")) {
      d.forward = true;
      Consume();
    } else if (AtIdent("external")) {
      d.external = true;
      Consume();
      if (!At(TokenKind::Semicolon))
        d.external_name = ParseExpr();
      while (AtIdent("name") || AtIdent("index")) {
        Consume();
        ParseExpr();
      }
    } else if (AtIdent("far")) {
      d.far = true;
      Consume();
    } else if (AtIdent("near")) {
      d.near = true;
      Consume();
    } else if (AtIdent("export")) {
      d.export_ = true;
      Consume();
    } else if (AtIdent("assembler")) {
      d.assembler = true;
      Report(loc, DiagId::not_supported, "an 'assembler' routine (inline assembler)");
      Consume();
    } else if (AtIdent("interrupt")) {
      d.interrupt = true; // sema checks the heading (interrupt procedures are the DOS machine's)
      Consume();
    } else if (At(TokenKind::KwInline)) {
      d.inline_ = true;
      Report(loc, DiagId::not_supported, "an 'inline' routine (machine code)");
      Consume();
      if (Accept(TokenKind::LParen)) {
        SkipUntil({TokenKind::RParen, TokenKind::Semicolon});
        Accept(TokenKind::RParen);
      }
    } else if (AtIdent("virtual")) {
      if (!in_object)
        Report(loc, DiagId::method_needs_object, "virtual");
      d.virtual_ = true;
      Consume();
      if (!At(TokenKind::Semicolon))
        d.virtual_index = ParseExpr();
    } else {
      return;
    }
    if (!Expect(TokenKind::Semicolon)) {
      SyncDeclaration();
      return;
    }
  }
}

// block = declarations ( compound-statement | asm-statement )
std::unique_ptr<ast::Block> Parser::ParseBlock(bool assembler) {
  auto block = std::make_unique<ast::Block>();
  DepthGuard guard(*this);
  if (!guard.ok()) {
    SkipUntil({TokenKind::KwEnd});
    block->body = Make<ast::CompoundStmt>(Loc());
    Accept(TokenKind::KwEnd);
    return block;
  }
  ParseDeclarations(block->decls, DeclContext::Block);
  if (At(TokenKind::KwAsm)) {
    if (!assembler)
      Report(Loc(), DiagId::not_supported, "inline assembler ('asm')");
    block->asm_body = ParseAsm();
    return block;
  }
  if (At(TokenKind::KwBegin)) {
    block->body = ParseCompound();
    return block;
  }
  ErrorHere(DiagId::expected_token, "'begin'", Found());
  block->body = Make<ast::CompoundStmt>(Loc());
  // Recover: a statement list without `begin`.
  if (!At(TokenKind::EndOfFile) && !At(TokenKind::Dot)) {
    ParseStatementList(block->body->stmts, {TokenKind::KwEnd});
    block->body->end_loc = Loc();
    Accept(TokenKind::KwEnd);
  }
  return block;
}

} // namespace roopc::parse
