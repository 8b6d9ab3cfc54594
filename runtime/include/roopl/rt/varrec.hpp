// `array of const` parameters (Borland Pascal 7's type-variant open arrays): the System unit's
// TVarRec, its VType constants, and pas::ConstArgs, the temporary an open array constructor
// `[1, 'a', s, 2.5, True]` becomes at the call (docs/codegen.md, "array of const").
//
// TVarRec is Borland's layout in C++ terms: the VType tag and one union of the value fields.
// Values that do not fit the union (reals, strings) are held by the ConstArgs temporary and
// pointed to, as TP points to an extended / string copy on the caller's stack; they live until
// the end of the call's full expression, as TP's do until the call returns.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

#include "array.hpp"
#include "string.hpp"
#include "types.hpp"

namespace pas {

inline constexpr integer vtInteger = 0;
inline constexpr integer vtBoolean = 1;
inline constexpr integer vtChar = 2;
inline constexpr integer vtExtended = 3;
inline constexpr integer vtString = 4;
inline constexpr integer vtPointer = 5;
inline constexpr integer vtPChar = 6;

struct TVarRec {
  byte VType = vtInteger;
  union {
    longint VInteger = 0;
    bool VBoolean;
    Char VChar;
    extended *VExtended;
    string *VString;
    pointer VPointer;
    PChar VPChar;
  };
};

/// One element of an open array constructor, tagged by the emitter with its TVarRec kind.
struct ConstItem {
  byte type = vtInteger;
  longint integer_ = 0;
  extended real = 0;
  string str;
  pointer ptr = nullptr;
};

inline ConstItem VInt(longint v) {
  ConstItem c;
  c.type = vtInteger;
  c.integer_ = v;
  return c;
}
inline ConstItem VBool(bool v) {
  ConstItem c;
  c.type = vtBoolean;
  c.integer_ = v ? 1 : 0;
  return c;
}
inline ConstItem VChr(Char v) {
  ConstItem c;
  c.type = vtChar;
  c.integer_ = static_cast<longint>(v);
  return c;
}
inline ConstItem VReal(extended v) {
  ConstItem c;
  c.type = vtExtended;
  c.real = v;
  return c;
}
/// A string value of any kind (a string[N], a literal, an expression's pas::string).
inline ConstItem VStr(StrArg v) {
  ConstItem c;
  c.type = vtString;
  c.str.assign(v);
  return c;
}
inline ConstItem VPtr(const void *v) {
  ConstItem c;
  c.type = vtPointer;
  c.ptr = const_cast<void *>(v);
  return c;
}

/// A PChar: TP tags character pointers vtPChar.
inline ConstItem VPChr(const Char *v) {
  ConstItem c;
  c.type = vtPChar;
  c.ptr = const_cast<Char *>(v);
  return c;
}

/// The TVarRec array of one call: `Show(pas::ConstArgs{pas::VInt(i), pas::VStr(s)})`.
/// Not copyable: its records point into its own items.
template <std::size_t N> class ConstArgs {
public:
  template <class... I>
    requires(sizeof...(I) == N && (std::is_same_v<I, ConstItem> && ...))
  explicit ConstArgs(const I &...items) : items_{items...} {
    for (std::size_t k = 0; k < N; ++k) {
      ConstItem &c = items_[k];
      TVarRec &r = recs_[k];
      r.VType = c.type;
      switch (c.type) {
      case vtBoolean:
        r.VBoolean = c.integer_ != 0;
        break;
      case vtChar:
        r.VChar = static_cast<Char>(c.integer_);
        break;
      case vtExtended:
        r.VExtended = &c.real;
        break;
      case vtString:
        r.VString = &c.str;
        break;
      case vtPointer:
        r.VPointer = c.ptr;
        break;
      case vtPChar:
        r.VPChar = static_cast<PChar>(c.ptr);
        break;
      default:
        r.VInteger = c.integer_;
        break;
      }
    }
  }
  ConstArgs(const ConstArgs &) = delete;
  ConstArgs &operator=(const ConstArgs &) = delete;

  operator OpenArray<const TVarRec>() const {
    return OpenArray<const TVarRec>(recs_.data(), static_cast<long long>(N));
  }

private:
  std::array<ConstItem, N> items_;
  std::array<TVarRec, N> recs_;
};

template <class... I> ConstArgs(const I &...) -> ConstArgs<sizeof...(I)>;

} // namespace pas
