{ The end-to-end test of the DOS machine's screen on a terminal (screen_check runs it on an
  80x25 pseudo-terminal and checks video_pty.expect): Crt's output and direct writes into
  video memory through `absolute $B800:0` must reach the terminal at their cells in their
  colours; a cell read back from video memory is what Crt wrote there; a Crt window clips and
  wraps its text. }
program VideoPty;

uses Crt;

type
  TCell = record
    Ch: Char;
    Attr: Byte;
  end;
  TScreen = array[1..25, 1..80] of TCell;

var
  Screen: TScreen absolute $B800:$0000;
  I: Integer;

begin
  TextBackground(Blue);
  TextColor(Yellow);
  ClrScr;
  GotoXY(10, 3);
  Write('Crt at 10,3');
  { a frame line drawn straight into video memory: white on red }
  Screen[6, 19].Ch := #201;
  Screen[6, 19].Attr := $4F;
  for I := 20 to 40 do
  begin
    Screen[6, I].Ch := #205;
    Screen[6, I].Attr := $4F;
  end;
  Screen[6, 41].Ch := #187;
  Screen[6, 41].Attr := $4F;
  Screen[7, 30].Ch := 'D';
  Screen[7, 30].Attr := $0A; { light green on black }
  { what Crt wrote, copied cell by cell to row 10 }
  for I := 0 to 10 do
    Screen[10, 50 + I] := Screen[3, 10 + I];
  Delay(10);
  { a window: its text wraps inside it }
  Window(60, 15, 70, 17);
  TextColor(White);
  TextBackground(Magenta);
  ClrScr;
  Write('in a window that wraps');
  GotoXY(1, 3);
end.
