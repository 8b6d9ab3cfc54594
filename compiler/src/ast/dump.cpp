// Renders an AST as one-line S-expressions. Deterministic (no addresses, no locations), so
// parser tests can compare a construct's shape with a short expected string.
#include "ast/dump.hpp"

#include <string>

namespace roopc::ast {
namespace {

class Dumper {
public:
  std::string out;

  void Open(std::string_view head) {
    out += '(';
    out += head;
  }
  void Close() { out += ')'; }
  void Atom(std::string_view text) {
    out += ' ';
    out += text;
  }
  // Pascal notation: printable runs quoted, other bytes as #N ('a'#13#10'b').
  void Quoted(std::string_view text) {
    out += ' ';
    bool open = false;
    for (char c : text) {
      auto b = static_cast<unsigned char>(c);
      if (b < 32 || b >= 127) {
        if (open)
          out += '\'';
        open = false;
        out += '#' + std::to_string(b);
        continue;
      }
      if (!open)
        out += '\'';
      open = true;
      out += c == '\'' ? "''" : std::string(1, c);
    }
    if (open || text.empty())
      out += text.empty() ? "''" : "'";
  }
  void Opt(const Node *node) {
    if (node == nullptr)
      Atom("-");
    else
      Sub(*node);
  }
  void Sub(const Node &node) {
    out += ' ';
    Visit(node);
  }
  template <class T> void List(std::string_view head, const std::vector<T> &items) {
    out += ' ';
    Open(head);
    for (const auto &item : items)
      Opt(item.get());
    Close();
  }
  void Names(std::string_view head, const std::vector<Ident> &names) {
    out += ' ';
    Open(head);
    for (const Ident &n : names)
      Atom(n.name);
    Close();
  }
  void Labels(const std::vector<CaseLabel> &labels) {
    out += ' ';
    Open("labels");
    for (const CaseLabel &l : labels) {
      if (l.high) {
        out += " (..";
        Opt(l.low.get());
        Opt(l.high.get());
        out += ')';
      } else {
        Opt(l.low.get());
      }
    }
    Close();
  }
  void Fields(const FieldList &list) {
    for (const FieldGroup &g : list.fields) {
      out += ' ';
      Open("field");
      for (const Ident &n : g.names)
        Atom(n.name);
      Opt(g.type.get());
      Close();
    }
    if (list.variant) {
      const VariantPart &vp = *list.variant;
      out += ' ';
      Open("case");
      if (!vp.tag_name.empty())
        Atom(vp.tag_name.name);
      Opt(vp.tag_type.get());
      for (const Variant &v : vp.variants) {
        out += ' ';
        Open("variant");
        Labels(v.labels);
        Fields(v.fields);
        Close();
      }
      Close();
    }
  }
  void Heading(const RoutineHeading &h) {
    static constexpr std::string_view kKinds[] = {"procedure", "function", "constructor",
                                                  "destructor"};
    Atom(kKinds[static_cast<int>(h.kind)]);
    if (!h.object_name.empty())
      Atom(h.object_name.name + "." + h.name.name);
    else if (!h.name.empty())
      Atom(h.name.name);
    for (const ParamGroup &p : h.params) {
      out += ' ';
      Open(p.mode == ParamMode::Var ? "var" : p.mode == ParamMode::Const ? "const" : "param");
      for (const Ident &n : p.names)
        Atom(n.name);
      Opt(p.type.get());
      Close();
    }
    if (h.result) {
      out += " (result";
      Sub(*h.result);
      out += ')';
    }
    const RoutineDirectives &d = h.directives;
    std::pair<bool, std::string_view> flags[] = {
        {d.forward, "forward"},     {d.external, "external"},   {d.far, "far"},
        {d.near, "near"},           {d.assembler, "assembler"}, {d.inline_, "inline"},
        {d.interrupt, "interrupt"}, {d.virtual_, "virtual"},    {d.export_, "export"}};
    for (auto [on, name] : flags)
      if (on)
        Atom(name);
    if (d.virtual_index)
      Sub(*d.virtual_index);
    if (d.external_name)
      Sub(*d.external_name);
  }
  void BlockBody(const Block &b) {
    List("decls", b.decls);
    if (b.body)
      Sub(*b.body);
    if (b.asm_body)
      Sub(*b.asm_body);
  }
  void Uses(std::string_view head, const std::vector<UsedUnit> &uses) {
    out += ' ';
    Open(head);
    for (const UsedUnit &u : uses) {
      Atom(u.name.name);
      if (!u.in_file.empty())
        Quoted(u.in_file);
    }
    Close();
  }

  void Visit(const Node &node);
};

void Dumper::Visit(const Node &node) {
  Open(KindName(node.kind));
  switch (node.kind) {
  case NodeKind::Module: {
    const auto &m = Cast<Module>(node);
    Atom(m.module_kind == ModuleKind::Program ? "program" : "unit");
    Atom(m.name.empty() ? "-" : m.name.name);
    if (!m.program_params.empty())
      Names("params", m.program_params);
    Uses("uses", m.uses);
    if (m.module_kind == ModuleKind::Unit) {
      List("interface", m.interface_decls);
      Uses("implementation-uses", m.implementation_uses);
    }
    BlockBody(m.block);
    break;
  }
  case NodeKind::LabelDecl:
    for (const Ident &l : Cast<LabelDecl>(node).labels)
      Atom(l.name);
    break;
  case NodeKind::ConstDecl: {
    const auto &d = Cast<ConstDecl>(node);
    Atom(d.name.name);
    if (d.type)
      Sub(*d.type);
    Opt(d.value.get());
    break;
  }
  case NodeKind::TypeDecl: {
    const auto &d = Cast<TypeDecl>(node);
    Atom(d.name.name);
    Opt(d.type.get());
    break;
  }
  case NodeKind::VarDecl: {
    const auto &d = Cast<VarDecl>(node);
    for (const Ident &n : d.names)
      Atom(n.name);
    Opt(d.type.get());
    if (d.absolute) {
      out += " (absolute";
      Sub(*d.absolute);
      if (d.absolute_offset) {
        out += " :";
        Sub(*d.absolute_offset);
      }
      out += ')';
    }
    break;
  }
  case NodeKind::RoutineDecl: {
    const auto &d = Cast<RoutineDecl>(node);
    Heading(d.heading);
    if (d.body)
      BlockBody(*d.body);
    break;
  }
  case NodeKind::NamedType: {
    const auto &t = Cast<NamedType>(node);
    Atom(t.unit.empty() ? t.name.name : t.unit.name + "." + t.name.name);
    break;
  }
  case NodeKind::StringType:
    if (const auto &t = Cast<StringType>(node); t.capacity)
      Sub(*t.capacity);
    break;
  case NodeKind::SubrangeType: {
    const auto &t = Cast<SubrangeType>(node);
    Opt(t.low.get());
    Opt(t.high.get());
    break;
  }
  case NodeKind::EnumType:
    for (const Ident &v : Cast<EnumType>(node).values)
      Atom(v.name);
    break;
  case NodeKind::ArrayType: {
    const auto &t = Cast<ArrayType>(node);
    if (t.packed)
      Atom("packed");
    List("index", t.index_types);
    Opt(t.element.get());
    break;
  }
  case NodeKind::OpenArrayType: {
    const auto &t = Cast<OpenArrayType>(node);
    if (t.element)
      Sub(*t.element);
    else
      Atom("const");
    break;
  }
  case NodeKind::RecordType: {
    const auto &t = Cast<RecordType>(node);
    if (t.packed)
      Atom("packed");
    Fields(t.body);
    break;
  }
  case NodeKind::SetType:
    Opt(Cast<SetType>(node).element.get());
    break;
  case NodeKind::FileType:
    if (const auto &t = Cast<FileType>(node); t.element)
      Sub(*t.element);
    break;
  case NodeKind::PointerType:
    Opt(Cast<PointerType>(node).target.get());
    break;
  case NodeKind::ProcedureType:
    Heading(Cast<ProcedureType>(node).heading);
    break;
  case NodeKind::ObjectType: {
    const auto &t = Cast<ObjectType>(node);
    if (!t.parent.empty())
      Atom("(" + t.parent.name + ")");
    for (const ObjectField &f : t.fields) {
      out += ' ';
      Open(f.visibility == Visibility::Private ? "private-field" : "field");
      for (const Ident &n : f.group.names)
        Atom(n.name);
      Opt(f.group.type.get());
      Close();
    }
    for (const ObjectMethod &m : t.methods) {
      out += ' ';
      Open(m.visibility == Visibility::Private ? "private-method" : "method");
      Heading(m.heading);
      Close();
    }
    break;
  }
  case NodeKind::ErrorType:
  case NodeKind::EmptyStmt:
  case NodeKind::NilLiteral:
  case NodeKind::ErrorExpr:
    break;
  case NodeKind::LabeledStmt: {
    const auto &s = Cast<LabeledStmt>(node);
    Atom(s.label.name);
    Opt(s.stmt.get());
    break;
  }
  case NodeKind::AssignStmt: {
    const auto &s = Cast<AssignStmt>(node);
    Opt(s.target.get());
    Opt(s.value.get());
    break;
  }
  case NodeKind::CallStmt:
    Opt(Cast<CallStmt>(node).call.get());
    break;
  case NodeKind::CompoundStmt:
    for (const StmtPtr &s : Cast<CompoundStmt>(node).stmts)
      Opt(s.get());
    break;
  case NodeKind::IfStmt: {
    const auto &s = Cast<IfStmt>(node);
    Opt(s.cond.get());
    Opt(s.then_stmt.get());
    if (s.else_stmt)
      Sub(*s.else_stmt);
    break;
  }
  case NodeKind::CaseStmt: {
    const auto &s = Cast<CaseStmt>(node);
    Opt(s.selector.get());
    for (const CaseArm &arm : s.arms) {
      out += ' ';
      Open("arm");
      Labels(arm.labels);
      Opt(arm.stmt.get());
      Close();
    }
    if (s.has_else)
      List("else", s.else_stmts);
    break;
  }
  case NodeKind::WhileStmt: {
    const auto &s = Cast<WhileStmt>(node);
    Opt(s.cond.get());
    Opt(s.body.get());
    break;
  }
  case NodeKind::RepeatStmt: {
    const auto &s = Cast<RepeatStmt>(node);
    List("body", s.stmts);
    Opt(s.cond.get());
    break;
  }
  case NodeKind::ForStmt: {
    const auto &s = Cast<ForStmt>(node);
    Opt(s.var.get());
    Opt(s.start.get());
    Atom(s.downto ? "downto" : "to");
    Opt(s.stop.get());
    Opt(s.body.get());
    break;
  }
  case NodeKind::WithStmt: {
    const auto &s = Cast<WithStmt>(node);
    List("records", s.records);
    Opt(s.body.get());
    break;
  }
  case NodeKind::GotoStmt:
    Atom(Cast<GotoStmt>(node).label.name);
    break;
  case NodeKind::AsmStmt:
    if (Cast<AsmStmt>(node).is_inline)
      Atom("inline");
    break;
  case NodeKind::NameExpr:
    Atom(Cast<NameExpr>(node).name.name);
    break;
  case NodeKind::IntLiteral:
    Atom(std::to_string(Cast<IntLiteral>(node).value));
    break;
  case NodeKind::RealLiteral:
    Atom(Cast<RealLiteral>(node).spelling);
    break;
  case NodeKind::StringLiteral:
    Quoted(Cast<StringLiteral>(node).value);
    break;
  case NodeKind::ParenExpr:
    Opt(Cast<ParenExpr>(node).inner.get());
    break;
  case NodeKind::UnaryExpr: {
    const auto &e = Cast<UnaryExpr>(node);
    Atom(Spelling(e.op));
    Opt(e.operand.get());
    break;
  }
  case NodeKind::BinaryExpr: {
    const auto &e = Cast<BinaryExpr>(node);
    Atom(Spelling(e.op));
    Opt(e.lhs.get());
    Opt(e.rhs.get());
    break;
  }
  case NodeKind::DerefExpr:
    Opt(Cast<DerefExpr>(node).operand.get());
    break;
  case NodeKind::FieldExpr: {
    const auto &e = Cast<FieldExpr>(node);
    Opt(e.base.get());
    Atom(e.field.name);
    break;
  }
  case NodeKind::IndexExpr: {
    const auto &e = Cast<IndexExpr>(node);
    Opt(e.base.get());
    for (const ExprPtr &i : e.indices)
      Opt(i.get());
    if (e.offset) {
      out += " :";
      Opt(e.offset.get());
    }
    break;
  }
  case NodeKind::CallExpr: {
    const auto &e = Cast<CallExpr>(node);
    Opt(e.callee.get());
    for (const ExprPtr &a : e.args)
      Opt(a.get());
    break;
  }
  case NodeKind::FormatExpr: {
    const auto &e = Cast<FormatExpr>(node);
    Opt(e.value.get());
    Opt(e.width.get());
    if (e.decimals)
      Sub(*e.decimals);
    break;
  }
  case NodeKind::SetExpr:
    for (const SetElement &el : Cast<SetExpr>(node).elements) {
      if (el.high) {
        out += " (..";
        Opt(el.low.get());
        Opt(el.high.get());
        out += ')';
      } else {
        Opt(el.low.get());
      }
    }
    break;
  case NodeKind::InheritedExpr:
    Atom(Cast<InheritedExpr>(node).method.name);
    break;
  case NodeKind::ArrayInit:
    for (const ExprPtr &e : Cast<ArrayInit>(node).elements)
      Opt(e.get());
    break;
  case NodeKind::RecordInit:
    for (const FieldInit &f : Cast<RecordInit>(node).fields) {
      Atom(f.field.name + ":");
      Opt(f.value.get());
    }
    break;
  }
  Close();
}

} // namespace

std::string Dump(const Module &module) {
  Dumper d;
  d.Visit(module);
  return d.out;
}

std::string Dump(const Node &node) {
  Dumper d;
  d.Visit(node);
  return d.out;
}

std::string Dump(const Block &block) {
  Dumper d;
  d.Open("Block");
  d.BlockBody(block);
  d.Close();
  return d.out;
}

} // namespace roopc::ast
