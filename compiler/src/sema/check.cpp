// sema::Check and the Checker's handling of the predefined identifiers, the uses clause and
// declarations (constants, types, variables, labels, routines with forward declarations).
#include "sema/check.hpp"

#include "sema/checker.hpp"
#include "sema/pchar.hpp"

#include <algorithm>
#include <cctype>

namespace roopc::sema {

using diag::DiagId;

CheckedProgram Check(const ast::Module &module, const SourceManager &sources,
                     diag::DiagnosticEngine &diags, const CheckOptions &options) {
  CheckedProgram out;
  out.module = &module;
  // The side tables live in the module's table arena (the tokens' pages, reused).
  const std::shared_ptr<Arena> &memory = module.TableArena();
  out.types = std::make_unique<TypeTable>(memory);
  out.symbols = std::make_unique<SymbolTable>(memory);
  ExprInfo blank; // every entry keeps its constant value in the table arena too
  blank.value.use_memory(memory.get());
  out.exprs = ast::NodeTable<ExprInfo>(memory, module.node_count, blank);
  out.typeOf = ast::NodeTable<const Type *>(memory, module.node_count, nullptr);
  // Room for about one declaration in ten nodes (the benchmark: one in eleven), fewer routines
  // and with statements; more only grows them.
  out.declared = ast::NodeMap<std::vector<Symbol *>>(memory, module.node_count / 8 + 16);
  out.routines = ast::NodeMap<Routine *>(memory, module.node_count / 32 + 16);
  out.withFirstBinding = ast::NodeMap<int>(memory, module.node_count / 128 + 16);
  out.layout = options.layout;
  Checker checker(module, sources, diags, options, out);
  checker.run();
  return out;
}

Checker::Checker(const ast::Module &module, const SourceManager &sources,
                 diag::DiagnosticEngine &diags, const CheckOptions &options, CheckedProgram &out)
    : module_(module), sources_(sources), diags_(diags), options_(options), out_(out),
      types_(*out.types), symbols_(*out.symbols) {}

void Checker::notSupported(SourceLoc loc, const std::string &what) {
  diags_.Report(loc, DiagId::sema_not_supported, what);
}

bool Checker::inRoutineChain(const Routine *r) const {
  for (const Routine *x = routine_; x; x = x->parent)
    if (x == r)
      return true;
  return false;
}

void Checker::run() {
  out_.systemScope = symbols_.pushScope(nullptr, nullptr);
  scope_ = out_.systemScope;
  declarePredefined();
  // used units' interface symbols sit between System and the module's own declarations
  importScope_ = symbols_.pushScope(out_.systemScope, nullptr);
  // `System.Close(F)`, `System.Delete(S, 1, 1)`: the System unit's name qualifies its
  // identifiers as any unit's does (objects with a Close method call the standard one so)
  Symbol *system = symbols_.newSymbol(Symbol::Kind::Module, "System");
  system->unitScope = out_.systemScope;
  importScope_->byName["system"] = system;
  out_.globalScope = symbols_.pushScope(importScope_, nullptr);
  scope_ = out_.globalScope;
  if (module_.module_kind == ast::ModuleKind::Unit) {
    unit_ = Lower(module_.name.name);
    out_.unitName = module_.name.name;
    checkUses(module_.uses);
    inInterface_ = true;
    checkDecls(module_.interface_decls);
    inInterface_ = false;
    if (options_.interfaceOnly)
      return;
    checkUses(module_.implementation_uses);
    checkBlock(module_.block);
    checkMethodsImplemented();
    return;
  }
  checkUses(module_.uses);
  checkBlock(module_.block);
  checkMethodsImplemented();
}

void Checker::declarePredefined() {
  auto type = [&](const char *name, const Type *t) {
    Symbol *s = symbols_.newSymbol(Symbol::Kind::TypeName, name);
    s->type = t;
    symbols_.declare(scope_, s);
  };
  for (IntKind k : {IntKind::ShortInt, IntKind::Byte, IntKind::Integer, IntKind::Word,
                    IntKind::LongInt})
    type(IntName(k), types_.integer(k));
  type("boolean", types_.boolean());
  type("char", types_.charType());
  type("real", types_.real(RealKind::Real));
  type("single", types_.real(RealKind::Single));
  type("double", types_.real(RealKind::Double));
  type("extended", types_.real(RealKind::Extended));
  type("comp", types_.real(RealKind::Comp));
  type("text", types_.text());
  type("pointer", types_.untypedPointer());
  type("TVarRec", varRecType());
  declarePredefinedIssue14(); // PChar, and `file` for file(F) typecasts (check_pchar.cpp)
  auto constant = [&](const char *name, ConstValue v) {
    Symbol *s = symbols_.newSymbol(Symbol::Kind::Constant, name);
    s->type = v.type;
    s->value = std::move(v);
    symbols_.declare(scope_, s);
  };
  constant("True", ConstValue::Ordinal(1, types_.boolean()));
  constant("False", ConstValue::Ordinal(0, types_.boolean()));
  constant("MaxInt", ConstValue::Ordinal(32767, types_.integer(IntKind::Integer)));
  constant("MaxLongint", ConstValue::Ordinal(2147483647, types_.integer(IntKind::LongInt)));
  // TVarRec's VType values (Borland's numbering)
  const char *const vtNames[] = {"vtInteger", "vtBoolean", "vtChar",  "vtExtended",
                                 "vtString",  "vtPointer", "vtPChar"};
  for (int i = 0; i < 7; ++i)
    constant(vtNames[i], ConstValue::Ordinal(i, types_.integer(IntKind::ShortInt)));
  for (const char *name : {"Input", "Output"}) {
    Symbol *s = symbols_.newSymbol(Symbol::Kind::Variable, name);
    s->type = types_.text();
    symbols_.declare(scope_, s);
  }
  // System's variables (the runtime's pas::ExitProc() etc., emit::Emitter::symbolName)
  const std::pair<const char *, const Type *> systemVars[] = {
      {"ExitProc", types_.untypedPointer()},         {"ErrorAddr", types_.untypedPointer()},
      {"ExitCode", types_.integer(IntKind::Integer)}, {"RandSeed", types_.integer(IntKind::LongInt)},
      {"FileMode", types_.integer(IntKind::Byte)}};
  for (const auto &[name, t] : systemVars) {
    Symbol *s = symbols_.newSymbol(Symbol::Kind::Variable, name);
    s->type = t;
    symbols_.declare(scope_, s);
  }
  for (const BuiltinInfo &b : AllBuiltins()) {
    Symbol *s = symbols_.newSymbol(Symbol::Kind::Builtin, b.name);
    s->builtin = &b;
    symbols_.declare(scope_, s);
  }
  // `System.Insert(...)`: System's identifiers qualified by the unit's name, as inside a
  // TCollection descendant, whose methods Insert and Delete hide the string routines
  Symbol *sys = symbols_.newSymbol(Symbol::Kind::Module, "System");
  sys->unitScope = scope_;
  symbols_.declare(scope_, sys);
}

void Checker::checkUses(const std::vector<ast::UsedUnit> &uses) {
  for (const ast::UsedUnit &u : uses) {
    std::string lower = Lower(u.name.name);
    if (lower == "system") {
      notSupported(u.name.loc, "unit '" + u.name.name + "'");
      continue;
    }
    const CheckedProgram *found = nullptr;
    for (const CheckedProgram *cp : options_.units)
      if (cp && Lower(cp->unitName) == lower)
        found = cp;
    if (!found) {
      diags_.Report(u.name.loc, DiagId::unit_not_found, u.name.name);
      continue;
    }
    // a later unit's identifiers hide an earlier one's, the module's own hide both
    Scope *unitScope = symbols_.pushScope(nullptr, nullptr);
    for (Symbol *s : found->globalScope->ordered)
      if (s->exported) {
        importScope_->byName[Lower(s->name)] = s;
        unitScope->byName[Lower(s->name)] = s;
        unitScope->ordered.push_back(s);
      }
    if (found->builtinUnit)
      builtinUnits_.insert(Lower(found->unitName));
    Symbol *m = symbols_.newSymbol(Symbol::Kind::Module, found->unitName);
    m->unitScope = unitScope;
    m->unit = Lower(found->unitName);
    importScope_->byName[lower] = m;
    out_.units.push_back(
        UsedUnitInfo{found->unitName, !found->runtimeHeader.empty(), found->runtimeHeader});
  }
}

Symbol *Checker::declare(Symbol::Kind kind, const ast::Ident &name) {
  Symbol *s = symbols_.newSymbol(kind, name.name);
  s->level = level_;
  s->declOffset = name.loc.offset;
  if (level_ == 0) {
    s->unit = unit_;
    s->exported = inInterface_;
  }
  if (Symbol *prev = symbols_.declare(scope_, s)) {
    (void)prev;
    diags_.Report(name.loc, DiagId::duplicate_identifier, name.name);
  }
  return s;
}

void Checker::checkBlock(const ast::Block &block) {
  labels_.emplace_back();
  std::vector<int> savedBarriers;
  savedBarriers.swap(jumpBarriers_);
  checkDecls(block.decls);
  checkUnresolvedForwards(scope_);
  if (block.body) {
    stmtDepth_ = 0;
    checkStmts(block.body->stmts);
    finishLabels();
  } else if (block.asm_body) {
    notSupported(block.asm_body->loc, "an assembler routine");
  }
  jumpBarriers_.swap(savedBarriers);
  labels_.pop_back();
}

void Checker::checkUnresolvedForwards(Scope *scope) {
  for (Symbol *s : scope->ordered)
    if (s->kind == Symbol::Kind::Routine && s->routine && s->routine->forward &&
        !s->routine->defined) {
      SourceLoc loc{module_.file, s->declOffset};
      diags_.Report(loc, DiagId::unresolved_forward, s->name);
    }
}

void Checker::checkDecls(const std::vector<ast::DeclPtr> &decls) {
  for (const ast::DeclPtr &d : decls) {
    if (!d)
      continue;
    // pointer types may name a type declared later in the same type section
    inTypeSection_ = d->kind == ast::NodeKind::TypeDecl;
    if (!inTypeSection_)
      resolvePendingPointers();
    switch (d->kind) {
    case ast::NodeKind::ConstDecl:
      checkConstDecl(ast::Cast<ast::ConstDecl>(*d));
      break;
    case ast::NodeKind::TypeDecl:
      checkTypeDecl(ast::Cast<ast::TypeDecl>(*d));
      break;
    case ast::NodeKind::VarDecl:
      checkVarDecl(ast::Cast<ast::VarDecl>(*d));
      break;
    case ast::NodeKind::LabelDecl:
      checkLabelDecl(ast::Cast<ast::LabelDecl>(*d));
      break;
    case ast::NodeKind::RoutineDecl:
      checkRoutineDecl(ast::Cast<ast::RoutineDecl>(*d));
      break;
    default:
      break;
    }
  }
  inTypeSection_ = false;
  resolvePendingPointers();
}

void Checker::checkConstDecl(const ast::ConstDecl &d) {
  if (d.type) {
    // A typed constant: an initialised variable.
    const Type *t = resolveType(*d.type);
    if (d.value)
      checkTypedConstInit(*d.value, t);
    Symbol *s = declare(Symbol::Kind::Variable, d.name);
    s->type = t;
    s->typedConstant = true;
    out_.declared[d.id] = {s};
    return;
  }
  std::optional<ConstValue> v;
  const Type *t = types_.error();
  if (d.value) {
    t = checkExpr(*d.value);
    v = constantOf(*d.value);
  }
  Symbol *s = declare(Symbol::Kind::Constant, d.name);
  s->type = t;
  if (v)
    s->value = *v;
  else
    s->type = types_.error();
  out_.declared[d.id] = {s};
}

// `@X` / `Addr(X)` of a variable or typed constant declared at the program or unit level:
// TP's address constant, allowed in a typed constant.
bool Checker::IsGlobalAddress(const ast::Expr &e) {
  const ast::Expr *x = nullptr;
  if (const auto *u = ast::As<ast::UnaryExpr>(&e); u && u->op == ast::UnaryOp::AddressOf)
    x = u->operand.get();
  if (const auto *c = ast::As<ast::CallExpr>(&e);
      c && c->args.size() == 1 && infoOf(e).ref == RefKind::BuiltinCall && infoOf(e).builtin &&
      infoOf(e).builtin->shape == BuiltinShape::AddrShape)
    x = c->args[0].get();
  if (!x || !ast::As<ast::NameExpr>(x))
    return false;
  const ExprInfo &xi = infoOf(*x);
  return xi.ref == RefKind::Variable && xi.symbol && xi.symbol->level == 0;
}

const ast::Expr *OneElementArrayInit(const ast::Expr &init, const Type *type) {
  const auto *par = ast::As<ast::ParenExpr>(&init);
  if (!par || !type || type->kind != TypeKind::Array || type->openArray ||
      OrdCount(type->index) != 1)
    return nullptr;
  return par->inner.get();
}

void Checker::checkTypedConstInit(const ast::Expr &init, const Type *type) {
  if (IsError(type))
    return;
  if (const ast::Expr *only = OneElementArrayInit(init, type)) { // V: array[1..1] of T = (X)
    infoOf(init).type = type;
    checkTypedConstInit(*only, type->base);
    return;
  }
  if (const auto *arr = ast::As<ast::ArrayInit>(&init)) {
    infoOf(init).type = type;
    if (type->kind != TypeKind::Array) {
      diags_.Report(init.loc, DiagId::type_mismatch, quote(type), "an array constant");
      return;
    }
    const std::int64_t n = OrdCount(type->index);
    if (static_cast<std::int64_t>(arr->elements.size()) != n) {
      diags_.Report(init.loc, DiagId::wrong_init_count, n, arr->elements.size());
      return;
    }
    for (const ast::ExprPtr &el : arr->elements)
      if (el)
        checkTypedConstInit(*el, type->base);
    return;
  }
  if (const auto *rec = ast::As<ast::RecordInit>(&init)) {
    infoOf(init).type = type;
    if (type->kind == TypeKind::Object) {
      checkObjectConstInit(*rec, type);
      return;
    }
    if (type->kind != TypeKind::Record) {
      diags_.Report(init.loc, DiagId::type_mismatch, quote(type), "a record constant");
      return;
    }
    std::size_t next = 0;
    std::vector<int> variant; // the variant (path) the fields given so far lie in
    for (const ast::FieldInit &f : rec->fields) {
      std::size_t i = next;
      while (i < type->fields.size() && !ast::SameName(type->fields[i].name, f.field.name))
        ++i;
      if (i == type->fields.size()) {
        diags_.Report(f.field.loc, DiagId::unknown_field, PascalName(type), f.field.name);
        continue;
      }
      next = i + 1;
      // a constant initialises one variant: its fields (and those of variants nested in it)
      const std::vector<int> &fv = type->fields[i].variant;
      const std::size_t common = std::min(fv.size(), variant.size());
      if (!std::equal(fv.begin(), fv.begin() + static_cast<std::ptrdiff_t>(common),
                      variant.begin())) {
        diags_.Report(f.field.loc, DiagId::const_two_variants, f.field.name);
        continue;
      }
      if (fv.size() > variant.size())
        variant = fv;
      if (f.value)
        checkTypedConstInit(*f.value, type->fields[i].type);
    }
    return;
  }
  if (type->kind == TypeKind::Procedural) {
    // const Say: Action = Shout;  (or nil)
    const ast::Expr *saved = procTargetExpr_;
    procTargetExpr_ = &init;
    checkExpr(init);
    procTargetExpr_ = saved;
    if (infoOf(init).ref != RefKind::ProcValue && !constantOf(init))
      return;
    checkAssignable(init, type);
    return;
  }
  // A string typed constant may be initialised by a char; arrays of char by a string.
  checkExpr(init);
  if (IsCodeAddressConstant(init)) {
    checkAssignable(init, type); // Load: @T.Load, VmtLink: Ofs(TypeOf(T)^) (TStreamRec)
    return;
  }
  if (type->kind == TypeKind::Pointer &&
      (IsGlobalAddress(init) || (IsCharPointer(type) && isGlobalCharArray(init)))) {
    checkAssignable(init, type); // an address constant: P: PWord = @Target
    return;
  }
  if (!constantOf(init))
    return;
  checkAssignable(init, type);
}

void Checker::checkTypeDecl(const ast::TypeDecl &d) {
  // Declare the name first so that pointer types in the same section can refer to it.
  Symbol *s = declare(Symbol::Kind::TypeName, d.name);
  s->type = types_.error();
  Symbol *savedTypeDecl = currentTypeDecl_;
  currentTypeDecl_ = s;
  const Type *t = d.type ? resolveType(*d.type) : types_.error();
  currentTypeDecl_ = savedTypeDecl;
  // A new anonymous type takes the declared name; an alias (type Int = integer) keeps
  // the original type (TP treats both names as the same type).
  if (!IsError(t) && t->name.empty() && !t->declared) {
    Type *named = const_cast<Type *>(t);
    named->name = d.name.name;
    named->declared = true;
    named->declLevel = level_;
    named->unit = unit_;
  }
  s->type = t;
  out_.declared[d.id] = {s};
}

void Checker::checkVarDecl(const ast::VarDecl &d) {
  const Type *t = d.type ? resolveType(*d.type) : types_.error();
  AbsoluteAt at;
  const bool absolute = d.absolute && checkAbsolute(d, at); // check_dosmachine.cpp
  std::vector<Symbol *> syms;
  for (const ast::Ident &name : d.names) {
    Symbol *s = declare(Symbol::Kind::Variable, name);
    s->type = t;
    syms.push_back(s);
    if (absolute) {
      out_.absolutes[s] = at;
      s->addressed = true; // bytes at an address, or another variable's: TP's layout
    }
  }
  out_.declared[d.id] = std::move(syms);
}

Routine *Checker::makeRoutine(const ast::RoutineHeading &h) {
  Routine *r = symbols_.newRoutine();
  r->name = h.name.name;
  r->parent = routine_;
  r->level = level_ + 1;
  for (const ast::ParamGroup &g : h.params) {
    const Type *t = nullptr;
    if (g.type) {
      if (const auto *oa = ast::As<ast::OpenArrayType>(g.type.get())) {
        if (!oa->element) {
          // array of const: an open array of System's TVarRec, built by the caller
          if (g.mode == ast::ParamMode::Var)
            diags_.Report(g.type->loc, DiagId::var_array_of_const);
          Type *a = types_.make(TypeKind::Array);
          a->openArray = true;
          a->arrayOfConst = true;
          a->base = varRecType();
          a->index = types_.integer(IntKind::Integer);
          t = a;
        } else {
          // array of T: indexed from 0, its size known at run time
          const Type *el = resolveType(*oa->element);
          if (IsError(el)) {
            t = el;
          } else {
            Type *a = types_.make(TypeKind::Array);
            a->openArray = true;
            a->base = el;
            a->index = types_.integer(IntKind::Integer);
            t = a;
          }
        }
      } else {
        t = resolveType(*g.type);
      }
    } else if (g.mode == ast::ParamMode::Value) {
      notSupported(g.loc, "an untyped value parameter");
      t = types_.error();
    }
    // t stays null for an untyped var or const parameter (`var X`)
    for (const ast::Ident &n : g.names) {
      Param p;
      p.name = n.name;
      p.type = t;
      p.mode = g.mode == ast::ParamMode::Var     ? Param::Mode::Var
               : g.mode == ast::ParamMode::Const ? Param::Mode::Const
                                                 : Param::Mode::Value;
      r->params.push_back(p);
    }
  }
  if (h.kind == ast::RoutineKind::Function) {
    if (h.result) {
      r->result = resolveType(*h.result);
      // TP allows ordinal, real, string and pointer results; sets, records and arrays are
      // accepted too (Free Pascal does, and C++ returns them by value)
      if (!IsError(r->result) &&
          (r->result->kind == TypeKind::Text || r->result->kind == TypeKind::File)) {
        diags_.Report(h.result->loc, DiagId::bad_result_type, quote(r->result));
        r->result = types_.error();
      }
    } else {
      // missing_result_type is reported by the caller; the error type keeps the uses of the
      // function's result from adding errors of their own
      r->result = types_.error();
    }
  }
  return r;
}

bool Checker::sameHeading(const Routine &a, const Routine &b) const {
  if (a.params.size() != b.params.size())
    return false;
  for (std::size_t i = 0; i < a.params.size(); ++i)
    if (a.params[i].mode != b.params[i].mode || !SameType(a.params[i].type, b.params[i].type) ||
        !ast::SameName(a.params[i].name, b.params[i].name))
      return false;
  if ((a.result == nullptr) != (b.result == nullptr))
    return false;
  return a.result == nullptr || SameType(a.result, b.result);
}

void Checker::checkRoutineDecl(const ast::RoutineDecl &d) {
  const ast::RoutineHeading &h = d.heading;
  if (!h.object_name.empty()) {
    checkMethodImpl(d);
    return;
  }
  if (h.kind == ast::RoutineKind::Constructor || h.kind == ast::RoutineKind::Destructor) {
    notSupported(h.loc, "a constructor or destructor outside an object");
    return;
  }
  Routine *r = nullptr;
  Symbol *prev = scope_->lookupLocal(h.name.name);
  if (h.directives.external) {
    checkExternalDecl(d, prev);
    return;
  }
  if (prev && prev->kind == Symbol::Kind::Routine && prev->routine && prev->routine->forward &&
      !prev->routine->defined && d.body) {
    // The body of a forward-declared routine: the heading may omit the parameter list.
    r = prev->routine;
    if (!h.params.empty() || h.result) {
      Routine *again = makeRoutine(h);
      if (!sameHeading(*r, *again))
        diags_.Report(h.name.loc, DiagId::heading_mismatch, h.name.name);
    }
  } else {
    r = makeRoutine(h);
    Symbol *s = declare(Symbol::Kind::Routine, h.name);
    s->routine = r;
    r->symbol = s;
    if (h.kind == ast::RoutineKind::Function && !h.result)
      diags_.Report(h.name.loc, DiagId::missing_result_type, h.name.name);
    if (h.directives.forward || (!d.body && !h.directives.inline_)) {
      r->forward = true; // (an inline routine's machine code is its body: reported by the parser)
      if (r->level > 1)
        r->calledBeforeDefined = true; // a nested forward routine needs the std::function form
    }
  }
  out_.routines[d.id] = r;
  if (h.directives.interrupt || r->interrupt)
    checkInterruptHeading(d, r); // check_dosmachine.cpp
  if (!d.body)
    return;
  r->defined = true;
  checkRoutineBody(d, r, nullptr);
}

void Checker::checkRoutineBody(const ast::RoutineDecl &d, Routine *r, const Type *object) {
  const ast::RoutineHeading &h = d.heading;
  // The routine's own scope: its parameters, then its locals.
  Scope *saved = scope_;
  Routine *savedRoutine = routine_;
  const int savedLevel = level_;
  const int savedWithCounter = withCounter_;
  const int savedLoopDepth = loopDepth_;
  loopDepth_ = 0;
  std::vector<int> savedWith;
  savedWith.swap(withStack_);
  // a method sees its object's fields and methods (inherited ones too) outside its own scope
  scope_ = symbols_.pushScope(object ? objectScope(object, saved) : saved, r);
  r->scope = scope_;
  routine_ = r;
  level_ = r->level;
  withCounter_ = 0;
  r->paramSymbols.clear();
  // Parameter locations come from this heading when it lists them, else from the routine name.
  std::vector<SourceLoc> locs;
  for (const ast::ParamGroup &g : h.params)
    for (const ast::Ident &n : g.names)
      locs.push_back(n.loc);
  for (std::size_t i = 0; i < r->params.size(); ++i) {
    const Param &p = r->params[i];
    ast::Ident id;
    id.name = p.name;
    id.loc = i < locs.size() ? locs[i] : h.name.loc;
    if (object && findMember(object, p.name))
      diags_.Report(id.loc, DiagId::duplicate_identifier, p.name);
    Symbol *s = declare(Symbol::Kind::Parameter, id);
    s->type = p.type ? p.type : untypedType(); // untyped: only typecasts, @, Move...
    s->mode = p.mode;
    r->paramSymbols.push_back(s);
  }
  if (object) {
    // Self: the object the method was called for (a var parameter in TP)
    Symbol *self = symbols_.newSymbol(Symbol::Kind::Parameter, "Self");
    self->type = object;
    self->mode = Param::Mode::Var;
    self->level = level_;
    symbols_.declare(scope_, self);
    r->selfSymbol = self;
  }
  checkBlock(*d.body);
  scope_ = saved;
  routine_ = savedRoutine;
  level_ = savedLevel;
  withCounter_ = savedWithCounter;
  loopDepth_ = savedLoopDepth;
  withStack_.swap(savedWith);
}

// `procedure P(...); external ['ns::Name'];`: a routine whose C++ definition comes from a
// library (docs/codegen.md, "External routines"). It may repeat a heading of the unit's
// interface.
void Checker::checkExternalDecl(const ast::RoutineDecl &d, Symbol *prev) {
  const ast::RoutineHeading &h = d.heading;
  if (level_ != 0) {
    diags_.Report(h.loc, DiagId::external_not_global);
    return;
  }
  std::string ns, name = h.name.name;
  if (const ast::Expr *e = h.directives.external_name.get()) {
    checkExpr(*e);
    auto v = constantOf(*e);
    if (!v)
      return;
    std::string text = v->kind == ConstValue::Kind::String ? v->str
                       : v->kind == ConstValue::Kind::Ordinal && IsCharLike(v->type)
                           ? std::string(1, static_cast<char>(v->ord))
                           : std::string();
    // a C++ qualified name: identifiers separated by ::
    bool ok = !text.empty();
    std::size_t start = 0;
    while (ok) {
      std::size_t sep = text.find("::", start);
      std::string part = text.substr(start, sep == std::string::npos ? sep : sep - start);
      ok = !part.empty() && !std::isdigit(static_cast<unsigned char>(part[0]));
      for (char c : part)
        ok = ok && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
      if (sep == std::string::npos)
        break;
      start = sep + 2;
    }
    if (!ok) {
      diags_.Report(e->loc, DiagId::bad_external_name,
                    v->kind == ConstValue::Kind::String ? "'" + v->str + "'" : "a non-string");
      return;
    }
    if (auto sep = text.rfind("::"); sep != std::string::npos) {
      ns = text.substr(0, sep);
      name = text.substr(sep + 2);
    } else {
      name = text;
    }
  }
  Routine *r = nullptr;
  if (prev && prev->kind == Symbol::Kind::Routine && prev->routine && prev->routine->forward &&
      !prev->routine->defined) {
    // the interface heading (or a forward one) made external here
    r = prev->routine;
    if (!h.params.empty() || h.result) {
      Routine *again = makeRoutine(h);
      if (!sameHeading(*r, *again))
        diags_.Report(h.name.loc, DiagId::heading_mismatch, h.name.name);
    }
  } else {
    r = makeRoutine(h);
    Symbol *s = declare(Symbol::Kind::Routine, h.name);
    s->routine = r;
    r->symbol = s;
    if (h.kind == ast::RoutineKind::Function && !h.result)
      diags_.Report(h.name.loc, DiagId::missing_result_type, h.name.name);
  }
  r->external = true;
  r->externalNs = ns;
  r->externalName = name;
  r->forward = false;
  r->defined = true;
  // TP's `external` without a name in a module that links object files ({$L NAME.OBJ}): the
  // code is in the object file, which a native program cannot link. A parameterless procedure
  // is taken for linked data (BGI drivers and fonts made by BINOBJ: its address goes to
  // RegisterBGIdriver/RegisterBGIfont), and calling it is reported; a routine with parameters
  // or a result is machine code, reported here. (Without {$L}, a nameless external is C++
  // code of the unit's namespace: docs/codegen.md, "External routines".)
  if (!h.directives.external_name && LinksObjectFiles(module_)) {
    if (r->params.empty() && !r->result)
      r->linkedBgiFile = true;
    else
      diags_.Report(h.name.loc, DiagId::object_file_routine, h.name.name);
  }
  out_.routines[d.id] = r;
  // the C++ body was written against the types of the parameters and result: they keep
  // TP's bytes (sema/observed.hpp)
  if (options_.layout == DataLayout::Turbo) {
    for (const Param &p : r->params)
      if (p.type)
        out_.externalTypes.push_back(p.type);
    if (r->result)
      out_.externalTypes.push_back(r->result);
  }
}

// Whether the module links object files ({$L NAME.OBJ}; not the {$L+}/{$L-} switch).
bool Checker::LinksObjectFiles(const ast::Module &m) {
  for (const ast::Directive &d : m.directives)
    if (d.name == "L" && !d.argument.empty() && d.argument[0] != '+' && d.argument[0] != '-')
      return true;
  return false;
}

} // namespace roopc::sema
