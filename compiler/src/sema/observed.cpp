// ObservedTypes::Find: the closure of the types the modules observe (observed.hpp).
#include "sema/observed.hpp"

namespace roopc::sema {

void ObservedTypes::add(const Type *t, bool throughPointers) {
  // An observed type's bytes include those of every type stored inside it (not behind a
  // pointer, unless throughPointers): its fields, its elements, an object's ancestors.
  std::vector<const Type *> work{t};
  std::unordered_set<const Type *> seen; // (a type added before may lead to pointers now)
  while (!work.empty()) {
    const Type *x = work.back();
    work.pop_back();
    if (!x || !seen.insert(x).second)
      continue;
    set_.insert(x);
    switch (x->kind) {
    case TypeKind::Array:
      work.push_back(x->base);
      break;
    case TypeKind::Record:
      for (const Field &f : x->fields)
        work.push_back(f.type);
      break;
    case TypeKind::Object:
      for (const Field &f : x->fields)
        work.push_back(f.type);
      if (x->object)
        work.push_back(x->object->parent);
      break;
    case TypeKind::Pointer:
      if (throughPointers)
        work.push_back(x->base);
      break;
    default:
      break; // scalars, strings, sets, pointers, files: nothing inside changes
    }
  }
}

ObservedTypes ObservedTypes::Find(const std::vector<Module> &modules, bool unitAlone) {
  ObservedTypes plan;
  plan.all_ = false;
  for (const Module &mod : modules) {
    if (!mod.checked)
      continue;
    for (const Type *t : mod.checked->observedTypes)
      plan.add(t);
    if (!mod.builtin)
      for (const Type *t : mod.checked->externalTypes)
        plan.add(t, true);
  }
  for (const Module &mod : modules) {
    const CheckedProgram *m = mod.checked;
    // a runtime unit's types are declared by the runtime's C++ in TP's layout; units
    // translated without their program cannot know how programs will use their interfaces
    if (!m || !m->globalScope || (m->runtimeHeader.empty() && !unitAlone))
      continue;
    for (const Symbol *s : m->globalScope->ordered)
      if (s->exported && s->type &&
          (s->kind == Symbol::Kind::TypeName || s->kind == Symbol::Kind::Variable))
        plan.add(s->type);
  }
  return plan;
}

} // namespace roopc::sema
