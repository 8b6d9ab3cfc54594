unit KeyboardHelpers;

interface

function Shout(S: string): string;

implementation

function Shout(S: string): string;
var
  I: Integer;
begin
  for I := 1 to Length(S) do
    S[I] := UpCase(S[I]);
  Shout := S + '!';
end;

end.
