// The Checker's Turbo Pascal objects (TP 5.5/6.0): object type declarations (fields, static
// and virtual methods, constructors, destructors, `private`), the rules for redeclaring an
// ancestor's methods, method implementations `T.M` with the object's members visible inside,
// member access `x.f` / `x.M(...)` / `T.M(...)` / `inherited M(...)`, `with` over objects,
// New/Dispose with a constructor or destructor, and TypeOf.
#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

namespace {

Method::Kind KindOf(ast::RoutineKind k) {
  switch (k) {
  case ast::RoutineKind::Procedure:
    return Method::Kind::Procedure;
  case ast::RoutineKind::Function:
    return Method::Kind::Function;
  case ast::RoutineKind::Constructor:
    return Method::Kind::Constructor;
  case ast::RoutineKind::Destructor:
    return Method::Kind::Destructor;
  }
  return Method::Kind::Procedure;
}

const char *KindName(Method::Kind k) {
  switch (k) {
  case Method::Kind::Procedure:
    return "procedure";
  case Method::Kind::Function:
    return "function";
  case Method::Kind::Constructor:
    return "constructor";
  case Method::Kind::Destructor:
    return "destructor";
  }
  return "method";
}

} // namespace

Checker::Member Checker::findMember(const Type *obj, std::string_view name) const {
  for (const Type *t = obj; t && t->kind == TypeKind::Object && t->object;
       t = t->object->parent) {
    const ObjectInfo &o = *t->object;
    for (std::size_t i = 0; i < t->fields.size(); ++i)
      if (ast::SameName(t->fields[i].name, name)) {
        Member m;
        m.owner = t;
        m.symbol = o.fieldSymbols[i];
        m.isPrivate = o.fieldPrivate[i];
        return m;
      }
    for (std::size_t i = 0; i < o.methods.size(); ++i)
      if (ast::SameName(o.methods[i].name, name)) {
        Member m;
        m.owner = t;
        m.symbol = o.methodSymbols[i];
        m.method = &o.methods[i];
        m.isPrivate = o.methods[i].isPrivate;
        return m;
      }
  }
  return {};
}

bool Checker::sameSignature(const Routine &a, const Routine &b) const {
  if (a.params.size() != b.params.size())
    return false;
  for (std::size_t i = 0; i < a.params.size(); ++i)
    if (a.params[i].mode != b.params[i].mode || !SameType(a.params[i].type, b.params[i].type))
      return false;
  if ((a.result == nullptr) != (b.result == nullptr))
    return false;
  return a.result == nullptr || SameType(a.result, b.result);
}

const Type *Checker::currentObject() const {
  for (const Routine *r = routine_; r; r = r->parent)
    if (r->objectType)
      return r->objectType;
  return nullptr;
}

bool Checker::checkMemberVisible(const Member &m, const ast::Ident &name) {
  // TP 6: private members are visible in the whole module that declares the object type
  if (m.isPrivate && m.owner->unit != unit_) {
    diags_.Report(name.loc, DiagId::private_member, name.name, m.owner->name);
    return false;
  }
  return true;
}

// ---- declarations ---------------------------------------------------------------------------

const Type *Checker::resolveObjectType(const ast::ObjectType &node) {
  if (!currentTypeDecl_ || level_ != 0 || !IsError(currentTypeDecl_->type)) {
    diags_.Report(node.loc, DiagId::object_not_global);
    return types_.error();
  }
  Type *obj = types_.makeObject();
  ObjectInfo &o = *obj->object;
  // named now, so that its own methods' parameters can be of this type
  obj->name = currentTypeDecl_->name;
  obj->declared = true;
  obj->declLevel = level_;
  obj->unit = unit_;
  o.declOffset = node.loc.offset;
  currentTypeDecl_->type = obj;
  if (!node.parent.empty()) {
    Symbol *ps = scope_->lookup(node.parent.name);
    if (!ps) {
      diags_.Report(node.parent.loc, DiagId::unknown_identifier, node.parent.name);
    } else if (ps->kind != Symbol::Kind::TypeName || !ps->type ||
               ps->type->kind != TypeKind::Object) {
      if (!(ps->type && IsError(ps->type)))
        diags_.Report(node.parent.loc, DiagId::not_an_object_type, node.parent.name);
    } else if (ps->type == obj) {
      diags_.Report(node.parent.loc, DiagId::not_an_object_type, node.parent.name);
    } else {
      o.parent = ps->type;
      o.hasVmt = ps->type->object->hasVmt;
    }
  }
  markZeroInit(obj);
  for (const ast::ObjectField &f : node.fields) {
    const Type *ft = f.group.type ? resolveType(*f.group.type) : types_.error();
    for (const ast::Ident &n : f.group.names) {
      bool dup = ast::SameName(n.name, "Self");
      for (const Field &own : obj->fields)
        dup = dup || ast::SameName(own.name, n.name);
      if (dup || (o.parent && findMember(o.parent, n.name)))
        diags_.Report(n.loc, DiagId::duplicate_identifier, n.name);
      obj->fields.push_back(Field{n.name, ft, {}});
      o.fieldPrivate.push_back(f.visibility == ast::Visibility::Private);
      Symbol *s = symbols_.newSymbol(Symbol::Kind::Field, n.name);
      s->type = ft;
      s->unit = unit_;
      s->declOffset = n.loc.offset;
      o.fieldSymbols.push_back(s);
    }
  }
  checkObjectMethods(node, obj);
  return obj;
}

void Checker::checkObjectMethods(const ast::ObjectType &node, Type *obj) {
  ObjectInfo &o = *obj->object;
  for (const ast::ObjectMethod &am : node.methods) {
    const ast::RoutineHeading &h = am.heading;
    Routine *r = makeRoutine(h);
    if (h.kind == ast::RoutineKind::Constructor)
      r->result = types_.boolean(); // a constructor call is true unless it called Fail
    r->objectType = obj;
    r->forward = true;
    Method &m = o.methods.emplace_back();
    m.name = h.name.name;
    m.kind = KindOf(h.kind);
    m.isVirtual = h.directives.virtual_;
    m.isPrivate = am.visibility == ast::Visibility::Private;
    m.routine = r;
    m.owner = obj;
    m.declOffset = h.name.loc.offset;
    r->method = &m;
    if (h.kind == ast::RoutineKind::Function && !h.result)
      diags_.Report(h.name.loc, DiagId::missing_result_type, h.name.name);
    if (m.kind == Method::Kind::Constructor && m.isVirtual) {
      diags_.Report(h.loc, DiagId::constructor_virtual);
      m.isVirtual = false;
    }
    if (h.directives.virtual_index)
      notSupported(h.directives.virtual_index->loc, "a dynamic method index");
    bool dup = ast::SameName(m.name, "Self");
    for (const Field &f : obj->fields)
      dup = dup || ast::SameName(f.name, m.name);
    for (std::size_t i = 0; i + 1 < o.methods.size(); ++i)
      dup = dup || ast::SameName(o.methods[i].name, m.name);
    Member inherited = o.parent ? findMember(o.parent, m.name) : Member{};
    if (inherited && !inherited.method)
      dup = true; // a method cannot take the name of an inherited field
    if (dup)
      diags_.Report(h.name.loc, DiagId::duplicate_identifier, m.name);
    if (!dup && inherited && inherited.method->isVirtual) {
      // TP: a virtual method stays virtual, with the very same heading, in every descendant
      if (!m.isVirtual)
        diags_.Report(h.name.loc, DiagId::virtual_redeclared_static, m.name,
                      inherited.owner->name);
      else if (!sameSignature(*r, *inherited.method->routine) ||
               inherited.method->kind != m.kind)
        diags_.Report(h.name.loc, DiagId::virtual_heading_differs, m.name,
                      inherited.owner->name);
      else
        m.overrides = inherited.method;
      m.isVirtual = true;
    }
    if (m.isVirtual)
      o.hasVmt = true;
    Symbol *s = symbols_.newSymbol(Symbol::Kind::Routine, m.name);
    s->routine = r;
    s->unit = unit_;
    s->declOffset = h.name.loc.offset;
    r->symbol = s;
    o.methodSymbols.push_back(s);
    declaredMethods_.emplace_back(&m, h.name.loc);
  }
}

void Checker::checkObjectConstInit(const ast::RecordInit &init, const Type *obj) {
  std::vector<const Field *> fields; // every field in declaration order, ancestors' first
  std::vector<const Type *> chain;
  for (const Type *t = obj; t && t->kind == TypeKind::Object && t->object; t = t->object->parent)
    chain.insert(chain.begin(), t);
  for (const Type *t : chain)
    for (const Field &f : t->fields)
      fields.push_back(&f);
  std::size_t next = 0;
  for (const ast::FieldInit &f : init.fields) {
    std::size_t i = next;
    while (i < fields.size() && !ast::SameName(fields[i]->name, f.field.name))
      ++i;
    if (i == fields.size()) {
      diags_.Report(f.field.loc, DiagId::unknown_field, PascalName(obj), f.field.name);
      continue;
    }
    next = i + 1;
    if (f.value)
      checkTypedConstInit(*f.value, fields[i]->type);
  }
}

Scope *Checker::objectScope(const Type *obj, Scope *parent) {
  Scope *sc = symbols_.pushScope(parent, nullptr);
  // ancestors first: a descendant's member hides the ancestor's of the same name
  std::vector<const Type *> chain;
  for (const Type *t = obj; t && t->kind == TypeKind::Object && t->object; t = t->object->parent)
    chain.push_back(t);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const ObjectInfo &o = *(*it)->object;
    for (Symbol *s : o.fieldSymbols)
      sc->byName[Lower(s->name)] = s;
    for (Symbol *s : o.methodSymbols)
      sc->byName[Lower(s->name)] = s;
  }
  return sc;
}

void Checker::checkMethodImpl(const ast::RoutineDecl &d) {
  const ast::RoutineHeading &h = d.heading;
  Symbol *ts = scope_->lookup(h.object_name.name);
  if (!ts) {
    diags_.Report(h.object_name.loc, DiagId::unknown_identifier, h.object_name.name);
    return;
  }
  if (ts->kind != Symbol::Kind::TypeName || !ts->type || ts->type->kind != TypeKind::Object) {
    if (!(ts->type && IsError(ts->type)))
      diags_.Report(h.object_name.loc, DiagId::not_an_object_type, h.object_name.name);
    return;
  }
  const Type *obj = ts->type;
  if (obj->unit != unit_ || level_ != 0) {
    diags_.Report(h.name.loc, DiagId::method_not_declared, obj->name, h.name.name);
    return;
  }
  Method *m = nullptr;
  for (Method &x : obj->object->methods)
    if (ast::SameName(x.name, h.name.name))
      m = &x;
  if (!m) {
    diags_.Report(h.name.loc, DiagId::method_not_declared, obj->name, h.name.name);
    return;
  }
  if (KindOf(h.kind) != m->kind) {
    diags_.Report(h.loc, DiagId::method_kind_differs, obj->name, m->name, KindName(m->kind),
                  KindName(KindOf(h.kind)));
    return;
  }
  if (m->defined) {
    diags_.Report(h.name.loc, DiagId::method_redefined, obj->name, m->name);
    return;
  }
  if (!d.body) {
    diags_.Report(h.name.loc, DiagId::method_not_declared, obj->name, h.name.name);
    return;
  }
  Routine *r = m->routine;
  if (!h.params.empty() || h.result) {
    // the implementation may repeat the heading; it must then be the same
    Routine *again = makeRoutine(h);
    again->result = r->result && !h.result ? r->result : again->result;
    if (!sameHeading(*r, *again))
      diags_.Report(h.name.loc, DiagId::heading_mismatch, obj->name + "." + m->name);
  }
  m->defined = true;
  r->defined = true;
  out_.routines[d.id] = r;
  checkRoutineBody(d, r, obj);
}

void Checker::checkMethodsImplemented() {
  for (const auto &[m, loc] : declaredMethods_)
    if (!m->defined)
      diags_.Report(loc, DiagId::method_not_implemented, m->owner->name, m->name);
}

// ---- member access --------------------------------------------------------------------------

const Type *Checker::checkMethodArgs(const ast::Expr &callee, const Method &m,
                                     const std::vector<ast::ExprPtr> *args, ExprInfo &info) {
  const Type *t = checkUserCall(callee, m.routine, args, info);
  ExprInfo &self = info;
  self.ref = RefKind::MethodCall;
  self.routine = m.routine;
  self.method = &m;
  return t;
}

const Type *Checker::checkMemberRef(const Member &m, const ast::Expr &e, const ast::Ident &name,
                                    ExprInfo &info, bool asCallee, int withBinding) {
  checkMemberVisible(m, name);
  info.symbol = m.symbol;
  info.withBinding = withBinding;
  if (!m.method) {
    info.ref = withBinding >= 0 ? RefKind::WithField : RefKind::ObjectField;
    info.assignable =
        withBinding < 0 || !out_.withBindings[static_cast<std::size_t>(withBinding)].readOnly;
    return m.symbol->type;
  }
  if (asCallee) {
    info.ref = RefKind::MethodCall;
    info.routine = m.method->routine;
    info.method = m.method;
    return types_.voidType();
  }
  return checkMethodArgs(e, *m.method, nullptr, info);
}

bool Checker::withBindingHas(const WithBinding &b, std::string_view name) const {
  if (b.type->kind == TypeKind::Object)
    return static_cast<bool>(findMember(b.type, name));
  for (const Field &f : b.type->fields)
    if (ast::SameName(f.name, name))
      return true;
  return false;
}

const Type *Checker::checkMember(const ast::FieldExpr &e, const std::vector<ast::ExprPtr> *args,
                                 ExprInfo &info, bool asCallee) {
  // T.M inside a method of T or a descendant: T's implementation, bound statically
  if (const auto *bn = ast::As<ast::NameExpr>(e.base.get())) {
    bool shadowed = false;
    for (int b : withStack_)
      shadowed = shadowed || withBindingHas(out_.withBindings[static_cast<std::size_t>(b)],
                                            bn->name.name);
    Symbol *ts = shadowed ? nullptr : scope_->lookup(bn->name.name);
    if (ts && ts->kind == Symbol::Kind::TypeName && ts->type &&
        ts->type->kind == TypeKind::Object) {
      const Type *t = ts->type;
      ExprInfo &bi = infoOf(*bn);
      bi.ref = RefKind::TypeName;
      bi.symbol = ts;
      bi.type = t;
      const Type *self = currentObject();
      Member m = findMember(t, e.field.name);
      if (!m) {
        diags_.Report(e.field.loc, DiagId::method_not_declared, t->name, e.field.name);
        return types_.error();
      }
      if (!m.method) {
        diags_.Report(e.field.loc, DiagId::field_is_not_method, e.field.name);
        return types_.error();
      }
      if (!self || !IsObjectDescendant(self, t)) {
        diags_.Report(e.loc, DiagId::method_outside_object, t->name + "." + e.field.name,
                      t->name, t->name);
        return types_.error();
      }
      checkMemberVisible(m, e.field);
      const Type *r = checkMethodArgs(e, *m.method, args, info);
      info.staticOwner = m.owner;
      info.symbol = m.symbol;
      return r;
    }
  }
  const Type *bt = checkExpr(*e.base);
  if (IsError(bt))
    return bt;
  Member m = findMember(bt, e.field.name);
  if (!m) {
    diags_.Report(e.field.loc, DiagId::unknown_member, PascalName(bt), e.field.name);
    return types_.error();
  }
  checkMemberVisible(m, e.field);
  info.symbol = m.symbol;
  if (!m.method) {
    if (args) {
      diags_.Report(e.field.loc, DiagId::not_callable, e.field.name);
      return types_.error();
    }
    info.ref = RefKind::Field;
    info.fieldIndex = -1;
    info.assignable = infoOf(*e.base).assignable;
    return m.symbol->type;
  }
  if (asCallee && !args) {
    info.ref = RefKind::MethodCall;
    info.routine = m.method->routine;
    info.method = m.method;
  }
  return checkMethodArgs(e, *m.method, args, info);
}

const Type *Checker::checkInherited(const ast::InheritedExpr &e,
                                    const std::vector<ast::ExprPtr> *args, ExprInfo &info) {
  const Type *self = currentObject();
  if (!self) {
    diags_.Report(e.loc, DiagId::inherited_outside_method);
    return types_.error();
  }
  const Type *parent = self->object->parent;
  Member m = parent ? findMember(parent, e.method.name) : Member{};
  if (!m || !m.method) {
    diags_.Report(e.method.loc, DiagId::no_ancestor_method, self->name, e.method.name);
    return types_.error();
  }
  checkMemberVisible(m, e.method);
  const Type *r = checkMethodArgs(e, *m.method, args, info);
  info.staticOwner = m.owner;
  info.symbol = m.symbol;
  ExprInfo &ei = infoOf(e);
  ei.ref = RefKind::MethodCall;
  ei.method = m.method;
  ei.routine = m.method->routine;
  ei.staticOwner = m.owner;
  return r;
}

// ---- New, Dispose, TypeOf -------------------------------------------------------------------

const Type *Checker::checkNewDispose(const ast::Expr &callee, const BuiltinInfo &b,
                                     const std::vector<ast::ExprPtr> &args, ExprInfo &info,
                                     bool statement, bool &handled) {
  handled = false;
  const bool isNew = b.id == Builtin::New;
  // the function form New(PType[, Init(...)])
  const Type *ptrType = nullptr;
  if (isNew && !statement && !args.empty()) {
    if (const auto *n = ast::As<ast::NameExpr>(args[0].get())) {
      Symbol *s = scope_->lookup(n->name.name);
      if (s && s->kind == Symbol::Kind::TypeName) {
        ptrType = s->type;
        ExprInfo &ai = infoOf(*n);
        ai.ref = RefKind::TypeName;
        ai.symbol = s;
        ai.type = s->type;
      }
    }
    if (!ptrType) {
      diags_.Report(callee.loc, DiagId::procedure_in_expression, b.name);
      for (const ast::ExprPtr &a : args)
        checkExpr(*a);
      handled = true;
      return types_.error();
    }
  }
  if (args.size() != 2 && !ptrType)
    return nullptr; // New(P) / Dispose(P): the plain standard procedure
  handled = true;
  info.ref = RefKind::NewObject;
  info.builtin = &b;
  if (args.size() > 2) {
    diags_.Report(callee.loc, DiagId::bad_builtin_call,
                  std::string("'") + b.name + "' expects at most 2 arguments");
    return types_.error();
  }
  const Type *pt = ptrType;
  if (!pt) {
    pt = checkExpr(*args[0]);
    if (IsError(pt))
      return types_.error();
    if (isNew && !infoOf(*args[0]).assignable) {
      // New(PDerived(P), Init): P (of an ancestor's pointer type) gets the new object
      const auto *cast = ast::As<ast::CallExpr>(args[0].get());
      const ExprInfo &ci = infoOf(*args[0]);
      const bool castOfVariable =
          cast && ci.ref == RefKind::Typecast && cast->args.size() == 1 &&
          infoOf(*cast->args[0]).assignable && pt->kind == TypeKind::Pointer && pt->base &&
          AssignConversion(infoOf(*cast->args[0]).type, pt) == Conversion::None;
      if (!castOfVariable)
        diags_.Report(args[0]->loc, DiagId::var_arg_not_variable, 1, b.name);
    }
  }
  if (IsError(pt))
    return types_.error();
  if (pt->kind != TypeKind::Pointer || !pt->base) {
    diags_.Report(args[0]->loc, DiagId::not_object_pointer, quote(pt));
    return types_.error();
  }
  const Type *result = statement ? types_.voidType() : pt;
  if (args.size() == 1)
    return result; // New(PType)
  const Type *obj = pt->base;
  if (IsError(obj))
    return result;
  if (obj->kind != TypeKind::Object) {
    diags_.Report(args[0]->loc, DiagId::not_object_pointer, quote(pt));
    return types_.error();
  }
  // the second argument names a constructor (New) or destructor (Dispose) of the object
  const ast::Expr &second = *args[1];
  const ast::Expr *name = &second;
  const std::vector<ast::ExprPtr> *callArgs = nullptr;
  if (const auto *c = ast::As<ast::CallExpr>(&second)) {
    name = c->callee.get();
    callArgs = &c->args;
  }
  const auto *n = ast::As<ast::NameExpr>(name);
  if (!n) {
    diags_.Report(second.loc, isNew ? DiagId::constructor_expected : DiagId::destructor_expected,
                  "this expression", obj->name);
    return types_.error();
  }
  Member m = findMember(obj, n->name.name);
  const Method::Kind want = isNew ? Method::Kind::Constructor : Method::Kind::Destructor;
  if (!m) {
    diags_.Report(n->name.loc, DiagId::method_not_declared, obj->name, n->name.name);
    return types_.error();
  }
  if (!m.method || m.method->kind != want) {
    diags_.Report(n->name.loc, isNew ? DiagId::constructor_expected : DiagId::destructor_expected,
                  n->name.name, obj->name);
    return types_.error();
  }
  checkMemberVisible(m, n->name);
  ExprInfo &ci = infoOf(*name);
  ci.ref = RefKind::MethodCall;
  ci.symbol = m.symbol;
  ci.method = m.method;
  ci.routine = m.method->routine;
  ci.type = types_.voidType();
  ExprInfo &si = infoOf(second);
  checkMethodArgs(*name, *m.method, callArgs, si);
  si.type = types_.voidType();
  return result;
}

const Type *Checker::checkTypeOf(const ast::Expr &callee, const std::vector<ast::ExprPtr> *args,
                                 ExprInfo &info) {
  info.ref = RefKind::TypeOfCall;
  if (!args || args->size() != 1) {
    diags_.Report(callee.loc, DiagId::bad_builtin_call, "'TypeOf' expects 1 argument");
    return types_.error();
  }
  const ast::Expr &a = *(*args)[0];
  const Type *t = nullptr;
  if (const auto *n = ast::As<ast::NameExpr>(&a)) {
    Symbol *s = scope_->lookup(n->name.name);
    bool shadowed = false;
    for (int b : withStack_)
      shadowed = shadowed ||
                 withBindingHas(out_.withBindings[static_cast<std::size_t>(b)], n->name.name);
    if (s && !shadowed && s->kind == Symbol::Kind::TypeName) {
      t = s->type;
      ExprInfo &ai = infoOf(a);
      ai.ref = RefKind::TypeName;
      ai.symbol = s;
      ai.type = t;
    }
  } else if (const auto *f = ast::As<ast::FieldExpr>(&a)) {
    // TypeOf(Objects.TCollection): a unit-qualified type name
    if (Symbol *s = qualifiedSymbol(*f); s && s->kind == Symbol::Kind::TypeName) {
      t = s->type;
      ExprInfo &ai = infoOf(a);
      ai.ref = RefKind::TypeName;
      ai.symbol = s;
      ai.type = t;
    }
  }
  if (!t)
    t = checkExpr(a);
  if (IsError(t))
    return types_.untypedPointer();
  if (t->kind != TypeKind::Object || !t->object->hasVmt)
    diags_.Report(a.loc, DiagId::typeof_needs_vmt, quote(t));
  return types_.untypedPointer();
}

} // namespace roopc::sema
