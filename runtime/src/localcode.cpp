// Far local routines' addresses (rt/localcode.hpp): the live pas::LocalCode objects, and the
// calls TCollection.ForEach / FirstThat / LastThat make through such an address.
#include <roopl/rt/localcode.hpp>

namespace pas {

LocalCode *&LocalCode::Top() {
  thread_local LocalCode *top = nullptr;
  return top;
}

LocalCode::~LocalCode() {
  // frames end innermost first, so this is normally the top one
  for (LocalCode **p = &Top(); *p; p = &(*p)->next_)
    if (*p == this) {
      *p = next_;
      return;
    }
}

const LocalCode *LocalCode::Find(const void *p) {
  for (const LocalCode *c = Top(); c; c = c->next_)
    if (c == p)
      return c;
  return nullptr;
}

// A pointer that is no live LocalCode is a global routine's code (`@GlobalProc`, given to
// ForEach; TP required a local routine there and crashed on a global one): called with the
// item as its one pointer parameter.
void CallLocalProc(void *Action, void *Item) {
  if (const LocalCode *c = LocalCode::Find(Action)) {
    c->call(Item);
    return;
  }
  reinterpret_cast<void (*)(void *)>(Action)(Item);
}

bool CallLocalFunc(void *Test, void *Item) {
  if (const LocalCode *c = LocalCode::Find(Test))
    return c->call(Item);
  return reinterpret_cast<bool (*)(void *)>(Test)(Item);
}

} // namespace pas
