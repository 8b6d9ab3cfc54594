// The Checker's labels and gotos (labels.hpp): declaration, definition on a statement of the
// block at any depth, gotos in the same block, and what TP 7 reported: a label defined twice
// (TP's error 81), a goto to a label of another block (error 80), a goto to a label the block's
// statements never define (error 82).
#include "sema/checker.hpp"

#include <algorithm>

namespace roopc::sema {

using diag::DiagId;

void Checker::checkLabelDecl(const ast::LabelDecl &d) {
  if (labels_.empty())
    return; // outside a block (the parser has reported it)
  for (const ast::Ident &l : d.labels) {
    BlockLabels::Label label;
    label.spelling = l.name;
    if (!labels_.back().labels.emplace(Lower(l.name), std::move(label)).second)
      diags_.Report(l.loc, DiagId::duplicate_identifier, l.name);
  }
}

bool Checker::labelOfOuterBlock(const std::string &key) const {
  for (std::size_t i = 0; i + 1 < labels_.size(); ++i)
    if (labels_[i].labels.count(key))
      return true;
  return false;
}

void Checker::checkLabeledStmt(const ast::LabeledStmt &l) {
  const std::string key = Lower(l.label.name);
  auto it = labels_.back().labels.find(key);
  if (it == labels_.back().labels.end()) {
    if (labelOfOuterBlock(key))
      diags_.Report(l.label.loc, DiagId::label_not_in_block, l.label.name);
    else
      diags_.Report(l.label.loc, DiagId::undeclared_label, l.label.name);
  } else if (it->second.defined) {
    diags_.Report(l.label.loc, DiagId::label_already_defined, l.label.name);
  } else {
    it->second.defined = true;
    it->second.definedAt = l.label.loc;
    it->second.enclosing = jumpBarriers_;
  }
  if (l.stmt)
    checkStmt(*l.stmt);
}

void Checker::checkGoto(const ast::GotoStmt &g) {
  const std::string key = Lower(g.label.name);
  if (!labels_.back().labels.count(key)) {
    if (labelOfOuterBlock(key))
      diags_.Report(g.label.loc, DiagId::label_not_in_block, g.label.name);
    else
      diags_.Report(g.label.loc, DiagId::undeclared_label, g.label.name);
    return;
  }
  labels_.back().jumps.push_back({key, g.label.name, g.label.loc, jumpBarriers_});
}

// At the end of a block's statements: every goto has its label defined, and it is inside
// every for/with statement around the label (jumping out of nested statements, forward or
// backward, is fine; into a for or with from outside it is TP's undefined case, and C++ cannot
// express it).
void Checker::finishLabels() {
  const BlockLabels &block = labels_.back();
  for (const BlockLabels::Jump &j : block.jumps) {
    const BlockLabels::Label &l = block.labels.at(j.key);
    if (!l.defined) {
      diags_.Report(j.loc, DiagId::label_not_defined, j.spelling);
      continue;
    }
    const bool inside =
        l.enclosing.size() <= j.enclosing.size() &&
        std::equal(l.enclosing.begin(), l.enclosing.end(), j.enclosing.begin());
    if (!inside)
      notSupported(j.loc, "a goto into a 'for' or 'with' statement from outside it");
  }
}

} // namespace roopc::sema
