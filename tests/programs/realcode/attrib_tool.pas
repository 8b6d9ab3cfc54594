{ fpc: differs - Free Pascal's Dos unit for Linux reports a missing file as DosError 3 and keeps no Hidden, System or Archive attribute; DOS reports 2 and keeps them }
{ ATTR - an ATTRIB clone: shows and changes file attributes with GetFAttr/SetFAttr, taking
  commands like "+R NAME" and "-A NAME" from standard input, with DOS's error messages for
  DosError (2 file not found, 3 path not found, 5 access denied). The program makes its
  sample files first. }
program Attr;

uses Dos;

var
  Line: string;
  F: file;

function ErrorText(Code: Integer): string;
begin
  case Code of
    2: ErrorText := 'File not found';
    3: ErrorText := 'Path not found';
    5: ErrorText := 'Access denied';
  else
    ErrorText := 'DOS error';
  end;
end;

function AttrText(A: Word): string;
var
  S: string[6];
begin
  S := '      ';
  if A and Archive <> 0 then S[1] := 'A';
  if A and SysFile <> 0 then S[2] := 'S';
  if A and Hidden <> 0 then S[3] := 'H';
  if A and ReadOnly <> 0 then S[4] := 'R';
  if A and Directory <> 0 then S[5] := 'D';
  AttrText := S;
end;

procedure Show(const Name: string);
var
  A: Word;
begin
  Assign(F, Name);
  GetFAttr(F, A);
  if DosError <> 0 then
    Writeln(Name, ': ', ErrorText(DosError))
  else
    Writeln(AttrText(A), '  ', Name);
end;

procedure Change(Op, Letter: Char; const Name: string);
var
  A, Bit: Word;
begin
  case UpCase(Letter) of
    'R': Bit := ReadOnly;
    'H': Bit := Hidden;
    'S': Bit := SysFile;
    'A': Bit := Archive;
    'D': Bit := Directory;
  else
    begin
      Writeln('Invalid switch - ', Op, Letter);
      Exit;
    end;
  end;
  Assign(F, Name);
  GetFAttr(F, A);
  if DosError = 0 then
  begin
    if Op = '+' then
      A := A or Bit
    else
      A := A and not Bit;
    SetFAttr(F, A);
  end;
  if DosError <> 0 then
    Writeln(Name, ': ', ErrorText(DosError))
  else
    Show(Name);
end;

procedure MakeFile(const Name: string);
begin
  Assign(F, Name);
  Rewrite(F, 1);
  Close(F);
end;

begin
  MakeFile('CONFIG.SYS');
  MakeFile('AUTOEXEC.BAT');
  MkDir('UTILS');
  while not Eof do
  begin
    Readln(Line);
    if Line = '' then
      Continue;
    Writeln('> ', Line);
    if (Length(Line) > 3) and (Line[1] in ['+', '-']) and (Line[3] = ' ') then
      Change(Line[1], Line[2], Copy(Line, 4, 255))
    else
      Show(Line);
  end;
  { leave nothing read-only behind }
  Assign(F, 'CONFIG.SYS');
  SetFAttr(F, 0);
end.
