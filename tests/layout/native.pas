{ The native-layout opt-out through add_roopl_program(... NATIVE_LAYOUT) (tests/layout/
  CMakeLists.txt): C++ sizes, reals as doubles without rounding to 6 bytes, and the roopl
  unit's frames on double matrices. }
program Native;

uses roopl;

type
  Part = record
    Id: integer;
    Weight: real;
  end;

var
  F: frame;
  X: real;
  P: Part;

begin
  Writeln('real ', SizeOf(real), ', Part ', SizeOf(Part), ', matrix ', SizeOf(matrix));
  X := 1 / 3;
  Writeln('1/3 kept as a double: ', X = 1 / 3);
  P.Weight := 0.1;
  Writeln('0.1 * 3 = 0.3: ', P.Weight * 3 = 0.3);
  F.Create(10, 20, 30, 0, Pi / 2, 0);
  F.WriteLocation;
  F.Invert;
  Writeln(F.location^[3, 4]:0:4);
  F.Destroy;
end.
