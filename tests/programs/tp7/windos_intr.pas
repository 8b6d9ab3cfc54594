{ fpc: differs - Free Pascal has no WinDos unit for Linux }
{ WinDos mirrors the Dos unit's DOS calls: TRegisters, MsDos and Intr($21), as a
  program written for both units' names used them }
program WinDosIntr;
uses WinDos;
var
  R: TRegisters;
begin
  R.AH := $30;              { DOS version }
  MsDos(R);
  Writeln('DOS ', R.AL, '.', R.AH);
  R.AH := $19;              { current drive }
  Intr($21, R);
  Writeln('drive ', Chr(R.AL + Ord('A')));
  if R.Flags and fCarry = 0 then Writeln('no carry');
end.
