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

namespace {

unsigned char Fold(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 'A' && u <= 'Z' ? static_cast<unsigned char>(u + ('a' - 'A')) : u;
}

bool SameName(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (Fold(a[i]) != Fold(b[i]))
      return false;
  return true;
}

} // namespace

NameMap::Key NameMap::MakeKey(std::string_view name) {
  std::uint64_t h = 14695981039346656037ull; // FNV-1a over the case-folded bytes
  for (char c : name) {
    h ^= Fold(c);
    h *= 1099511628211ull;
  }
  return {name, h | 1}; // never 0
}

std::size_t NameMap::slotOf(const Key &key) const {
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t i = (key.hash ^ (key.hash >> 29)) & mask;; i = (i + 1) & mask) {
    const Slot &slot = slots_[i];
    if (slot.hash == 0 || (slot.hash == key.hash && SameName(slot.name, key.name)))
      return i;
  }
}

Symbol *NameMap::find(const Key &key) const {
  if (size_ == 0)
    return nullptr;
  const Slot &slot = slots_[slotOf(key)];
  return slot.hash == 0 ? nullptr : slot.symbol;
}

NameMap::Slot &NameMap::slotFor(const Key &key) {
  if ((size_ + 1) * 2 > slots_.size()) {
    std::pmr::vector<Slot> old(slots_.get_allocator());
    old.swap(slots_);
    slots_.resize(old.empty() ? 8 : old.size() * 2);
    for (const Slot &s : old)
      if (s.hash != 0)
        slots_[slotOf(Key{s.name, s.hash})] = s;
  }
  return slots_[slotOf(key)];
}

Symbol *NameMap::insert(Symbol *s) {
  const Key key = MakeKey(s->name);
  Slot &slot = slotFor(key);
  if (slot.hash != 0 && slot.symbol != nullptr)
    return slot.symbol;
  if (slot.hash == 0)
    ++size_;
  slot = Slot{key.hash, s, s->name};
  return nullptr;
}

void NameMap::assign(Symbol *s) {
  const Key key = MakeKey(s->name);
  Slot &slot = slotFor(key);
  if (slot.hash == 0)
    ++size_;
  slot = Slot{key.hash, s, s->name};
}

Symbol *Scope::lookupLocal(std::string_view name) const { return byName.find(name); }

Symbol *Scope::lookup(std::string_view name) const {
  const NameMap::Key key = NameMap::MakeKey(name);
  for (const Scope *s = this; s; s = s->parent)
    if (Symbol *found = s->byName.find(key))
      return found;
  return nullptr;
}

SymbolTable::SymbolTable(std::shared_ptr<std::pmr::memory_resource> memory)
    : memory_(std::move(memory)),
      scopes_(memory_ ? memory_.get() : std::pmr::new_delete_resource()),
      symbols_(memory_ ? memory_.get() : std::pmr::new_delete_resource()),
      routines_(memory_ ? memory_.get() : std::pmr::new_delete_resource()) {}

Scope *SymbolTable::pushScope(Scope *parent, Routine *routine) {
  Scope &s = scopes_.emplace_back(memory_.get());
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
  if (Symbol *earlier = scope->byName.insert(s))
    return earlier;
  scope->ordered.push_back(s);
  return nullptr;
}

} // namespace roopc::sema
