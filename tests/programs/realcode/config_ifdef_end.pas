{ fpc: same }
{ SETUP.PAS - reads KEY=VALUE lines of a configuration from standard input.
  The debugging version and the release version of the main program are
  both in the file, chosen with conditional compilation; each ends with
  its own END. and the source ends at the first one compiled, so the
  $ENDIF after the release version is never read, and neither is the
  text of the old version after it. }
program Setup;

{$DEFINE RELEASE}

const
  MaxKeys = 10;

var
  Keys: array[1..MaxKeys] of string[12];
  Values: array[1..MaxKeys] of string[40];
  NKeys, I, Eq: integer;
  Line: string;

function Trim(S: string): string;
begin
  while (Length(S) > 0) and (S[1] = ' ') do Delete(S, 1, 1);
  while (Length(S) > 0) and (S[Length(S)] = ' ') do Dec(S[0]);
  Trim := S;
end;

function Lookup(const K: string): string;
var I: integer;
begin
  Lookup := '(unset)';
  for I := 1 to NKeys do
    if Keys[I] = K then Lookup := Values[I];
end;

procedure ReadConfig;
begin
  NKeys := 0;
  while not Eof do
  begin
    Readln(Line);
    Line := Trim(Line);
    if (Line = '') or (Line[1] = ';') then Continue;
    Eq := Pos('=', Line);
    if (Eq = 0) or (NKeys = MaxKeys) then
    begin
      Writeln('ignored: ', Line);
      Continue;
    end;
    Inc(NKeys);
    Keys[NKeys] := Trim(Copy(Line, 1, Eq - 1));
    for I := 1 to Length(Keys[NKeys]) do Keys[NKeys][I] := UpCase(Keys[NKeys][I]);
    Values[NKeys] := Trim(Copy(Line, Eq + 1, 255));
  end;
end;

{$IFDEF RELEASE}
begin
  ReadConfig;
  Writeln(NKeys, ' settings');
  Writeln('port  = ', Lookup('PORT'));
  Writeln('baud  = ', Lookup('BAUD'));
  Writeln('robot = ', Lookup('ROBOT'));
  Writeln('tool  = ', Lookup('TOOL'));
end.
{$ELSE}
begin
  ReadConfig;
  for I := 1 to NKeys do Writeln(I: 2, ' ', Keys[I], ' = "', Values[I], '"');
end.
{$ENDIF}

Version 1 read the file with Assign(F, 'SETUP.CFG') - see the backup disk.
