// EmitProgram and the Emitter's declarations: the file's frame (includes, namespace, main),
// types (enums, records, aliases), constants, variables and routines. Nested routines become
// lambdas at the point of their declaration, functions return a `F_result` variable.
#include <algorithm>
#include <cstdio>
#include <set>

#include "emit/emitter.hpp"

namespace roopc::emit {

using namespace roopc::sema;

std::string EmitProgram(const CheckedProgram &program, const SourceManager &sources,
                        const EmitOptions &options) {
  Emitter e(program, sources, options);
  return e.run();
}

EmittedUnit EmitUnit(const CheckedProgram &unit, const SourceManager &sources,
                     const EmitOptions &options) {
  Emitter e(unit, sources, options);
  return e.runUnit();
}

std::string Emitter::qualify(const std::string &unit, const std::string &name) const {
  if (qualifyAll_)
    return (unit.empty() ? ns_ : CppNamespace(unit)) + "::" + name;
  if (unit.empty() || unit == unit_)
    return name;
  return CppNamespace(unit) + "::" + name;
}

// `#include "u.hpp"` for a translated unit, `#include <roopl/units/crt.hpp>` for a built-in
// unit of the runtime.
std::string Emitter::unitInclude(const std::string &name) const {
  for (const UsedUnitInfo &u : p_.units)
    if (Lower(u.name) == Lower(name) && u.runtimeUnit)
      return "#include <" + u.header + ">";
  return "#include \"" + Lower(name) + ".hpp\"";
}

void Emitter::preamble(const std::string &what) {
  w_.line("// " + ns_ + ": " + what + " " + options_.sourceName +
          " by roopc. Edit the Pascal source, not this file.");
}

EmittedUnit Emitter::runUnit() {
  const ast::Module &m = *p_.module;
  unit_ = Lower(m.name.name);
  ns_ = CppNamespace(unit_);
  for (const auto &[id, r] : p_.routines)
    if (r->calledBeforeDefined)
      needsFunctional_ = true;
  EmittedUnit out;
  // the interface
  preamble("interface of unit " + m.name.name + ", translated from");
  w_.raw("#pragma once");
  w_.raw("#include <roopl/pascal.hpp>");
  if (needsFunctional_)
    w_.raw("#include <functional>");
  for (const ast::UsedUnit &u : m.uses)
    w_.raw(unitInclude(u.name.name));
  w_.blank();
  comments(m);
  at(m);
  w_.line("namespace " + ns_ + " {");
  w_.blank();
  emitDecls(m.interface_decls, DeclMode::Interface);
  w_.blank();
  w_.line("void initialization();");
  w_.blank();
  w_.line("} // namespace " + ns_);
  out.hpp = w_.take();

  // the implementation
  w_ = CppWriter(options_.sourceName, options_.lineDirectives);
  preamble("implementation of unit " + m.name.name + ", translated from");
  w_.raw("#include \"" + (options_.ownHeader.empty() ? unit_ + ".hpp" : options_.ownHeader) +
         "\"");
  for (const ast::UsedUnit &u : m.implementation_uses)
    w_.raw(unitInclude(u.name.name));
  w_.blank();
  w_.line("namespace " + ns_ + " {");
  w_.blank();
  emitDecls(m.interface_decls, DeclMode::InterfaceDefinitions);
  emitDecls(m.block.decls, DeclMode::Global);
  w_.blank();
  if (m.block.body) {
    comments(*m.block.body);
    at(*m.block.body);
    w_.open("void initialization()");
    stmts(m.block.body->stmts);
    comments(m.block.body->end_comments);
    w_.close();
  } else {
    w_.line("void initialization() {}");
  }
  comments(m.trailing_comments);
  w_.blank();
  w_.line("} // namespace " + ns_);
  out.cpp = w_.take();
  return out;
}

Emitter::Emitter(const CheckedProgram &program, const SourceManager &sources,
                 const EmitOptions &options)
    : p_(program), sources_(sources), options_(options),
      w_(options.sourceName, options.lineDirectives) {
  // Room for the C++ up front (about 2.6 bytes a byte of Pascal; untouched room costs nothing):
  // growing the text by doubling copied it and faulted in twice its size.
  w_.reserve(4 * sources.Text(program.module->file).size());
}

int Emitter::lineOf(SourceLoc loc) const {
  if (!loc.IsValid())
    return 0;
  return static_cast<int>(sources_.GetLineCol(loc).line);
}

void Emitter::at(const ast::Node &n) { at(n.loc); }

void Emitter::at(SourceLoc loc) {
  if (!loc.IsValid())
    return;
  const ast::Module &m = *p_.module;
  lastLine_ = lineOf(loc);
  lastFile_ = loc.file;
  if (loc.file == m.file)
    w_.setSourceLine(lastLine_);
  else
    w_.setSourceLine(lastLine_, sources_.DisplayName(loc.file));
}

void Emitter::comments(const std::vector<ast::Comment> &cs) {
  for (const ast::Comment &c : cs) {
    if (c.is_directive)
      continue;
    // a comment after code on the same line stays on that line
    if (c.loc.IsValid() && c.loc.file == lastFile_ && lineOf(c.loc) == lastLine_ &&
        w_.trailingComment(c.text))
      continue;
    if (c.loc.IsValid()) {
      if (c.loc.file == p_.module->file)
        w_.setSourceLine(lineOf(c.loc));
      else
        w_.setSourceLine(lineOf(c.loc), sources_.DisplayName(c.loc.file));
    }
    w_.comment(c.text);
  }
}

void Emitter::comments(const ast::Node &n) { comments(n.leading_comments); }

std::string Emitter::run() {
  const ast::Module &m = *p_.module;
  std::string progName = m.name.name;
  if (progName.empty()) {
    // a program without a heading is named after its file
    std::string base = options_.sourceName;
    if (auto slash = base.find_last_of('/'); slash != std::string::npos)
      base = base.substr(slash + 1);
    if (auto dot = base.find('.'); dot != std::string::npos)
      base = base.substr(0, dot);
    progName.clear();
    for (char c : base)
      progName += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    if (progName.empty() || std::isdigit(static_cast<unsigned char>(progName[0])))
      progName = "program_" + progName;
  }
  ns_ = CppNamespace(Lower(progName));

  for (const auto &[id, r] : p_.routines)
    if (r->calledBeforeDefined)
      needsFunctional_ = true;

  preamble("translated from");
  w_.raw("#include <roopl/pascal.hpp>");
  if (needsFunctional_)
    w_.raw("#include <functional>");
  // every translated unit, also those used only by other units: main() initialises them all
  for (const std::string &h : options_.runtimeHeaders)
    w_.raw("#include <" + h + ">");
  for (const std::string &u : options_.unitInitOrder)
    w_.raw("#include \"" + Lower(u) + ".hpp\"");
  w_.blank();
  comments(m);
  at(m);
  w_.line("namespace " + ns_ + " {");
  w_.blank();
  emitDecls(m.block.decls, false);
  if (m.block.body) {
    w_.blank();
    comments(*m.block.body);
    at(*m.block.body);
    w_.open("void main_program()");
    stmts(m.block.body->stmts);
    comments(m.block.body->end_comments);
    w_.close();
  }
  comments(m.trailing_comments);
  w_.blank();
  w_.line("} // namespace " + ns_);
  w_.blank();
  w_.open("int main(int argc, char **argv)");
  w_.line("pas::Init(argc, argv);");
  for (const std::string &u : options_.unitInitOrder)
    w_.line(CppNamespace(Lower(u)) + "::initialization();");
  w_.line(ns_ + "::main_program();");
  w_.line("pas::Halt(0);");
  w_.close();
  return w_.take();
}

// ---- types ---------------------------------------------------------------------------------

std::string Emitter::intType(IntKind k) const {
  switch (k) {
  case IntKind::ShortInt:
    return "pas::shortint";
  case IntKind::Byte:
    return "pas::byte";
  case IntKind::Integer:
    return "pas::integer";
  case IntKind::Word:
    return "pas::word";
  case IntKind::LongInt:
    return "pas::longint";
  }
  return "pas::integer";
}

std::string Emitter::valueType(const Type *t) const {
  if (!t)
    return "void";
  if (!t->cppName.empty())
    return t->cppName;
  if (t->kind == TypeKind::Array && t->openArray)
    return "pas::OpenArray<" + cppType(t->base) + ">";
  if (t->declared && (t->kind == TypeKind::Enum || t->kind == TypeKind::Record ||
                      t->kind == TypeKind::Subrange || t->kind == TypeKind::Array ||
                      t->kind == TypeKind::String || t->kind == TypeKind::Pointer ||
                      t->kind == TypeKind::Set || t->kind == TypeKind::Object ||
                      t->kind == TypeKind::Procedural || t->kind == TypeKind::File)) {
    const std::string name = CppName(t->name);
    // inside an object's class or methods, a member named as the type (`Color: Color`) hides
    // it: the type is named from its namespace (objects and so their members are global)
    if (t->declLevel == 0 && memberNames_.count(name))
      return (t->unit.empty() ? ns_ : CppNamespace(t->unit)) + "::" + name;
    return qualify(t->unit, name);
  }
  return structuralType(t);
}

// An array bound or string length: the Pascal constant's name where the source wrote one
// (pas::Array<TPart, 1, MaxParts>), the number otherwise (and for System's constants).
std::string Emitter::constantOr(const Symbol *c, std::int64_t value) const {
  if (c && c->value.kind == ConstValue::Kind::Ordinal && c->value.ord == value &&
      !(p_.systemScope && p_.systemScope->lookupLocal(c->name) == c))
    return symbolName(*c);
  return std::to_string(value);
}

std::string Emitter::structuralType(const Type *t) const {
  if (!t)
    return "void";
  switch (t->kind) {
  case TypeKind::Integer:
    return intType(t->intKind);
  case TypeKind::Boolean:
    return "bool";
  case TypeKind::Char:
    return "pas::Char";
  case TypeKind::Real:
    switch (t->realKind) {
    case RealKind::Real:
      return "pas::real";
    case RealKind::Single:
      return "pas::single";
    case RealKind::Double:
      return "pas::double_";
    case RealKind::Extended:
      return "pas::extended";
    case RealKind::Comp:
      return "pas::comp";
    }
    return "pas::real";
  case TypeKind::String:
    if (t->maxLen == 255 && !t->hiConst)
      return "pas::string";
    return "pas::String<" + constantOr(t->hiConst, t->maxLen) + ">";
  case TypeKind::Subrange: {
    const Type *b = OrdinalBase(t);
    if (b->kind == TypeKind::Integer)
      return intType(StorageFor(t->lo, t->hi));
    return valueType(b);
  }
  case TypeKind::Array:
    return "pas::Array<" + componentType(t, t->base) + ", " +
           constantOr(t->index->kind == TypeKind::Subrange ? t->index->loConst : nullptr,
                      OrdLow(t->index)) +
           ", " +
           constantOr(t->index->kind == TypeKind::Subrange ? t->index->hiConst : nullptr,
                      OrdHigh(t->index)) +
           ">";
  case TypeKind::Enum:
  case TypeKind::Record: {
    auto it = anonNames_.find(t);
    return it != anonNames_.end() ? it->second : "int";
  }
  case TypeKind::Text:
    return "pas::Text";
  case TypeKind::File:
    return t->base ? "pas::File<" + cppType(t->base) + ">" : "pas::UntypedFile";
  case TypeKind::Procedural:
    return procType(t, "");
  case TypeKind::Set: {
    const Type *b = t->base;
    if (!b)
      return "pas::Set<0, 255>";
    return "pas::Set<" + std::to_string(OrdLow(b)) + ", " + std::to_string(OrdHigh(b)) + ">";
  }
  case TypeKind::Pointer:
    return t->base ? cppType(t->base) + " *" : "void *";
  case TypeKind::Nil:
    return "std::nullptr_t";
  case TypeKind::Void:
    return "void";
  default:
    return "int";
  }
}

void Emitter::emitTypeDefinition(const Type *t, const std::string &name) {
  if (t->kind == TypeKind::Enum) {
    // TP stores an enumeration of more than 256 values in a word
    std::string s = "enum " + name + (EnumBytes(t) > 1 ? " : std::uint16_t { " : " : std::uint8_t { ");
    for (std::size_t i = 0; i < t->enumerators.size(); ++i)
      s += (i ? ", " : "") + CppName(t->enumerators[i]);
    w_.line(s + " };");
    return;
  }
  if (t->kind == TypeKind::Record) {
    // a field whose type is spelled like a field (`Kind: Kind`) gets its type through an alias
    // declared before the struct (a local record cannot name its types qualified)
    for (const Field &f : t->fields) {
      const std::string plain = componentType(t, f.type);
      if (memberTypeClashes(t, plain)) {
        const std::string alias = name + "_" + CppName(f.name) + "_t";
        w_.line("using " + alias + " = " + plain + ";");
        fieldAliases_[&f] = alias;
      }
    }
    w_.open("struct " + name);
    emitRecordFields(t, {});
    w_.close(";");
    return;
  }
}

void Emitter::declareAnonymous(const Type *t, const std::string &hint) {
  if (!t)
    return;
  switch (t->kind) {
  case TypeKind::Array:
    declareAnonymous(t->index, hint + "_index");
    declareAnonymous(t->base, hint + "_element");
    return;
  case TypeKind::Subrange:
    declareAnonymous(t->base, hint);
    return;
  case TypeKind::Set:
  case TypeKind::File:
    // `set of (A, B)`, `file of (X, Y)`: the enumeration's constants must exist in C++
    declareAnonymous(t->base, hint + "_element");
    return;
  case TypeKind::Record:
    for (const Field &f : t->fields)
      declareAnonymous(f.type, hint + "_" + f.name);
    [[fallthrough]];
  case TypeKind::Enum: {
    if (t->declared || anonNames_.count(t))
      return;
    std::string name = CppName(hint) + "_type";
    std::set<std::string> used;
    for (const auto &[k, v] : anonNames_)
      used.insert(v);
    for (int i = 2; used.count(name); ++i)
      name = CppName(hint) + std::to_string(i) + "_type";
    anonNames_[t] = name;
    emitTypeDefinition(t, name);
    return;
  }
  default:
    return;
  }
}

// ---- declarations --------------------------------------------------------------------------

void Emitter::emitDecls(const std::vector<ast::DeclPtr> &decls, DeclMode mode) {
  const bool local = mode == DeclMode::Local;
  for (const ast::DeclPtr &d : decls) {
    if (!d)
      continue;
    if (mode == DeclMode::InterfaceDefinitions) {
      // only the storage of the interface's variables and typed constants
      if (d->kind == ast::NodeKind::VarDecl)
        emitVar(ast::Cast<ast::VarDecl>(*d), mode);
      if (d->kind == ast::NodeKind::ConstDecl && ast::Cast<ast::ConstDecl>(*d).type)
        emitConst(ast::Cast<ast::ConstDecl>(*d), mode);
      continue;
    }
    switch (d->kind) {
    case ast::NodeKind::ConstDecl:
      emitConst(ast::Cast<ast::ConstDecl>(*d), mode);
      break;
    case ast::NodeKind::TypeDecl:
      emitType(ast::Cast<ast::TypeDecl>(*d));
      break;
    case ast::NodeKind::VarDecl:
      emitVar(ast::Cast<ast::VarDecl>(*d), mode);
      break;
    case ast::NodeKind::RoutineDecl:
      if (local)
        emitNestedRoutine(ast::Cast<ast::RoutineDecl>(*d));
      else
        emitRoutine(ast::Cast<ast::RoutineDecl>(*d));
      break;
    case ast::NodeKind::LabelDecl:
      comments(*d);
      break;
    default:
      break;
    }
  }
}

namespace {

bool ContainsCall(const ast::Expr &e, const CheckedProgram &p) {
  const ExprInfo &i = p.info(e);
  if (i.ref == RefKind::BuiltinCall || i.ref == RefKind::RoutineCall ||
      i.ref == RefKind::MethodCall || i.ref == RefKind::NewObject)
    return true;
  if (const auto *b = ast::As<ast::BinaryExpr>(&e))
    return ContainsCall(*b->lhs, p) || ContainsCall(*b->rhs, p);
  if (const auto *u = ast::As<ast::UnaryExpr>(&e))
    return ContainsCall(*u->operand, p);
  if (const auto *par = ast::As<ast::ParenExpr>(&e))
    return ContainsCall(*par->inner, p);
  return ast::As<ast::CallExpr>(&e) != nullptr;
}

} // namespace

void Emitter::emitConst(const ast::ConstDecl &d, DeclMode mode) {
  const bool local = mode == DeclMode::Local;
  if (mode != DeclMode::InterfaceDefinitions)
    comments(d);
  at(d);
  auto it = p_.declared.find(d.id);
  if (it == p_.declared.end() || it->second.empty())
    return;
  const Symbol &s = *it->second[0];
  const std::string name = CppName(s.name);
  if (s.typedConstant) {
    if (mode == DeclMode::Interface) {
      declareAnonymous(s.type, s.name);
      w_.line("extern " + varType(s) + " " + name + ";");
      return;
    }
    w_.line(std::string(local ? "static " : "") + varType(s) + " " + name + " = " +
            initializer(*d.value, s.type) + ";");
    return;
  }
  const Type *t = s.type;
  std::string type;
  if (IsIntegerLike(t)) {
    const IntKind k = IntKindOf(t);
    type = k == IntKind::LongInt ? "pas::longint" : k == IntKind::Word ? "pas::word"
                                                                       : "pas::integer";
  } else if (t->kind == TypeKind::String) {
    w_.line(std::string(mode == DeclMode::Interface ? "inline " : "") + "const pas::string " +
            name + " = " + CppStringLiteral(s.value.str) + ";");
    return;
  } else if (t->kind == TypeKind::Set) {
    w_.line("constexpr " + cppType(t) + " " + name + " = " + expr(*d.value).text + ";");
    return;
  } else {
    type = valueType(t);
  }
  std::string value = ContainsCall(*d.value, p_) || IsCharLike(t) ? constant(s.value, t).text
                                                                   : expr(*d.value).text;
  w_.line("constexpr " + type + " " + name + " = " + value + ";");
}

std::string Emitter::initializer(const ast::Expr &init, const Type *type) {
  if (const ast::Expr *only = OneElementArrayInit(init, type)) // V: array[1..1] of T = (X)
    return "{{" + initializer(*only, type->base) + "}}";
  if (const auto *arr = ast::As<ast::ArrayInit>(&init)) {
    std::string s = "{{";
    for (std::size_t i = 0; i < arr->elements.size(); ++i)
      s += (i ? ", " : "") + initializer(*arr->elements[i], type->base);
    return s + "}}";
  }
  if (const auto *rec = ast::As<ast::RecordInit>(&init);
      rec && type && type->kind == TypeKind::Object)
    return objectInitializer(*rec, type);
  if (const auto *rec = ast::As<ast::RecordInit>(&init); rec && type && HasVariants(type))
    return variantRecordInit(*rec, type, {});
  if (const auto *rec = ast::As<ast::RecordInit>(&init)) {
    // designated initialisers in field order (TP requires the order of declaration)
    std::string s = "{";
    for (std::size_t i = 0; i < rec->fields.size(); ++i) {
      const ast::FieldInit &f = rec->fields[i];
      std::string fieldName = f.field.name;
      const Type *ft = nullptr;
      for (const Field &fd : type->fields)
        if (ast::SameName(fd.name, f.field.name)) {
          fieldName = fd.name;
          ft = fd.type;
        }
      s += (i ? ", ." : ".") + CppName(fieldName) + " = " + initializer(*f.value, ft);
    }
    return s + "}";
  }
  const ExprInfo &i = p_.info(init);
  if (i.conversion == Conversion::StringToCharArray || i.conversion == Conversion::StringToPChar ||
      i.conversion == Conversion::CharArrayToPChar)
    return converted(init, type, expr(init).text); // emit_pchar.cpp
  if (i.value && i.value->kind != ConstValue::Kind::Set && i.value->kind != ConstValue::Kind::Nil)
    return constant(*i.value, type && type->kind == TypeKind::Real && i.value->kind ==
                                                 ConstValue::Kind::Ordinal
                                  ? type
                                  : i.value->type)
        .text;
  return typedPointer(type, init, expr(init).text); // const P: PInteger = @X
}

bool Emitter::HasVariants(const Type *t) {
  for (const Field &f : t->fields)
    if (!f.variant.empty())
      return true;
  return false;
}

// (Kind: Circle; Radius: 2.0) for a record with a variant part: C++ cannot designate a member
// of the anonymous union, so the fields of `prefix` go in order (`{}` for one not given), then
// the union, designating the chosen variant: {u8"disc", {1, 2}, Circle, {.Radius = 2.0}}.
std::string Emitter::variantRecordInit(const ast::RecordInit &rec, const Type *t,
                                       const std::vector<int> &prefix) {
  auto starts = [&](const Field &f, const std::vector<int> &p) {
    return f.variant.size() >= p.size() && std::equal(p.begin(), p.end(), f.variant.begin());
  };
  auto given = [&](const Field &f) -> const ast::Expr * {
    for (const ast::FieldInit &fi : rec.fields)
      if (ast::SameName(fi.field.name, f.name) && fi.value)
        return fi.value.get();
    return nullptr;
  };
  std::string s = "{";
  bool first = true;
  int chosen = -1;
  for (const Field &f : t->fields) {
    if (!starts(f, prefix))
      continue;
    const ast::Expr *v = given(f);
    if (f.variant.size() == prefix.size()) {
      s += (first ? "" : ", ") + (v ? initializer(*v, f.type) : std::string("{}"));
      first = false;
    } else if (v && chosen < 0) {
      chosen = f.variant[prefix.size()];
    }
  }
  if (chosen >= 0) {
    std::vector<int> p = prefix;
    p.push_back(chosen);
    std::string member;
    if (!VariantIsStruct(t, p)) {
      for (const Field &f : t->fields)
        if (f.variant == p)
          if (const ast::Expr *v = given(f))
            member = "." + CppName(f.name) + " = " + initializer(*v, f.type);
    } else {
      member = "." + VariantMember(p) + " = " + variantRecordInit(rec, t, p);
    }
    s += (first ? "{" : ", {") + member + "}";
  }
  return s + "}";
}

void Emitter::emitType(const ast::TypeDecl &d) {
  emitTypeInner(d);
  auto it = p_.declared.find(d.id);
  if (it == p_.declared.end() || it->second.empty())
    return;
  // pointer aliases that waited for this type (PList = ^TList; TList = array ...)
  const Type *t = it->second[0]->type;
  emittedTypes_.insert(t);
  auto waiting = deferredPointers_.find(t);
  if (waiting == deferredPointers_.end())
    return;
  for (const std::string &alias : waiting->second)
    w_.line(alias);
  deferredPointers_.erase(waiting);
}

bool Emitter::declareAheadForPointer(const Type *t) {
  while (t && t->kind == TypeKind::Array)
    t = t->base;
  if (!t || emittedTypes_.count(t) || emittedRecords_.count(t))
    return true;
  if (t->kind == TypeKind::Record || t->kind == TypeKind::Object) {
    if (!t->declared || !t->name.size())
      return false; // an anonymous record is written with the type that holds it
    if (t->unit == unit_)
      w_.line("struct " + CppName(t->name) + ";");
    return true;
  }
  // an enumeration, subrange, string[N]... type of this unit declared further down
  return !(t->declared && t->unit == unit_ && t->declLevel == level_);
}

void Emitter::emitTypeInner(const ast::TypeDecl &d) {
  comments(d);
  at(d);
  auto it = p_.declared.find(d.id);
  if (it == p_.declared.end() || it->second.empty())
    return;
  const Symbol &s = *it->second[0];
  const Type *t = s.type;
  const std::string name = CppName(s.name);
  if (t->declared && ast::SameName(t->name, s.name) && t->declLevel == level_) {
    if (t->kind == TypeKind::Object) {
      for (const Field &f : t->fields)
        declareAnonymous(f.type, s.name + "_" + f.name);
      if (const auto *node = ast::As<ast::ObjectType>(d.type.get()))
        emitObjectType(*node, t);
      emittedRecords_.insert(t);
      return;
    }
    if (t->kind == TypeKind::Record)
      for (const Field &f : t->fields)
        declareAnonymous(f.type, s.name + "_" + f.name);
    if (t->kind == TypeKind::Array)
      declareAnonymous(t, s.name);
    if (t->kind == TypeKind::Enum || t->kind == TypeKind::Record) {
      emitTypeDefinition(t, name);
      if (t->kind == TypeKind::Record)
        emittedRecords_.insert(t);
      return;
    }
    // subrange, array, string[N], pointer: an alias of the structural C++ type
    if (t->kind == TypeKind::Pointer && t->base && t->base->declared &&
        (t->base->kind == TypeKind::Record || t->base->kind == TypeKind::Object) &&
        t->base->unit == unit_ && !emittedRecords_.count(t->base))
      w_.line("struct " + CppName(t->base->name) + ";");
    // a pointer to an array, string, set... type that may be declared after it (PItems =
    // ^TItems; TItems = array ...): C++ cannot name the alias before it, so spell it out
    if (t->kind == TypeKind::Pointer && t->base && t->base->declared &&
        t->base->unit == unit_ &&
        (t->base->kind == TypeKind::Array || t->base->kind == TypeKind::String ||
         t->base->kind == TypeKind::Set || t->base->kind == TypeKind::Subrange ||
         t->base->kind == TypeKind::Procedural || t->base->kind == TypeKind::File)) {
      if (declareAheadForPointer(t->base)) {
        w_.line("using " + name + " = " + structuralType(t->base) + " *;");
        return;
      }
      // the target names a type still to come that C++ cannot declare ahead: the alias
      // follows the target's declaration
      deferredPointers_[t->base].push_back("using " + name + " = " + structuralType(t) + ";");
      return;
    }
    if (t->kind == TypeKind::Procedural) {
      w_.line("using " + name + " = " + procType(t, "*") + ";");
      return;
    }
    // C++ cannot declare an alias of a pointer to a non-class type ahead of that type: the
    // alias follows the type's own declaration
    if (t->kind == TypeKind::Pointer && t->base && t->base->declared &&
        t->base->kind != TypeKind::Record && t->base->kind != TypeKind::Object &&
        t->base->unit == unit_ && t->base->declLevel == level_ &&
        !emittedTypes_.count(t->base)) {
      deferredPointers_[t->base].push_back("using " + name + " = " + structuralType(t) + ";");
      return;
    }
    w_.line("using " + name + " = " + structuralType(t) + ";");
    return;
  }
  w_.line("using " + name + " = " + valueType(t) + ";");
}

void Emitter::emitVar(const ast::VarDecl &d, DeclMode mode) {
  if (mode != DeclMode::InterfaceDefinitions)
    comments(d);
  at(d);
  auto it = p_.declared.find(d.id);
  if (it == p_.declared.end() || it->second.empty())
    return;
  const auto &syms = it->second;
  if (mode != DeclMode::InterfaceDefinitions)
    declareAnonymous(syms[0]->type, syms[0]->name);
  if (emitAbsoluteVar(syms, mode)) // emit_dosmachine.cpp
    return;
  const std::string type = varType(*syms[0]);
  if (mode == DeclMode::Interface) {
    for (const Symbol *sym : syms)
      w_.line("extern " + type + (type.back() == '*' ? "" : " ") + CppName(sym->name) + ";");
    return;
  }
  // variables of one declaration held differently (one of them addressed): one line each
  bool mixed = false;
  for (const Symbol *sym : syms)
    mixed = mixed || varType(*sym) != type;
  if (mixed) {
    for (const Symbol *sym : syms)
      w_.line(varType(*sym) + " " + CppName(sym->name) + "{};");
    return;
  }
  // `T *a, b` would make b a T: pointer types get one declaration per name
  if (type.find('*') != std::string::npos) {
    for (const Symbol *sym : syms)
      w_.line(type + CppName(sym->name) + "{};");
    return;
  }
  std::string s = type + " ";
  for (std::size_t i = 0; i < syms.size(); ++i)
    s += (i ? ", " : "") + CppName(syms[i]->name) + "{}";
  w_.line(s + ";");
}

// The C++ type of a parameter: const parameters by const reference, var by reference;
// untyped ones as pas::Untyped / pas::UntypedConst, open arrays as pas::OpenArray views.
std::string Emitter::paramType(const Param &p) { return paramTypeOf(p); }

std::string Emitter::paramTypeOf(const Param &p) const {
  if (!p.type)
    return p.mode == Param::Mode::Const ? "pas::UntypedConst" : "pas::Untyped";
  if (p.type->arrayOfConst) // the caller's TVarRecs, read only (pas::ConstArgs makes them)
    return "pas::OpenArray<const pas::TVarRec>";
  if (p.type->kind == TypeKind::Array && p.type->openArray)
    return p.mode == Param::Mode::Var     ? "pas::OpenArray<" + cppType(p.type->base) + ">"
           : p.mode == Param::Mode::Const ? "pas::OpenArray<const " + cppType(p.type->base) + ">"
                                          : "pas::OpenArrayValue<" + cppType(p.type->base) + ">";
  if (p.mode == Param::Mode::Const)
    return "const " + cppType(p.type) + " &";
  if (p.mode == Param::Mode::Var)
    return cppType(p.type) + " &";
  return heldType(p.type); // a value parameter is held as a value (see shadowedParam)
}

// A procedural type: `R (declarator)(params)` (declarator "*" or "*name"), or std::add_pointer_t<R(params)> when there is
// no declarator (the type in a `T name` position).
std::string Emitter::procType(const Type *t, const std::string &declarator) const {
  std::string params;
  for (std::size_t i = 0; i < t->params.size(); ++i)
    params += (i ? ", " : "") + paramTypeOf(t->params[i]);
  const std::string result = t->result ? valueType(t->result) : "void";
  if (declarator.empty())
    return "std::add_pointer_t<" + result + "(" + params + ")>";
  return result + " (" + declarator + ")(" + params + ")";
}

// Whether the C++ type `text` of a member of `owner` names a type spelled like one of the
// owner's fields: `Handler: Handler;` is fine in Pascal, whose field names live apart, but in
// C++ the field would change what `Handler` means inside the struct.
bool Emitter::memberTypeClashes(const Type *owner, const std::string &text) const {
  auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t b = 0; b < text.size();) {
    if (!ident(text[b])) {
      ++b;
      continue;
    }
    std::size_t e = b;
    while (e < text.size() && ident(text[e]))
      ++e;
    const bool qualified = b >= 2 && text[b - 1] == ':' && text[b - 2] == ':';
    for (const Field &f : owner->fields)
      if (!qualified && CppName(f.name) == text.substr(b, e - b))
        return true;
    b = e;
  }
  return false;
}

// The fields of a record whose variant path starts with `prefix`: those of exactly that path,
// then an anonymous union of one anonymous struct per variant (TP's overlay).
void Emitter::emitRecordFields(const Type *t, const std::vector<int> &prefix) {
  auto starts = [&](const Field &f, const std::vector<int> &p) {
    return f.variant.size() >= p.size() && std::equal(p.begin(), p.end(), f.variant.begin());
  };
  int maxVariant = -1;
  for (const Field &f : t->fields) {
    if (!starts(f, prefix))
      continue;
    if (f.variant.size() == prefix.size()) {
      auto alias = fieldAliases_.find(&f);
      w_.line((alias != fieldAliases_.end() ? alias->second : componentType(t, f.type)) + " " +
              CppName(f.name) + ";");
    }
    else
      maxVariant = std::max(maxVariant, f.variant[prefix.size()]);
  }
  if (maxVariant < 0)
    return;
  w_.open("union");
  for (int v = 0; v <= maxVariant; ++v) {
    std::vector<int> p = prefix;
    p.push_back(v);
    bool any = false;
    for (const Field &f : t->fields)
      any = any || starts(f, p);
    if (!any)
      continue;
    if (!VariantIsStruct(t, p)) {
      emitRecordFields(t, p); // one field: a member of the union itself
      continue;
    }
    w_.open("struct");
    emitRecordFields(t, p);
    w_.close(" " + VariantMember(p) + ";");
  }
  w_.close(";");
}

// A variant with several fields (or a nested variant part) is a named struct member of the
// union (C++ does not allow members with constructors, such as pas::String, in anonymous
// structs); a variant of one field is that field, directly in the union.
bool Emitter::VariantIsStruct(const Type *t, const std::vector<int> &p) {
  int direct = 0;
  bool deeper = false;
  for (const Field &f : t->fields) {
    if (f.variant.size() < p.size() || !std::equal(p.begin(), p.end(), f.variant.begin()))
      continue;
    if (f.variant.size() == p.size())
      ++direct;
    else
      deeper = true;
  }
  return direct != 1 || deeper;
}

std::string Emitter::VariantMember(const std::vector<int> &p) {
  std::string s = "variant";
  for (int v : p)
    s += "_" + std::to_string(v);
  return s;
}

// The C++ member path of a record's field: `variant_1.Text` for a field of a struct variant.
std::string Emitter::fieldPath(const Type *t, std::size_t index) const {
  const Field &f = t->fields[index];
  std::string s;
  for (std::size_t d = 1; d <= f.variant.size(); ++d) {
    std::vector<int> p(f.variant.begin(), f.variant.begin() + static_cast<std::ptrdiff_t>(d));
    if (VariantIsStruct(t, p))
      s += VariantMember(p) + ".";
  }
  return s + CppName(f.name);
}

std::string Emitter::paramList(const Routine &r) {
  if (r.interrupt)
    return interruptParams(); // its parameters are the registers (emit_dosmachine.cpp)
  std::string s;
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const Param &p = r.params[i];
    if (i)
      s += ", ";
    const std::string t = r.external ? externalParamType(p) : paramType(p);
    s += t;
    if (t.back() != '&')
      s += " ";
    s += CppName(p.name) + (shadowedParam(r, i) ? "_value" : "");
  }
  return s;
}

std::string Emitter::functionType(const Routine &r) {
  if (r.interrupt)
    return "void(pas::InterruptFrame &)";
  std::string s = (r.result ? valueType(r.result) : std::string("void")) + "(";
  for (std::size_t i = 0; i < r.params.size(); ++i) {
    const Param &p = r.params[i];
    if (i)
      s += ", ";
    s += paramType(p);
  }
  return s + ")";
}

void Emitter::emitRoutine(const ast::RoutineDecl &d) {
  comments(d);
  at(d);
  auto it = p_.routines.find(d.id);
  if (it == p_.routines.end())
    return;
  const Routine &r = *it->second;
  if (r.external) {
    emitExternal(r);
    return;
  }
  if (r.method) {
    emitMethod(d, r);
    return;
  }
  const std::string head = (r.result ? valueType(r.result) : std::string("void")) + " " +
                           CppName(r.name) + "(" + paramList(r) + ")";
  if (!d.body) {
    w_.line(head + ";");
    return;
  }
  w_.open(head);
  emitRoutineBody(d, r);
  w_.close();
  w_.blank();
}

// An external routine: only its C++ declaration, in its namespace (docs/codegen.md). A unit's
// interface heading made external in the implementation is declared with the interface.
void Emitter::emitExternal(const Routine &r) {
  if (!emittedExternals_.insert(&r).second)
    return;
  const bool foreign = !r.externalNs.empty() && r.externalNs != ns_;
  qualifyAll_ = foreign; // the types are named from outside the unit's namespace
  std::string proto = (r.result ? valueType(r.result) : std::string("void")) + " " +
                      r.externalName + "(" + paramList(r) + ");";
  qualifyAll_ = false;
  if (r.linkedBgiFile) // its address goes to RegisterBGIdriver/RegisterBGIfont, built in
    proto = "inline void " + r.externalName + "() {} // a BGI file linked in with {$L}";
  if (!foreign) {
    w_.line(proto);
    return;
  }
  w_.raw("} // namespace " + ns_);
  w_.raw("namespace " + r.externalNs + " {");
  w_.line(proto);
  w_.raw("} // namespace " + r.externalNs);
  w_.raw("namespace " + ns_ + " {");
}

void Emitter::emitNestedRoutine(const ast::RoutineDecl &d) {
  comments(d);
  at(d);
  auto it = p_.routines.find(d.id);
  if (it == p_.routines.end())
    return;
  const Routine &r = *it->second;
  const std::string name = CppName(r.name);
  const std::string lambda = "[&](" + paramList(r) + ") -> " +
                             (r.result ? valueType(r.result) : std::string("void"));
  if (!d.body) {
    w_.line("std::function<" + functionType(r) + "> " + name + ";");
    emitLocalCode(r);
    return;
  }
  if (r.calledBeforeDefined) {
    if (!r.forward)
      w_.line("std::function<" + functionType(r) + "> " + name + ";");
    emitLocalCode(r);
    w_.open(name + " = " + lambda);
  } else {
    w_.open("auto " + name + " = " + lambda);
  }
  emitRoutineBody(d, r);
  w_.close(";");
  emitLocalCode(r);
}

void Emitter::emitRoutineBody(const ast::RoutineDecl &d, const Routine &r) {
  std::vector<Breakable> outerLoops;
  outerLoops.swap(breakables_);
  routineStack_.push_back(&r);
  ++level_;
  interruptPrologue(r); // an interrupt procedure's registers (emit_dosmachine.cpp)
  if (r.method && r.method->kind == Method::Kind::Constructor)
    w_.line("bool " + CppName(r.name) + "_result = true; // false after Fail");
  else if (r.result)
    w_.line(heldType(r.result) + " " + CppName(r.name) + "_result{};");
  // value parameters whose bytes are seen: in TP's storage layout (shadowedParam)
  for (std::size_t i = 0; i < r.params.size(); ++i)
    if (shadowedParam(r, i))
      w_.line(cppType(r.params[i].type) + " " + CppName(r.params[i].name) + " = " +
              CppName(r.params[i].name) + "_value;");
  if (ZeroingInit(r))
    w_.line("ZeroFields_(); // TP's TObject.Init zero-fills the object's fields");
  emitDecls(d.body->decls, true);
  if (d.body->body) {
    comments(*d.body->body);
    stmts(d.body->body->stmts);
    comments(d.body->body->end_comments);
  }
  if (r.result) {
    if (d.body->body && d.body->body->end_loc.IsValid())
      w_.setSourceLine(lineOf(d.body->body->end_loc));
    w_.line("return " + CppName(r.name) + "_result;");
  }
  --level_;
  routineStack_.pop_back();
  breakables_.swap(outerLoops);
}

} // namespace roopc::emit
