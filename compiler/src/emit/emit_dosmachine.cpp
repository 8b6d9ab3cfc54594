// The Emitter's side of the DOS machine (docs/codegen.md, "The DOS machine"):
//   var Screen: TScreen absolute $B800:0  ->  an accessor, each use `Screen()`:
//       inline TScreen &Screen(pas::Loc loc = pas::Loc::current()) {
//         return pas::Absolute<TScreen>(0xB800, 0x0000, loc); } // absolute $B800:$0000
//   var B: array[0..3] of Byte absolute L  ->  TBytes &B = pas::Reinterpret<TBytes>(L);
//   Mem[S:O], MemW, MemL  ->  pas::Mem(S, O) (a reference), Port[P] -> pas::Port(P)
//   Seg(X), Ofs(X)  ->  pas::Seg(&X); Ptr(S, O) -> pas::Ptr(S, O); CSeg -> pas::CSeg()
//   procedure Tick(AX: Word); interrupt  ->  void Tick(pas::InterruptFrame &intr_frame_),
//       whose body starts `pas::word &AX = intr_frame_.AX;`
// and `pas::Poll();` in the loops of a module with interrupt procedures. (TP's stack check,
// {$S+}, needs no code: the runtime reports the fault at the stack's end as error 202.)
#include "emit/emitter.hpp"

#include <cstdio>

namespace roopc::emit {

using namespace roopc::sema;

namespace {

std::string Hex4(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%04X", v);
  return buf;
}

std::string Dollar4(unsigned v) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "$%04X", v);
  return buf;
}

} // namespace

const AbsoluteAt *Emitter::absoluteOf(const Symbol &s) const {
  auto it = p_.absolutes.find(&s);
  return it == p_.absolutes.end() ? nullptr : &it->second;
}

std::string Emitter::variableRef(const Symbol &s) const {
  const AbsoluteAt *a = absoluteOf(s);
  if (a && !a->variable)
    return symbolName(s) + "()"; // an accessor: the memory may change under the program
  return symbolName(s);
}

bool Emitter::emitAbsoluteVar(const std::vector<Symbol *> &syms, DeclMode mode) {
  const AbsoluteAt *a = absoluteOf(*syms[0]);
  if (!a)
    return false;
  const std::string type = cppType(syms[0]->type);
  for (const Symbol *sym : syms) {
    const std::string name = CppName(sym->name);
    if (!a->variable) {
      // at a fixed address: an accessor (in a unit's header when it is in the interface)
      if (mode == DeclMode::InterfaceDefinitions)
        continue;
      const std::string call = "return pas::Absolute<" + type + ">(" + Hex4(a->segment) + ", " +
                               Hex4(a->offset) + ", loc);";
      const std::string note = " // absolute " + Dollar4(a->segment) + ":" + Dollar4(a->offset);
      if (mode == DeclMode::Local)
        w_.line("auto " + name + " = [](pas::Loc loc = pas::Loc::current()) -> " + type +
                " & { " + call + " };" + note);
      else
        w_.line("inline " + type + " &" + name + "(pas::Loc loc = pas::Loc::current()) { " + call +
                " }" + note);
      continue;
    }
    // over another variable: a reference to its storage, seen as this type
    if (mode == DeclMode::Interface) {
      w_.line("extern " + type + " &" + name + ";");
      continue;
    }
    w_.line(type + " &" + name + " = pas::Reinterpret<" + type + ">(" + expr(*a->variable).text +
            ");");
  }
  return true;
}

CppExpr Emitter::machineIndex(const ast::IndexExpr &e, const BuiltinInfo &b) {
  std::string s = std::string(b.cppName) + "(" + expr(*e.indices.front()).text;
  if (e.offset)
    s += ", " + expr(*e.offset).text;
  return {s + ")"};
}

// Special argument shapes of Seg and Ofs before the general rule (helper objects: the
// identity word of a VMT, Ofs(TypeOf(T)^)); true when the argument was one.
bool Emitter::segOfsSpecialForm(const BuiltinInfo &b, const ast::Expr &arg, CppExpr &out) {
  (void)b;
  (void)arg;
  (void)out;
  return false;
}

CppExpr Emitter::machineBuiltin(const BuiltinInfo &b, const std::vector<ast::ExprPtr> *args) {
  switch (b.id) {
  case Builtin::Seg:
  case Builtin::Ofs: {
    CppExpr special;
    if (segOfsSpecialForm(b, *(*args)[0], special))
      return special;
    return {std::string(b.cppName) + "(" + addressOf(*(*args)[0]).text + ")"};
  }
  case Builtin::Ptr:
    return {"pas::Ptr(" + expr(*(*args)[0]).text + ", " + expr(*(*args)[1]).text + ")"};
  default: // CSeg, DSeg, SSeg, SPtr, PrefixSeg
    return {std::string(b.cppName) + "()"};
  }
}

std::string Emitter::interruptParams() const { return "pas::InterruptFrame &intr_frame_"; }

void Emitter::interruptPrologue(const Routine &r) {
  if (r.interrupt)
    for (const Param &p : r.params)
      for (const char *reg : {"Flags", "CS", "IP", "AX", "BX", "CX", "DX", "SI", "DI", "DS", "ES",
                              "BP"})
        if (ast::SameName(p.name, reg))
          w_.line("[[maybe_unused]] pas::word &" + CppName(p.name) + " = intr_frame_." + reg + ";");
}

void Emitter::pollInLoop() {
  if (p_.hasInterruptProcedures)
    w_.line("pas::Poll(); // a safe point for the timer's interrupt procedures");
}

} // namespace roopc::emit
