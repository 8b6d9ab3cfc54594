// The Emitter's share of TP's Objects unit (docs/codegen.md, "The Objects unit"):
//   @Nested          -> Nested_far.address(): a pas::LocalCode declared beside the lambda, so
//                       that TCollection.ForEach can call the nested routine in its frame;
//   @T.M             -> pas::CodeOf<T, Root, &T::M>(): the method's code as a descriptor;
//   Ofs(TypeOf(T)^)  -> pas::VmtOfs<T, Root>(): the type's VMT identity word;
// and TObject.Init's zero-fill: ZeroFields_() in every object type rooted in the Objects unit's
// TObject, called first thing in TObject::Init.
#include "emit/emitter.hpp"

namespace roopc::emit {

using namespace roopc::sema;

namespace {

bool HoldsFileEA(const Type *t) {
  if (!t)
    return false;
  switch (t->kind) {
  case TypeKind::File:
  case TypeKind::Text:
    return true;
  case TypeKind::Array:
    return HoldsFileEA(t->base);
  case TypeKind::Record:
  case TypeKind::Object:
    for (const Field &f : t->fields)
      if (HoldsFileEA(f.type))
        return true;
    return false;
  default:
    return false;
  }
}

} // namespace

std::string Emitter::localCodeName(const Routine &r) const { return CppName(r.name) + "_far"; }

// Declared where the nested routine's name first exists (after its lambda, or after the
// std::function of a routine called before its body is complete), once.
void Emitter::emitLocalCode(const Routine &r) {
  if (!r.addressTaken || !localCodes_.insert(&r).second)
    return;
  w_.line("pas::LocalCode " + localCodeName(r) + "{" + CppName(r.name) +
          "}; // @" + r.name + ": its address with this frame");
}

CppExpr Emitter::methodCode(const ast::Expr &x) {
  const ExprInfo &xi = p_.info(x);
  const std::string t = cppType(xi.staticOwner);
  return {"pas::CodeOf<" + t + ", " + rootType(xi.staticOwner) + ", &" + t +
          "::" + CppName(xi.method->name) + ">()"};
}

CppExpr Emitter::vmtOffset(const std::vector<ast::ExprPtr> &args) {
  const ast::Expr *a = args[0].get();
  while (const auto *p = ast::As<ast::ParenExpr>(a))
    a = p->inner.get();
  const auto *deref = ast::As<ast::DerefExpr>(a);
  const ast::Expr *c = deref ? deref->operand.get() : nullptr;
  while (const auto *p = c ? ast::As<ast::ParenExpr>(c) : nullptr)
    c = p->inner.get();
  const auto *call = c ? ast::As<ast::CallExpr>(c) : nullptr;
  if (!call || call->args.size() != 1)
    return {"pas::word(0)"};
  const ast::Expr &x = *call->args[0];
  const ExprInfo &xi = p_.info(x);
  if (xi.ref == RefKind::TypeName)
    return {"pas::VmtOfs<" + cppType(xi.type) + ", " + rootType(xi.type) + ">()"};
  return {"pas::VmtOfsOf(" + expr(x).text + ")"};
}

std::string Emitter::rootType(const Type *t) const {
  while (t && t->object && t->object->parent)
    t = t->object->parent;
  return cppType(t);
}

// TP's TObject.Init zero-fills the whole object after its VMT link, whatever its type: each
// type clears its own fields after its ancestor's (file fields excepted: a file variable
// holds the runtime's state, and TP's zeroed one was unusable anyway).
void Emitter::emitZeroFields(const Type *t) {
  const ObjectInfo &o = *t->object;
  if (!o.zeroInit)
    return;
  std::vector<std::string> lines;
  for (const Field &f : t->fields)
    if (!HoldsFileEA(f.type))
      lines.push_back(CppName(f.name) + " = decltype(" + CppName(f.name) + "){};");
  if (o.parent && lines.empty())
    return; // the ancestor's clears everything there is
  w_.line("// TObject.Init (unit Objects) zero-fills every field, as TP's does");
  w_.open(o.parent ? "void ZeroFields_() override" : "virtual void ZeroFields_()");
  if (o.parent)
    w_.line(cppType(o.parent) + "::ZeroFields_();");
  for (const std::string &l : lines)
    w_.line(l);
  w_.close();
}

bool Emitter::ZeroingInit(const Routine &r) {
  const Method *m = r.method;
  return m && m->kind == Method::Kind::Constructor && m->owner && m->owner->object &&
         m->owner->object->zeroInit && !m->owner->object->parent &&
         ast::SameName(m->name, "Init");
}

} // namespace roopc::emit
