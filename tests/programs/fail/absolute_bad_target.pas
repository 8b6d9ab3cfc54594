{ error-at: 16, 17, 18, 19, 20, 21 }
{ What `absolute` cannot name: a constant, a routine, a type, an expression, an address part
  out of 0..$FFFF, an address from a variable, an unknown identifier. }
program AbsoluteBadTarget;

const
  Size = 10;
type
  TBuf = array[0..9] of Byte;
var
  Seg0: Word;

function Twice(N: Integer): Integer; begin Twice := 2 * N end;

var
  A: Byte absolute Size;
  B: Byte absolute Twice;
  C: Byte absolute TBuf;
  D: Byte absolute $10000:0;
  E: Byte absolute Seg0:$17;
  F: Byte absolute Nowhere;

begin
end.
