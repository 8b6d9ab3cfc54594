// A string variable passed for a `var` parameter of another string type: Turbo Pascal's
// {$V-} (relaxed var-string checking) and the routines of the built-in units, which take every
// string type whatever {$V} says (FSplit's DirStr, NameStr and ExtStr).
//
// TP handed the callee the variable's address and let it work with the parameter's maximum
// length, writing past a shorter variable's end. Here the callee works on a String<N> of the
// parameter's type, initialised from the variable; when the call's full expression ends
// (for a call statement: right after the call) the proxy writes its value back, truncated to
// the variable's size. Only an alias of the same variable read inside the callee (a global
// also passed as the parameter) could tell the difference.
#pragma once

#include "string.hpp"

namespace pas {

template <int N, int M> class VarStringProxy {
public:
  explicit VarStringProxy(String<M> &target) : copy_(target), target_(target) {}
  VarStringProxy(const VarStringProxy &) = delete;
  VarStringProxy &operator=(const VarStringProxy &) = delete;
  ~VarStringProxy() { target_ = copy_; }
  operator String<N> &() { return copy_; }

private:
  String<N> copy_;
  String<M> &target_;
};

/// pas::VarString<N>(s): s (a String<M>) as the `var` argument of a String<N> parameter.
template <int N, int M> VarStringProxy<N, M> VarString(String<M> &target) {
  return VarStringProxy<N, M>(target);
}

} // namespace pas
