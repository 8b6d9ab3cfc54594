{ The DOS machine's screen on a terminal, scrolling: 30 numbered lines written with Crt scroll
  the 25-line screen (sent to the terminal as scrolls of the whole screen), then a window on
  the right half scrolls on its own while the left half keeps its lines (redrawn cell by cell:
  the terminal has no scroll of half its width). }
program ScrollPty;

uses Crt;

var
  I: Integer;

begin
  ClrScr;
  for I := 1 to 30 do
    Writeln('line ', I);
  Window(41, 1, 80, 5);
  TextBackground(Cyan);
  TextColor(Black);
  ClrScr;
  for I := 1 to 8 do
    Writeln('window ', I);
  Window(1, 1, 80, 25);
  GotoXY(1, 1);
end.
