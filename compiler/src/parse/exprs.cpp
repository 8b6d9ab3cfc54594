// Expressions with Pascal's four precedence levels (unary; multiplying; adding; relational),
// designators with their selectors (.field [index] ^ (args)), set constructors, string
// constants assembled from quoted pieces, #codes and ^X control characters.
#include "parse/parser.hpp"

namespace roopc::parse {

using diag::DiagId;

namespace {

bool RelOp(TokenKind k, ast::BinaryOp &op) {
  switch (k) {
  case TokenKind::Equal:
    op = ast::BinaryOp::Eq;
    return true;
  case TokenKind::NotEqual:
    op = ast::BinaryOp::Ne;
    return true;
  case TokenKind::Less:
    op = ast::BinaryOp::Lt;
    return true;
  case TokenKind::Greater:
    op = ast::BinaryOp::Gt;
    return true;
  case TokenKind::LessEqual:
    op = ast::BinaryOp::Le;
    return true;
  case TokenKind::GreaterEqual:
    op = ast::BinaryOp::Ge;
    return true;
  case TokenKind::KwIn:
    op = ast::BinaryOp::In;
    return true;
  default:
    return false;
  }
}

bool AddOp(TokenKind k, ast::BinaryOp &op) {
  switch (k) {
  case TokenKind::Plus:
    op = ast::BinaryOp::Add;
    return true;
  case TokenKind::Minus:
    op = ast::BinaryOp::Sub;
    return true;
  case TokenKind::KwOr:
    op = ast::BinaryOp::Or;
    return true;
  case TokenKind::KwXor:
    op = ast::BinaryOp::Xor;
    return true;
  default:
    return false;
  }
}

bool MulOp(TokenKind k, ast::BinaryOp &op) {
  switch (k) {
  case TokenKind::Star:
    op = ast::BinaryOp::Mul;
    return true;
  case TokenKind::Slash:
    op = ast::BinaryOp::RealDiv;
    return true;
  case TokenKind::KwDiv:
    op = ast::BinaryOp::Div;
    return true;
  case TokenKind::KwMod:
    op = ast::BinaryOp::Mod;
    return true;
  case TokenKind::KwAnd:
    op = ast::BinaryOp::And;
    return true;
  case TokenKind::KwShl:
    op = ast::BinaryOp::Shl;
    return true;
  case TokenKind::KwShr:
    op = ast::BinaryOp::Shr;
    return true;
  default:
    return false;
  }
}

bool Adjacent(const Token &a, const Token &b) {
  return a.loc.file == b.loc.file && a.loc.offset + a.length == b.loc.offset;
}

} // namespace

// expression = simple-expression [ ( "=" | "<>" | "<" | ">" | "<=" | ">=" | "in" )
//              simple-expression ]
ast::ExprPtr Parser::ParseExpr(ast::ExprPtr first) {
  DepthGuard guard(*this);
  if (!guard.ok())
    return Error_Expr(Loc());
  ast::ExprPtr lhs = ParseSimpleExpr(std::move(first));
  ast::BinaryOp op;
  if (RelOp(Kind(), op)) {
    auto e = Make<ast::BinaryExpr>(lhs->loc);
    e->op = op;
    e->op_loc = Consume().loc;
    e->lhs = std::move(lhs);
    e->rhs = ParseSimpleExpr();
    return e;
  }
  return lhs;
}

// simple-expression = [ "+" | "-" ] term { ( "+" | "-" | "or" | "xor" ) term }
ast::ExprPtr Parser::ParseSimpleExpr(ast::ExprPtr first) {
  ast::ExprPtr lhs;
  if (!first && (At(TokenKind::Plus) || At(TokenKind::Minus))) {
    auto u = Make<ast::UnaryExpr>(Loc());
    u->op = At(TokenKind::Plus) ? ast::UnaryOp::Plus : ast::UnaryOp::Minus;
    Consume();
    u->operand = ParseTerm();
    lhs = std::move(u);
  } else {
    lhs = ParseTerm(std::move(first));
  }
  ast::BinaryOp op;
  while (AddOp(Kind(), op)) {
    auto e = Make<ast::BinaryExpr>(lhs->loc);
    e->op = op;
    e->op_loc = Consume().loc;
    e->lhs = std::move(lhs);
    e->rhs = ParseTerm();
    lhs = std::move(e);
  }
  return lhs;
}

// term = factor { ( "*" | "/" | "div" | "mod" | "and" | "shl" | "shr" ) factor }
ast::ExprPtr Parser::ParseTerm(ast::ExprPtr first) {
  ast::ExprPtr lhs = first ? std::move(first) : ParseFactor();
  ast::BinaryOp op;
  while (MulOp(Kind(), op)) {
    auto e = Make<ast::BinaryExpr>(lhs->loc);
    e->op = op;
    e->op_loc = Consume().loc;
    e->lhs = std::move(lhs);
    e->rhs = ParseFactor();
    lhs = std::move(e);
  }
  return lhs;
}

// A '^' in factor position directly followed by a letter or one of @ [ ] ^ _ is a control
// character constant (^M is #13), not a pointer operation.
bool Parser::AtControlChar() const {
  if (!At(TokenKind::Caret))
    return false;
  const Token &caret = Tok();
  const Token &next = Tok(1);
  if (!Adjacent(caret, next))
    return false;
  if (next.kind == TokenKind::Identifier)
    return next.length == 1;
  return next.kind == TokenKind::At || next.kind == TokenKind::LBracket ||
         next.kind == TokenKind::RBracket || next.kind == TokenKind::Caret;
}

// string-constant = { quoted-string | "#" code | "^" letter }   (adjacent pieces)
ast::ExprPtr Parser::ParseStringPieces() {
  auto lit = Make<ast::StringLiteral>(Loc());
  const Token *prev = nullptr;
  std::size_t begin = Tok().loc.offset;
  FileId file = Tok().loc.file;
  std::size_t end = begin;
  while (true) {
    if (At(TokenKind::StringLiteral) && (prev == nullptr || Adjacent(*prev, Tok()))) {
      lit->value += tokens_.StringValue(Tok());
      prev = &Consume();
    } else if (AtControlChar() && (prev == nullptr || Adjacent(*prev, Tok()))) {
      Consume(); // ^
      const Token &c = Consume();
      char ch = Spelling(c)[0];
      int code = 0;
      if (ch >= 'a' && ch <= 'z')
        code = ch - 'a' + 1;
      else if (ch >= 'A' && ch <= 'Z')
        code = ch - 'A' + 1;
      else if (ch == '@')
        code = 0;
      else if (ch == '[')
        code = 27;
      else if (ch == ']')
        code = 29;
      else if (ch == '^')
        code = 30;
      else if (ch == '_')
        code = 31;
      lit->value += static_cast<char>(code);
      prev = &c;
    } else {
      break;
    }
    if (prev->loc.file == file)
      end = prev->loc.offset + prev->length;
  }
  lit->spelling = std::string(tokens_.sources().Text(file).substr(begin, end - begin));
  return lit;
}

// factor = designator | unsigned-constant | "nil" | set-constructor | "(" expression ")"
//        | "not" factor | "@" factor | ( "+" | "-" ) factor | "inherited" ident
//        | "string" "(" expression ")" | "file" "(" expression ")"
ast::ExprPtr Parser::ParseFactor() {
  DepthGuard guard(*this);
  if (!guard.ok())
    return Error_Expr(Loc());
  SourceLoc loc = Loc();
  switch (Kind()) {
  case TokenKind::IntLiteral: {
    const Token &t = Consume();
    auto e = Make<ast::IntLiteral>(loc);
    e->value = tokens_.IntValue(t);
    e->spelling = std::string(Spelling(t));
    e->hex = !e->spelling.empty() && e->spelling[0] == '$';
    return e;
  }
  case TokenKind::RealLiteral: {
    const Token &t = Consume();
    auto e = Make<ast::RealLiteral>(loc);
    e->value = tokens_.RealValue(t);
    e->spelling = std::string(Spelling(t));
    return e;
  }
  case TokenKind::StringLiteral:
    return ParseStringPieces();
  case TokenKind::Caret:
    if (AtControlChar())
      return ParseStringPieces();
    break;
  case TokenKind::KwNil:
    Consume();
    return Make<ast::NilLiteral>(loc);
  case TokenKind::LBracket:
    return ParseSelectors(ParseSetConstructor());
  case TokenKind::LParen: {
    Consume();
    auto e = Make<ast::ParenExpr>(loc);
    e->inner = ParseExpr();
    Expect(TokenKind::RParen); // if missing, the enclosing construct resynchronises
    // (a)^ and (a).b are designators; (a)(b) is not Pascal, so no call selector here.
    if (At(TokenKind::LParen))
      return e;
    return ParseSelectors(std::move(e));
  }
  case TokenKind::KwNot:
  case TokenKind::At:
  case TokenKind::Plus:
  case TokenKind::Minus: {
    auto e = Make<ast::UnaryExpr>(loc);
    e->op = At(TokenKind::KwNot)  ? ast::UnaryOp::Not
            : At(TokenKind::At)   ? ast::UnaryOp::AddressOf
            : At(TokenKind::Plus) ? ast::UnaryOp::Plus
                                  : ast::UnaryOp::Minus;
    Consume();
    e->operand = ParseFactor();
    return e;
  }
  case TokenKind::Identifier:
  case TokenKind::KwInherited:
  case TokenKind::KwString:
    return ParseDesignator();
  case TokenKind::KwFile:
    if (Kind(1) == TokenKind::LParen)
      return ParseDesignator(); // file(F): a typecast to the untyped file type
    break;
  default:
    break;
  }
  ErrorHere(DiagId::expected_expression, Found());
  return Error_Expr(loc);
}

// designator = ( ident | "inherited" ident | "string" | "file" ) { selector }
ast::ExprPtr Parser::ParseDesignator() {
  SourceLoc loc = Loc();
  ast::ExprPtr base;
  if (At(TokenKind::KwInherited)) {
    Consume();
    auto e = Make<ast::InheritedExpr>(loc);
    e->method = ParseIdent();
    base = std::move(e);
  } else if (At(TokenKind::KwString) || (At(TokenKind::KwFile) && Kind(1) == TokenKind::LParen)) {
    // string(x), file(F): typecasts to string and to the untyped file type
    auto e = Make<ast::NameExpr>(loc);
    e->name = IdentFrom(Consume());
    base = std::move(e);
  } else if (At(TokenKind::Identifier)) {
    auto e = Make<ast::NameExpr>(loc);
    e->name = IdentFrom(Consume());
    base = std::move(e);
  } else if (At(TokenKind::LParen) || At(TokenKind::At)) {
    return ParseFactor(); // (p)^.x := ... or @P as a statement start: let sema judge
  } else {
    ErrorHere(DiagId::expected_identifier, Found());
    return Error_Expr(loc);
  }
  return ParseSelectors(std::move(base));
}

// selector = "." ident | "[" expression [":" expression] { "," expression } "]" | "^"
//          | "(" args ")"          (the ":" form is Mem[segment:offset])
ast::ExprPtr Parser::ParseSelectors(ast::ExprPtr base) {
  while (true) {
    SourceLoc loc = base->loc;
    if (At(TokenKind::Dot) && Kind(1) == TokenKind::Identifier) {
      Consume();
      auto e = Make<ast::FieldExpr>(loc);
      e->base = std::move(base);
      e->field = IdentFrom(Consume());
      base = std::move(e);
    } else if (At(TokenKind::LBracket)) {
      Consume();
      auto e = Make<ast::IndexExpr>(loc);
      e->base = std::move(base);
      do {
        e->indices.push_back(ParseExpr());
        // Mem[seg:ofs], MemW[...], MemL[...]: sema checks that the base is one of them
        if (!e->offset && Accept(TokenKind::Colon))
          e->offset = ParseExpr();
      } while (Accept(TokenKind::Comma));
      Expect(TokenKind::RBracket);
      base = std::move(e);
    } else if (At(TokenKind::Caret)) {
      Consume();
      auto e = Make<ast::DerefExpr>(loc);
      e->operand = std::move(base);
      base = std::move(e);
    } else if (At(TokenKind::LParen)) {
      DepthGuard guard(*this);
      if (!guard.ok())
        return base;
      Consume();
      auto e = Make<ast::CallExpr>(loc);
      e->callee = std::move(base);
      if (!At(TokenKind::RParen)) {
        do {
          e->args.push_back(ParseCallArg());
        } while (Accept(TokenKind::Comma));
      }
      Expect(TokenKind::RParen);
      base = std::move(e);
    } else {
      return base;
    }
  }
}

// call-arg = expression [ ":" expression [ ":" expression ] ]   (widths only in Write/Str)
ast::ExprPtr Parser::ParseCallArg() {
  ast::ExprPtr value = ParseExpr();
  if (!At(TokenKind::Colon))
    return value;
  auto f = Make<ast::FormatExpr>(value->loc);
  f->value = std::move(value);
  Consume();
  f->width = ParseExpr();
  if (Accept(TokenKind::Colon))
    f->decimals = ParseExpr();
  return f;
}

// set-constructor = "[" [ element { "," element } ] "]";  element = expression [ ".." expression ]
ast::ExprPtr Parser::ParseSetConstructor() {
  auto s = Make<ast::SetExpr>(Consume().loc);
  if (!At(TokenKind::RBracket)) {
    do {
      ast::SetElement el;
      el.low = ParseExpr();
      if (Accept(TokenKind::DotDot))
        el.high = ParseExpr();
      s->elements.push_back(std::move(el));
    } while (Accept(TokenKind::Comma));
  }
  Expect(TokenKind::RBracket);
  return s;
}

} // namespace roopc::parse
