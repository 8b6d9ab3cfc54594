{ error-at: 13 }
program PackedStringVarParam;
{ A packed string type (array[1..N] of Char) is a string value, not a string
  variable: a var parameter of a string type needs a string variable }
var
  Name: array[1..8] of Char;
  S: string;
procedure Upper(var T: string);
begin
end;
begin
  Name := 'ABCDEFGH';
  Upper(Name);
  S := Name;
end.
