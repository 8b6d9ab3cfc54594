// The Emitter's statements: one C++ statement per Pascal statement where possible; `for` with
// TP's evaluate-once bounds (pas::ForRange unless the plain loop is safe), `case` as `switch`
// with GNU case ranges, `repeat` as do/while, `with` as references to the records.
#include "emit/emitter.hpp"

namespace roopc::emit {

using namespace roopc::sema;

void Emitter::stmts(const std::vector<ast::StmtPtr> &list) {
  for (const ast::StmtPtr &s : list)
    if (s)
      stmt(*s);
}

std::string Emitter::exitStatement() const {
  if (routineStack_.empty() || !routineStack_.back()->result)
    return "return;";
  return "return " + CppName(routineStack_.back()->name) + "_result;";
}

// The body of if/while/for/with: a compound statement's statements inside the braces the
// caller opened; anything else indented on its own line.
void Emitter::nested(const ast::Stmt &s) {
  if (const auto *c = ast::As<ast::CompoundStmt>(&s)) {
    comments(*c);
    stmts(c->stmts);
    comments(c->end_comments);
    return;
  }
  stmt(s);
}

namespace {

bool IsBlock(const ast::Stmt *s) {
  return s && (s->kind == ast::NodeKind::CompoundStmt || s->kind == ast::NodeKind::EmptyStmt);
}

} // namespace

void Emitter::stmt(const ast::Stmt &s) {
  comments(s);
  if (s.kind == ast::NodeKind::EmptyStmt)
    return;
  at(s);
  switch (s.kind) {
  case ast::NodeKind::EmptyStmt:
    return;
  case ast::NodeKind::AssignStmt:
    assign(ast::Cast<ast::AssignStmt>(s));
    return;
  case ast::NodeKind::CallStmt:
    callStmt(*ast::Cast<ast::CallStmt>(s).call);
    return;
  case ast::NodeKind::CompoundStmt: {
    w_.open("");
    nested(s);
    w_.close();
    return;
  }
  case ast::NodeKind::IfStmt: {
    const ast::IfStmt *i = &ast::Cast<ast::IfStmt>(s);
    std::string head = "if (" + expr(*i->cond).text + ")";
    bool chained = false;
    while (true) {
      if (chained || IsBlock(i->then_stmt.get()) || i->else_stmt) {
        w_.open(head);
        nested(*i->then_stmt);
        w_.dedent();
      } else {
        w_.line(head);
        w_.indent();
        stmt(*i->then_stmt);
        w_.dedent();
        return;
      }
      if (!i->else_stmt) {
        w_.line("}");
        return;
      }
      if (const auto *elseIf = ast::As<ast::IfStmt>(i->else_stmt.get())) {
        comments(*elseIf);
        head = "} else if (" + expr(*elseIf->cond).text + ")";
        i = elseIf;
        chained = true;
        continue;
      }
      w_.line("} else {");
      w_.indent();
      nested(*i->else_stmt);
      w_.close();
      return;
    }
  }
  case ast::NodeKind::CaseStmt:
    caseStmt(ast::Cast<ast::CaseStmt>(s));
    return;
  case ast::NodeKind::WhileStmt: {
    const auto &wh = ast::Cast<ast::WhileStmt>(s);
    loopBody("while (" + expr(*wh.cond).text + ")", *wh.body);
    return;
  }
  case ast::NodeKind::RepeatStmt: {
    const auto &r = ast::Cast<ast::RepeatStmt>(s);
    breakables_.push_back(Breakable{true, ++nextLoopId_, false});
    w_.open("do");
    pollInLoop();
    stmts(r.stmts);
    if (r.until_loc.IsValid())
      w_.setSourceLine(lineOf(r.until_loc));
    w_.close(" while (!" + sub(*r.cond, kUnary) + ");");
    const Breakable b = breakables_.back();
    breakables_.pop_back();
    if (b.needsLabel)
      w_.line("break_" + std::to_string(b.id) + ":;");
    return;
  }
  case ast::NodeKind::ForStmt:
    forStmt(ast::Cast<ast::ForStmt>(s));
    return;
  case ast::NodeKind::WithStmt:
    withStmt(ast::Cast<ast::WithStmt>(s));
    return;
  case ast::NodeKind::GotoStmt: {
    const auto &g = ast::Cast<ast::GotoStmt>(s);
    const bool numeric = !g.label.name.empty() && std::isdigit(static_cast<unsigned char>(
                                                      g.label.name[0]));
    w_.line("goto " + (numeric ? "L_" + g.label.name : CppName(Lower(g.label.name))) + ";");
    return;
  }
  case ast::NodeKind::LabeledStmt: {
    const auto &l = ast::Cast<ast::LabeledStmt>(s);
    const bool numeric = !l.label.name.empty() && std::isdigit(static_cast<unsigned char>(
                                                      l.label.name[0]));
    const std::string label = numeric ? "L_" + l.label.name : CppName(Lower(l.label.name));
    if (!l.stmt || l.stmt->kind == ast::NodeKind::EmptyStmt) {
      w_.line(label + ":;");
      return;
    }
    w_.line(label + ":");
    stmt(*l.stmt);
    return;
  }
  default:
    return;
  }
}

// `s := s + x + y` with s a string variable or parameter: appended in place,
// `pas::AppendTo(s, x, y)`, as fpc does (TP's result: see string.hpp). Only when no other
// operand mentions s or calls a user routine (which could change s between TP's reading of
// it and the concatenation).
bool Emitter::appendAssign(const ast::AssignStmt &s) {
  const ExprInfo &ti = p_.info(*s.target);
  if (s.target->kind != ast::NodeKind::NameExpr || !ti.symbol || !ti.type ||
      ti.type->kind != TypeKind::String ||
      (ti.ref != RefKind::Variable && ti.ref != RefKind::Parameter))
    return false;
  auto unparen = [](const ast::Expr *e) {
    while (const auto *p = ast::As<ast::ParenExpr>(e))
      e = p->inner.get();
    return e;
  };
  // the left spine of string '+': ((s + x) + y) + z gives z, y, x
  std::vector<const ast::Expr *> parts;
  const ast::Expr *e = unparen(s.value.get());
  while (const auto *b = ast::As<ast::BinaryExpr>(e)) {
    const ExprInfo &bi = p_.info(*b);
    if (b->op != ast::BinaryOp::Add || !bi.type || bi.type->kind != TypeKind::String || bi.value)
      return false;
    parts.push_back(b->rhs.get());
    e = unparen(b->lhs.get());
  }
  const ExprInfo &li = p_.info(*e);
  if (parts.empty() || e->kind != ast::NodeKind::NameExpr || li.symbol != ti.symbol ||
      (li.ref != RefKind::Variable && li.ref != RefKind::Parameter))
    return false;
  for (const ast::Expr *x : parts)
    if (!appendablePart(*x, ti.symbol))
      return false;
  std::string call = "pas::AppendTo(" + expr(*s.target).text;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it)
    call += ", " + sub(**it, kAssign);
  w_.line(call + ");");
  return true;
}

// An operand of an in-place append: reads no part of `target` and calls no user routine.
bool Emitter::appendablePart(const ast::Expr &e, const Symbol *target) const {
  const ExprInfo &i = p_.info(e);
  if (i.value && (i.ref == RefKind::Value || i.ref == RefKind::Constant))
    return true;
  auto all = [&](const std::vector<ast::ExprPtr> &xs) {
    for (const ast::ExprPtr &x : xs)
      if (!x || !appendablePart(*x, target))
        return false;
    return true;
  };
  switch (e.kind) {
  case ast::NodeKind::IntLiteral:
  case ast::NodeKind::RealLiteral:
  case ast::NodeKind::StringLiteral:
  case ast::NodeKind::NilLiteral:
    return true;
  case ast::NodeKind::NameExpr:
    switch (i.ref) {
    case RefKind::Variable:
    case RefKind::Parameter:
      return i.symbol != target;
    case RefKind::Constant:
    case RefKind::EnumValue:
    case RefKind::WithField:
    case RefKind::ObjectField:
    case RefKind::SelfRef:
      return true;
    default:
      return false; // a call without parentheses, a function result, ...
    }
  case ast::NodeKind::ParenExpr:
    return appendablePart(*ast::Cast<ast::ParenExpr>(e).inner, target);
  case ast::NodeKind::UnaryExpr: {
    const auto &u = ast::Cast<ast::UnaryExpr>(e);
    return u.op != ast::UnaryOp::AddressOf && appendablePart(*u.operand, target);
  }
  case ast::NodeKind::BinaryExpr: {
    const auto &b = ast::Cast<ast::BinaryExpr>(e);
    return appendablePart(*b.lhs, target) && appendablePart(*b.rhs, target);
  }
  case ast::NodeKind::DerefExpr:
    return appendablePart(*ast::Cast<ast::DerefExpr>(e).operand, target);
  case ast::NodeKind::FieldExpr:
    return i.ref == RefKind::Field && appendablePart(*ast::Cast<ast::FieldExpr>(e).base, target);
  case ast::NodeKind::IndexExpr: {
    const auto &x = ast::Cast<ast::IndexExpr>(e);
    return i.ref == RefKind::Index && appendablePart(*x.base, target) && all(x.indices);
  }
  case ast::NodeKind::CallExpr: {
    const auto &c = ast::Cast<ast::CallExpr>(e);
    if (i.ref != RefKind::BuiltinCall && i.ref != RefKind::Typecast)
      return false;
    return all(c.args);
  }
  default:
    return false;
  }
}

void Emitter::assign(const ast::AssignStmt &s) {
  if (appendAssign(s))
    return;
  // `@P := Ptr`: the procedural variable P takes the routine address Ptr holds
  if (const auto *u = ast::As<ast::UnaryExpr>(s.target.get());
      u && u->op == ast::UnaryOp::AddressOf) {
    const Type *vt = p_.info(*s.value).type;
    const std::string v = expr(*u->operand).text;
    if (vt && vt->kind == TypeKind::Nil)
      w_.line(v + " = nullptr;");
    else
      w_.line(v + " = reinterpret_cast<" + cppType(p_.info(*u->operand).type) + ">(" +
              expr(*s.value).text + ");");
    return;
  }
  const ExprInfo &ti = p_.info(*s.target);
  std::string target;
  if (ti.ref == RefKind::FunctionResult)
    target = CppName(ti.routine->name) + "_result";
  else
    target = lvalue(*s.target);
  // 8- and 16-bit integer targets narrow as TP stores them, so the value may be computed
  // modulo 2^16 (no cast needed on i := i + 1)
  const Type *tt = ti.type;
  const bool loose = IsIntegerLike(tt) && IntBits(IntKindOf(tt)) <= 16;
  std::string value = loose ? exprLoose(*s.value).text : expr(*s.value).text;
  value = converted(*s.value, tt, value); // char arrays, {$X+}'s PChars (emit_pchar.cpp)
  // an untyped pointer (pointer, @x under {$T-}) stored in a typed one
  value = typedPointer(tt, *s.value, value);
  // {$R+}: a value that may lie outside the target's range is checked (run-time error 201)
  const ExprInfo &vi = p_.info(*s.value);
  if (IsOrdinal(tt) && IsOrdinal(vi.type) && !vi.value && rangeChecksAt(s.loc) &&
      (OrdLow(vi.type) < OrdLow(tt) || OrdHigh(vi.type) > OrdHigh(tt)))
    value = "pas::RangeCheck(" + expr(*s.value).text + ", " + std::to_string(OrdLow(tt)) + ", " +
            std::to_string(OrdHigh(tt)) + ")";
  w_.line(target + " = " + value + ";");
}

void Emitter::loopBody(const std::string &head, const ast::Stmt &body) {
  breakables_.push_back(Breakable{true, ++nextLoopId_, false});
  w_.open(head);
  pollInLoop();
  nested(body);
  w_.close();
  const Breakable b = breakables_.back();
  breakables_.pop_back();
  if (b.needsLabel)
    w_.line("break_" + std::to_string(b.id) + ":;");
}

void Emitter::callStmt(const ast::Expr &call) {
  const ExprInfo &info = p_.info(call);
  if (info.ref == RefKind::BuiltinCall && info.builtin && info.builtin->id == Builtin::Exit) {
    w_.line(exitStatement());
    return;
  }
  if (info.ref == RefKind::BuiltinCall && info.builtin && info.builtin->id == Builtin::Fail) {
    w_.line("return false; // Fail");
    return;
  }
  if (info.ref == RefKind::BuiltinCall && info.builtin && info.builtin->id == Builtin::Break) {
    // inside a case (a C++ switch) `break` would leave the switch: jump past the loop instead
    if (!breakables_.empty() && !breakables_.back().loop) {
      for (auto it = breakables_.rbegin(); it != breakables_.rend(); ++it)
        if (it->loop) {
          it->needsLabel = true;
          w_.line("goto break_" + std::to_string(it->id) + ";");
          return;
        }
    }
    w_.line("break;");
    return;
  }
  if (info.ref == RefKind::BuiltinCall && info.builtin &&
      info.builtin->shape == BuiltinShape::NewDispose) {
    const auto *c = ast::As<ast::CallExpr>(&call);
    const ast::Expr &p = *c->args[0];
    const Type *pt = p_.info(p).type;
    // pas::New: heap overflow is error 203 at this line; pas::Dispose(nil) is error 204
    (void)pt;
    w_.line(std::string(info.builtin->id == Builtin::New ? "pas::New(" : "pas::Dispose(") +
            expr(p).text + ");");
    return;
  }
  if (info.ref == RefKind::BuiltinCall && info.builtin && info.builtin->id == Builtin::Continue) {
    w_.line("continue;");
    return;
  }
  w_.line(expr(call).text + ";");
}

void Emitter::caseStmt(const ast::CaseStmt &s) {
  const Type *st = p_.info(*s.selector).type;
  std::string sel = expr(*s.selector).text;
  if (IsBooleanLike(st))
    sel = "static_cast<int>(" + sel + ")";
  breakables_.push_back(Breakable{false, 0, false});
  w_.open("switch (" + sel + ")");
  for (const ast::CaseArm &arm : s.arms) {
    comments(arm.leading_comments);
    for (const ast::CaseLabel &l : arm.labels) {
      const ExprInfo &lo = p_.info(*l.low);
      std::string text = "case " + constant(*lo.value, st).text;
      if (l.high) {
        const ExprInfo &hi = p_.info(*l.high);
        if (hi.value->ord != lo.value->ord)
          text += " ... " + constant(*hi.value, st).text;
      }
      w_.line(text + ":");
    }
    w_.indent();
    if (arm.stmt)
      nested(*arm.stmt);
    w_.line("break;");
    w_.dedent();
  }
  if (s.else_loc.IsValid())
    w_.setSourceLine(lineOf(s.else_loc));
  w_.line("default:");
  w_.indent();
  stmts(s.else_stmts);
  w_.line("break;");
  w_.dedent();
  w_.close();
  breakables_.pop_back();
}

void Emitter::forStmt(const ast::ForStmt &s) {
  const ExprInfo &vi = p_.info(*s.var);
  const Type *vt = vi.type;
  const std::string v = expr(*s.var).text;
  const ExprInfo &stop = p_.info(*s.stop);
  // The plain C++ loop is exact when the bound is a constant strictly inside the variable's
  // range (the increment after the last iteration cannot overflow) and the variable's C++ type
  // has ++/-- (integers and chars).
  const bool plainType = IsIntegerLike(vt) || IsCharLike(vt);
  bool plain = false;
  if (plainType && stop.value && stop.value->kind == ConstValue::Kind::Ordinal)
    plain = s.downto ? stop.value->ord > OrdLow(vt) : stop.value->ord < OrdHigh(vt);
  std::string head;
  if (plain) {
    const bool loose = IsIntegerLike(vt) && IntBits(IntKindOf(vt)) <= 16;
    const std::string start = loose ? exprLoose(*s.start).text : expr(*s.start).text;
    head = "for (" + v + " = " + start + "; " + v + (s.downto ? " >= " : " <= ") +
           sub(*s.stop, kRelational + 1) + "; " + (s.downto ? "--" : "++") + v + ")";
  } else {
    // the range's name: the variable's own (a unit's global is written qualified, u::Row; a
    // field or an element is named after its record or array: with1.Col, Cells[1])
    std::size_t from = 0;
    for (std::size_t k = v.find("::"); k != std::string::npos && k < v.find_first_of(".[");
         k = v.find("::", k + 2))
      from = k + 2;
    std::size_t to = from;
    while (to < v.size() && (std::isalnum(static_cast<unsigned char>(v[to])) || v[to] == '_'))
      ++to;
    const std::string r = v.substr(from, to - from) + "_for";
    head = std::string("for (pas::") + (s.downto ? "ForDownRange " : "ForRange ") + r + "(" + v +
           ", " + expr(*s.start).text + ", " + expr(*s.stop).text + "); " + r + "; " + r +
           ".next())";
  }
  loopBody(head, *s.body);
}

void Emitter::withStmt(const ast::WithStmt &s) {
  auto it = p_.withFirstBinding.find(s.id);
  w_.open("");
  if (it != p_.withFirstBinding.end()) {
    for (std::size_t i = 0; i < s.records.size(); ++i) {
      const WithBinding &b = p_.withBindings[static_cast<std::size_t>(it->second) + i];
      w_.line("auto &" + b.cppName + " = " + expr(*b.record).text + ";");
    }
  }
  nested(*s.body);
  w_.close();
}

} // namespace roopc::emit
