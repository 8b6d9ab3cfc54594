// The Emitter's share of {$X+}'s null-terminated strings (sema/check_pchar.cpp decides, the
// conversions it records in ExprInfo say what to write; runtime: rt/pchar.hpp):
//   P := 'text'      ->  P = pas::PCharLit<"text">();   (a writable null-terminated copy)
//   P := Buf         ->  P = pas::PCharOf(Buf);          (Buf: array[0..N] of Char)
//   Buf := 'ab'      ->  Buf = pas::FromCharsPadded<pas::Array<pas::Char, 0, 9>>("ab");
//   Writeln(P)       ->  pas::Writeln(pas::Output, pas::ZStr(P));   (up to the #0)
//   P + I, P - Q     ->  P + I, pas::PCharDiff(P, Q)
#include "emit/emitter.hpp"
#include "sema/pchar.hpp"

namespace roopc::emit {

using namespace roopc::sema;

std::string Emitter::converted(const ast::Expr &e, const Type *to, const std::string &text) {
  const ExprInfo &i = p_.info(e);
  auto literalBytes = [&]() {
    return i.value->kind == ConstValue::Kind::String
               ? i.value->str
               : std::string(1, static_cast<char>(i.value->ord));
  };
  switch (i.conversion) {
  case Conversion::StringToPChar:
    if (!i.value)
      return text;
    return "pas::PCharLit<" + CppStringLiteral(literalBytes()) + ">()";
  case Conversion::CharArrayToPChar:
    return "pas::PCharOf(" + text + ")";
  case Conversion::PCharToString:
    return "pas::ZStr(" + text + ")";
  case Conversion::StringToCharArray: {
    if (!i.value || !to || to->kind != TypeKind::Array)
      return text;
    const std::string bytes = literalBytes();
    const bool shorter = static_cast<std::int64_t>(bytes.size()) < OrdCount(to->index);
    return std::string(shorter ? "pas::FromCharsPadded<" : "pas::FromChars<") + cppType(to) +
           ">(" + CppStringLiteral(bytes) + ")";
  }
  default:
    return text;
  }
}

// P + I, I + P, P - I (pointer arithmetic in C++ too) and P - Q (a Word in TP).
// (An array operand, marked CharArrayToPChar by sema, is its first element's address.)
bool Emitter::pcharBinary(const ast::BinaryExpr &e, CppExpr &out) {
  auto isArray = [&](const ast::Expr &x) {
    return p_.info(x).conversion == Conversion::CharArrayToPChar;
  };
  const bool lp = IsCharPointer(p_.info(*e.lhs).type) || isArray(*e.lhs);
  const bool rp = IsCharPointer(p_.info(*e.rhs).type) || isArray(*e.rhs);
  if (!lp && !rp)
    return false;
  auto operand = [&](const ast::Expr &x, int prec) {
    return isArray(x) ? "pas::PCharOf(" + expr(x).text + ")" : sub(x, prec);
  };
  if (e.op == ast::BinaryOp::Sub && lp && rp) {
    out = {"pas::PCharDiff(" + operand(*e.lhs, kComma) + ", " + operand(*e.rhs, kComma) + ")"};
    return true;
  }
  if (e.op == ast::BinaryOp::Add || e.op == ast::BinaryOp::Sub) {
    const char *op = e.op == ast::BinaryOp::Add ? " + " : " - ";
    out = {operand(*e.lhs, kAdditive) + op + operand(*e.rhs, kAdditive + 1), kAdditive};
    return true;
  }
  if (!isArray(*e.lhs) && !isArray(*e.rhs))
    return false; // pointer comparisons are plain C++ ones
  const char *op = e.op == ast::BinaryOp::Eq   ? " == "
                   : e.op == ast::BinaryOp::Ne ? " != "
                   : e.op == ast::BinaryOp::Lt ? " < "
                   : e.op == ast::BinaryOp::Gt ? " > "
                   : e.op == ast::BinaryOp::Le ? " <= "
                                               : " >= ";
  const bool eq = e.op == ast::BinaryOp::Eq || e.op == ast::BinaryOp::Ne;
  const int prec = eq ? kEquality : kRelational;
  out = {operand(*e.lhs, prec) + op + operand(*e.rhs, prec + 1), prec};
  return true;
}

} // namespace roopc::emit
