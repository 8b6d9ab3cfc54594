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
bool Emitter::pcharBinary(const ast::BinaryExpr &e, CppExpr &out) {
  const Type *lt = p_.info(*e.lhs).type;
  const Type *rt = p_.info(*e.rhs).type;
  const bool lp = IsCharPointer(lt), rp = IsCharPointer(rt);
  if (!lp && !rp)
    return false;
  if (e.op == ast::BinaryOp::Sub && lp && rp) {
    out = {"pas::PCharDiff(" + expr(*e.lhs).text + ", " + expr(*e.rhs).text + ")"};
    return true;
  }
  if (e.op != ast::BinaryOp::Add && e.op != ast::BinaryOp::Sub)
    return false;
  const char *op = e.op == ast::BinaryOp::Add ? " + " : " - ";
  out = {sub(*e.lhs, kAdditive) + op + sub(*e.rhs, kAdditive + 1), kAdditive};
  return true;
}

} // namespace roopc::emit
