{ error-at: 11, 18 }
program GotoOtherBlock;
{ A label belongs to the block that declares it: no GOTO out of a
  procedure to the program's label (TP 7 error 80, label not within
  current block), nor a label of the program defined inside a procedure. }
label Quit, Here;

procedure Check(N: integer);
begin
  if N < 0 then
    goto Quit;
  Writeln(N);
end;

procedure Mark;
begin
  Writeln('mark');
Here:
end;

begin
  Check(1);
  Check(-1);
Quit:
  Writeln('done');
end.
