{ error-at: 18, 19, 20, 21, 22, 23, 24 }
{ What the extended syntax does not allow: a PChar is no string (StrPas converts it), a
  string variable is no PChar, only zero-based arrays of Char are PChars and take shorter
  constants, and a var PChar parameter needs a PChar variable }
program PCharMismatch;

var
  P: PChar;
  S: string;
  B: array[1..10] of Char;
  A: array[0..9] of Char;

procedure Advance(var Q: PChar);
begin
end;

begin
  S := P;
  P := S;
  P := B;
  B := 'short';
  Advance(A);
  Advance('text');
  A := 'a constant longer than ten';
end.
