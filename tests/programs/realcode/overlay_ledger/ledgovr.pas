{ LEDGOVR - starts the overlay manager: the overlays are in LEDGER.OVR beside the program,
  in EMS when there is some, with a buffer big enough for the two overlaid units. }
unit LedgOvr;

interface

uses Overlay;

implementation

const
  OvrBufSize = 49152; { 48 KB }

begin
  OvrInit('LEDGER.OVR');
  if OvrResult <> ovrOk then
  begin
    case OvrResult of
      ovrNotFound: Writeln('Overlay file LEDGER.OVR not found.');
    else
      Writeln('Overlay manager error ', OvrResult, '.');
    end;
    Halt(1);
  end;
  OvrInitEMS;
  if OvrResult <> ovrOk then
    Writeln('No EMS for the overlays, using conventional memory.');
  OvrSetBuf(OvrBufSize);
  if OvrResult <> ovrOk then
  begin
    Writeln('Not enough memory for the overlay buffer.');
    Halt(2);
  end;
  OvrSetRetry(OvrGetBuf div 3);
end.
