// The address of a nested routine (`@PrintIt` of a routine declared inside the routine taking
// its address): TP's far local procedure, which TCollection.ForEach, FirstThat and LastThat
// call with the frame of the routine declaring it (docs/codegen.md, "The Objects unit").
//
// roopc emits a nested routine as a lambda capturing its enclosing frame by reference; a
// pas::LocalCode declared beside the lambda stands for its address. It lives as long as that
// frame (as TP's frame pointer is good as long as the caller runs), and the untyped pointer
// `@PrintIt` points at it. CallLocalProc / CallLocalFunc call such a pointer with one item:
// a LocalCode calls its lambda, any other pointer is taken for a global routine's code (TP
// would crash there; roopc calls it with the item).
#pragma once

#include <cstddef>
#include <tuple>
#include <type_traits>

namespace pas {

namespace detail {

template <class M> struct LambdaCall;
template <class C, class R, class... A> struct LambdaCall<R (C::*)(A...) const> {
  using Result = R;
  using Args = std::tuple<A...>;
};
template <class C, class R, class... A> struct LambdaCall<R (C::*)(A...)> {
  using Result = R;
  using Args = std::tuple<A...>;
};

/// One item passed as TP passed it: the item's pointer itself to a value (or const) parameter
/// of a pointer type, the item as the variable to a var parameter (or a const one of a
/// structured type, which TP passes by reference).
template <class A> decltype(auto) ItemAs(void *item) {
  using V = std::remove_cvref_t<A>;
  if constexpr (std::is_pointer_v<V> || std::is_null_pointer_v<V>)
    return static_cast<V>(item);
  else
    return static_cast<A>(*static_cast<std::remove_reference_t<A> *>(item));
}

/// Calls f with no argument or with the item; a procedure gives false.
template <class F, class R, class... A> bool CallWithItem(F &f, void *item, std::tuple<A...> *) {
  static_assert(sizeof...(A) <= 1, "a far local routine takes no parameter or one");
  if constexpr (std::is_void_v<R>) {
    if constexpr (sizeof...(A) == 0)
      (void)item, f();
    else
      f(ItemAs<A...>(item));
    return false;
  } else {
    if constexpr (sizeof...(A) == 0)
      return (void)item, static_cast<bool>(f());
    else
      return static_cast<bool>(f(ItemAs<A...>(item)));
  }
}

} // namespace detail

class LocalCode {
public:
  template <class F> explicit LocalCode(F &fn) : fn_(&fn), call_(&Call<F>), next_(Top()) {
    Top() = this;
  }
  ~LocalCode();
  LocalCode(const LocalCode &) = delete;
  LocalCode &operator=(const LocalCode &) = delete;

  /// `@Name`: the untyped pointer standing for the routine.
  void *address() { return this; }
  /// Calls the routine with one item (a procedure returns false).
  bool call(void *item) const { return call_(fn_, item); }
  /// The LocalCode `p` points at, or null when p is no live LocalCode's address.
  static const LocalCode *Find(const void *p);

private:
  template <class F> static bool Call(void *fn, void *item) {
    using Traits = detail::LambdaCall<decltype(&F::operator())>;
    return detail::CallWithItem<F, typename Traits::Result>(
        *static_cast<F *>(fn), item, static_cast<typename Traits::Args *>(nullptr));
  }
  static LocalCode *&Top(); // the live ones, the innermost first

  void *fn_;
  bool (*call_)(void *, void *);
  LocalCode *next_;
};

/// Action(Item) for TCollection.ForEach: a far local procedure or a global one.
void CallLocalProc(void *Action, void *Item);
/// Test(Item) for FirstThat / LastThat: a far local boolean function or a global one.
bool CallLocalFunc(void *Test, void *Item);

} // namespace pas
