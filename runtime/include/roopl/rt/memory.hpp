// Memory and word-level standard routines: Hi, Lo, Swap, GetMem, FreeMem, MemAvail,
// MaxAvail, Assigned.
//
// New/Dispose of typed pointers are C++ new/delete (docs/codegen.md, "Objects"); GetMem and
// FreeMem allocate raw blocks. The heap is the C++ heap: MemAvail/MaxAvail report a large
// constant (TP's 640 KB limits have no meaning here; see runtime/README.md).
#pragma once

#include "loc.hpp"
#include "packed.hpp"
#include "types.hpp"

#include <type_traits>

namespace pas {

/// Hi(x): the high byte of a 16-bit value (bits 8..15 of x). Lo(x): the low byte.
template <class T>
  requires std::is_integral_v<T>
constexpr byte Hi(T x) {
  return static_cast<byte>((static_cast<unsigned long long>(x) >> 8) & 0xFF);
}
template <class T>
  requires std::is_integral_v<T>
constexpr byte Lo(T x) {
  return static_cast<byte>(static_cast<unsigned long long>(x) & 0xFF);
}

/// Swap(x): the two low bytes exchanged; a longint keeps its high word (as TP 7's Swap).
template <class T>
  requires std::is_integral_v<T>
constexpr T Swap(T x) {
  auto u = static_cast<unsigned long long>(x);
  auto low = ((u & 0xFF) << 8) | ((u >> 8) & 0xFF);
  return static_cast<T>((u & ~0xFFFFull) | low);
}

namespace detail {
void *get_mem(long long size, Loc loc);
void free_mem(void *p, Loc loc);
/// While a New runs: the line its heap overflow (run-time error 203) is reported at.
struct HeapSite {
  explicit HeapSite(Loc loc);
  ~HeapSite();
  HeapSite(const HeapSite &) = delete;
  HeapSite &operator=(const HeapSite &) = delete;
};
[[noreturn]] void invalid_pointer(Loc loc);
// Sanitizer builds keep the sanitizer's operator new, so New and Dispose count their blocks
// against the heap's bound here instead (memory.cpp).
void count_new(void *p, Loc loc);
void count_dispose(void *p);
} // namespace detail

/// GetMem(p, size): p points to `size` fresh bytes (zeroed); out of memory is error 203.
// A variable's storage type (packed.hpp) is taken as its value.
template <class S>
  requires IsStorage<S>
constexpr byte Hi(const S &x) {
  return Hi(Value(x));
}
template <class S>
  requires IsStorage<S>
constexpr byte Lo(const S &x) {
  return Lo(Value(x));
}
template <class S>
  requires IsStorage<S>
constexpr ValueType<S> Swap(const S &x) {
  return Swap(Value(x));
}

template <class P> void GetMem(P *&p, long long size, Loc loc = Loc::current()) {
  p = static_cast<P *>(detail::get_mem(size, loc));
}
/// FreeMem(p, size): releases a GetMem block (size is TP's; the C++ heap does not need it);
/// nil is run-time error 204 (invalid pointer operation).
template <class P> void FreeMem(P *&p, long long /*size*/ = 0, Loc loc = Loc::current()) {
  detail::free_mem(p, loc);
}

longint MemAvail();
longint MaxAvail();

template <class P> constexpr bool Assigned(P *p) { return p != nullptr; }

/// New(p) and Dispose(p) for typed pointers: a heap overflow is run-time error 203 and
/// Dispose(nil) run-time error 204 (invalid pointer operation), at the caller's line.
/// Dispose leaves p as it was (dangling), as TP does, so it also takes a typecast pointer
/// (Dispose(PItem(Item)), as Turbo Vision's FreeItem overrides write it).
template <class T> void New(T *&p, Loc loc = Loc::current()) {
  detail::HeapSite site(loc);
  p = new T{};
#if defined(__SANITIZE_ADDRESS__)
  detail::count_new(p, loc);
#endif
}
template <class T> void Dispose(T *const &p, Loc loc = Loc::current()) {
  if (!p)
    detail::invalid_pointer(loc);
#if defined(__SANITIZE_ADDRESS__)
  detail::count_dispose(p);
#endif
  delete p;
}

} // namespace pas
