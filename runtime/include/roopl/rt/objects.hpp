// Turbo Pascal objects in C++ (docs/codegen.md, "Objects"): the function form of New with a
// constructor, and TypeOf. Object types themselves are plain C++ classes written by roopc.
// Below them, what the Objects unit's streams need ("The Objects unit"): a method's code as a
// pointer (@T.Load, @T.Store) and the VMT identity word of a type (Ofs(TypeOf(T)^)).
#pragma once

#include <cstdint>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <utility>

#include "localcode.hpp"

namespace pas {

/// New(P, Init(args)) and New(PType, Init(args)): `object` (just allocated with new T())
/// after calling its constructor method `init` with `args`; nil (and the object freed) when
/// the constructor failed (called Fail, so returned false).
template <class T, class Method, class... Args>
T *Construct(T *object, Method init, Args &&...args) {
  if (!(object->*init)(std::forward<Args>(args)...)) {
    delete object;
    return nullptr;
  }
  return object;
}

/// TypeOf(x) / TypeOf(T): the identity of an object type (TP: its VMT address) as an untyped
/// pointer, from the C++ type_info of the object's dynamic type.
inline void *TypeOf(const std::type_info &type) { return const_cast<std::type_info *>(&type); }

/// TypeOf(x): the type of the object x actually is (a descendant through a pointer).
template <class T>
  requires std::is_polymorphic_v<T>
void *TypeOf(const T &object) {
  return TypeOf(typeid(object));
}

// ---- the Objects unit's streams -------------------------------------------------------------
//
// An object handed around as an untyped pointer is its root class's pointer (a PObject for
// Turbo Vision's types): the thunks below convert through the root, so that every cast is
// between a class and its own base.

/// @T.M of a constructor or method with no parameter or one (TStreamRec's Load and Store):
/// the code, called for an object (`self`, as its root pointer) with the argument's address
/// or pointer value; a constructor returns false when it failed (Fail), a method true.
struct MethodCode {
  bool (*call)(void *self, void *arg);
};

namespace detail {

template <class M> struct MemberCall;
template <class C, class R, class... A> struct MemberCall<R (C::*)(A...)> {
  using Result = R;
  using Args = std::tuple<A...>;
};

template <class T, class Root, auto M, class R, class... A>
bool CallMember(void *self, void *arg, std::tuple<A...> *) {
  static_assert(sizeof...(A) <= 1, "a Load/Store method takes no parameter or one");
  T *obj = static_cast<T *>(static_cast<Root *>(self));
  if constexpr (sizeof...(A) == 0) {
    (void)arg;
    if constexpr (std::is_same_v<R, bool>)
      return (obj->*M)();
    else
      return (obj->*M)(), true;
  } else {
    if constexpr (std::is_same_v<R, bool>)
      return (obj->*M)(ItemAs<A...>(arg));
    else
      return (obj->*M)(ItemAs<A...>(arg)), true;
  }
}

template <class T, class Root, auto M> bool MethodThunk(void *self, void *arg) {
  using Traits = MemberCall<decltype(M)>;
  return CallMember<T, Root, M, typename Traits::Result>(
      self, arg, static_cast<typename Traits::Args *>(nullptr));
}

template <class T, class Root, auto M> inline constexpr MethodCode kMethodCode{&MethodThunk<T, Root, M>};

template <class T, class Root> void *NewObject() { return static_cast<Root *>(new T()); }
template <class Root> void DeleteObject(void *p) { delete static_cast<Root *>(p); }

/// The VMT word of a type: registered with how to make and free one (for TStream.Get), or
/// only known by its type (TypeOf(x) of an instance whose type no Ofs(TypeOf(T)^) named).
std::uint16_t vmt_word(const std::type_info &type, void *(*make)(), void (*free)(void *));

} // namespace detail

/// @T.M: the code of T's method or constructor M (the member of T, also when inherited).
template <class T, class Root, auto M> void *CodeOf() {
  return const_cast<MethodCode *>(&detail::kMethodCode<T, Root, M>);
}

/// Ofs(TypeOf(T)^): T's VMT identity, a word of its own (TP: the VMT's offset in DS).
template <class T, class Root> std::uint16_t VmtOfs() {
  static const std::uint16_t word =
      detail::vmt_word(typeid(T), &detail::NewObject<T, Root>, &detail::DeleteObject<Root>);
  return word;
}

/// Ofs(TypeOf(x)^): the VMT identity of the type x actually is.
template <class T>
  requires std::is_polymorphic_v<T>
std::uint16_t VmtOfsOf(const T &object) {
  return detail::vmt_word(typeid(object), nullptr, nullptr);
}

/// TStream.Get's part: a new object of the type whose VMT word is `vmt` (nil when no
/// Ofs(TypeOf(T)^) named it), its release, and the calls of a Load or Store code.
void *NewObjectOfVmt(std::uint16_t Vmt);
void FreeObjectOfVmt(std::uint16_t Vmt, void *Obj);
bool CallConstructorCode(void *Code, void *Obj, void *Arg);
void CallMethodCode(void *Code, void *Obj, void *Arg);

} // namespace pas
