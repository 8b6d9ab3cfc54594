// Turbo Pascal 7's WinDos unit (`uses WinDos` -> namespace windos): the Dos unit's services
// under TP 7's WinDos names, with null-terminated strings (pas::PChar) for names and paths.
// It runs on the Dos unit's C++ (units/dos.hpp: the same host mapping, attributes and times)
// but has its own DosError, as TP's two units do. FileSplit returns TP's fc* flags and stores
// at most fsDirectory/fsFileName/fsExtension characters; CreateDir, RemoveDir and SetCurDir
// report in DosError (3 path not found, 5 access denied), not through IOResult.
#pragma once

#include <roopl/rt/array.hpp>
#include <roopl/rt/text.hpp>
#include <roopl/rt/types.hpp>
#include <roopl/units/dos.hpp>

namespace windos {

inline constexpr pas::word fCarry = 0x0001, fParity = 0x0004, fAuxiliary = 0x0010,
                           fZero = 0x0040, fSign = 0x0080, fOverflow = 0x0800;
inline constexpr pas::word fmClosed = pas::fmClosed, fmInput = pas::fmInput,
                           fmOutput = pas::fmOutput, fmInOut = pas::fmInOut;
inline constexpr pas::byte faReadOnly = 0x01, faHidden = 0x02, faSysFile = 0x04,
                           faVolumeID = 0x08, faDirectory = 0x10, faArchive = 0x20,
                           faAnyFile = 0x3F;
inline constexpr pas::byte fsPathName = 79, fsDirectory = 67, fsFileName = 8, fsExtension = 4;
inline constexpr pas::byte fcExtension = 0x0001, fcFileName = 0x0002, fcDirectory = 0x0004,
                           fcWildcards = 0x0008;

/// TFileRec(F) and TTextRec(T): the runtime's view of every file variable (rt/text.hpp).
using TFileRec = pas::FileRecView;
using TTextBuf = pas::TextBuf;
using PTextBuf = pas::TextBuf *;
using TTextRec = pas::TextRecView;
/// TRegisters is the Dos unit's Registers; Intr, MsDos, GetIntVec and SetIntVec are dos::'s.
using TRegisters = dos::Registers;

struct TSearchRec {
  pas::Array<pas::byte, 1, 21> Fill; // the search's state, as the Dos unit keeps it
  pas::byte Attr;
  pas::longint Time;
  pas::longint Size;
  pas::Array<pas::Char, 0, 12> Name;
};

struct TDateTime {
  pas::word Year, Month, Day, Hour, Min, Sec;
};

/// WinDos's DosError: 0, or the DOS error code of its last routine.
extern pas::integer DosError;

pas::word DosVersion();
void GetDate(pas::word &Year, pas::word &Month, pas::word &Day, pas::word &DayOfWeek);
void SetDate(pas::word Year, pas::word Month, pas::word Day);
void GetTime(pas::word &Hour, pas::word &Minute, pas::word &Second, pas::word &Sec100);
void SetTime(pas::word Hour, pas::word Minute, pas::word Second, pas::word Sec100);
void GetCBreak(bool &Break);
void SetCBreak(bool Break);
void GetVerify(bool &Verify);
void SetVerify(bool Verify);
pas::longint DiskFree(pas::byte Drive);
pas::longint DiskSize(pas::byte Drive);
void GetFAttr(pas::Untyped F, pas::word &Attr);
void SetFAttr(pas::Untyped F, pas::word Attr);
void GetFTime(pas::Untyped F, pas::longint &Time);
void SetFTime(pas::Untyped F, pas::longint Time);
void FindFirst(pas::PChar Path, pas::word Attr, TSearchRec &F);
void FindNext(TSearchRec &F);
void UnpackTime(pas::longint P, TDateTime &T);
void PackTime(const TDateTime &T, pas::longint &P);
pas::PChar FileSearch(pas::PChar Dest, pas::PChar Name, pas::PChar List);
pas::PChar FileExpand(pas::PChar Dest, pas::PChar Name);
pas::word FileSplit(pas::PChar Path, pas::PChar Dir, pas::PChar Name, pas::PChar Ext);
pas::PChar GetCurDir(pas::PChar Dir, pas::byte Drive);
void SetCurDir(pas::PChar Dir);
void CreateDir(pas::PChar Dir);
void RemoveDir(pas::PChar Dir);
pas::integer GetArgCount();
pas::PChar GetArgStr(pas::PChar Dest, pas::integer Index, pas::word MaxLen);
pas::PChar GetEnvVar(pas::PChar VarName);

} // namespace windos
