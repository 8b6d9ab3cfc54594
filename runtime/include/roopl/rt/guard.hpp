// What keeps a translated program from ending in a signal (docs/codegen.md, "Run-time
// errors"), and the poll that lets the timer reach a busy loop:
//   pas::StackCheck()  at the entry of every routine under {$S+} (TP's default): below the
//                      stack's limit it is run-time error 202 at the routine's line;
//   pas::Deref(p)      at every p^: nil is run-time error 216 at the line (the protected-mode
//                      "general protection fault" of Borland Pascal 7);
//   pas::Poll()        on the back edges of the loops of a program that declares interrupt
//                      procedures: a safe point every 2000 iterations, where hooked timer
//                      and Ctrl-Break procedures run (runtime/README.md, "The DOS machine").
// Any other fault (a wild pointer, a stack overflow outside checked code) is caught by the
// runtime's signal handlers and reported as 216 or 202 without a line.
#pragma once

#include "loc.hpp"

#include <cstdint>

namespace pas {

namespace detail {
extern std::uintptr_t stack_limit;
[[noreturn]] void stack_overflow(Loc loc);
[[noreturn]] void nil_dereference(Loc loc);
extern int poll_countdown;
void poll();
} // namespace detail

inline void StackCheck(Loc loc = Loc::current()) {
  std::uintptr_t sp;
#if defined(__x86_64__)
  asm volatile("mov %%rsp, %0" : "=r"(sp));
#elif defined(__aarch64__)
  asm volatile("mov %0, sp" : "=r"(sp));
#else
  sp = reinterpret_cast<std::uintptr_t>(__builtin_frame_address(0));
#endif
  if (__builtin_expect(sp < detail::stack_limit, 0))
    detail::stack_overflow(loc);
}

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
