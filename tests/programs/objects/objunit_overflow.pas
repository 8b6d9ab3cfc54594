{ fpc: differs - the run-time error message names the line in objects.pas (TP printed an address) }
program objunit_overflow;
{ A collection created with Delta 0 cannot grow: inserting past its limit is run-time error
  214 (collection overflow). }
uses Objects;

var
  C: TCollection;
  I: Integer;

begin
  C.Init(3, 0);
  for I := 1 to 3 do
    C.Insert(nil);
  Writeln('three in a collection of three');
  C.Insert(nil);
  Writeln('not reached');
end.
