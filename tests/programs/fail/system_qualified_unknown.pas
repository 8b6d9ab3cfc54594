{ error-at: 8 }
program SystemQualifiedUnknown;
{ System.X names the System unit's X; the unit has no ClrScr (that is Crt's) }
var
  S: string;
begin
  System.Writeln('fine');
  System.ClrScr;
  S := System.Copy('abc', 2, 1);
end.
