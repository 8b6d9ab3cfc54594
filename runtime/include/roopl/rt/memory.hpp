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
void free_mem(void *p);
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
/// FreeMem(p, size): releases a GetMem block (size is TP's; the C++ heap does not need it).
template <class P> void FreeMem(P *&p, long long /*size*/ = 0) {
  detail::free_mem(p);
}

longint MemAvail();
longint MaxAvail();

template <class P> constexpr bool Assigned(P *p) { return p != nullptr; }

/// New(p) and Dispose(p) for typed pointers; New(p, Init(a)) is `pas::New(p); p->Init(a);`.
/// Dispose leaves p as it was (dangling), as TP does.
template <class T> void New(T *&p) { p = new T{}; }
template <class T> void Dispose(T *&p) { delete p; }

} // namespace pas
