{ error-at: 9, 14 }
program ObjectFileExternal;
{ TP linked assembler routines from object files: {$L} and `external` without
  a name. A native program cannot link them: a routine with parameters is
  reported at its heading, a parameterless one (BGI driver data made with
  BINOBJ, whose address may go to RegisterBGIdriver) where it is called }
{$L FASTFILL.OBJ}
{$L DRIVER.OBJ}
procedure FastFill(var Buf; Count: Word; Value: Byte); external;
procedure DriverData; external;
var
  Buf: array[1..16] of Byte;
begin
  DriverData;
  FastFill(Buf, SizeOf(Buf), 0);
  Writeln(Buf[1]);
end.
