{ fpc: differs - the DOS machine's message for a service it does not emulate }
{ A DOS service the machine does not emulate (here int $21 function $4B, EXEC) is no silent
  no-op: the program stops with a message naming the interrupt and the function (on standard
  error) and exit status 1, after what it wrote. }
program DosNotEmulated;

uses Dos;

var
  R: Registers;

begin
  Writeln('about to run a child program through DOS');
  R.AX := $4B00;
  MsDos(R);
  Writeln('never reached');
end.
