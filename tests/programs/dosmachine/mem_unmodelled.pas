{ fpc: differs - the DOS machine models some of the PC's memory, not all }
{ Mem at an address the machine does not model (here the EGA/VGA graphics memory at $A000,
  which text-mode programs poke by mistake) is run-time error 216 at the line, never a write
  somewhere it should not go. }
program MemUnmodelled;

var
  I: Integer;

begin
  Mem[$B800:0] := Ord('A'); { the text screen: modelled }
  Writeln('text screen: ', Chr(Mem[$B800:0]));
  for I := 0 to 3 do
    Mem[$A000:I] := $FF;
  Writeln('never reached');
end.
