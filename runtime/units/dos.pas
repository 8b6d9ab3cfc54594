{ The Dos unit's interface for roopc: what `uses Dos` declares. Its C++ is in the runtime
  library (runtime/include/roopl/units/dos.hpp, runtime/src/dos.cpp, namespace dos), so roopc
  reads this file for the declarations and includes that header instead of translating it.
  Intr, MsDos and the interrupt vectors work on the runtime's model of a DOS PC (docs/dos.md).
  DosError holds the DOS error code of the last routine that sets it, as DOS gave it: 2 file
  not found, 3 path not found, 5 access denied, 6 invalid handle, 18 no more files. }
unit Dos;

interface

const
  { file attributes }
  ReadOnly = $01; Hidden = $02; SysFile = $04; VolumeID = $08; Directory = $10;
  Archive = $20; AnyFile = $3F;
  { the modes of a file variable }
  fmClosed = $D7B0; fmInput = $D7B1; fmOutput = $D7B2; fmInOut = $D7B3;

type
  ComStr = string[127];
  PathStr = string[79];
  DirStr = string[67];
  NameStr = string[8];
  ExtStr = string[4];

  DateTime = record
    Year, Month, Day, Hour, Min, Sec: Word;
  end;

  SearchRec = record
    Fill: array[1..21] of Byte;
    Attr: Byte;
    Time: Longint;
    Size: Longint;
    Name: string[12];
  end;

  { ---- FileRec and TextRec: what FileRec(F) and TextRec(T) show of a file variable. The
    runtime keeps the fields true (runtime/include/roopl/rt/text.hpp, pas::FileRecView and
    pas::TextRecView, which these declarations mirror field for field). }
  FileRec = record
    Handle: Word;
    Mode: Word;
    RecSize: Word;
    Private: array[1..26] of Byte;
    UserData: array[1..16] of Byte;
    Name: array[0..79] of Char;
  end;

  TextBuf = array[0..127] of Char;
  TextRec = record
    Handle: Word;
    Mode: Word;
    BufSize: Word;
    Private: Word;
    BufPos: Word;
    BufEnd: Word;
    BufPtr: ^TextBuf;
    OpenFunc: Pointer;
    InOutFunc: Pointer;
    FlushFunc: Pointer;
    CloseFunc: Pointer;
    UserData: array[1..16] of Byte;
    Name: array[0..79] of Char;
    Buffer: TextBuf;
  end;

var
  DosError: Integer;

function DosVersion: Word; external 'dos::DosVersion';
procedure GetDate(var Year, Month, Day, DayOfWeek: Word); external 'dos::GetDate';
procedure SetDate(Year, Month, Day: Word); external 'dos::SetDate';
procedure GetTime(var Hour, Minute, Second, Sec100: Word); external 'dos::GetTime';
procedure SetTime(Hour, Minute, Second, Sec100: Word); external 'dos::SetTime';
procedure GetCBreak(var Break: Boolean); external 'dos::GetCBreak';
procedure SetCBreak(Break: Boolean); external 'dos::SetCBreak';
procedure GetVerify(var Verify: Boolean); external 'dos::GetVerify';
procedure SetVerify(Verify: Boolean); external 'dos::SetVerify';
function DiskFree(Drive: Byte): Longint; external 'dos::DiskFree';
function DiskSize(Drive: Byte): Longint; external 'dos::DiskSize';
procedure FindFirst(Path: PathStr; Attr: Word; var F: SearchRec); external 'dos::FindFirst';
procedure FindNext(var F: SearchRec); external 'dos::FindNext';
procedure FindClose(var F: SearchRec); external 'dos::FindClose';
procedure UnpackTime(P: Longint; var T: DateTime); external 'dos::UnpackTime';
procedure PackTime(var T: DateTime; var P: Longint); external 'dos::PackTime';
function FSearch(Path: PathStr; DirList: string): PathStr; external 'dos::FSearch';
function FExpand(Path: PathStr): PathStr; external 'dos::FExpand';
procedure FSplit(Path: PathStr; var Dir: DirStr; var Name: NameStr; var Ext: ExtStr);
  external 'dos::FSplit';
function EnvCount: Integer; external 'dos::EnvCount';
function EnvStr(Index: Integer): string; external 'dos::EnvStr';
function GetEnv(EnvVar: string): string; external 'dos::GetEnv';
procedure SwapVectors; external 'dos::SwapVectors';
procedure Exec(Path: PathStr; ComLine: ComStr); external 'dos::Exec';
function DosExitCode: Word; external 'dos::DosExitCode';

{ ---- a file's attributes and date (F: any file variable, assigned; the time needs it open).
  DosError: 2 file not found, 3 path not found, 5 access denied, 6 invalid handle. }
procedure GetFAttr(var F; var Attr: Word); external 'dos::GetFAttr';
procedure SetFAttr(var F; Attr: Word); external 'dos::SetFAttr';
procedure GetFTime(var F; var Time: Longint); external 'dos::GetFTime';
procedure SetFTime(var F; Time: Longint); external 'dos::SetFTime';

{ The DOS machine: registers, interrupts, vectors, Keep (runtime/src/dosmachine/dos_unit.cpp) }
const
  FCarry = $0001; FParity = $0004; FAuxiliary = $0010; FZero = $0040; FSign = $0080;
  FOverflow = $0800;

type
  Registers = record
    case Integer of
      0: (AX, BX, CX, DX, BP, SI, DI, DS, ES, Flags: Word);
      1: (AL, AH, BL, BH, CL, CH, DL, DH: Byte);
  end;

procedure Intr(IntNo: Byte; var Regs: Registers); external 'dos::Intr';
procedure MsDos(var Regs: Registers); external 'dos::MsDos';
procedure GetIntVec(IntNo: Byte; var Vector: Pointer); external 'dos::GetIntVec';
procedure SetIntVec(IntNo: Byte; Vector: Pointer); external 'dos::SetIntVec';
procedure Keep(ExitCode: Word); external 'dos::Keep';

implementation

end.
