// Untyped var and const parameters (`procedure P(var X; n: word)`), variable typecasts and
// the address helpers FillChar, Move, BlockRead and BlockWrite use (docs/codegen.md).
//
// An untyped parameter is the address of the caller's variable: pas::Untyped (var) or
// pas::UntypedConst (const). Inside the routine it is used through a typecast,
// `TBytes(X)` -> `pas::Reinterpret<TBytes>(X)`, through @X -> `pas::AddrOf(X)`, or passed on
// to Move/FillChar or another untyped parameter.
#pragma once

#include <memory>
#include <type_traits>

namespace pas {

struct Untyped {
  void *p;
  template <class T>
    requires(!std::is_same_v<std::remove_cv_t<T>, Untyped> && !std::is_const_v<T>)
  constexpr Untyped(T &x) : p(static_cast<void *>(std::addressof(x))) {}
  struct Address {
    void *p;
  };
  constexpr explicit Untyped(Address a) : p(a.p) {}
};

/// P^ of an untyped pointer: the variable at P, as an untyped parameter sees it (nil is fine
/// as long as nothing is read or written through it: FillChar(P^, 0, 0)).
constexpr Untyped UntypedAt(void *p) { return Untyped(Untyped::Address{p}); }

struct UntypedConst {
  const void *p;
  template <class T>
    requires(!std::is_same_v<std::remove_cv_t<T>, Untyped> &&
             !std::is_same_v<std::remove_cv_t<T>, UntypedConst>)
  constexpr UntypedConst(const T &x) : p(static_cast<const void *>(std::addressof(x))) {}
  constexpr UntypedConst(Untyped u) : p(u.p) {}
};

/// The address of a variable, or of the variable an untyped parameter stands for.
template <class T> constexpr void *address_of(T &x) {
  return const_cast<void *>(static_cast<const void *>(std::addressof(x)));
}
inline void *address_of(Untyped &u) { return u.p; }
inline void *address_of(const Untyped &u) { return u.p; }
inline void *address_of(UntypedConst &u) { return const_cast<void *>(u.p); }
inline void *address_of(const UntypedConst &u) { return const_cast<void *>(u.p); }

/// @x of a const or untyped parameter: a plain (writable, as in TP) pointer.
template <class T> constexpr T *AddrOf(const T &x) { return const_cast<T *>(std::addressof(x)); }
inline void *AddrOf(Untyped u) { return u.p; }
inline void *AddrOf(UntypedConst u) { return const_cast<void *>(u.p); }

/// T(x) on a variable: the same bytes seen as a T (roopc checks that the sizes agree; the
/// runtime and translated programs are compiled with -fno-strict-aliasing).
template <class T, class S> constexpr T &Reinterpret(S &x) { return *static_cast<T *>(address_of(x)); }
template <class T, class S> constexpr T &Reinterpret(const S &x) {
  return *static_cast<T *>(address_of(x));
}

} // namespace pas
