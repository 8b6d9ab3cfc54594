// The Checker's share of TP's Objects unit (docs/codegen.md, "The Objects unit"): the three
// addresses Turbo Vision's non-visual code takes and C++ has no direct equivalent for.
//   @Nested      a far local routine's address, handed to TCollection.ForEach / FirstThat /
//                LastThat, which call it with the frame of the routine declaring it;
//   @T.M         the code of a method or constructor, as TStreamRec's Load and Store hold it;
//   Ofs(TypeOf(T)^)  the VMT identity of an object type as a word (TStreamRec.VmtLink).
// It also marks the Objects unit's TObject, whose Init zero-fills every field of the object.
#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

namespace {

const ast::Expr *StripParensCA(const ast::Expr *e) {
  while (const auto *p = ast::As<ast::ParenExpr>(e))
    e = p->inner.get();
  return e;
}

bool IsPointerLikeCA(const Type *t) {
  return t && (t->kind == TypeKind::Pointer || t->kind == TypeKind::Nil);
}

} // namespace

// TP passes one parameter of such a routine as the item's pointer (value or const of a pointer
// type), as a reference to the item (var of any type; const of a structured type, which TP
// passes by reference): those are the routines the runtime can call with one item.
const Type *Checker::checkLocalRoutineAddress(Symbol *s, ExprInfo &xi, SourceLoc loc) {
  Routine *r = s->routine;
  bool ok = r->params.size() <= 1 && (!r->result || IsBooleanLike(r->result));
  if (ok && r->params.size() == 1) {
    const Param &p = r->params[0];
    if (!p.type || (p.type->kind == TypeKind::Array && p.type->openArray)) {
      ok = false;
    } else if (p.mode == Param::Mode::Var) {
      ok = true;
    } else if (IsPointerLikeCA(p.type)) {
      ok = true;
    } else if (p.mode == Param::Mode::Const) {
      const bool structured = p.type->kind == TypeKind::String ||
                              p.type->kind == TypeKind::Object ||
                              p.type->kind == TypeKind::Record ||
                              p.type->kind == TypeKind::Array;
      auto l = p.type->kind == TypeKind::Object ? std::nullopt : CppLayout(p.type);
      ok = structured && (p.type->kind == TypeKind::Object || p.type->kind == TypeKind::String ||
                          !l || l->size > 4);
    } else {
      ok = false;
    }
  }
  if (!ok)
    diags_.Report(loc, DiagId::local_address_signature, s->name);
  r->addressTaken = true;
  noteCall(r); // taken before its body is complete: the std::function form
  xi.ref = RefKind::ProcValue;
  xi.routine = r;
  xi.symbol = s;
  xi.type = procTypeOf(r);
  return types_.untypedPointer();
}

const Type *Checker::checkMethodAddress(const ast::Expr &x, ExprInfo &info, SourceLoc loc) {
  const auto *f = ast::As<ast::FieldExpr>(StripParensCA(&x));
  if (!f)
    return nullptr;
  const ast::Expr *base = StripParensCA(f->base.get());
  Symbol *ts = nullptr;
  if (const auto *bn = ast::As<ast::NameExpr>(base)) {
    for (int b : withStack_)
      if (withBindingHas(out_.withBindings[static_cast<std::size_t>(b)], bn->name.name))
        return nullptr; // a field of a with record: not a type name
    ts = scope_->lookup(bn->name.name);
  } else if (const auto *bf = ast::As<ast::FieldExpr>(base)) {
    ts = qualifiedSymbol(*bf); // Unit.T.M
  }
  if (!ts || ts->kind != Symbol::Kind::TypeName || !ts->type ||
      ts->type->kind != TypeKind::Object)
    return nullptr;
  const Type *t = ts->type;
  ExprInfo &bi = infoOf(*base);
  bi.ref = RefKind::TypeName;
  bi.symbol = ts;
  bi.type = t;
  Member m = findMember(t, f->field.name);
  if (!m) {
    diags_.Report(f->field.loc, DiagId::method_not_declared, t->name, f->field.name);
    return types_.error();
  }
  if (!m.method) {
    diags_.Report(f->field.loc, DiagId::field_is_not_method, f->field.name);
    return types_.error();
  }
  checkMemberVisible(m, f->field);
  const Method &method = *m.method;
  const Routine &r = *method.routine;
  bool ok = (method.kind == Method::Kind::Constructor ||
             method.kind == Method::Kind::Procedure) &&
            r.params.size() <= 1;
  if (ok && r.params.size() == 1) {
    const Param &p = r.params[0];
    ok = p.type && !(p.type->kind == TypeKind::Array && p.type->openArray) &&
         (p.mode != Param::Mode::Value || IsPointerLikeCA(p.type));
  }
  if (!ok) {
    diags_.Report(loc, DiagId::method_address_signature, t->name + "." + method.name);
    return types_.error();
  }
  ExprInfo &xi = infoOf(x);
  xi.ref = RefKind::MethodCode;
  xi.symbol = m.symbol;
  xi.method = &method;
  xi.routine = method.routine;
  xi.staticOwner = t; // the type named: its member pointer is taken (T::M, also inherited)
  xi.type = types_.untypedPointer();
  info.ref = RefKind::Value;
  return types_.untypedPointer();
}

// Ofs(TypeOf(T)^): TP's VMT link of T as a data-segment offset, the word TStreamRec.VmtLink
// holds and TStream.Put compares with Ofs(TypeOf(P^)^). roopc gives every object type with a
// VMT a word of its own (the runtime hands them out), so the idiom keeps its meaning whatever
// a general Ofs of data addresses gives. Recognised on the argument's shape, before any other
// meaning of Ofs: null when the argument is not TypeOf(...)^.
const Type *Checker::checkVmtOffset(const ast::Expr &callee,
                                    const std::vector<ast::ExprPtr> &args, ExprInfo &info) {
  if (args.size() != 1)
    return nullptr;
  const auto *deref = ast::As<ast::DerefExpr>(StripParensCA(args[0].get()));
  if (!deref)
    return nullptr;
  const auto *call = ast::As<ast::CallExpr>(StripParensCA(deref->operand.get()));
  if (!call)
    return nullptr;
  const auto *name = ast::As<ast::NameExpr>(call->callee.get());
  if (!name)
    return nullptr;
  Symbol *s = scope_->lookup(name->name.name);
  if (!s || s->kind != Symbol::Kind::Builtin || !s->builtin || s->builtin->id != Builtin::TypeOf)
    return nullptr;
  const Type *t = checkExpr(*call);
  ExprInfo &di = infoOf(*deref);
  di.type = untypedType();
  di.ref = RefKind::Deref;
  (void)callee;
  info.ref = RefKind::VmtOffset;
  info.builtin = s->builtin;
  if (IsError(t))
    return types_.error();
  return types_.integer(IntKind::Word);
}

bool Checker::IsCodeAddressConstant(const ast::Expr &e) {
  const ast::Expr *x = StripParensCA(&e);
  if (infoOf(*x).ref == RefKind::VmtOffset)
    return true;
  const auto *u = ast::As<ast::UnaryExpr>(x);
  if (!u || u->op != ast::UnaryOp::AddressOf)
    return false;
  const ExprInfo &oi = infoOf(*StripParensCA(u->operand.get()));
  if (oi.ref == RefKind::MethodCode)
    return true;
  // @GlobalRoutine: its code address, a constant as in TP
  return oi.ref == RefKind::ProcValue && oi.routine && oi.routine->level == 1;
}

void Checker::markZeroInit(Type *obj) {
  ObjectInfo &o = *obj->object;
  if (o.parent)
    o.zeroInit = o.parent->object && o.parent->object->zeroInit;
  else
    o.zeroInit = Lower(unit_) == "objects" && ast::SameName(obj->name, "TObject");
}

} // namespace roopc::sema
