{ The WinDos unit's interface for roopc: what `uses WinDos` declares, TP 7's names for the
  Dos unit's services with null-terminated strings (PChar) for names and paths. Its C++ is in
  the runtime library (runtime/include/roopl/units/windos.hpp, runtime/src/units/windos.cpp,
  namespace windos, on the Dos unit's C++), so roopc reads this file for the declarations and
  includes that header instead of translating it. DosError is WinDos's own, holding DOS's
  error codes as the Dos unit's does; CreateDir, RemoveDir and SetCurDir report in DosError.
  TRegisters, Intr, MsDos, GetIntVec and SetIntVec belong with the DOS machine's Intr/MsDos
  (the Dos unit's Registers) and are not declared here. }
unit WinDos;

interface

const
  { flags of TRegisters.Flags }
  fCarry = $0001; fParity = $0004; fAuxiliary = $0010; fZero = $0040; fSign = $0080;
  fOverflow = $0800;
  { the modes of a file variable }
  fmClosed = $D7B0; fmInput = $D7B1; fmOutput = $D7B2; fmInOut = $D7B3;
  { file attributes }
  faReadOnly = $01; faHidden = $02; faSysFile = $04; faVolumeID = $08; faDirectory = $10;
  faArchive = $20; faAnyFile = $3F;
  { the longest parts of a file name }
  fsPathName = 79; fsDirectory = 67; fsFileName = 8; fsExtension = 4;
  { what FileSplit found }
  fcExtension = $0001; fcFileName = $0002; fcDirectory = $0004; fcWildcards = $0008;

type
  { what TFileRec(F) and TTextRec(T) show of a file variable (the Dos unit's FileRec and
    TextRec under TP 7's WinDos names) }
  TFileRec = record
    Handle: Word;
    Mode: Word;
    RecSize: Word;
    Private: array[1..26] of Byte;
    UserData: array[1..16] of Byte;
    Name: array[0..79] of Char;
  end;

  PTextBuf = ^TTextBuf;
  TTextBuf = array[0..127] of Char;
  TTextRec = record
    Handle: Word;
    Mode: Word;
    BufSize: Word;
    Private: Word;
    BufPos: Word;
    BufEnd: Word;
    BufPtr: PTextBuf;
    OpenFunc: Pointer;
    InOutFunc: Pointer;
    FlushFunc: Pointer;
    CloseFunc: Pointer;
    UserData: array[1..16] of Byte;
    Name: array[0..79] of Char;
    Buffer: TTextBuf;
  end;

  TSearchRec = record
    Fill: array[1..21] of Byte;
    Attr: Byte;
    Time: Longint;
    Size: Longint;
    Name: array[0..12] of Char;
  end;

  TDateTime = record
    Year, Month, Day, Hour, Min, Sec: Word;
  end;

  { the Dos unit's Registers under WinDos's name (the C++ type is dos::Registers) }
  TRegisters = record
    case Integer of
      0: (AX, BX, CX, DX, BP, SI, DI, DS, ES, Flags: Word);
      1: (AL, AH, BL, BH, CL, CH, DL, DH: Byte);
  end;

var
  DosError: Integer;

function DosVersion: Word; external 'windos::DosVersion';
procedure GetDate(var Year, Month, Day, DayOfWeek: Word); external 'windos::GetDate';
procedure SetDate(Year, Month, Day: Word); external 'windos::SetDate';
procedure GetTime(var Hour, Minute, Second, Sec100: Word); external 'windos::GetTime';
procedure SetTime(Hour, Minute, Second, Sec100: Word); external 'windos::SetTime';
procedure GetCBreak(var Break: Boolean); external 'windos::GetCBreak';
procedure SetCBreak(Break: Boolean); external 'windos::SetCBreak';
procedure GetVerify(var Verify: Boolean); external 'windos::GetVerify';
procedure SetVerify(Verify: Boolean); external 'windos::SetVerify';
function DiskFree(Drive: Byte): Longint; external 'windos::DiskFree';
function DiskSize(Drive: Byte): Longint; external 'windos::DiskSize';
procedure GetFAttr(var F; var Attr: Word); external 'windos::GetFAttr';
procedure SetFAttr(var F; Attr: Word); external 'windos::SetFAttr';
procedure GetFTime(var F; var Time: Longint); external 'windos::GetFTime';
procedure SetFTime(var F; Time: Longint); external 'windos::SetFTime';
procedure FindFirst(Path: PChar; Attr: Word; var F: TSearchRec); external 'windos::FindFirst';
procedure FindNext(var F: TSearchRec); external 'windos::FindNext';
procedure UnpackTime(P: Longint; var T: TDateTime); external 'windos::UnpackTime';
procedure PackTime(var T: TDateTime; var P: Longint); external 'windos::PackTime';
function FileSearch(Dest, Name, List: PChar): PChar; external 'windos::FileSearch';
function FileExpand(Dest, Name: PChar): PChar; external 'windos::FileExpand';
function FileSplit(Path, Dir, Name, Ext: PChar): Word; external 'windos::FileSplit';
function GetCurDir(Dir: PChar; Drive: Byte): PChar; external 'windos::GetCurDir';
procedure SetCurDir(Dir: PChar); external 'windos::SetCurDir';
procedure CreateDir(Dir: PChar); external 'windos::CreateDir';
procedure RemoveDir(Dir: PChar); external 'windos::RemoveDir';
function GetArgCount: Integer; external 'windos::GetArgCount';
function GetArgStr(Dest: PChar; Index: Integer; MaxLen: Word): PChar; external 'windos::GetArgStr';
function GetEnvVar(VarName: PChar): PChar; external 'windos::GetEnvVar';
{ the DOS machine's services and vectors, as the Dos unit's (docs/dos.md) }
procedure Intr(IntNo: Byte; var Regs: TRegisters); external 'dos::Intr';
procedure MsDos(var Regs: TRegisters); external 'dos::MsDos';
procedure GetIntVec(IntNo: Byte; var Vector: Pointer); external 'dos::GetIntVec';
procedure SetIntVec(IntNo: Byte; Vector: Pointer); external 'dos::SetIntVec';

implementation

end.
