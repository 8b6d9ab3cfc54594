{ fpc: differs - Free Pascal's FSplit on Linux splits paths at '/', Turbo Pascal's at '\' and ':' }
{ BAKNAME.PAS - for each file name read from standard input prints the
  name of its backup copy (same folder, extension .BAK) and the name the
  new version gets (.NEW), as the club's editor batch file needed.  The
  parts come from Dos.FSplit into string variables declared on the spot,
  and GetDir fills a string[67], the size of a DOS path. }
program BakName;

uses Dos;

var
  Path: PathStr;
  D: string[67];
  N: string[8];
  E: string[4];
  Cur: string[67];
  Count: integer;

function Upper(S: string): string;
var I: integer;
begin
  for I := 1 to Length(S) do S[I] := UpCase(S[I]);
  Upper := S;
end;

begin
  GetDir(0, Cur);
  if Length(Cur) > 0 then Writeln('current directory found');
  Count := 0;
  while not Eof do
  begin
    Readln(Path);
    if Path = '' then Continue;
    Inc(Count);
    FSplit(Upper(Path), D, N, E);
    Write(Path: 24, '  dir=', D: 12, ' name=', N: 8, ' ext=', E: 4);
    if E = '.BAK' then
      Writeln('  (a backup already)')
    else
      Writeln('  -> ', D + N + '.BAK', ', ', D + N + '.NEW');
  end;
  Writeln(Count, ' names');
end.
