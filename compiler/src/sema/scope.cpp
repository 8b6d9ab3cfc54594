// Scope lookup and the SymbolTable's ownership of symbols, routines and scopes.
#include "sema/scope.hpp"

#include <cctype>

namespace roopc::sema {

std::string Lower(std::string_view s) {
  std::string r(s);
  for (char &c : r)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

Symbol *Scope::lookupLocal(std::string_view name) const {
  auto it = byName.find(Lower(name));
  return it == byName.end() ? nullptr : it->second;
}

Symbol *Scope::lookup(std::string_view name) const {
  const std::string key = Lower(name);
  for (const Scope *s = this; s; s = s->parent) {
    auto it = s->byName.find(key);
    if (it != s->byName.end())
      return it->second;
  }
  return nullptr;
}

SymbolTable::SymbolTable(std::shared_ptr<std::pmr::memory_resource> memory)
    : memory_(std::move(memory)),
      scopes_(memory_ ? memory_.get() : std::pmr::new_delete_resource()),
      symbols_(memory_ ? memory_.get() : std::pmr::new_delete_resource()),
      routines_(memory_ ? memory_.get() : std::pmr::new_delete_resource()) {}

Scope *SymbolTable::pushScope(Scope *parent, Routine *routine) {
  Scope &s = scopes_.emplace_back();
  s.parent = parent;
  s.routine = routine;
  return &s;
}

Symbol *SymbolTable::newSymbol(Symbol::Kind kind, std::string name) {
  Symbol &s = symbols_.emplace_back();
  s.kind = kind;
  s.name = std::move(name);
  return &s;
}

Routine *SymbolTable::newRoutine() { return &routines_.emplace_back(); }

Symbol *SymbolTable::declare(Scope *scope, Symbol *s) {
  auto [it, inserted] = scope->byName.emplace(Lower(s->name), s);
  if (!inserted)
    return it->second;
  scope->ordered.push_back(s);
  return nullptr;
}

} // namespace roopc::sema
