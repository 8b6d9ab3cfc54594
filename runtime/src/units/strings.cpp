// The Strings unit (TP 7): null-terminated strings. Each routine follows TP 7's description
// (runtime/include/roopl/units/strings.hpp lists the rules); a nil string reads as "".
#include <roopl/units/strings.hpp>

#include <roopl/rt/strings.hpp>

#include <cstring>
#include <new>

namespace strings {

namespace {

const pas::Char kEmpty[1] = {0};

/// A string to read: nil reads as the empty string.
const pas::Char *in(const pas::Char *s) { return s ? s : kEmpty; }

std::size_t length(const pas::Char *s) {
  return std::strlen(reinterpret_cast<const char *>(in(s)));
}

/// The comparison of StrComp & co.: the first `max` characters (or all), TP's result being
/// the difference of the first two that differ.
pas::integer compare(const pas::Char *a, const pas::Char *b, std::size_t max, bool fold) {
  a = in(a);
  b = in(b);
  for (std::size_t i = 0; i < max; ++i) {
    pas::Char x = a[i], y = b[i];
    if (fold) {
      x = pas::UpCase(x);
      y = pas::UpCase(y);
    }
    if (x != y || x == 0)
      return static_cast<pas::integer>(static_cast<int>(x) - static_cast<int>(y));
  }
  return 0;
}

constexpr std::size_t kAll = static_cast<std::size_t>(-1);

} // namespace

pas::word StrLen(pas::PChar Str) { return static_cast<pas::word>(length(Str)); }

pas::PChar StrEnd(pas::PChar Str) { return Str ? Str + length(Str) : nullptr; }

pas::PChar StrMove(pas::PChar Dest, pas::PChar Source, pas::word Count) {
  if (Dest && Source && Count)
    std::memmove(Dest, Source, Count); // exactly Count characters, overlapping or not
  return Dest;
}

pas::PChar StrCopy(pas::PChar Dest, pas::PChar Source) {
  if (Dest)
    std::memmove(Dest, in(Source), length(Source) + 1);
  return Dest;
}

pas::PChar StrECopy(pas::PChar Dest, pas::PChar Source) {
  if (!Dest)
    return nullptr;
  const std::size_t n = length(Source);
  std::memmove(Dest, in(Source), n + 1);
  return Dest + n;
}

pas::PChar StrLCopy(pas::PChar Dest, pas::PChar Source, pas::word MaxLen) {
  if (!Dest)
    return nullptr;
  const pas::Char *s = in(Source);
  std::size_t n = 0;
  while (n < MaxLen && s[n] != 0)
    ++n;
  std::memmove(Dest, s, n);
  Dest[n] = 0;
  return Dest;
}

pas::PChar StrPCopy(pas::PChar Dest, pas::string Source) {
  if (!Dest)
    return nullptr;
  const int n = Source.length();
  std::memmove(Dest, Source.chars(), static_cast<std::size_t>(n));
  Dest[n] = 0;
  return Dest;
}

pas::PChar StrCat(pas::PChar Dest, pas::PChar Source) {
  if (Dest)
    StrCopy(StrEnd(Dest), Source);
  return Dest;
}

pas::PChar StrLCat(pas::PChar Dest, pas::PChar Source, pas::word MaxLen) {
  if (!Dest)
    return nullptr;
  const std::size_t have = length(Dest);
  if (have < MaxLen) // MaxLen counts the whole result, Dest's characters included
    StrLCopy(Dest + have, Source, static_cast<pas::word>(MaxLen - have));
  return Dest;
}

pas::integer StrComp(pas::PChar Str1, pas::PChar Str2) { return compare(Str1, Str2, kAll, false); }
pas::integer StrIComp(pas::PChar Str1, pas::PChar Str2) { return compare(Str1, Str2, kAll, true); }
pas::integer StrLComp(pas::PChar Str1, pas::PChar Str2, pas::word MaxLen) {
  return compare(Str1, Str2, MaxLen, false);
}
pas::integer StrLIComp(pas::PChar Str1, pas::PChar Str2, pas::word MaxLen) {
  return compare(Str1, Str2, MaxLen, true);
}

pas::PChar StrScan(pas::PChar Str, pas::Char Chr) {
  if (!Str)
    return nullptr;
  for (pas::PChar p = Str;; ++p) { // the #0 is part of the string: StrScan(S, #0) = StrEnd(S)
    if (*p == Chr)
      return p;
    if (*p == 0)
      return nullptr;
  }
}

pas::PChar StrRScan(pas::PChar Str, pas::Char Chr) {
  if (!Str)
    return nullptr;
  pas::PChar found = nullptr;
  for (pas::PChar p = Str;; ++p) {
    if (*p == Chr)
      found = p;
    if (*p == 0)
      return found;
  }
}

pas::PChar StrPos(pas::PChar Str1, pas::PChar Str2) {
  const std::size_t n = length(Str2);
  if (!Str1 || n == 0)
    return nullptr; // TP: an empty Str2 is found nowhere
  for (pas::PChar p = Str1; *p != 0; ++p) {
    std::size_t i = 0;
    while (i < n && p[i] == Str2[i]) // stops at Str1's #0, which Str2 has not before n
      ++i;
    if (i == n)
      return p;
  }
  return nullptr;
}

pas::PChar StrUpper(pas::PChar Str) {
  if (Str)
    for (pas::PChar p = Str; *p != 0; ++p)
      *p = pas::UpCase(*p);
  return Str;
}

pas::PChar StrLower(pas::PChar Str) {
  if (Str)
    for (pas::PChar p = Str; *p != 0; ++p)
      if (*p >= 'A' && *p <= 'Z')
        *p = static_cast<pas::Char>(*p + 32);
  return Str;
}

pas::string StrPas(pas::PChar Str) {
  const std::size_t n = length(Str);
  return pas::string(pas::StrArg(in(Str), static_cast<int>(n > 255 ? 255 : n)));
}

pas::PChar StrNew(pas::PChar Str) {
  const std::size_t n = length(Str);
  if (n == 0)
    return nullptr; // TP: nil, and no heap used, for nil or an empty string
  auto *p = new (std::nothrow) pas::Char[n + 1];
  if (!p)
    return nullptr;
  std::memcpy(p, Str, n + 1);
  return p;
}

void StrDispose(pas::PChar Str) { delete[] Str; }

} // namespace strings
