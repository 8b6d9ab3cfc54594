{ A Free Pascal stand-in for TP 7's Overlay unit, for the differential test of the realcode
  programs (Free Pascal for Linux has none): the overlay manager's interface, every routine
  succeeding as in a program whose code all fits in memory. }
unit Overlay;

interface

const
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
  OvrTrapCount, OvrLoadCount: Word;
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
  Buf, Retry: Longint;

function NoRead(OvrSeg: Word): Integer;
begin
  NoRead := 0;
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
    Buf := Size;
    if Retry > Buf then
      Retry := Buf;
    OvrResult := ovrOk;
  end;
end;

function OvrGetBuf: Longint;
begin
  OvrGetBuf := Buf;
end;

procedure OvrSetRetry(Size: Longint);
begin
  if Size < 0 then
    Size := 0;
  if Size > Buf then
    Size := Buf;
  Retry := Size;
end;

function OvrGetRetry: Longint;
begin
  OvrGetRetry := Retry;
end;

procedure OvrClearBuf;
begin
  OvrResult := ovrOk;
end;

begin
  OvrResult := ovrOk;
  OvrReadBuf := NoRead;
end.
