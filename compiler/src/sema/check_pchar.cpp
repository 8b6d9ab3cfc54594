// The Checker's share of TP 7's null-terminated strings, the extended syntax of {$X+} (TP's
// default; the Language Guide's "Using null-terminated strings"):
// - System's PChar = ^Char; every pointer to Char is a character pointer;
// - a string constant (or a char constant) is assignment-compatible with a character pointer:
//   P := 'text' points P at a null-terminated copy;
// - a zero-based character array `array[0..N] of Char` is compatible with a character pointer
//   (it stands for the address of its first element) and can be given a shorter string
//   constant, the rest of it being #0 (typed constants and assignments);
// - P + I, I + P, P - I (a character pointer I characters further or back), P - Q (a Word:
//   the characters between them), P < Q etc. (their addresses), P[I] (the character I after P,
//   a variable), Inc(P[, N]) and Dec(P[, N]);
// - Write/Writeln print character pointers and zero-based character arrays up to the #0, Val,
//   Assign and Rename take them as strings, Read/Readln and Str fill zero-based character
//   arrays with a null-terminated string.
// With {$X-} none of this holds (and a function call is no statement, check_stmt.cpp).
#include "sema/pchar.hpp"

#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

bool IsCharPointer(const Type *t) {
  return t && t->kind == TypeKind::Pointer && t->base && t->base->kind == TypeKind::Char;
}

bool IsZeroBasedCharArray(const Type *t) {
  return t && t->kind == TypeKind::Array && !t->openArray && t->base &&
         t->base->kind == TypeKind::Char && t->index && IsIntegerLike(t->index) &&
         OrdLow(t->index) == 0;
}

// PChar, the `file` of file(F) typecasts and System as a qualifier (issue 14).
void Checker::declarePredefinedIssue14() {
  Type *p = types_.make(TypeKind::Pointer);
  p->base = types_.charType();
  p->name = "PChar";
  p->cppName = "pas::PChar";
  pchar_ = p;
  Symbol *s = symbols_.newSymbol(Symbol::Kind::TypeName, "PChar");
  s->type = p;
  symbols_.declare(scope_, s);
  // `file` in file(F): the parser turns the reserved word into this name only there
  Type *f = types_.make(TypeKind::File);
  f->name = "file";
  Symbol *fs = symbols_.newSymbol(Symbol::Kind::TypeName, "file");
  fs->type = f;
  symbols_.declare(scope_, fs);
  // `System.Close(F)`: the System unit's names, qualified (where a method or a local hides
  // them, as in TP programs with objects that have a Close method)
  Symbol *sys = symbols_.newSymbol(Symbol::Kind::Module, "System");
  sys->unitScope = scope_;
  symbols_.declare(scope_, sys);
}

bool Checker::extendedSyntax(SourceLoc loc) const { return switchOn(loc, "X", true); }

// What assigning `e` (of type `from`) to a `to` needs under the extended syntax, when plain
// assignment compatibility says Incompatible; Incompatible if nothing applies.
Conversion Checker::pcharConversion(const ast::Expr &e, const Type *to, const Type *from) {
  if (!extendedSyntax(e.loc))
    return Conversion::Incompatible;
  const ExprInfo &info = infoOf(e);
  if (IsCharPointer(to)) {
    // a string or char constant: a null-terminated copy of it
    if (info.value && (info.value->kind == ConstValue::Kind::String || IsCharLike(from)))
      return Conversion::StringToPChar;
    // a zero-based character array that is a variable: the address of its first element
    if (IsZeroBasedCharArray(from) &&
        (info.assignable || info.ref == RefKind::Variable || info.ref == RefKind::Parameter))
      return Conversion::CharArrayToPChar;
    return Conversion::Incompatible;
  }
  // a zero-based character array from a shorter string constant: the rest is #0
  if (IsZeroBasedCharArray(to) && info.value &&
      (info.value->kind == ConstValue::Kind::String || IsCharLike(from))) {
    const std::int64_t len = info.value->kind == ConstValue::Kind::String
                                 ? static_cast<std::int64_t>(info.value->str.size())
                                 : 1;
    if (len < OrdCount(to->index))
      return Conversion::StringToCharArray;
  }
  return Conversion::Incompatible;
}

// `const P: PChar = Buf;` with Buf a global zero-based character array: an address constant.
bool Checker::isGlobalCharArray(const ast::Expr &e) {
  const auto *n = ast::As<ast::NameExpr>(&e);
  if (!n)
    return false;
  const ExprInfo &i = infoOf(e);
  return i.ref == RefKind::Variable && i.symbol && i.symbol->level == 0 &&
         IsZeroBasedCharArray(i.type);
}

// P + I, I + P, P - I, P - Q and P < Q (...) on character pointers; null when `e` is none of
// these (the caller reports what does not fit). A zero-based character array variable stands
// for the pointer to its first element there too (`StrEnd(Buf) - Buf`).
const Type *Checker::checkPCharBinary(const ast::BinaryExpr &e, const Type *lt,
                                      const Type *rt) {
  if (!extendedSyntax(e.op_loc))
    return nullptr;
  auto pointerLike = [&](const ast::Expr &x, const Type *t) {
    if (IsCharPointer(t))
      return true;
    const ExprInfo &i = infoOf(x);
    return IsZeroBasedCharArray(t) &&
           (i.assignable || i.ref == RefKind::Variable || i.ref == RefKind::Parameter);
  };
  const bool lp = pointerLike(*e.lhs, lt), rp = pointerLike(*e.rhs, rt);
  if (!lp && !rp)
    return nullptr;
  // the pointer an array operand stands for, and the type of `array + I`
  auto asPointer = [&](const ast::Expr &x, const Type *t) {
    if (IsCharPointer(t))
      return t;
    infoOf(x).conversion = Conversion::CharArrayToPChar;
    return pchar_;
  };
  const Type *r = nullptr;
  switch (e.op) {
  case ast::BinaryOp::Add:
    if (lp && IsIntegerLike(rt))
      r = asPointer(*e.lhs, lt);
    else if (rp && IsIntegerLike(lt))
      r = asPointer(*e.rhs, rt);
    break;
  case ast::BinaryOp::Sub:
    if (lp && IsIntegerLike(rt)) {
      r = asPointer(*e.lhs, lt);
    } else if (lp && rp) {
      asPointer(*e.lhs, lt);
      asPointer(*e.rhs, rt);
      r = types_.integer(IntKind::Word);
    }
    break;
  case ast::BinaryOp::Eq:
  case ast::BinaryOp::Ne:
    // a pointer compared with an array: the array's address (pointers alone go on as usual)
    if (lp && rp && (IsCharPointer(lt) != IsCharPointer(rt))) {
      asPointer(*e.lhs, lt);
      asPointer(*e.rhs, rt);
      r = types_.boolean();
    }
    break;
  case ast::BinaryOp::Lt:
  case ast::BinaryOp::Gt:
  case ast::BinaryOp::Le:
  case ast::BinaryOp::Ge:
    if (lp && rp && (IsCharPointer(lt) || IsCharPointer(rt))) {
      asPointer(*e.lhs, lt);
      asPointer(*e.rhs, rt);
      r = types_.boolean();
    }
    break;
  default:
    break;
  }
  return r;
}

// P[I]: the character I places after where P points (a variable, whatever P is).
const Type *Checker::checkPCharIndex(const ast::Expr &ix, const Type *indexType) {
  if (!IsIntegerLike(indexType)) {
    diags_.Report(ix.loc, DiagId::type_mismatch, "'integer'", quote(indexType));
    return types_.error();
  }
  return types_.charType();
}

// The arguments of standard routines that take null-terminated strings under {$X+}: their
// types as the routine's shape checks them (a string, or an integer for Inc/Dec's pointer),
// and the conversion the emitter applies (PCharToString: the characters up to the #0).
void Checker::pcharBuiltinArgs(const BuiltinInfo &b, const std::vector<ast::ExprPtr> &args,
                               std::vector<const Type *> &types) {
  if (args.empty() || !extendedSyntax(args[0]->loc))
    return;
  auto valueOf = [](const ast::Expr &a) -> const ast::Expr & {
    if (const auto *f = ast::As<ast::FormatExpr>(&a))
      return *f->value;
    return a;
  };
  auto asString = [&](std::size_t i) {
    if (i >= types.size() || !IsNullTerminated(types[i]))
      return;
    types[i] = types_.string255();
    infoOf(valueOf(*args[i])).conversion = Conversion::PCharToString;
  };
  auto zeroArrayTarget = [&](std::size_t i) {
    if (i < types.size() && IsZeroBasedCharArray(types[i]))
      types[i] = types_.string255();
  };
  switch (b.shape) {
  case BuiltinShape::WriteArgs: {
    const Type *t0 = types[0];
    if (t0 && t0->kind == TypeKind::File)
      return; // a typed file's components are written as they are
    for (std::size_t i = t0 && t0->kind == TypeKind::Text ? 1 : 0; i < args.size(); ++i)
      asString(i);
    return;
  }
  case BuiltinShape::ReadArgs: {
    const Type *t0 = types[0];
    if (t0 && t0->kind == TypeKind::File)
      return;
    for (std::size_t i = 0; i < args.size(); ++i)
      zeroArrayTarget(i);
    return;
  }
  case BuiltinShape::StrProc:
    zeroArrayTarget(1);
    return;
  case BuiltinShape::ValProc:
    asString(0);
    return;
  case BuiltinShape::AssignProc:
    asString(1);
    return;
  case BuiltinShape::IncDec:
    if (IsCharPointer(types[0]))
      types[0] = types_.integer(IntKind::LongInt);
    return;
  default:
    return;
  }
}

} // namespace roopc::sema
