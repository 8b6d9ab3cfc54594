{ error-at: 9, 12 }
{ `absolute` overlays a variable or a parameter; a typed constant is neither (TP 7:
  "variable identifier expected"), and a typed constant cannot itself be absolute. }
program AbsoluteTypedConstant;

const
  Limit: Integer = 10;
var
  Alias: Word absolute Limit;

const
  Flags: Byte absolute $40:$17 = 0;

begin
  Writeln(Alias);
end.
