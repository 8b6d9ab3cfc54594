// The Emitter's Turbo Pascal objects (docs/codegen.md, "Objects"): one C++ struct per object
// type (the ancestor as its public base, virtual methods as C++ virtual functions, a virtual
// destructor in every root so that delete through an ancestor pointer is defined), methods
// defined out of class as `T::M`, method calls, New/Dispose with constructors and
// destructors, and TypeOf.
#include "emit/emitter.hpp"

namespace roopc::emit {

using namespace roopc::sema;

namespace {

const char *KindComment(Method::Kind k) {
  switch (k) {
  case Method::Kind::Constructor:
    return "constructor";
  case Method::Kind::Destructor:
    return "destructor";
  default:
    return nullptr;
  }
}

} // namespace

std::string Emitter::methodHead(const Routine &r, const std::string &qualifier) {
  return (r.result ? valueType(r.result) : std::string("void")) + " " + qualifier +
         CppName(r.name) + "(" + paramList(r) + ")";
}

std::unordered_set<std::string> Emitter::MemberNamesOf(const Type *t) const {
  std::unordered_set<std::string> names;
  for (; t && t->object; t = t->object->parent) {
    for (const Field &f : t->fields)
      names.insert(CppName(f.name));
    for (const Method &m : t->object->methods)
      names.insert(CppName(m.name));
  }
  return names;
}

void Emitter::emitObjectType(const ast::ObjectType &node, const Type *t) {
  const ObjectInfo &o = *t->object;
  const std::string name = CppName(t->name);
  std::string head = "struct " + name;
  if (o.parent)
    head += " : " + cppType(o.parent);
  w_.open(head);
  memberNames_ = MemberNamesOf(t);
  // members in source order (TP 6 sections may add fields after methods)
  std::size_t fi = 0, mi = 0;
  std::vector<std::size_t> firstField; // index into t->fields of each field group
  for (const ast::ObjectField &f : node.fields) {
    firstField.push_back(fi);
    fi += f.group.names.size();
  }
  // TP 6's private: C++ keeps the members public (the rule is per module, sema checks it)
  bool inPrivate = false;
  auto privacy = [&](bool isPrivate) {
    if (isPrivate == inPrivate)
      return;
    inPrivate = isPrivate;
    w_.line(isPrivate ? "// private: only this " + std::string(unit_.empty() ? "program" : "unit") +
                            " uses the members below"
                      : "// public");
  };
  std::size_t gi = 0;
  while (gi < node.fields.size() || mi < node.methods.size()) {
    const bool field = mi == node.methods.size() ||
                       (gi < node.fields.size() &&
                        node.fields[gi].group.loc.offset < node.methods[mi].loc.offset);
    if (field) {
      const ast::ObjectField &f = node.fields[gi];
      comments(f.group.leading_comments);
      at(f.group.loc);
      for (std::size_t k = 0; k < f.group.names.size(); ++k) {
        const std::size_t i = firstField[gi] + k;
        if (i >= t->fields.size())
          break;
        const std::string type = componentType(t, t->fields[i].type);
        privacy(o.fieldPrivate[i]);
        w_.line(type + (type.back() == '*' ? "" : " ") + CppName(t->fields[i].name) + ";");
      }
      ++gi;
      continue;
    }
    const std::size_t i = mi++;
    if (i >= o.methods.size())
      continue;
    const Method &m = o.methods[i];
    comments(node.methods[i].leading_comments);
    at(node.methods[i].loc);
    std::string s = methodHead(*m.routine, "");
    if (m.overrides)
      s += " override";
    else if (m.isVirtual)
      s = "virtual " + s;
    s += ";";
    privacy(m.isPrivate);
    const char *note = KindComment(m.kind);
    w_.line(s + (note ? std::string(" // ") + note : ""));
  }
  comments(node.end_comments);
  emitZeroFields(t);
  if (!o.parent) {
    w_.line("// Dispose may delete a descendant through a pointer to this type");
    w_.line("virtual ~" + name + "() = default;");
  }
  memberNames_.clear();
  w_.close(";");
  w_.blank();
}

void Emitter::emitMethod(const ast::RoutineDecl &d, const Routine &r) {
  comments(d);
  at(d);
  memberNames_ = MemberNamesOf(r.objectType);
  w_.open(methodHead(r, CppName(r.objectType->name) + "::"));
  emitRoutineBody(d, r);
  memberNames_.clear();
  w_.close();
  w_.blank();
}

// Whether `e` is (part of) a const parameter: C++ sees it as const, TP lets a method called for
// it change it (TP passes const objects by reference, and the method gets Self by reference).
bool Emitter::rootedInConst(const ast::Expr &e) const {
  const ExprInfo &i = p_.info(e);
  switch (e.kind) {
  case ast::NodeKind::NameExpr:
    if (i.ref == RefKind::Parameter && i.symbol)
      return i.symbol->mode == Param::Mode::Const;
    if (i.ref == RefKind::WithField && i.withBinding >= 0)
      return rootedInConst(*p_.withBindings[static_cast<std::size_t>(i.withBinding)].record);
    return false;
  case ast::NodeKind::FieldExpr:
    return i.ref == RefKind::Field && rootedInConst(*ast::Cast<ast::FieldExpr>(e).base);
  case ast::NodeKind::IndexExpr:
    return rootedInConst(*ast::Cast<ast::IndexExpr>(e).base);
  case ast::NodeKind::ParenExpr:
    return rootedInConst(*ast::Cast<ast::ParenExpr>(e).inner);
  default:
    return false;
  }
}

CppExpr Emitter::methodCall(const ast::Expr &callee, const std::vector<ast::ExprPtr> *args,
                            const ExprInfo &info) {
  const Method *m = info.method;
  if (!m)
    return {"0"};
  const Routine &r = *m->routine;
  std::string s;
  const ExprInfo &ci = p_.info(callee);
  const int withBinding = info.withBinding >= 0 ? info.withBinding : ci.withBinding;
  const Type *staticOwner = info.staticOwner ? info.staticOwner : ci.staticOwner;
  if (staticOwner) {
    // T.M / inherited M: the ancestor's implementation, not a virtual call
    s = cppType(staticOwner) + "::";
  } else if (const auto *f = ast::As<ast::FieldExpr>(&callee)) {
    const ExprInfo &bi = p_.info(*f->base);
    if (bi.ref == RefKind::SelfRef)
      s = "this->";
    else if (const auto *dr = ast::As<ast::DerefExpr>(f->base.get()))
      s = sub(*dr->operand, kPostfix) + "->";
    else if (rootedInConst(*f->base))
      s = "const_cast<" + cppType(bi.type) + " &>(" + expr(*f->base).text + ").";
    else
      s = sub(*f->base, kPostfix) + ".";
  } else if (withBinding >= 0) {
    const WithBinding &b = p_.withBindings[static_cast<std::size_t>(withBinding)];
    if (rootedInConst(*b.record))
      s = "const_cast<" + cppType(b.type) + " &>(" + b.cppName + ").";
    else
      s = b.cppName + ".";
  }
  s += CppName(m->name) + "(";
  if (args)
    for (std::size_t i = 0; i < args->size(); ++i)
      s += (i ? ", " : "") + argument(*(*args)[i], i < r.params.size() ? &r.params[i] : nullptr);
  return {s + ")"};
}

// The arguments of a constructor called through pas::Construct, which forwards them: a value
// for a string parameter is converted first (a string literal or a char does not forward to a
// pas::String by itself).
std::string Emitter::constructorArgs(const ast::Expr &second, const Routine &r) {
  std::string s;
  const auto *c = ast::As<ast::CallExpr>(&second);
  if (!c)
    return s;
  for (std::size_t i = 0; i < c->args.size(); ++i) {
    const Param *p = i < r.params.size() ? &r.params[i] : nullptr;
    std::string a = argument(*c->args[i], p);
    const Type *at = p_.info(*c->args[i]).type;
    if (p && p->mode != Param::Mode::Var && p->type && p->type->kind == TypeKind::String &&
        !(at && at->kind == TypeKind::String && at->maxLen == p->type->maxLen &&
          isStringObject(*c->args[i])))
      a = cppType(p->type) + "(" + a + ")";
    s += ", " + a;
  }
  return s;
}

CppExpr Emitter::newObject(const ast::Expr &callee, const std::vector<ast::ExprPtr> &args,
                           const ExprInfo &info) {
  (void)callee;
  const bool isNew = info.builtin && info.builtin->id == Builtin::New;
  const ExprInfo &first = p_.info(*args[0]);
  // the method call of the second argument: Init(...) or Done(...)
  auto methodOf = [&](const std::string &receiver) -> std::string {
    const ast::Expr &second = *args[1];
    const ExprInfo &si = p_.info(second);
    const std::vector<ast::ExprPtr> *margs = nullptr;
    if (const auto *c = ast::As<ast::CallExpr>(&second))
      margs = &c->args;
    const Routine &r = *si.method->routine;
    std::string s = receiver + CppName(si.method->name) + "(";
    if (margs)
      for (std::size_t i = 0; i < margs->size(); ++i)
        s += (i ? ", " : "") +
             argument(*(*margs)[i], i < r.params.size() ? &r.params[i] : nullptr);
    return s + ")";
  };
  if (isNew && first.ref == RefKind::TypeName) {
    // the function form: P := New(PType[, Init(...)])
    const std::string made = "new " + cppType(first.type->base) + "()";
    if (args.size() < 2)
      return {made};
    const ast::Expr &second = *args[1];
    const ExprInfo &si = p_.info(second);
    return {"pas::Construct(" + made + ", &" + cppType(first.type->base) +
            "::" + CppName(si.method->name) + constructorArgs(second, *si.method->routine) +
            ")"};
  }
  const std::string p = sub(*args[0], kPostfix);
  const Type *pt = first.type;
  if (isNew) { // New(P, Init(...)): allocate, then run the constructor (nil if it fails)
    const ast::Expr &second = *args[1];
    const ExprInfo &si = p_.info(second);
    const std::string type = cppType(pt->base);
    // New(PDerived(P), Init): the variable inside the typecast gets the object
    const ast::Expr *target = args[0].get();
    if (const auto *cast = ast::As<ast::CallExpr>(target);
        cast && first.ref == RefKind::Typecast && cast->args.size() == 1)
      target = cast->args[0].get();
    return {expr(*target).text + " = pas::Construct(new " + type + "(), &" + type +
                "::" + CppName(si.method->name) + constructorArgs(second, *si.method->routine) +
                ")",
            kAssign};
  }
  // Dispose(P, Done(...)): run the destructor, then free
  return {methodOf(p + "->") + ", delete " + p, kComma};
}

// A typed constant of an object type: a C++ class with a virtual destructor is no aggregate, so
// the value is built by an immediately called lambda that sets the fields.
std::string Emitter::objectInitializer(const ast::RecordInit &init, const Type *obj) {
  std::vector<const Field *> fields;
  std::vector<const Type *> chain;
  for (const Type *t = obj; t && t->kind == TypeKind::Object && t->object; t = t->object->parent)
    chain.insert(chain.begin(), t);
  for (const Type *t : chain)
    for (const Field &f : t->fields)
      fields.push_back(&f);
  std::string s = "[] { " + cppType(obj) + " o{}; ";
  for (const ast::FieldInit &f : init.fields)
    for (const Field *fd : fields)
      if (ast::SameName(fd->name, f.field.name) && f.value) {
        s += "o." + CppName(fd->name) + " = " + initializer(*f.value, fd->type) + "; ";
        break;
      }
  return s + "return o; }()";
}

CppExpr Emitter::typeOf(const std::vector<ast::ExprPtr> &args) {
  const ast::Expr &a = *args[0];
  const ExprInfo &ai = p_.info(a);
  if (ai.ref == RefKind::TypeName)
    return {"pas::TypeOf(typeid(" + cppType(ai.type) + "))"};
  return {"pas::TypeOf(" + expr(a).text + ")"};
}

} // namespace roopc::emit
