// Turbo Pascal's Dos unit on a POSIX system (`uses dos` -> namespace dos).
//
// Dates and times are the host's local time. FindFirst/FindNext match DOS wildcards (* and ?,
// name and extension matched separately, case-insensitively) against the host directory.
// File attributes are derived: Directory, ReadOnly (no write permission), Hidden (a name
// starting with '.'), Archive (a regular file). SetDate/SetTime do nothing (a program may not
// set the host clock); DiskFree/DiskSize are clamped to longint. File names are DOS paths on
// the drives the environment maps (ROOPL_DRIVE_X; C: is the starting folder). Intr and MsDos
// reach the DOS machine's emulated services and the program's interrupt procedures.
// See runtime/README.md and docs/dos.md.
#pragma once

#include <roopl/rt/array.hpp>
#include <roopl/rt/loc.hpp>
#include <roopl/rt/string.hpp>
#include <roopl/rt/text.hpp>
#include <roopl/rt/types.hpp>

namespace dos {

// File attributes.
inline constexpr pas::byte ReadOnly = 0x01, Hidden = 0x02, SysFile = 0x04, VolumeID = 0x08,
                           Directory = 0x10, Archive = 0x20, AnyFile = 0x3F;
// FileRec modes (TP's fmClosed..fmInOut).
inline constexpr pas::word fmClosed = pas::fmClosed, fmInput = pas::fmInput,
                           fmOutput = pas::fmOutput, fmInOut = pas::fmInOut;

using ComStr = pas::String<127>;
using PathStr = pas::String<79>;
using DirStr = pas::String<67>;
using NameStr = pas::String<8>;
using ExtStr = pas::String<4>;

struct DateTime {
  pas::word Year, Month, Day, Hour, Min, Sec;
};

struct SearchRec {
  pas::Array<pas::byte, 1, 21> Fill; // the search's state, as TP keeps it
  pas::byte Attr;
  pas::longint Time;
  pas::longint Size;
  pas::String<12> Name;
};

/// FileRec(F) and TextRec(T): the runtime's view of every file variable (rt/text.hpp).
using FileRec = pas::FileRecView;
using TextBuf = pas::TextBuf;
using TextRec = pas::TextRecView;

/// TP's DosError: 0, or the DOS error code of the last Dos routine (2 file not found,
/// 3 path not found, 5 access denied, 6 invalid handle, 8 not enough memory, 18 no more
/// files).
extern pas::integer DosError;

void GetDate(pas::word &year, pas::word &month, pas::word &day, pas::word &day_of_week);
void GetTime(pas::word &hour, pas::word &minute, pas::word &second, pas::word &sec100);
void SetDate(pas::word year, pas::word month, pas::word day);
void SetTime(pas::word hour, pas::word minute, pas::word second, pas::word sec100);

void PackTime(const DateTime &t, pas::longint &packed);
void UnpackTime(pas::longint packed, DateTime &t);
/// GetFAttr(var F; var Attr), ...: F is any file variable (an untyped parameter, as in TP).
/// The attributes are the host's (see above) with what SetFAttr gave during the run: ReadOnly
/// is the host's write permission, Hidden/SysFile/Archive set or cleared by SetFAttr are
/// remembered by the runtime for the program's lifetime. The time needs the file open.
void GetFTime(pas::Untyped F, pas::longint &Time);
void SetFTime(pas::Untyped F, pas::longint Time);
void GetFAttr(pas::Untyped F, pas::word &Attr);
void SetFAttr(pas::Untyped F, pas::word Attr);

void FindFirst(pas::StrArg path, pas::word attr, SearchRec &s);
void FindNext(SearchRec &s);
/// Releases a search's state (TP 7 does not need it; calling it is harmless).
void FindClose(SearchRec &s);

void FSplit(pas::StrArg path, DirStr &dir, NameStr &name, ExtStr &ext);
PathStr FExpand(pas::StrArg path);
PathStr FSearch(pas::StrArg path, pas::StrArg dirlist);

pas::string GetEnv(pas::StrArg name);
pas::integer EnvCount();
pas::string EnvStr(pas::integer index);

pas::longint DiskFree(pas::byte drive);
pas::longint DiskSize(pas::byte drive);

/// Exec(path, cmdline): runs the program; DosExitCode is its exit status.
void Exec(pas::StrArg path, pas::StrArg cmdline);
pas::word DosExitCode();
void SwapVectors();

/// DOS 5.00, as a TP program on DOS 5 saw it (Lo = major, Hi = minor).
pas::word DosVersion();

void GetCBreak(bool &on);
void SetCBreak(bool on);
void GetVerify(bool &on);
void SetVerify(bool on);

// ---- The DOS machine: registers, interrupts, vectors, Keep (runtime/src/dosmachine/dos_unit.cpp)

// Flags in Registers.Flags.
inline constexpr pas::word FCarry = 0x0001, FParity = 0x0004, FAuxiliary = 0x0010,
                           FZero = 0x0040, FSign = 0x0080, FOverflow = 0x0800;

/// TP's Registers: AX..Flags as words, overlaid by AL, AH, BL, BH, CL, CH, DL, DH (the record's
/// two variants, as roopc names them).
struct Registers {
  union {
    struct {
      pas::word AX, BX, CX, DX, BP, SI, DI, DS, ES, Flags;
    } variant_0;
    struct {
      pas::byte AL, AH, BL, BH, CL, CH, DL, DH;
    } variant_1;
  };
};

/// Intr(IntNo, Regs): the interrupt's service with these registers; MsDos(Regs) is Intr($21).
/// A service the machine does not emulate stops the program with a message naming it.
void Intr(pas::byte IntNo, Registers &Regs, pas::Loc loc = pas::Loc::current());
void MsDos(Registers &Regs, pas::Loc loc = pas::Loc::current());
void GetIntVec(pas::byte IntNo, void *&Vector);
void SetIntVec(pas::byte IntNo, void *Vector, pas::Loc loc = pas::Loc::current());
/// Keep(ExitCode): DOS would keep the program resident; here it ends (the output is flushed).
[[noreturn]] void Keep(pas::word ExitCode);

} // namespace dos
