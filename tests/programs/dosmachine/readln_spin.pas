{ fpc: differs - FPC keeps reading empty lines at the end of the input }
{ A command loop that waits for "quit" on an input that ends before it: Readln at the end
  of the input gives empty lines; the program keeps asking, so it is stopped with a message
  (exit status 100) instead of spinning. }
program ReadlnSpin;

var
  Command: string;
  Count: Integer;

begin
  Count := 0;
  repeat
    Readln(Command);
    if Command <> '' then
    begin
      Inc(Count);
      Writeln('command ', Count, ': ', Command);
    end;
  until Command = 'quit';
  Writeln('bye');
end.
