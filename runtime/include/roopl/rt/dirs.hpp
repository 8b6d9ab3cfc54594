// Directory routines of the System unit: ChDir, MkDir, RmDir, GetDir; and FileMode.
//
// Errors follow the I/O rules of text.hpp: {$I+} raises them, pas::NoIOCheck() defers them
// to IOResult. Paths use '/' or '\' and drive letters are ignored (GetDir reports the
// current directory as the host spells it).
#pragma once

#include "loc.hpp"
#include "string.hpp"
#include "types.hpp"

namespace pas {

/// Where a directory routine reports its error: checked (the default) or {$I-}.
struct DirCheck {
  Loc loc;
  bool check;
  constexpr DirCheck(Loc l = Loc::current()) : loc(l), check(true) {}
  constexpr DirCheck(bool c, Loc l = Loc::current()) : loc(l), check(c) {}
};
/// {$I-} for a directory routine: pas::MkDir(name, pas::NoDirCheck()).
constexpr DirCheck NoDirCheck(Loc l = Loc::current()) { return DirCheck(false, l); }

void ChDir(StrArg dir, DirCheck c = DirCheck());
void MkDir(StrArg dir, DirCheck c = DirCheck());
void RmDir(StrArg dir, DirCheck c = DirCheck());
/// GetDir(drive, s): the current directory (drive 0 = current drive; all drives are one).
void GetDir(long long drive, string &s);
/// GetDir into a string variable of any size (TP's GetDir takes every string type): the
/// directory truncated to it.
template <int N>
  requires(N != 255)
void GetDir(long long drive, String<N> &s) {
  string full;
  GetDir(drive, full);
  s = full;
}

/// TP's FileMode: 0 opens typed and untyped files read-only on Reset, 2 (the default)
/// read/write; 1 write-only is treated as read/write.
byte &FileMode();

} // namespace pas
