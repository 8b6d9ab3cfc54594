{ error-at: 22, 29 }
program VPlusStringMismatch;
{ Under $V+ (Turbo Pascal's default) a string variable passed for a VAR
  parameter of a string type must have the parameter's maximum length;
  $V- relaxes that, and only where it is in force. }
type
  Name20 = string[20];
var
  Short: string[20];
  Long: string[40];
  Any: string;

procedure Upper(var S: string);
begin
end;

procedure Fix(var S: Name20);
begin
end;

begin
  Upper(Short);        { string[20] for string: rejected under $V+ }
  Upper(Any);
  Fix(Short);          { the same maximum length: fine }
{$V-}
  Upper(Long);         { relaxed }
  Fix(Long);
{$V+}
  Fix(Long);           { strict again }
end.
