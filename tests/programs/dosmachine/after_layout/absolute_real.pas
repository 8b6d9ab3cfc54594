{ fpc: differs - FPC's real is a double; TP's 6-byte real is what this shows }
{ (Kept out of the suite until reals have TP's 6-byte layout (helper layout's work, issue 16):
  move it to tests/programs/dosmachine/ then.) `absolute` over a real shows TP's 6-byte real:
  exponent byte (biased by $81) first, then the mantissa from its lowest byte, the sign in the
  top bit of the last byte. 1.0 is 81 00 00 00 00 00, -1.0 81 00 00 00 00 80, 0.5 80 00 00 00
  00 00, 10.0 84 00 00 00 00 20. }
program AbsoluteReal;

var
  X: Real;
  Bytes: array[0..5] of Byte absolute X;

procedure Show(V: Real);
const
  Digits: array[0..15] of Char = '0123456789ABCDEF';
var
  I: Integer;
begin
  X := V;
  Write(V: 6: 2, ' =');
  for I := 0 to 5 do
    Write(' ', Digits[Bytes[I] shr 4], Digits[Bytes[I] and 15]);
  Writeln;
end;

begin
  Writeln('SizeOf(Real) = ', SizeOf(Real));
  Show(1.0);
  Show(-1.0);
  Show(0.5);
  Show(10.0);
  Show(0.0);
end.
