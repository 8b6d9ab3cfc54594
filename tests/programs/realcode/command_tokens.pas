{ fpc: same }
{ CMDTOK - splits command lines into argument vectors the way a C program gets argv: each
  token copied to the heap with StrNew into an array of PChar, quotes grouping blanks, /X and
  -X switches recognised, then everything handed back with StrDispose. Reads one command line
  per input line (a 1993 batch front end for a compiler driver). }
program CmdTok;

uses Strings;

const
  MaxArgs = 16;

type
  TArgv = array[0..MaxArgs - 1] of PChar;

var
  Argv: TArgv;
  Argc: Integer;
  Line: array[0..255] of Char;
  LineNo: Integer;

procedure Split(P: PChar);
var
  Tok: array[0..255] of Char;
  Q: PChar;
  InQuote: Boolean;
begin
  Argc := 0;
  while (P^ <> #0) and (Argc < MaxArgs) do
  begin
    while P^ = ' ' do
      Inc(P);
    if P^ = #0 then
      Break;
    Q := Tok;
    InQuote := False;
    while (P^ <> #0) and (InQuote or (P^ <> ' ')) do
    begin
      if P^ = '"' then
        InQuote := not InQuote
      else
      begin
        Q^ := P^;
        Inc(Q);
      end;
      Inc(P);
    end;
    Q^ := #0;
    Argv[Argc] := StrNew(Tok);
    Inc(Argc);
  end;
end;

procedure Release;
var
  I: Integer;
begin
  for I := 0 to Argc - 1 do
    StrDispose(Argv[I]);
  Argc := 0;
end;

function IsSwitch(A: PChar): Boolean;
begin
  IsSwitch := (A <> nil) and ((A[0] = '/') or (A[0] = '-')) and (A[1] <> #0);
end;

procedure Report;
var
  I, Files, Switches: Integer;
  Output: PChar;
begin
  Files := 0;
  Switches := 0;
  Output := nil;
  Write('line ', LineNo, ': ', Argc, ' args');
  if Argc > 0 then
    Write(', program ', Argv[0]);
  Writeln;
  for I := 1 to Argc - 1 do
    if IsSwitch(Argv[I]) then
    begin
      Inc(Switches);
      if StrLIComp(Argv[I] + 1, 'o', 1) = 0 then
        Output := Argv[I] + 2;
      Writeln('    switch ', UpCase(Argv[I][1]), ' [', Argv[I] + 2, ']');
    end
    else if Argv[I] = nil then
      Writeln('    empty')
    else
    begin
      Inc(Files);
      Writeln('    file   ', Argv[I], ' (', StrLen(Argv[I]), ')');
    end;
  Write('    ', Files, ' files, ', Switches, ' switches');
  if Output <> nil then
    Write(', output to ', Output);
  Writeln;
end;

begin
  LineNo := 0;
  while not Eof do
  begin
    Readln(Line);
    Inc(LineNo);
    Split(Line);
    Report;
    Release;
  end;
end.
