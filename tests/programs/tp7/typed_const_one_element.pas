{ fpc: same }
program TypedConstOneElement;
{ One-element array constants, as version tables and option lists begin life:
  (X) is the list of one element X when the type is an array of one }
type
  TPoint = record
    X, Y: Integer;
  end;
const
  ThisVersion = 1;
  VersionCodes: array[1..ThisVersion] of string[4] = ('1.00');
  Limits: array[0..0] of Integer = (7);
  Scale: array[1..1] of Real = (2.5);
  Grid: array[1..1, 1..3] of Byte = ((1, 2, 3));
  Origin: array[1..1] of TPoint = ((X: 10; Y: -4));
  Initial: array[1..1] of Char = ('A');
var
  I: Integer;
begin
  Writeln('version ', VersionCodes[ThisVersion]);
  Writeln(Limits[0] * 6, ' ', Scale[1]:4:1);
  for I := 1 to 3 do
    Write(Grid[1, I], ' ');
  Writeln;
  Writeln(Origin[1].X, ',', Origin[1].Y, ' ', Initial[1]);
end.
