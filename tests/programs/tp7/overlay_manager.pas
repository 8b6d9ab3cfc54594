{ fpc: differs - Free Pascal has no Overlay unit for Linux }
{ A program set up for TP 7's overlay manager as the manual shows it: $O+ and $F+, the
  overlaid units named with $O, OvrInit with a check of OvrResult, EMS, a larger buffer, the
  retry area and a read function of the program's own chained in front of the manager's. In
  a native executable nothing is overlaid, so every call succeeds and the program runs. }
{$O+,F+}
program OverlayManager;

uses Overlay, Dos, Strings;

{$O Dos}
{$O Strings}

var
  SaveOvrRead: OvrReadFunc;
  Reads: Integer;

function CountingRead(OvrSeg: Word): Integer; far;
begin
  Inc(Reads);
  CountingRead := SaveOvrRead(OvrSeg);
end;

procedure Check(const What: string);
begin
  Write(What, ': ');
  case OvrResult of
    ovrOk: Writeln('ok');
    ovrError: Writeln('error');
    ovrNotFound: Writeln('overlay file not found');
    ovrNoMemory: Writeln('not enough memory');
    ovrIOError: Writeln('I/O error');
    ovrNoEMSDriver: Writeln('no EMS driver');
    ovrNoEMSMemory: Writeln('not enough EMS memory');
  else
    Writeln('unknown result ', OvrResult);
  end;
end;

begin
  OvrInit('OVERLAY.OVR');
  Check('OvrInit');
  if OvrResult <> ovrOk then
    Halt(1);
  OvrInitEMS;
  Check('OvrInitEMS');
  Writeln('initial buffer: ', OvrGetBuf, ' bytes');
  OvrSetBuf(OvrGetBuf + 32768);
  Check('OvrSetBuf');
  Writeln('buffer: ', OvrGetBuf, ' bytes');
  OvrSetRetry(OvrGetBuf div 3);
  Writeln('retry area: ', OvrGetRetry, ' bytes');
  OvrSetRetry(OvrGetBuf * 2);
  Writeln('retry area at most the buffer: ', OvrGetRetry = OvrGetBuf);
  SaveOvrRead := OvrReadBuf;
  OvrReadBuf := CountingRead;
  OvrFileMode := 0;
  Writeln('overlaid code runs: ', DosVersion > 0, ' ', StrLen('from an overlaid unit'));
  OvrClearBuf;
  Check('OvrClearBuf');
  Writeln('loads ', OvrLoadCount, ', traps ', OvrTrapCount, ', reads ', Reads);
end.
