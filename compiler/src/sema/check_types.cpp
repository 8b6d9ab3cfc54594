// The Checker's resolution of type denoters (ast::TypeNode) into semantic types: names,
// string[N], subranges, enumerations, arrays (multi-dimensional, any ordinal index), records.
#include "sema/checker.hpp"

namespace roopc::sema {

using diag::DiagId;

const Type *Checker::resolveType(const ast::TypeNode &t) {
  if (t.id < out_.typeOf.size() && out_.typeOf[t.id])
    return out_.typeOf[t.id];
  const Type *r = resolveTypeUncached(t);
  if (!r)
    r = types_.error();
  if (t.id >= out_.typeOf.size())
    out_.typeOf.resize(t.id + 1, nullptr);
  out_.typeOf[t.id] = r;
  return r;
}

const Type *Checker::resolveOrdinalIndex(const ast::TypeNode &t) {
  const Type *r = resolveType(t);
  if (IsError(r))
    return r;
  if (!IsOrdinal(r)) {
    diags_.Report(t.loc, DiagId::expected_ordinal_type, quote(r));
    return types_.error();
  }
  if (OrdCount(r) > 65536) {
    diags_.Report(t.loc, DiagId::array_too_large);
    return types_.error();
  }
  return r;
}

void Checker::checkFieldList(const ast::FieldList &fields, Type *record) {
  for (const ast::FieldGroup &g : fields.fields) {
    const Type *ft = g.type ? resolveType(*g.type) : types_.error();
    for (const ast::Ident &n : g.names) {
      for (const Field &f : record->fields)
        if (ast::SameName(f.name, n.name))
          diags_.Report(n.loc, DiagId::duplicate_identifier, n.name);
      record->fields.push_back(Field{n.name, ft, {}});
    }
  }
  if (fields.variant) {
    checkVariantPart(*fields.variant, record, {});
    markObserved(record); // the variants overlay each other's bytes
  }
}

void Checker::resolvePendingPointers() {
  for (const PendingPointer &p : pendingPointers_) {
    Symbol *s = scope_->lookup(p.target->name.name);
    if (!s) {
      diags_.Report(p.target->name.loc, DiagId::unknown_identifier, p.target->name.name);
      p.pointer->base = types_.error();
    } else if (s->kind != Symbol::Kind::TypeName) {
      diags_.Report(p.target->name.loc, DiagId::not_a_type, p.target->name.name);
      p.pointer->base = types_.error();
    } else if (s->type && s->type->kind == TypeKind::Pointer) {
      // C++ cannot name a pointer alias before it is declared
      notSupported(p.target->name.loc, "a pointer to a pointer type declared later");
      p.pointer->base = types_.error();
    } else {
      p.pointer->base = s->type;
    }
  }
  pendingPointers_.clear();
}

const Type *Checker::setOf(const Type *element) {
  // a set constructor's type: the set of the elements' whole host type (chars 0..255, an
  // enumeration's values, integers 0..255)
  Type *r = types_.make(TypeKind::Set);
  const Type *host = OrdinalBase(element);
  if (host && host->kind == TypeKind::Integer) {
    Type *bytes = types_.make(TypeKind::Subrange);
    bytes->base = types_.integer(IntKind::Integer);
    bytes->lo = 0;
    bytes->hi = 255;
    bytes->intKind = IntKind::Byte;
    host = bytes;
  }
  r->base = host;
  return r;
}

const Type *Checker::resolveTypeUncached(const ast::TypeNode &t) {
  switch (t.kind) {
  case ast::NodeKind::NamedType: {
    const auto &n = ast::Cast<ast::NamedType>(t);
    Symbol *s = nullptr;
    if (!n.unit.empty()) {
      Symbol *m = scope_->lookup(n.unit.name);
      if (!m || m->kind != Symbol::Kind::Module || !m->unitScope) {
        diags_.Report(n.unit.loc, DiagId::unknown_identifier, n.unit.name);
        return types_.error();
      }
      s = m->unitScope->lookupLocal(n.name.name);
    } else {
      s = scope_->lookup(n.name.name);
    }
    if (!s) {
      diags_.Report(n.name.loc, DiagId::unknown_identifier, n.name.name);
      return types_.error();
    }
    if (s->kind != Symbol::Kind::TypeName) {
      diags_.Report(n.name.loc, DiagId::not_a_type, n.name.name);
      return types_.error();
    }
    return s->type;
  }
  case ast::NodeKind::StringType: {
    const auto &st = ast::Cast<ast::StringType>(t);
    if (!st.capacity)
      return types_.string255();
    checkExpr(*st.capacity);
    auto v = constantOf(*st.capacity);
    if (!v)
      return types_.error();
    if (v->kind != ConstValue::Kind::Ordinal || !IsIntegerLike(v->type) || v->ord < 1 ||
        v->ord > 255) {
      diags_.Report(st.capacity->loc, DiagId::bad_string_length);
      return types_.error();
    }
    if (const Symbol *c = namedConstant(*st.capacity)) {
      // string[MaxName]: a type of its own that remembers the name (strings of one length
      // are compatible whatever their Type)
      Type *r = types_.make(TypeKind::String);
      *r = *types_.stringOf(static_cast<int>(v->ord));
      r->hiConst = c;
      return r;
    }
    return types_.stringOf(static_cast<int>(v->ord));
  }
  case ast::NodeKind::SubrangeType: {
    const auto &sr = ast::Cast<ast::SubrangeType>(t);
    const Type *lt = checkExpr(*sr.low);
    const Type *ht = checkExpr(*sr.high);
    auto lo = constantOf(*sr.low);
    auto hi = constantOf(*sr.high);
    if (!lo || !hi || IsError(lt) || IsError(ht))
      return types_.error();
    if (!IsOrdinal(lt) || !IsOrdinal(ht)) {
      diags_.Report(sr.low->loc, DiagId::expected_ordinal_type, quote(IsOrdinal(lt) ? ht : lt));
      return types_.error();
    }
    if (!Comparable(lt, ht)) {
      diags_.Report(sr.high->loc, DiagId::type_mismatch, quote(lt), quote(ht));
      return types_.error();
    }
    if (lo->ord > hi->ord) {
      diags_.Report(sr.low->loc, DiagId::empty_range);
      return types_.error();
    }
    Type *r = types_.make(TypeKind::Subrange);
    const Type *host = OrdinalBase(lt);
    r->base = host;
    r->lo = lo->ord;
    r->hi = hi->ord;
    r->intKind = StorageFor(r->lo, r->hi);
    r->loConst = namedConstant(*sr.low);
    r->hiConst = namedConstant(*sr.high);
    return r;
  }
  case ast::NodeKind::EnumType: {
    const auto &en = ast::Cast<ast::EnumType>(t);
    Type *r = types_.make(TypeKind::Enum);
    r->lo = 0;
    r->hi = static_cast<std::int64_t>(en.values.size()) - 1;
    r->intKind = en.values.size() <= 256 ? IntKind::Byte : IntKind::Word;
    for (const ast::Ident &v : en.values) {
      r->enumerators.push_back(v.name);
      Symbol *s = declare(Symbol::Kind::Constant, v);
      s->type = r;
      s->value = ConstValue::Ordinal(static_cast<std::int64_t>(r->enumerators.size()) - 1, r);
    }
    return r;
  }
  case ast::NodeKind::ArrayType: {
    const auto &at = ast::Cast<ast::ArrayType>(t);
    const Type *elem = at.element ? resolveType(*at.element) : types_.error();
    std::vector<const Type *> indices;
    for (const ast::TypePtr &ix : at.index_types)
      indices.push_back(ix ? resolveOrdinalIndex(*ix) : types_.error());
    if (IsError(elem))
      return types_.error();
    // array[A, B] of T is array[A] of array[B] of T
    const Type *cur = elem;
    for (auto it = indices.rbegin(); it != indices.rend(); ++it) {
      if (IsError(*it))
        return types_.error();
      Type *a = types_.make(TypeKind::Array);
      a->index = *it;
      a->base = cur;
      cur = a;
    }
    return cur;
  }
  case ast::NodeKind::RecordType: {
    const auto &rt = ast::Cast<ast::RecordType>(t);
    Type *r = types_.make(TypeKind::Record);
    checkFieldList(rt.body, r);
    return r;
  }
  case ast::NodeKind::SetType: {
    const auto &st = ast::Cast<ast::SetType>(t);
    const Type *el = st.element ? resolveType(*st.element) : types_.error();
    if (IsError(el))
      return el;
    if (!IsOrdinal(el) || OrdLow(el) < 0 || OrdHigh(el) > 255) {
      diags_.Report(st.element->loc, DiagId::bad_set_element, quote(el));
      return types_.error();
    }
    Type *r = types_.make(TypeKind::Set);
    r->base = el;
    return r;
  }
  case ast::NodeKind::FileType: {
    // file of T (a record of fixed size per element) or an untyped file
    const auto &ft = ast::Cast<ast::FileType>(t);
    Type *r = types_.make(TypeKind::File);
    if (ft.element) {
      r->base = resolveType(*ft.element);
      if (IsError(r->base))
        return types_.error();
      if (r->base->kind == TypeKind::Text || r->base->kind == TypeKind::File) {
        diags_.Report(ft.element->loc, DiagId::type_mismatch, "a type without files",
                      quote(r->base));
        return types_.error();
      }
      markObserved(r->base); // a typed file holds TP's records
    }
    return r;
  }
  case ast::NodeKind::PointerType: {
    const auto &pt = ast::Cast<ast::PointerType>(t);
    Type *r = types_.make(TypeKind::Pointer);
    const auto *named = ast::As<ast::NamedType>(pt.target.get());
    if (named && inTypeSection_ && named->unit.empty()) {
      Symbol *s = scope_->lookupLocal(named->name.name);
      if (!s || (s->kind == Symbol::Kind::TypeName && IsError(s->type))) {
        // declared later in this section (or being declared now): resolved at its end
        pendingPointers_.push_back(PendingPointer{r, named});
        r->base = nullptr;
        return r;
      }
    }
    r->base = pt.target ? resolveType(*pt.target) : types_.error();
    if (IsError(r->base))
      return types_.error();
    return r;
  }
  case ast::NodeKind::ProcedureType: {
    // procedure(x: integer) / function(a, b: real): real: a routine's address
    const auto &pt = ast::Cast<ast::ProcedureType>(t);
    const Routine *heading = makeRoutine(pt.heading);
    Type *r = types_.make(TypeKind::Procedural);
    r->params = heading->params;
    r->result = heading->result;
    return r;
  }
  case ast::NodeKind::ObjectType:
    return resolveObjectType(ast::Cast<ast::ObjectType>(t));
  case ast::NodeKind::OpenArrayType:
    notSupported(t.loc, "an open array type");
    return types_.error();
  default:
    return types_.error();
  }
}

// case [Tag:] T of L1: (fields); L2: (fields; case ...): every variant's fields are fields of
// the record (TP overlays the variants), tagged with the path of variants they sit in.
void Checker::checkVariantPart(const ast::VariantPart &v, Type *record, std::vector<int> path) {
  const Type *tag = v.tag_type ? resolveType(*v.tag_type) : types_.error();
  if (!IsError(tag) && !IsOrdinal(tag)) {
    diags_.Report(v.tag_type->loc, DiagId::expected_ordinal_type, quote(tag));
    tag = types_.error();
  }
  if (!v.tag_name.empty()) {
    for (const Field &f : record->fields)
      if (ast::SameName(f.name, v.tag_name.name))
        diags_.Report(v.tag_name.loc, DiagId::duplicate_identifier, v.tag_name.name);
    record->fields.push_back(Field{v.tag_name.name, tag, path});
  }
  for (std::size_t i = 0; i < v.variants.size(); ++i) {
    const ast::Variant &var = v.variants[i];
    for (const ast::CaseLabel &l : var.labels)
      for (const ast::Expr *x : {l.low.get(), l.high.get()}) {
        if (!x)
          continue;
        const Type *lt = checkExpr(*x);
        if (constantOf(*x) && !IsError(tag) && !IsError(lt) && !Comparable(tag, lt))
          diags_.Report(x->loc, DiagId::type_mismatch, quote(tag), quote(lt));
      }
    std::vector<int> inner = path;
    inner.push_back(static_cast<int>(i));
    for (const ast::FieldGroup &g : var.fields.fields) {
      const Type *ft = g.type ? resolveType(*g.type) : types_.error();
      for (const ast::Ident &n : g.names) {
        for (const Field &f : record->fields)
          if (ast::SameName(f.name, n.name))
            diags_.Report(n.loc, DiagId::duplicate_identifier, n.name);
        record->fields.push_back(Field{n.name, ft, inner});
      }
    }
    if (var.fields.variant)
      checkVariantPart(*var.fields.variant, record, inner);
  }
}

// The integer constant e names, when e is just a constant's name (MaxParts); null otherwise.
const Symbol *Checker::namedConstant(const ast::Expr &e) {
  const ExprInfo &i = infoOf(e);
  if (e.kind != ast::NodeKind::NameExpr || !i.symbol || i.symbol->kind != Symbol::Kind::Constant ||
      !i.symbol->type || !IsIntegerLike(i.symbol->type))
    return nullptr;
  return i.symbol;
}

} // namespace roopc::sema
