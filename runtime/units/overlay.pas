{ The Overlay unit: TP's overlay manager, accepted and harmless. Under DOS it loaded overlaid
  units' code from the .OVR file into a buffer on demand; a native executable holds all of its
  code, so there is nothing to load: every routine succeeds (OvrResult = ovrOk), the buffer
  size is only remembered, and OvrReadBuf is never called by the manager (a program that
  chains its own read function, as TP's manual shows, keeps working). The directives $O+,
  $F+ and "$O UnitName" are accepted and change nothing. Translated with the program like any
  unit. }
unit Overlay;

interface

const
  { OvrResult codes }
  ovrOk = 0;
  ovrError = -1;
  ovrNotFound = -2;
  ovrNoMemory = -3;
  ovrIOError = -4;
  ovrNoEMSDriver = -5;
  ovrNoEMSMemory = -6;

type
  OvrReadFunc = function(OvrSeg: Word): Integer;

var
  OvrResult: Integer;
  OvrTrapCount: Word;
  OvrLoadCount: Word;
  OvrFileMode: Byte;
  OvrReadBuf: OvrReadFunc;

procedure OvrInit(FileName: String);
procedure OvrInitEMS;
procedure OvrSetBuf(Size: Longint);
function OvrGetBuf: Longint;
procedure OvrSetRetry(Size: Longint);
function OvrGetRetry: Longint;
procedure OvrClearBuf;

implementation

var
  BufSize: Longint;
  RetrySize: Longint;

{ The manager's own read function: there is never an overlay to read, so nothing to do. }
function ReadNothing(OvrSeg: Word): Integer; far;
begin
  ReadNothing := ovrOk;
end;

procedure OvrInit(FileName: String);
begin
  OvrResult := ovrOk;
end;

procedure OvrInitEMS;
begin
  OvrResult := ovrOk;
end;

procedure OvrSetBuf(Size: Longint);
begin
  if Size < 0 then
    OvrResult := ovrError
  else
  begin
    BufSize := Size;
    if RetrySize > BufSize then
      RetrySize := BufSize;
    OvrResult := ovrOk;
  end;
end;

function OvrGetBuf: Longint;
begin
  OvrGetBuf := BufSize;
end;

procedure OvrSetRetry(Size: Longint);
begin
  if Size < 0 then
    Size := 0;
  if Size > BufSize then
    Size := BufSize;
  RetrySize := Size;
end;

function OvrGetRetry: Longint;
begin
  OvrGetRetry := RetrySize;
end;

procedure OvrClearBuf;
begin
  OvrResult := ovrOk;
end;

begin
  OvrResult := ovrOk;
  OvrFileMode := 0;
  BufSize := 0;
  RetrySize := 0;
  OvrReadBuf := ReadNothing;
end.
