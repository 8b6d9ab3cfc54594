// Turbo Pascal 7's Strings unit (`uses Strings` -> namespace strings): routines on
// null-terminated strings (PChar, pas::Char *). Semantics are TP's (runtime/README.md,
// "Strings"): StrLCopy copies at most MaxLen characters, StrLCat's MaxLen is the length of the
// whole result, StrScan/StrRScan count the #0 as part of the string, StrPos of an empty
// string is nil, StrComp & co. return the difference of the first two characters that differ
// (as unsigned codes), StrIComp/StrLIComp compare with UpCase, StrUpper/StrLower change only
// 'a'..'z' / 'A'..'Z' (UpCase's rule), StrPas takes at most 255 characters, StrNew of nil or
// of an empty string is nil. Unlike TP's, every routine reads a nil string as empty
// instead of reading memory at address 0.
#pragma once

#include <roopl/rt/string.hpp>
#include <roopl/rt/types.hpp>

namespace strings {

pas::word StrLen(pas::PChar Str);
pas::PChar StrEnd(pas::PChar Str);
pas::PChar StrMove(pas::PChar Dest, pas::PChar Source, pas::word Count);
pas::PChar StrCopy(pas::PChar Dest, pas::PChar Source);
pas::PChar StrECopy(pas::PChar Dest, pas::PChar Source);
pas::PChar StrLCopy(pas::PChar Dest, pas::PChar Source, pas::word MaxLen);
pas::PChar StrPCopy(pas::PChar Dest, pas::string Source);
pas::PChar StrCat(pas::PChar Dest, pas::PChar Source);
pas::PChar StrLCat(pas::PChar Dest, pas::PChar Source, pas::word MaxLen);
pas::integer StrComp(pas::PChar Str1, pas::PChar Str2);
pas::integer StrIComp(pas::PChar Str1, pas::PChar Str2);
pas::integer StrLComp(pas::PChar Str1, pas::PChar Str2, pas::word MaxLen);
pas::integer StrLIComp(pas::PChar Str1, pas::PChar Str2, pas::word MaxLen);
pas::PChar StrScan(pas::PChar Str, pas::Char Chr);
pas::PChar StrRScan(pas::PChar Str, pas::Char Chr);
pas::PChar StrPos(pas::PChar Str1, pas::PChar Str2);
pas::PChar StrUpper(pas::PChar Str);
pas::PChar StrLower(pas::PChar Str);
pas::string StrPas(pas::PChar Str);
pas::PChar StrNew(pas::PChar Str);
void StrDispose(pas::PChar Str);

} // namespace strings
