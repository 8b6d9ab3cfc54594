{ The Objects unit of Turbo Pascal 7: the non-visual base of Turbo Vision that TP programs used
  on their own (TObject, collections, streams, TPoint/TRect, PString helpers, stream
  registration). Its interface gives the public names of TP 7's unit; the implementation is
  written for roopc in Pascal, with a few routines in C++ declared `external` below (DOS file
  handles, raw byte moves, the calls of far local routines and of registered Load/Store
  methods): runtime/src/objects_rt.cpp and runtime/include/roopl/rt/objects.hpp.
  Translated with the program like any unit; docs/codegen.md ("The Objects unit") says what
  roopc does for it, runtime/README.md lists every name with its status.

  Streams write what TP 7's streams wrote, byte for byte: Put writes the registered ObjType as
  a word and then what the object's Store writes; TCollection.Store writes Count, Limit and
  Delta as 16-bit integers; WriteStr a length byte and the characters; StrWrite a word length
  and the characters. A stream file written by a TP 7 program reads back. }
unit Objects;

interface

const
  { TDosStream / TBufStream access modes (the DOS function in the high byte) }
  stCreate = $3C00;
  stOpenRead = $3D00;
  stOpenWrite = $3D01;
  stOpen = $3D02;

  { TStream.Status codes }
  stOk = 0;
  stError = -1;
  stInitError = -2;
  stReadError = -3;
  stWriteError = -4;
  stGetError = -5;
  stPutError = -6;

  { The most items a collection holds: TP's 65520 div SizeOf(Pointer) with its 4-byte
    pointers, kept so that programs see the limits TP gave them }
  MaxCollectionSize = 16380;

  { TCollection.Error codes (run-time errors 213 and 214) }
  coIndexError = -1;
  coOverflow = -2;

  { size of a VMT's header in TP (instance size, its negation, DMT offset, reserved) }
  vmtHeaderSize = 8;

type
  { typecast records }
  WordRec = record
    Lo, Hi: Byte;
  end;
  LongRec = record
    Lo, Hi: Word;
  end;
  PtrRec = record
    Ofs, Seg: Word;
  end;

  { dynamic strings }
  PString = ^String;

  { null-terminated strings (the Strings unit's type; see the note in the implementation) }
  PChar = ^Char;

  { character sets }
  PCharSet = ^TCharSet;
  TCharSet = set of Char;

  { general arrays }
  PByteArray = ^TByteArray;
  TByteArray = array[0..32767] of Byte;
  PWordArray = ^TWordArray;
  TWordArray = array[0..16383] of Word;

  { the root of every Turbo Vision object }
  PObject = ^TObject;
  TObject = object
    constructor Init;
    procedure Free;
    destructor Done; virtual;
  end;

  { the registration record of a stream type (RegisterType) }
  PStreamRec = ^TStreamRec;
  TStreamRec = record
    ObjType: Word;
    VmtLink: Word;
    Load: Pointer;
    Store: Pointer;
    Next: Word;
  end;

  { streams }
  PStream = ^TStream;
  TStream = object(TObject)
    Status: Integer;
    ErrorInfo: Integer;
    constructor Init;
    procedure CopyFrom(var S: TStream; Count: Longint);
    procedure Error(Code, Info: Integer); virtual;
    procedure Flush; virtual;
    function Get: PObject;
    function GetPos: Longint; virtual;
    function GetSize: Longint; virtual;
    procedure Put(P: PObject);
    procedure Read(var Buf; Count: Word); virtual;
    function ReadStr: PString;
    procedure Reset;
    procedure Seek(Pos: Longint); virtual;
    function StrRead: PChar;
    procedure StrWrite(P: PChar);
    procedure Truncate; virtual;
    procedure Write(var Buf; Count: Word); virtual;
    procedure WriteStr(P: PString);
  end;

  { DOS file names }
  FNameStr = string[79];

  { a stream on a DOS file handle }
  PDosStream = ^TDosStream;
  TDosStream = object(TStream)
    Handle: Word;
    constructor Init(FileName: FNameStr; Mode: Word);
    destructor Done; virtual;
    function GetPos: Longint; virtual;
    function GetSize: Longint; virtual;
    procedure Read(var Buf; Count: Word); virtual;
    procedure Seek(Pos: Longint); virtual;
    procedure Truncate; virtual;
    procedure Write(var Buf; Count: Word); virtual;
  end;

  { a DOS file stream with a buffer }
  PBufStream = ^TBufStream;
  TBufStream = object(TDosStream)
    Buffer: Pointer;
    BufSize: Word;
    BufPtr: Word;
    BufEnd: Word;
    constructor Init(FileName: FNameStr; Mode, Size: Word);
    destructor Done; virtual;
    procedure Flush; virtual;
    function GetPos: Longint; virtual;
    function GetSize: Longint; virtual;
    procedure Read(var Buf; Count: Word); virtual;
    procedure Seek(Pos: Longint); virtual;
    procedure Truncate; virtual;
    procedure Write(var Buf; Count: Word); virtual;
  end;

  { a stream in expanded memory: here in ordinary memory, in 16 KB pages }
  PEmsStream = ^TEmsStream;
  TEmsStream = object(TStream)
    Handle: Word;
    PageCount: Word;
    Size: Longint;
    Position: Longint;
    constructor Init(MinSize, MaxSize: Longint);
    destructor Done; virtual;
    function GetPos: Longint; virtual;
    function GetSize: Longint; virtual;
    procedure Read(var Buf; Count: Word); virtual;
    procedure Seek(Pos: Longint); virtual;
    procedure Truncate; virtual;
    procedure Write(var Buf; Count: Word); virtual;
  private
    Pages: Pointer;
    MaxPages: Longint;
    function SetPages(N: Longint): Boolean;
  end;

  { a stream in memory, in blocks of BlockSize bytes }
  PMemoryStream = ^TMemoryStream;
  TMemoryStream = object(TStream)
    SegCount: Integer;
    SegList: Pointer;
    CurSeg: Integer;
    BlockSize: Integer;
    Size: Longint;
    Position: Longint;
    constructor Init(ALimit: Longint; ABlockSize: Word);
    destructor Done; virtual;
    function GetPos: Longint; virtual;
    function GetSize: Longint; virtual;
    procedure Read(var Buf; Count: Word); virtual;
    procedure Seek(Pos: Longint); virtual;
    procedure Truncate; virtual;
    procedure Write(var Buf; Count: Word); virtual;
  private
    function ChangeListSize(ALimit: Word): Boolean;
  end;

  { the items of a collection }
  PItemList = ^TItemList;
  TItemList = array[0..MaxCollectionSize - 1] of Pointer;

  { a growing list of pointers }
  PCollection = ^TCollection;
  TCollection = object(TObject)
    Items: PItemList;
    Count: Integer;
    Limit: Integer;
    Delta: Integer;
    constructor Init(ALimit, ADelta: Integer);
    constructor Load(var S: TStream);
    destructor Done; virtual;
    function At(Index: Integer): Pointer;
    procedure AtDelete(Index: Integer);
    procedure AtFree(Index: Integer);
    procedure AtInsert(Index: Integer; Item: Pointer);
    procedure AtPut(Index: Integer; Item: Pointer);
    procedure Delete(Item: Pointer);
    procedure DeleteAll;
    procedure Error(Code, Info: Integer); virtual;
    function FirstThat(Test: Pointer): Pointer;
    procedure ForEach(Action: Pointer);
    procedure Free(Item: Pointer);
    procedure FreeAll;
    procedure FreeItem(Item: Pointer); virtual;
    function GetItem(var S: TStream): Pointer; virtual;
    function IndexOf(Item: Pointer): Integer; virtual;
    procedure Insert(Item: Pointer); virtual;
    function LastThat(Test: Pointer): Pointer;
    procedure Pack;
    procedure PutItem(var S: TStream; Item: Pointer); virtual;
    procedure SetLimit(ALimit: Integer); virtual;
    procedure Store(var S: TStream);
  end;

  { a collection kept in the order of Compare on the items' keys }
  PSortedCollection = ^TSortedCollection;
  TSortedCollection = object(TCollection)
    Duplicates: Boolean;
    constructor Init(ALimit, ADelta: Integer);
    constructor Load(var S: TStream);
    function Compare(Key1, Key2: Pointer): Integer; virtual;
    function IndexOf(Item: Pointer): Integer; virtual;
    procedure Insert(Item: Pointer); virtual;
    function KeyOf(Item: Pointer): Pointer; virtual;
    function Search(Key: Pointer; var Index: Integer): Boolean; virtual;
    procedure Store(var S: TStream);
  end;

  { a sorted collection of PString }
  PStringCollection = ^TStringCollection;
  TStringCollection = object(TSortedCollection)
    function Compare(Key1, Key2: Pointer): Integer; virtual;
    procedure FreeItem(Item: Pointer); virtual;
    function GetItem(var S: TStream): Pointer; virtual;
    procedure PutItem(var S: TStream; Item: Pointer); virtual;
  end;

  { a sorted collection of PChar }
  PStrCollection = ^TStrCollection;
  TStrCollection = object(TSortedCollection)
    function Compare(Key1, Key2: Pointer): Integer; virtual;
    procedure FreeItem(Item: Pointer); virtual;
    function GetItem(var S: TStream): Pointer; virtual;
    procedure PutItem(var S: TStream; Item: Pointer); virtual;
  end;

  { the index of a resource file: names with their position and size in the stream }
  PResourceCollection = ^TResourceCollection;
  TResourceCollection = object(TStringCollection)
    procedure FreeItem(Item: Pointer); virtual;
    function GetItem(var S: TStream): Pointer; virtual;
    function KeyOf(Item: Pointer): Pointer; virtual;
    procedure PutItem(var S: TStream; Item: Pointer); virtual;
  end;

  { objects stored in a stream under names }
  PResourceFile = ^TResourceFile;
  TResourceFile = object(TObject)
    Stream: PStream;
    Modified: Boolean;
    constructor Init(AStream: PStream);
    destructor Done; virtual;
    function Count: Integer;
    procedure Delete(Key: String);
    procedure Flush;
    function Get(Key: String): PObject;
    function KeyAt(I: Integer): String;
    procedure Put(Item: PObject; Key: String);
    function SwitchTo(AStream: PStream; Pack: Boolean): PStream;
  private
    BasePos: Longint;
    IndexPos: Longint;
    Index: TResourceCollection;
  end;

  { string lists: numbered strings stored in a stream }
  TStrIndexRec = record
    Key, Count, Offset: Word;
  end;
  PStrIndex = ^TStrIndex;
  TStrIndex = array[0..9999] of TStrIndexRec;

  PStringList = ^TStringList;
  TStringList = object(TObject)
    constructor Load(var S: TStream);
    destructor Done; virtual;
    function Get(Key: Word): String;
  private
    Stream: PStream;
    BasePos: Longint;
    IndexSize: Integer;
    Index: PStrIndex;
    procedure ReadStr(var S: String; Offset, Skip: Word);
  end;

  PStrListMaker = ^TStrListMaker;
  TStrListMaker = object(TObject)
    constructor Init(AStrSize, AIndexSize: Word);
    destructor Done; virtual;
    procedure Put(Key: Word; S: String);
    procedure Store(var S: TStream);
  private
    StrPos: Word;
    StrSize: Word;
    Strings: PByteArray;
    IndexPos: Word;
    IndexSize: Word;
    Index: PStrIndex;
    Cur: TStrIndexRec;
    procedure CloseCurrent;
  end;

  { points and rectangles }
  TPoint = object
    X, Y: Integer;
  end;

  TRect = object
    A, B: TPoint;
    procedure Assign(XA, YA, XB, YB: Integer);
    procedure Copy(R: TRect);
    procedure Move(ADX, ADY: Integer);
    procedure Grow(ADX, ADY: Integer);
    procedure Intersect(R: TRect);
    procedure Union(R: TRect);
    function Contains(P: TPoint): Boolean;
    function Equals(R: TRect): Boolean;
    function Empty: Boolean;
  end;

{ dynamic strings: a copy of S on the heap (nil for ''), and its release }
function NewStr(const S: String): PString;
procedure DisposeStr(P: PString);

{ 16 x 16 -> 32 bit multiplication, 32 / 16 -> 16 bit division (TP: inline code) }
function LongMul(X, Y: Integer): Longint;
function LongDiv(X: Longint; Y: Integer): Integer;

{ stream registration: run-time error 212 for an ObjType of 0 or one already registered }
procedure RegisterType(var S: TStreamRec);

{ the body of an abstract method: run-time error 211 }
procedure Abstract;

{ registers TCollection, TStringCollection and TStrCollection }
procedure RegisterObjects;

const
  { called with the stream (procedure(var S: TStream) far) whenever a stream reports an error }
  StreamError: Pointer = nil;

  { the EMS state TP kept (EMS does not exist here; TEmsStream is in memory) }
  EmsCurHandle: Word = $FFFF;
  EmsCurPage: Word = $FFFF;

  { the registration records of the Objects unit's types }
  RCollection: TStreamRec = (
    ObjType: 50;
    VmtLink: Ofs(TypeOf(TCollection)^);
    Load: @TCollection.Load;
    Store: @TCollection.Store);
  RStringCollection: TStreamRec = (
    ObjType: 51;
    VmtLink: Ofs(TypeOf(TStringCollection)^);
    Load: @TStringCollection.Load;
    Store: @TStringCollection.Store);
  RStrCollection: TStreamRec = (
    ObjType: 69;
    VmtLink: Ofs(TypeOf(TStrCollection)^);
    Load: @TStrCollection.Load;
    Store: @TStrCollection.Store);
  RStringList: TStreamRec = (
    ObjType: 52;
    VmtLink: Ofs(TypeOf(TStringList)^);
    Load: @TStringList.Load;
    Store: nil);
  RStrListMaker: TStreamRec = (
    ObjType: 52;
    VmtLink: Ofs(TypeOf(TStrListMaker)^);
    Load: nil;
    Store: @TStrListMaker.Store);

implementation

{ ---- run-time errors --------------------------------------------------------------------
  First in the implementation, so that the line a run-time error names in objects.pas stays
  the same when the rest of the unit changes. }

procedure Abstract;
begin
  RunError(211); { call of an abstract method }
end;

procedure RegisterError;
begin
  RunError(212); { stream registration error }
end;

{ TP stops the program: run-time error 213 (index out of range) or 214 (overflow) }
procedure TCollection.Error(Code, Info: Integer);
begin
  RunError(212 - Code);
end;

{ A nil Action or Test given to ForEach, FirstThat or LastThat (TP jumped to 0000:0000) }
procedure NoCode;
begin
  RunError(204); { invalid pointer operation }
end;

{ ---- the C++ side (runtime/src/objects_rt.cpp, runtime/include/roopl/rt/objects.hpp) ----- }

{ Calls of a routine's address as TCollection.ForEach/FirstThat/LastThat make them: a far
  local routine (@Proc of a nested routine, which reads the locals of the routine declaring
  it) or a global one, given one item. }
procedure CallAction(Action, Item: Pointer); external 'pas::CallLocalProc';
function CallTest(Test, Item: Pointer): Boolean; external 'pas::CallLocalFunc';

{ The registered Load and Store: @T.Load / @T.Store as stored in a TStreamRec. NewObjectOf
  makes an object of the type whose Ofs(TypeOf(T)^) is Vmt (nil when there is none),
  CallConstructor runs a constructor's code on it with the stream, CallMethod a method's. }
function NewObjectOf(Vmt: Word): Pointer; external 'pas::NewObjectOfVmt';
procedure FreeObject(Vmt: Word; Obj: Pointer); external 'pas::FreeObjectOfVmt';
function CallConstructor(Code, Obj, Arg: Pointer): Boolean; external 'pas::CallConstructorCode';
procedure CallMethod(Code, Obj, Arg: Pointer); external 'pas::CallMethodCode';

{ DOS handles: the functions return DOS's error code (0: none) }
function DosOpen(const Name: String; Mode: Word; var Handle: Word): Integer;
  external 'objects::rt::DosOpen';
function DosClose(Handle: Word): Integer; external 'objects::rt::DosClose';
function DosRead(Handle: Word; Buf: Pointer; Count: Word; var Done: Word): Integer;
  external 'objects::rt::DosRead';
function DosWrite(Handle: Word; Buf: Pointer; Count: Word; var Done: Word): Integer;
  external 'objects::rt::DosWrite';
function DosSeek(Handle: Word; Pos: Longint): Integer; external 'objects::rt::DosSeek';
function DosTell(Handle: Word; var Pos: Longint): Integer; external 'objects::rt::DosTell';
function DosFileSize(Handle: Word; var Size: Longint): Integer;
  external 'objects::rt::DosFileSize';
function DosTruncate(Handle: Word): Integer; external 'objects::rt::DosTruncate';

{ raw memory: N bytes from Src to Dst (they may overlap), the address N bytes past P, the
  length of a null-terminated string (0 for nil), and the comparison of two of them }
procedure MoveBytes(Src, Dst: Pointer; N: Longint); external 'objects::rt::MoveBytes';
function Offset(P: Pointer; N: Longint): Pointer; external 'objects::rt::Offset';
function CStrLen(P: PChar): Word; external 'objects::rt::CStrLen';
function CStrComp(A, B: PChar): Integer; external 'objects::rt::CStrComp';

{ Note for the merge with the Strings unit (helper sysunits): PChar above and CStrLen /
  CStrComp stand in for System's PChar and Strings' StrLen / StrComp / StrDispose, which were
  not in roopc when this unit was written; once they are, PChar goes from the interface
  (System's is the same type) and these helpers may call Strings. }

{ ---- general routines ------------------------------------------------------------------- }

function NewStr(const S: String): PString;
var
  P: PString;
begin
  if S = '' then
    NewStr := nil
  else
  begin
    { TP allocated Length(S) + 1 bytes; a roopc String variable is always 256 bytes (its C++
      copy moves them all), so the block is a whole string }
    New(P);
    P^ := S;
    NewStr := P;
  end;
end;

procedure DisposeStr(P: PString);
begin
  if P <> nil then
    Dispose(P);
end;

function LongMul(X, Y: Integer): Longint;
begin
  LongMul := Longint(X) * Y;
end;

function LongDiv(X: Longint; Y: Integer): Integer;
var
  Q: Longint;
begin
  if Y = 0 then
    RunError(200);
  Q := X div Y;
  { IDIV traps a quotient that does not fit in 16 bits: TP's division by zero error }
  if (Q < -32768) or (Q > 32767) then
    RunError(200);
  LongDiv := Q;
end;

{ ---- stream registration ---------------------------------------------------------------- }

type
  PTypeNode = ^TTypeNode;
  TTypeNode = record
    Rec: PStreamRec;
    Next: PTypeNode;
  end;

var
  StreamTypes: PTypeNode; { the registered types, the latest first }

procedure RegisterType(var S: TStreamRec);
var
  N: PTypeNode;
begin
  if S.ObjType = 0 then
    RegisterError;
  N := StreamTypes;
  while N <> nil do
  begin
    if N^.Rec^.ObjType = S.ObjType then
      RegisterError;
    N := N^.Next;
  end;
  New(N);
  N^.Rec := @S;
  N^.Next := StreamTypes;
  StreamTypes := N;
end;

function FindObjType(ObjType: Word): PStreamRec;
var
  N: PTypeNode;
begin
  FindObjType := nil;
  N := StreamTypes;
  while N <> nil do
  begin
    if N^.Rec^.ObjType = ObjType then
    begin
      FindObjType := N^.Rec;
      Exit;
    end;
    N := N^.Next;
  end;
end;

function FindVmtLink(VmtLink: Word): PStreamRec;
var
  N: PTypeNode;
begin
  FindVmtLink := nil;
  N := StreamTypes;
  while N <> nil do
  begin
    if N^.Rec^.VmtLink = VmtLink then
    begin
      FindVmtLink := N^.Rec;
      Exit;
    end;
    N := N^.Next;
  end;
end;

procedure RegisterObjects;
begin
  RegisterType(RCollection);
  RegisterType(RStringCollection);
  RegisterType(RStrCollection);
end;

{ ---- TObject ---------------------------------------------------------------------------- }

{ TP's TObject.Init zero-fills every field of the object after its VMT link, whatever the
  descendant: roopc does it for this constructor (docs/codegen.md, "The Objects unit"). }
constructor TObject.Init;
begin
end;

procedure TObject.Free;
begin
  Dispose(PObject(@Self), Done);
end;

destructor TObject.Done;
begin
end;

{ ---- TStream ---------------------------------------------------------------------------- }

type
  TStreamErrorProc = procedure(var S: TStream);

constructor TStream.Init;
begin
  inherited Init;
  Status := stOk;
  ErrorInfo := 0;
end;

procedure TStream.CopyFrom(var S: TStream; Count: Longint);
var
  Buf: array[0..1023] of Byte;
  N: Word;
begin
  while (Count > 0) and (Status = stOk) do
  begin
    if Count > SizeOf(Buf) then
      N := SizeOf(Buf)
    else
      N := Count;
    S.Read(Buf, N);
    Write(Buf, N);
    Dec(Count, N);
  end;
end;

procedure TStream.Error(Code, Info: Integer);
begin
  Status := Code;
  ErrorInfo := Info;
  if StreamError <> nil then
    TStreamErrorProc(StreamError)(Self);
end;

procedure TStream.Flush;
begin
end;

function TStream.Get: PObject;
var
  ObjType: Word;
  Rec: PStreamRec;
  Obj: Pointer;
begin
  Get := nil;
  Read(ObjType, SizeOf(ObjType));
  if (Status <> stOk) or (ObjType = 0) then
    Exit;
  Rec := FindObjType(ObjType);
  if (Rec = nil) or (Rec^.Load = nil) then
  begin
    Error(stGetError, ObjType);
    Exit;
  end;
  Obj := NewObjectOf(Rec^.VmtLink);
  if Obj = nil then
  begin
    Error(stGetError, ObjType);
    Exit;
  end;
  if CallConstructor(Rec^.Load, Obj, @Self) then
    Get := Obj
  else
    FreeObject(Rec^.VmtLink, Obj);
end;

function TStream.GetPos: Longint;
begin
  Abstract;
  GetPos := 0;
end;

function TStream.GetSize: Longint;
begin
  Abstract;
  GetSize := 0;
end;

procedure TStream.Put(P: PObject);
var
  ObjType: Word;
  Rec: PStreamRec;
  Vmt: Word;
begin
  if P = nil then
  begin
    ObjType := 0;
    Write(ObjType, SizeOf(ObjType));
    Exit;
  end;
  Vmt := Ofs(TypeOf(P^)^);
  Rec := FindVmtLink(Vmt);
  if (Rec = nil) or (Rec^.Store = nil) then
  begin
    Error(stPutError, Vmt);
    Exit;
  end;
  ObjType := Rec^.ObjType;
  Write(ObjType, SizeOf(ObjType));
  CallMethod(Rec^.Store, P, @Self);
end;

procedure TStream.Read(var Buf; Count: Word);
begin
  Abstract;
end;

function TStream.ReadStr: PString;
var
  L: Byte;
  P: PString;
begin
  Read(L, 1);
  if L = 0 then
    ReadStr := nil
  else
  begin
    New(P);
    P^[0] := Chr(L);
    Read(P^[1], L);
    ReadStr := P;
  end;
end;

procedure TStream.Reset;
begin
  Status := stOk;
  ErrorInfo := 0;
end;

procedure TStream.Seek(Pos: Longint);
begin
  Abstract;
end;

function TStream.StrRead: PChar;
var
  L: Word;
  P: PChar;
begin
  Read(L, SizeOf(L));
  if L = 0 then
    StrRead := nil
  else
  begin
    GetMem(P, L + 1);
    Read(P^, L);
    PChar(Offset(P, L))^ := #0;
    StrRead := P;
  end;
end;

procedure TStream.StrWrite(P: PChar);
var
  L: Word;
begin
  L := CStrLen(P);
  Write(L, SizeOf(L));
  if L > 0 then
    Write(P^, L);
end;

procedure TStream.Truncate;
begin
  Abstract;
end;

procedure TStream.Write(var Buf; Count: Word);
begin
  Abstract;
end;

procedure TStream.WriteStr(P: PString);
var
  Zero: Byte;
begin
  if P = nil then
  begin
    Zero := 0;
    Write(Zero, 1);
  end
  else
    Write(P^, Length(P^) + 1);
end;

{ ---- TDosStream ------------------------------------------------------------------------- }

const
  NoHandle = $FFFF;

constructor TDosStream.Init(FileName: FNameStr; Mode: Word);
var
  Code: Integer;
begin
  inherited Init;
  Code := DosOpen(FileName, Mode, Handle);
  if Code <> 0 then
  begin
    Handle := NoHandle;
    Error(stInitError, Code);
  end;
end;

destructor TDosStream.Done;
begin
  if Handle <> NoHandle then
    DosClose(Handle);
  Handle := NoHandle;
  inherited Done;
end;

function TDosStream.GetPos: Longint;
var
  Pos: Longint;
  Code: Integer;
begin
  GetPos := -1;
  if Status <> stOk then
    Exit;
  Code := DosTell(Handle, Pos);
  if Code <> 0 then
    Error(stError, Code)
  else
    GetPos := Pos;
end;

function TDosStream.GetSize: Longint;
var
  Size: Longint;
  Code: Integer;
begin
  GetSize := -1;
  if Status <> stOk then
    Exit;
  Code := DosFileSize(Handle, Size);
  if Code <> 0 then
    Error(stError, Code)
  else
    GetSize := Size;
end;

procedure TDosStream.Read(var Buf; Count: Word);
var
  Done: Word;
  Code: Integer;
begin
  if Status <> stOk then
  begin
    FillChar(Buf, Count, 0);
    Exit;
  end;
  Done := 0;
  Code := DosRead(Handle, @Buf, Count, Done);
  if Code <> 0 then
    Error(stReadError, Code) { DOS's error code }
  else if Done < Count then
    Error(stReadError, 0); { the end of the file }
  if Done < Count then
    FillChar(PByteArray(Offset(@Buf, Done))^, Count - Done, 0);
end;

procedure TDosStream.Seek(Pos: Longint);
var
  Code: Integer;
begin
  if Status <> stOk then
    Exit;
  if Pos < 0 then
    Pos := 0;
  Code := DosSeek(Handle, Pos);
  if Code <> 0 then
    Error(stError, Code);
end;

procedure TDosStream.Truncate;
var
  Code: Integer;
begin
  if Status <> stOk then
    Exit;
  Code := DosTruncate(Handle);
  if Code <> 0 then
    Error(stError, Code);
end;

procedure TDosStream.Write(var Buf; Count: Word);
var
  Done: Word;
  Code: Integer;
begin
  if Status <> stOk then
    Exit;
  Done := 0;
  Code := DosWrite(Handle, @Buf, Count, Done);
  if Code <> 0 then
    Error(stWriteError, Code) { DOS's error code }
  else if Done < Count then
    Error(stWriteError, 0); { the disk is full }
end;

{ ---- TBufStream -------------------------------------------------------------------------
  The buffer holds either bytes written and not yet sent to the file (BufEnd = 0, BufPtr of
  them), or bytes read ahead from the file (BufEnd of them, read up to BufPtr): the file's own
  position is then just past them. }

constructor TBufStream.Init(FileName: FNameStr; Mode, Size: Word);
begin
  inherited Init(FileName, Mode);
  BufSize := Size;
  if Size = 0 then
    BufSize := 1;
  GetMem(Buffer, BufSize);
  BufPtr := 0;
  BufEnd := 0;
end;

destructor TBufStream.Done;
begin
  Flush;
  if Buffer <> nil then
    FreeMem(Buffer, BufSize);
  Buffer := nil;
  inherited Done;
end;

procedure TBufStream.Flush;
var
  Pos: Longint;
begin
  if Status <> stOk then
    Exit;
  if BufEnd = 0 then
  begin
    { written bytes go out }
    if BufPtr > 0 then
      TDosStream.Write(PByteArray(Buffer)^, BufPtr);
  end
  else
  begin
    { bytes read ahead are given back: the file goes back to where the program is }
    Pos := TDosStream.GetPos - (BufEnd - BufPtr);
    TDosStream.Seek(Pos);
  end;
  BufPtr := 0;
  BufEnd := 0;
end;

function TBufStream.GetPos: Longint;
var
  Pos: Longint;
begin
  GetPos := -1;
  if Status <> stOk then
    Exit;
  Pos := TDosStream.GetPos;
  if Status <> stOk then
    Exit;
  if BufEnd = 0 then
    GetPos := Pos + BufPtr
  else
    GetPos := Pos - (BufEnd - BufPtr);
end;

function TBufStream.GetSize: Longint;
begin
  Flush;
  GetSize := TDosStream.GetSize;
end;

procedure TBufStream.Read(var Buf; Count: Word);
var
  Done, N: Word;
  Got: Longint;
begin
  if Status <> stOk then
  begin
    FillChar(Buf, Count, 0);
    Exit;
  end;
  if (BufEnd = 0) and (BufPtr > 0) then
    Flush; { switching from writing to reading }
  Done := 0;
  while (Done < Count) and (Status = stOk) do
  begin
    if BufPtr = BufEnd then
    begin
      { the buffer is used up: read the next part of the file into it }
      BufPtr := 0;
      BufEnd := 0;
      Got := TDosStream.GetSize - TDosStream.GetPos;
      if Status <> stOk then
        Break;
      if Got > BufSize then
        Got := BufSize;
      if Got <= 0 then
      begin
        Error(stReadError, 0);
        Break;
      end;
      TDosStream.Read(PByteArray(Buffer)^, Got);
      BufEnd := Got;
    end;
    N := BufEnd - BufPtr;
    if N > Count - Done then
      N := Count - Done;
    MoveBytes(Offset(Buffer, BufPtr), Offset(@Buf, Done), N);
    Inc(BufPtr, N);
    Inc(Done, N);
  end;
  if Done < Count then
    FillChar(PByteArray(Offset(@Buf, Done))^, Count - Done, 0);
end;

procedure TBufStream.Seek(Pos: Longint);
var
  FilePos: Longint;
begin
  if Status <> stOk then
    Exit;
  if BufEnd > 0 then
  begin
    { inside the bytes read ahead: move within the buffer }
    FilePos := TDosStream.GetPos;
    if (Pos >= FilePos - BufEnd) and (Pos <= FilePos) then
    begin
      BufPtr := Pos - (FilePos - BufEnd);
      Exit;
    end;
  end;
  Flush;
  TDosStream.Seek(Pos);
end;

procedure TBufStream.Truncate;
begin
  Flush;
  TDosStream.Truncate;
end;

procedure TBufStream.Write(var Buf; Count: Word);
var
  Done, N: Word;
begin
  if Status <> stOk then
    Exit;
  if BufEnd > 0 then
    Flush; { switching from reading to writing }
  Done := 0;
  while (Done < Count) and (Status = stOk) do
  begin
    if BufPtr = BufSize then
    begin
      TDosStream.Write(PByteArray(Buffer)^, BufPtr);
      BufPtr := 0;
    end;
    N := BufSize - BufPtr;
    if N > Count - Done then
      N := Count - Done;
    MoveBytes(Offset(@Buf, Done), Offset(Buffer, BufPtr), N);
    Inc(BufPtr, N);
    Inc(Done, N);
  end;
end;

{ ---- block lists (TMemoryStream, TEmsStream) --------------------------------------------- }

type
  PBlockList = ^TBlockList;
  TBlockList = array[0..16379] of Pointer;

{ Makes the list List of N blocks of BlockBytes hold NewN blocks (new ones zeroed): false when
  NewN is beyond what a list holds. }
function ResizeBlocks(var List: Pointer; N, NewN: Longint; BlockBytes: Word): Boolean;
var
  NewList: PBlockList;
  I: Longint;
begin
  ResizeBlocks := False;
  if (NewN < 0) or (NewN > 16380) then
    Exit;
  if NewN = N then
  begin
    ResizeBlocks := True;
    Exit;
  end;
  NewList := nil;
  if NewN > 0 then
  begin
    GetMem(NewList, NewN * SizeOf(Pointer));
    for I := 0 to NewN - 1 do
      if I < N then
        NewList^[I] := PBlockList(List)^[I]
      else
        GetMem(NewList^[I], BlockBytes);
  end;
  for I := NewN to N - 1 do
    FreeMem(PBlockList(List)^[I], BlockBytes);
  if List <> nil then
    FreeMem(List, N * SizeOf(Pointer));
  List := NewList;
  ResizeBlocks := True;
end;

{ Copies Count bytes between a stream's blocks (from position Pos on) and Buf, into the blocks
  when ToBlocks. }
procedure CopyBlocks(List: Pointer; BlockBytes: Word; Pos: Longint; Buf: Pointer; Count: Word;
  ToBlocks: Boolean);
var
  Done, N, InBlock: Word;
  Block: Pointer;
begin
  Done := 0;
  while Done < Count do
  begin
    InBlock := (Pos + Done) mod BlockBytes;
    Block := PBlockList(List)^[(Pos + Done) div BlockBytes];
    N := BlockBytes - InBlock;
    if N > Count - Done then
      N := Count - Done;
    if ToBlocks then
      MoveBytes(Offset(Buf, Done), Offset(Block, InBlock), N)
    else
      MoveBytes(Offset(Block, InBlock), Offset(Buf, Done), N);
    Inc(Done, N);
  end;
end;

{ Zeroes Count bytes of a stream's blocks from position Pos on. }
procedure ZeroBlocks(List: Pointer; BlockBytes: Word; Pos, Count: Longint);
var
  Zeros: array[0..511] of Byte;
  N: Word;
begin
  FillChar(Zeros, SizeOf(Zeros), 0);
  while Count > 0 do
  begin
    if Count > SizeOf(Zeros) then
      N := SizeOf(Zeros)
    else
      N := Count;
    CopyBlocks(List, BlockBytes, Pos, @Zeros, N, True);
    Inc(Pos, N);
    Dec(Count, N);
  end;
end;

{ ---- TMemoryStream ---------------------------------------------------------------------- }

constructor TMemoryStream.Init(ALimit: Longint; ABlockSize: Word);
var
  N: Longint;
begin
  inherited Init;
  if ABlockSize = 0 then
    BlockSize := 8192
  else
    BlockSize := ABlockSize;
  N := (ALimit + BlockSize - 1) div BlockSize;
  if not ChangeListSize(N) then
    Error(stInitError, 0);
  Size := 0;
  Position := 0;
  CurSeg := 0;
end;

destructor TMemoryStream.Done;
begin
  ChangeListSize(0);
  inherited Done;
end;

function TMemoryStream.ChangeListSize(ALimit: Word): Boolean;
begin
  ChangeListSize := False;
  if ResizeBlocks(SegList, SegCount, ALimit, BlockSize) then
  begin
    SegCount := ALimit;
    ChangeListSize := True;
  end;
end;

function TMemoryStream.GetPos: Longint;
begin
  if Status <> stOk then
    GetPos := -1
  else
    GetPos := Position;
end;

function TMemoryStream.GetSize: Longint;
begin
  if Status <> stOk then
    GetSize := -1
  else
    GetSize := Size;
end;

procedure TMemoryStream.Read(var Buf; Count: Word);
begin
  if (Status = stOk) and (Position + Count > Size) then
    Error(stReadError, 0);
  if Status <> stOk then
  begin
    FillChar(Buf, Count, 0);
    Exit;
  end;
  CopyBlocks(SegList, BlockSize, Position, @Buf, Count, False);
  Inc(Position, Count);
  CurSeg := Position div BlockSize;
end;

procedure TMemoryStream.Seek(Pos: Longint);
begin
  if Status <> stOk then
    Exit;
  if Pos < 0 then
    Pos := 0;
  Position := Pos;
  CurSeg := Position div BlockSize;
end;

procedure TMemoryStream.Truncate;
begin
  if Status <> stOk then
    Exit;
  if not ChangeListSize((Position + BlockSize - 1) div BlockSize) then
    Error(stError, 0)
  else
    Size := Position;
end;

procedure TMemoryStream.Write(var Buf; Count: Word);
var
  Need: Longint;
begin
  if Status <> stOk then
    Exit;
  Need := (Position + Count + BlockSize - 1) div BlockSize;
  if Need > SegCount then
    if not ChangeListSize(Need) then
    begin
      Error(stWriteError, 0);
      Exit;
    end;
  if Position > Size then
    { a write past the end after a Seek: the gap reads as zeros }
    ZeroBlocks(SegList, BlockSize, Size, Position - Size);
  CopyBlocks(SegList, BlockSize, Position, @Buf, Count, True);
  Inc(Position, Count);
  if Position > Size then
    Size := Position;
  CurSeg := Position div BlockSize;
end;


{ ---- TEmsStream -------------------------------------------------------------------------
  EMS does not exist here: the stream keeps 16 KB pages in ordinary memory (TP: the EMS pages
  of one handle), allocating them as it grows. }

const
  EmsPageSize = 16384;

var
  EmsHandles: Word; { the handles given out so far }

constructor TEmsStream.Init(MinSize, MaxSize: Longint);
begin
  inherited Init;
  { real mode: MaxSize is ignored (TP 7 used it under DPMI only); EMS ends at 256 MB here }
  MaxPages := 16380;
  Pages := nil;
  PageCount := 0;
  Size := 0;
  Position := 0;
  Handle := $FFFF;
  if not SetPages((MinSize + EmsPageSize - 1) div EmsPageSize) then
    Error(stInitError, 0)
  else
  begin
    Inc(EmsHandles);
    Handle := EmsHandles;
  end;
end;

destructor TEmsStream.Done;
begin
  SetPages(0);
  Handle := $FFFF;
  inherited Done;
end;

function TEmsStream.SetPages(N: Longint): Boolean;
begin
  SetPages := False;
  if N > MaxPages then
    Exit;
  if ResizeBlocks(Pages, PageCount, N, EmsPageSize) then
  begin
    PageCount := N;
    SetPages := True;
  end;
end;

function TEmsStream.GetPos: Longint;
begin
  if Status <> stOk then
    GetPos := -1
  else
    GetPos := Position;
end;

function TEmsStream.GetSize: Longint;
begin
  if Status <> stOk then
    GetSize := -1
  else
    GetSize := Size;
end;

procedure TEmsStream.Read(var Buf; Count: Word);
begin
  if (Status = stOk) and (Position + Count > Size) then
    Error(stReadError, 0);
  if Status <> stOk then
  begin
    FillChar(Buf, Count, 0);
    Exit;
  end;
  CopyBlocks(Pages, EmsPageSize, Position, @Buf, Count, False);
  Inc(Position, Count);
end;

procedure TEmsStream.Seek(Pos: Longint);
begin
  if Status <> stOk then
    Exit;
  if Pos < 0 then
    Pos := 0;
  Position := Pos;
end;

procedure TEmsStream.Truncate;
begin
  if Status <> stOk then
    Exit;
  if not SetPages((Position + EmsPageSize - 1) div EmsPageSize) then
    Error(stError, 0)
  else
    Size := Position;
end;

procedure TEmsStream.Write(var Buf; Count: Word);
var
  Need: Longint;
begin
  if Status <> stOk then
    Exit;
  Need := (Position + Count + EmsPageSize - 1) div EmsPageSize;
  if Need > PageCount then
    if not SetPages(Need) then
    begin
      Error(stWriteError, 0);
      Exit;
    end;
  if Position > Size then
    ZeroBlocks(Pages, EmsPageSize, Size, Position - Size);
  CopyBlocks(Pages, EmsPageSize, Position, @Buf, Count, True);
  Inc(Position, Count);
  if Position > Size then
    Size := Position;
end;

{ ---- TCollection ------------------------------------------------------------------------ }

constructor TCollection.Init(ALimit, ADelta: Integer);
begin
  inherited Init;
  Items := nil;
  Count := 0;
  Limit := 0;
  Delta := ADelta;
  SetLimit(ALimit);
end;

constructor TCollection.Load(var S: TStream);
var
  N, ALimit, I: Integer;
begin
  inherited Init;
  S.Read(N, SizeOf(Integer));
  S.Read(ALimit, SizeOf(Integer));
  S.Read(Delta, SizeOf(Integer));
  Items := nil;
  Count := 0;
  Limit := 0;
  if N < 0 then
    N := 0;
  if ALimit < N then
    ALimit := N;
  SetLimit(ALimit);
  if N > Limit then
    N := Limit;
  Count := N;
  for I := 0 to N - 1 do
    Items^[I] := GetItem(S);
end;

destructor TCollection.Done;
begin
  FreeAll;
  SetLimit(0);
  inherited Done;
end;

function TCollection.At(Index: Integer): Pointer;
begin
  if (Index < 0) or (Index >= Count) then
  begin
    Error(coIndexError, Index);
    At := nil;
  end
  else
    At := Items^[Index];
end;

procedure TCollection.AtDelete(Index: Integer);
begin
  if (Index < 0) or (Index >= Count) then
  begin
    Error(coIndexError, Index);
    Exit;
  end;
  if Index < Count - 1 then
    Move(Items^[Index + 1], Items^[Index], (Count - 1 - Index) * SizeOf(Pointer));
  Dec(Count);
end;

procedure TCollection.AtFree(Index: Integer);
var
  Item: Pointer;
begin
  Item := At(Index);
  AtDelete(Index);
  FreeItem(Item);
end;

procedure TCollection.AtInsert(Index: Integer; Item: Pointer);
begin
  if (Index < 0) or (Index > Count) then
  begin
    Error(coIndexError, Index);
    Exit;
  end;
  if Count = Limit then
    SetLimit(Limit + Delta);
  if Count = Limit then
  begin
    Error(coOverflow, Index);
    Exit;
  end;
  if Index < Count then
    Move(Items^[Index], Items^[Index + 1], (Count - Index) * SizeOf(Pointer));
  Items^[Index] := Item;
  Inc(Count);
end;

procedure TCollection.AtPut(Index: Integer; Item: Pointer);
begin
  if (Index < 0) or (Index >= Count) then
    Error(coIndexError, Index)
  else
    Items^[Index] := Item;
end;

procedure TCollection.Delete(Item: Pointer);
begin
  AtDelete(IndexOf(Item));
end;

procedure TCollection.DeleteAll;
begin
  Count := 0;
end;

function TCollection.FirstThat(Test: Pointer): Pointer;
var
  I: Integer;
begin
  FirstThat := nil;
  for I := 0 to Count - 1 do
    if Test = nil then
      NoCode
    else if CallTest(Test, Items^[I]) then
    begin
      FirstThat := Items^[I];
      Exit;
    end;
end;

procedure TCollection.ForEach(Action: Pointer);
var
  I, N: Integer;
begin
  N := Count;
  I := 0;
  while (I < N) and (I < Count) do
  begin
    if Action = nil then
      NoCode;
    CallAction(Action, Items^[I]);
    Inc(I);
  end;
end;

procedure TCollection.Free(Item: Pointer);
begin
  Delete(Item);
  FreeItem(Item);
end;

procedure TCollection.FreeAll;
var
  I: Integer;
begin
  for I := 0 to Count - 1 do
    FreeItem(Items^[I]);
  Count := 0;
end;

procedure TCollection.FreeItem(Item: Pointer);
begin
  if Item <> nil then
    Dispose(PObject(Item), Done);
end;

function TCollection.GetItem(var S: TStream): Pointer;
begin
  GetItem := S.Get;
end;

function TCollection.IndexOf(Item: Pointer): Integer;
var
  I: Integer;
begin
  IndexOf := -1;
  for I := 0 to Count - 1 do
    if Items^[I] = Item then
    begin
      IndexOf := I;
      Exit;
    end;
end;

procedure TCollection.Insert(Item: Pointer);
begin
  AtInsert(Count, Item);
end;

function TCollection.LastThat(Test: Pointer): Pointer;
var
  I: Integer;
begin
  LastThat := nil;
  for I := Count - 1 downto 0 do
    if Test = nil then
      NoCode
    else if CallTest(Test, Items^[I]) then
    begin
      LastThat := Items^[I];
      Exit;
    end;
end;

procedure TCollection.Pack;
var
  I, J: Integer;
begin
  J := 0;
  for I := 0 to Count - 1 do
    if Items^[I] <> nil then
    begin
      Items^[J] := Items^[I];
      Inc(J);
    end;
  Count := J;
end;

procedure TCollection.PutItem(var S: TStream; Item: Pointer);
begin
  S.Put(Item);
end;

procedure TCollection.SetLimit(ALimit: Integer);
var
  NewItems: PItemList;
begin
  if ALimit < Count then
    ALimit := Count;
  if ALimit > MaxCollectionSize then
    ALimit := MaxCollectionSize;
  if ALimit = Limit then
    Exit;
  NewItems := nil;
  if ALimit > 0 then
  begin
    GetMem(NewItems, ALimit * SizeOf(Pointer));
    if (Count > 0) and (Items <> nil) then
      Move(Items^, NewItems^, Count * SizeOf(Pointer));
  end;
  if (Limit > 0) and (Items <> nil) then
    FreeMem(Items, Limit * SizeOf(Pointer));
  Items := NewItems;
  Limit := ALimit;
end;

procedure TCollection.Store(var S: TStream);
var
  I: Integer;
begin
  S.Write(Count, SizeOf(Integer));
  S.Write(Limit, SizeOf(Integer));
  S.Write(Delta, SizeOf(Integer));
  for I := 0 to Count - 1 do
    PutItem(S, Items^[I]);
end;

{ ---- TSortedCollection ------------------------------------------------------------------ }

constructor TSortedCollection.Init(ALimit, ADelta: Integer);
begin
  inherited Init(ALimit, ADelta);
  Duplicates := False;
end;

constructor TSortedCollection.Load(var S: TStream);
begin
  inherited Load(S);
  S.Read(Duplicates, SizeOf(Boolean));
end;

function TSortedCollection.Compare(Key1, Key2: Pointer): Integer;
begin
  Abstract;
  Compare := 0;
end;

function TSortedCollection.IndexOf(Item: Pointer): Integer;
var
  I: Integer;
begin
  IndexOf := -1;
  if Search(KeyOf(Item), I) then
  begin
    { among equal keys, the item itself }
    if Duplicates then
      while (I < Count) and (Items^[I] <> Item) do
        Inc(I);
    if I < Count then
      IndexOf := I;
  end;
end;

procedure TSortedCollection.Insert(Item: Pointer);
var
  I: Integer;
begin
  { an item whose key is already there is left out, unless Duplicates }
  if not Search(KeyOf(Item), I) or Duplicates then
    AtInsert(I, Item);
end;

function TSortedCollection.KeyOf(Item: Pointer): Pointer;
begin
  KeyOf := Item;
end;

{ Binary search for Key. True when found; Index is then where it is (the first of equal keys
  when Duplicates), else where an item with that key belongs. }
function TSortedCollection.Search(Key: Pointer; var Index: Integer): Boolean;
var
  Lo, Hi, Mid, C: Integer;
  Found: Boolean;
begin
  Found := False;
  Lo := 0;
  Hi := Count - 1;
  while Lo <= Hi do
  begin
    Mid := (Lo + Hi) shr 1;
    C := Compare(KeyOf(Items^[Mid]), Key);
    if C < 0 then
      Lo := Mid + 1
    else
    begin
      Hi := Mid - 1;
      if C = 0 then
      begin
        Found := True;
        if not Duplicates then
          Lo := Mid; { any equal key will do: stop here }
      end;
    end;
  end;
  Index := Lo;
  Search := Found;
end;

procedure TSortedCollection.Store(var S: TStream);
begin
  inherited Store(S);
  S.Write(Duplicates, SizeOf(Boolean));
end;

{ ---- TStringCollection, TStrCollection -------------------------------------------------- }

function TStringCollection.Compare(Key1, Key2: Pointer): Integer;
var
  A, B: String;
begin
  A := '';
  B := '';
  if Key1 <> nil then
    A := PString(Key1)^;
  if Key2 <> nil then
    B := PString(Key2)^;
  if A < B then
    Compare := -1
  else if A > B then
    Compare := 1
  else
    Compare := 0;
end;

procedure TStringCollection.FreeItem(Item: Pointer);
begin
  DisposeStr(Item);
end;

function TStringCollection.GetItem(var S: TStream): Pointer;
begin
  GetItem := S.ReadStr;
end;

procedure TStringCollection.PutItem(var S: TStream; Item: Pointer);
begin
  S.WriteStr(Item);
end;

function TStrCollection.Compare(Key1, Key2: Pointer): Integer;
begin
  Compare := CStrComp(Key1, Key2);
end;

procedure TStrCollection.FreeItem(Item: Pointer);
begin
  if Item <> nil then
    FreeMem(Item, CStrLen(Item) + 1);
end;

function TStrCollection.GetItem(var S: TStream): Pointer;
begin
  GetItem := S.StrRead;
end;

procedure TStrCollection.PutItem(var S: TStream; Item: Pointer);
begin
  S.StrWrite(Item);
end;

{ ---- resource files ---------------------------------------------------------------------
  The stream holds, from BasePos on: 'FBPR', the size of the resource, the position of its
  index (both longints, relative to BasePos), the objects as Put wrote them, the index (a
  TResourceCollection's Store), then 'FBBL' and the distance back to BasePos. A resource
  appended to an .EXE is found after the EXE image, as TP found it. }

type
  PResourceItem = ^TResourceItem;
  TResourceItem = record
    Pos: Longint;
    Size: Longint;
    Key: String;
  end;

const
  ResMagic: Longint = $52504246;    { 'FBPR' }
  ResBackLink: Longint = $4C424246; { 'FBBL' }

procedure TResourceCollection.FreeItem(Item: Pointer);
var
  P: PResourceItem;
begin
  P := Item;
  if P <> nil then
    Dispose(P);
end;

function TResourceCollection.GetItem(var S: TStream): Pointer;
var
  P: PResourceItem;
  L: Byte;
begin
  New(P);
  S.Read(P^.Pos, SizeOf(Longint));
  S.Read(P^.Size, SizeOf(Longint));
  S.Read(L, 1);
  P^.Key[0] := Chr(L);
  S.Read(P^.Key[1], L);
  GetItem := P;
end;

function TResourceCollection.KeyOf(Item: Pointer): Pointer;
begin
  KeyOf := @PResourceItem(Item)^.Key;
end;

procedure TResourceCollection.PutItem(var S: TStream; Item: Pointer);
begin
  S.Write(PResourceItem(Item)^.Pos, SizeOf(Longint));
  S.Write(PResourceItem(Item)^.Size, SizeOf(Longint));
  S.Write(PResourceItem(Item)^.Key, Length(PResourceItem(Item)^.Key) + 1);
end;

constructor TResourceFile.Init(AStream: PStream);
type
  THeader = record
    Signature: Word;
    case Integer of
      0: (LastCount, PageCount, ReloCount: Word);
      1: (InfoType: Word; InfoSize: Longint);
  end;
var
  Header: THeader;
  Found, Done: Boolean;
begin
  inherited Init;
  Stream := AStream;
  Found := False;
  if Stream <> nil then
  begin
    BasePos := Stream^.GetPos;
    repeat
      Done := True;
      if BasePos <= Stream^.GetSize - 8 then
      begin
        Stream^.Seek(BasePos);
        Stream^.Read(Header.Signature, 2);
        Stream^.Read(Header.InfoType, 2);
        Stream^.Read(Header.InfoSize, 4);
        if Header.Signature = $5A4D then
        begin
          { 'MZ': an executable; the resource follows its image }
          Inc(BasePos, Longint(Header.PageCount) * 512 - ((-Header.LastCount) and 511));
          Done := False;
        end
        else if Header.Signature = $4246 then
        begin
          { 'FB': a block of Borland's; 'PR' is a resource, others are skipped }
          if Header.InfoType = $5250 then
            Found := True
          else
          begin
            Inc(BasePos, Header.InfoSize + 8);
            Done := False;
          end;
        end;
      end;
    until Done;
  end;
  if Found then
  begin
    Stream^.Seek(BasePos + 8);
    Stream^.Read(IndexPos, SizeOf(Longint));
    Stream^.Seek(BasePos + IndexPos);
    Index.Load(Stream^);
  end
  else
  begin
    IndexPos := 12;
    Index.Init(0, 8);
  end;
end;

destructor TResourceFile.Done;
begin
  Flush;
  Index.Done;
  if Stream <> nil then
    Dispose(Stream, Done);
  inherited Done;
end;

function TResourceFile.Count: Integer;
begin
  Count := Index.Count;
end;

procedure TResourceFile.Delete(Key: String);
var
  I: Integer;
begin
  if Index.Search(@Key, I) then
  begin
    Index.Free(Index.At(I));
    Modified := True;
  end;
end;

procedure TResourceFile.Flush;
var
  ResSize, LinkSize: Longint;
begin
  if Modified and (Stream <> nil) then
  begin
    Stream^.Seek(BasePos + IndexPos);
    Index.Store(Stream^);
    ResSize := Stream^.GetPos - BasePos;
    LinkSize := ResSize + 8;
    Stream^.Write(ResBackLink, SizeOf(Longint));
    Stream^.Write(LinkSize, SizeOf(Longint));
    Stream^.Seek(BasePos);
    Stream^.Write(ResMagic, SizeOf(Longint));
    Stream^.Write(ResSize, SizeOf(Longint));
    Stream^.Write(IndexPos, SizeOf(Longint));
    Stream^.Flush;
  end;
  Modified := False;
end;

function TResourceFile.Get(Key: String): PObject;
var
  I: Integer;
begin
  if (Stream = nil) or not Index.Search(@Key, I) then
    Get := nil
  else
  begin
    Stream^.Seek(BasePos + PResourceItem(Index.At(I))^.Pos);
    Get := Stream^.Get;
  end;
end;

function TResourceFile.KeyAt(I: Integer): String;
begin
  KeyAt := PResourceItem(Index.At(I))^.Key;
end;

procedure TResourceFile.Put(Item: PObject; Key: String);
var
  I: Integer;
  P: PResourceItem;
begin
  if Stream = nil then
    Exit;
  if Index.Search(@Key, I) then
    P := Index.At(I)
  else
  begin
    New(P);
    P^.Key := Key;
    Index.AtInsert(I, P);
  end;
  P^.Pos := IndexPos;
  Stream^.Seek(BasePos + IndexPos);
  Stream^.Put(Item);
  IndexPos := Stream^.GetPos - BasePos;
  P^.Size := IndexPos - P^.Pos;
  Modified := True;
end;

function TResourceFile.SwitchTo(AStream: PStream; Pack: Boolean): PStream;
var
  NewBasePos: Longint;

  procedure CopyItem(Item: PResourceItem); far;
  begin
    Stream^.Seek(BasePos + Item^.Pos);
    Item^.Pos := AStream^.GetPos - NewBasePos;
    AStream^.CopyFrom(Stream^, Item^.Size);
  end;

begin
  SwitchTo := Stream;
  if (AStream = nil) or (Stream = nil) then
    Exit;
  NewBasePos := AStream^.GetPos;
  if Pack then
  begin
    AStream^.Seek(NewBasePos + 12);
    Index.ForEach(@CopyItem);
    IndexPos := AStream^.GetPos - NewBasePos;
  end
  else
  begin
    Stream^.Seek(BasePos);
    AStream^.CopyFrom(Stream^, IndexPos);
  end;
  Stream := AStream;
  BasePos := NewBasePos;
  Modified := True;
end;

{ ---- string lists -----------------------------------------------------------------------
  A string list in a stream: the size of the string data (word), the strings (length byte and
  characters each), the number of index entries (integer), then the entries: the first key of
  a run of consecutive keys, how many, and where the run's first string starts. }

constructor TStringList.Load(var S: TStream);
var
  DataSize: Word;
begin
  inherited Init;
  Stream := @S;
  S.Read(DataSize, SizeOf(Word));
  BasePos := S.GetPos;
  S.Seek(BasePos + DataSize);
  S.Read(IndexSize, SizeOf(Integer));
  Index := nil;
  if IndexSize > 0 then
  begin
    GetMem(Index, IndexSize * SizeOf(TStrIndexRec));
    S.Read(Index^, IndexSize * SizeOf(TStrIndexRec));
  end;
end;

destructor TStringList.Done;
begin
  if Index <> nil then
    FreeMem(Index, IndexSize * SizeOf(TStrIndexRec));
  Index := nil;
  inherited Done;
end;

function TStringList.Get(Key: Word): String;
var
  I: Integer;
  S: String;
begin
  S := '';
  for I := 0 to IndexSize - 1 do
    if (Key >= Index^[I].Key) and (Longint(Key) - Index^[I].Key < Index^[I].Count) then
    begin
      ReadStr(S, Index^[I].Offset, Key - Index^[I].Key);
      Break;
    end;
  Get := S;
end;

procedure TStringList.ReadStr(var S: String; Offset, Skip: Word);
var
  L: Byte;
  I: Word;
begin
  Stream^.Seek(BasePos + Offset);
  for I := 0 to Skip do
  begin
    Stream^.Read(L, 1);
    S[0] := Chr(L);
    Stream^.Read(S[1], L);
  end;
end;

constructor TStrListMaker.Init(AStrSize, AIndexSize: Word);
begin
  inherited Init;
  StrSize := AStrSize;
  IndexSize := AIndexSize;
  GetMem(Strings, AStrSize);
  GetMem(Index, AIndexSize * SizeOf(TStrIndexRec));
end;

destructor TStrListMaker.Done;
begin
  FreeMem(Index, IndexSize * SizeOf(TStrIndexRec));
  FreeMem(Strings, StrSize);
  inherited Done;
end;

procedure TStrListMaker.CloseCurrent;
begin
  if Cur.Count <> 0 then
  begin
    { an index already full loses the run (TP wrote past its end) }
    if IndexPos < IndexSize then
    begin
      Index^[IndexPos] := Cur;
      Inc(IndexPos);
    end;
    Cur.Count := 0;
  end;
end;

procedure TStrListMaker.Put(Key: Word; S: String);
begin
  { a run holds up to 16 consecutive keys }
  if (Cur.Count = 16) or (Key <> Cur.Key + Cur.Count) then
    CloseCurrent;
  if Cur.Count = 0 then
  begin
    Cur.Key := Key;
    Cur.Offset := StrPos;
  end;
  { what does not fit in the sizes given to Init is left out (TP wrote past the end) }
  if Longint(StrPos) + Length(S) + 1 > StrSize then
    Exit;
  Inc(Cur.Count);
  MoveBytes(@S, Offset(Strings, StrPos), Length(S) + 1);
  Inc(StrPos, Length(S) + 1);
end;

procedure TStrListMaker.Store(var S: TStream);
begin
  CloseCurrent;
  S.Write(StrPos, SizeOf(Word));
  S.Write(Strings^, StrPos);
  S.Write(IndexPos, SizeOf(Word));
  S.Write(Index^, IndexPos * SizeOf(TStrIndexRec));
end;

{ ---- TRect ------------------------------------------------------------------------------ }

{ An empty rectangle becomes (0, 0, 0, 0), as TP 7's Grow and Intersect leave it. }
procedure CheckEmpty(var R: TRect);
begin
  if (R.A.X >= R.B.X) or (R.A.Y >= R.B.Y) then
    R.Assign(0, 0, 0, 0);
end;

procedure TRect.Assign(XA, YA, XB, YB: Integer);
begin
  A.X := XA;
  A.Y := YA;
  B.X := XB;
  B.Y := YB;
end;

procedure TRect.Copy(R: TRect);
begin
  A := R.A;
  B := R.B;
end;

procedure TRect.Move(ADX, ADY: Integer);
begin
  Inc(A.X, ADX);
  Inc(A.Y, ADY);
  Inc(B.X, ADX);
  Inc(B.Y, ADY);
end;

procedure TRect.Grow(ADX, ADY: Integer);
begin
  Dec(A.X, ADX);
  Dec(A.Y, ADY);
  Inc(B.X, ADX);
  Inc(B.Y, ADY);
  CheckEmpty(Self);
end;

procedure TRect.Intersect(R: TRect);
begin
  if R.A.X > A.X then A.X := R.A.X;
  if R.A.Y > A.Y then A.Y := R.A.Y;
  if R.B.X < B.X then B.X := R.B.X;
  if R.B.Y < B.Y then B.Y := R.B.Y;
  CheckEmpty(Self);
end;

procedure TRect.Union(R: TRect);
begin
  if R.A.X < A.X then A.X := R.A.X;
  if R.A.Y < A.Y then A.Y := R.A.Y;
  if R.B.X > B.X then B.X := R.B.X;
  if R.B.Y > B.Y then B.Y := R.B.Y;
end;

function TRect.Contains(P: TPoint): Boolean;
begin
  Contains := (P.X >= A.X) and (P.X < B.X) and (P.Y >= A.Y) and (P.Y < B.Y);
end;

function TRect.Equals(R: TRect): Boolean;
begin
  Equals := (A.X = R.A.X) and (A.Y = R.A.Y) and (B.X = R.B.X) and (B.Y = R.B.Y);
end;

function TRect.Empty: Boolean;
begin
  Empty := (A.X >= B.X) or (A.Y >= B.Y);
end;

end.
