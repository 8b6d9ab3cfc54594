// What keeps a translated program from ending in a signal (docs/codegen.md, "Run-time
// errors"), and the poll that lets the timer reach a busy loop:
//   pas::Deref(p)      at every p^: nil is run-time error 216 at the line (the protected-mode
//                      "general protection fault" of Borland Pascal 7);
//   pas::Poll()        on the back edges of the loops of a program that declares interrupt
//                      procedures: a safe point every 2000 iterations, where hooked timer
//                      and Ctrl-Break procedures run (runtime/README.md, "The DOS machine").
// A stack overflow (TP's {$S+} error 202) costs no check: the runtime's handler of the fault at
// the stack's end reports it at the heading of the routine that overflowed, and any other fault
// (a wild pointer) as 216 at its line, both read from the program's line tables.
#pragma once

#include "loc.hpp"

#include <cstdint>

namespace pas {

namespace detail {
[[noreturn]] void nil_dereference(Loc loc);
extern int poll_countdown;
void poll();
} // namespace detail

template <class T> inline T *Deref(T *p, Loc loc = Loc::current()) {
  if (__builtin_expect(p == nullptr, 0))
    detail::nil_dereference(loc);
  return p;
}

inline void Poll() {
  if (__builtin_expect(--detail::poll_countdown <= 0, 0))
    detail::poll();
}

} // namespace pas
