{ The Strings unit's interface for roopc: what `uses Strings` declares (TP 7's routines on
  null-terminated strings). Its C++ is in the runtime library
  (runtime/include/roopl/units/strings.hpp, runtime/src/units/strings.cpp, namespace strings),
  so roopc reads this file for the declarations and includes that header instead of
  translating it. A nil argument reads as an empty string. }
unit Strings;

interface

{ length, end }
function StrLen(Str: PChar): Word; external 'strings::StrLen';
function StrEnd(Str: PChar): PChar; external 'strings::StrEnd';
{ copying and appending }
function StrMove(Dest, Source: PChar; Count: Word): PChar; external 'strings::StrMove';
function StrCopy(Dest, Source: PChar): PChar; external 'strings::StrCopy';
function StrECopy(Dest, Source: PChar): PChar; external 'strings::StrECopy';
function StrLCopy(Dest, Source: PChar; MaxLen: Word): PChar; external 'strings::StrLCopy';
function StrPCopy(Dest: PChar; Source: String): PChar; external 'strings::StrPCopy';
function StrCat(Dest, Source: PChar): PChar; external 'strings::StrCat';
function StrLCat(Dest, Source: PChar; MaxLen: Word): PChar; external 'strings::StrLCat';
{ comparing }
function StrComp(Str1, Str2: PChar): Integer; external 'strings::StrComp';
function StrIComp(Str1, Str2: PChar): Integer; external 'strings::StrIComp';
function StrLComp(Str1, Str2: PChar; MaxLen: Word): Integer; external 'strings::StrLComp';
function StrLIComp(Str1, Str2: PChar; MaxLen: Word): Integer; external 'strings::StrLIComp';
{ searching }
function StrScan(Str: PChar; Chr: Char): PChar; external 'strings::StrScan';
function StrRScan(Str: PChar; Chr: Char): PChar; external 'strings::StrRScan';
function StrPos(Str1, Str2: PChar): PChar; external 'strings::StrPos';
{ case }
function StrUpper(Str: PChar): PChar; external 'strings::StrUpper';
function StrLower(Str: PChar): PChar; external 'strings::StrLower';
{ Pascal strings and the heap }
function StrPas(Str: PChar): String; external 'strings::StrPas';
function StrNew(Str: PChar): PChar; external 'strings::StrNew';
procedure StrDispose(Str: PChar); external 'strings::StrDispose';

implementation

end.
