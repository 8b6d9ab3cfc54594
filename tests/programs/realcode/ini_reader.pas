{ fpc: same }
{ INIREAD - reads a Windows-style .INI configuration file into PChar buffers.
  Written for TP 7 with the Strings unit: each line is read into a null-terminated buffer,
  sections and keys are matched case-insensitively, values are kept on the heap with StrNew.
  The program writes a sample SETUP.INI first, then looks values up as an installer would. }
program IniRead;

uses Strings;

const
  MaxEntries = 32;
  LineLen = 127;

type
  TLine = array[0..LineLen] of Char;
  TEntry = record
    Section, Key, Value: PChar;
  end;

var
  Entries: array[1..MaxEntries] of TEntry;
  Count: Integer;
  Current: TLine;

procedure WriteSample;
var
  F: Text;
begin
  Assign(F, 'SETUP.INI');
  Rewrite(F);
  Writeln(F, '; sample configuration');
  Writeln(F, '[Display]');
  Writeln(F, 'Mode = VGA');
  Writeln(F, 'Colors=16');
  Writeln(F, '');
  Writeln(F, '[Paths]');
  Writeln(F, '  Work=C:\WORK  ');
  Writeln(F, 'Temp = C:\TEMP');
  Writeln(F, '[sound]');
  Writeln(F, 'Card=SB16');
  Writeln(F, 'Port=220');
  Close(F);
end;

{ strips blanks at both ends, in place }
function Trim(S: PChar): PChar;
var
  E: PChar;
begin
  while S^ = ' ' do
    Inc(S);
  E := StrEnd(S);
  while (E > S) and ((E - 1)^ = ' ') do
    Dec(E);
  E^ := #0;
  Trim := S;
end;

procedure Add(Section, Key, Value: PChar);
begin
  if Count = MaxEntries then
    Exit;
  Inc(Count);
  Entries[Count].Section := StrNew(Section);
  Entries[Count].Key := StrNew(Key);
  Entries[Count].Value := StrNew(Value);
end;

procedure Load(const Name: string);
var
  F: Text;
  Line: TLine;
  P, Eq, Close: PChar;
begin
  Assign(F, Name);
  Reset(F);
  StrCopy(Current, '');
  while not Eof(F) do
  begin
    Readln(F, Line);
    P := Trim(Line);
    if (P^ = ';') or (P^ = #0) then
      Continue;
    if P^ = '[' then
    begin
      Close := StrScan(P, ']');
      if Close <> nil then
      begin
        Close^ := #0;
        StrLCopy(Current, P + 1, LineLen);
      end;
    end
    else
    begin
      Eq := StrScan(P, '=');
      if Eq <> nil then
      begin
        Eq^ := #0;
        Add(Current, Trim(P), Trim(Eq + 1));
      end;
    end;
  end;
  System.Close(F);
end;

function GetValue(Section, Key, Default: PChar): PChar;
var
  I: Integer;
begin
  GetValue := Default;
  for I := 1 to Count do
    if (StrIComp(Entries[I].Section, Section) = 0) and (StrIComp(Entries[I].Key, Key) = 0) then
    begin
      GetValue := Entries[I].Value;
      Exit;
    end;
end;

procedure FreeAll;
var
  I: Integer;
begin
  for I := 1 to Count do
    with Entries[I] do
    begin
      StrDispose(Section);
      StrDispose(Key);
      StrDispose(Value);
    end;
  Count := 0;
end;

var
  I: Integer;
  Port: Integer;
  Code: Integer;
  Buf: TLine;

begin
  WriteSample;
  Count := 0;
  Load('SETUP.INI');
  Writeln(Count, ' entries read');
  for I := 1 to Count do
    with Entries[I] do
      Writeln('  [', Section, '] ', Key, ' = "', Value, '"');
  Writeln('display mode: ', GetValue('DISPLAY', 'mode', 'CGA'));
  Writeln('work path:    ', GetValue('paths', 'WORK', '.'));
  Writeln('printer:      ', GetValue('Printer', 'Port', 'LPT1'));
  StrCopy(Buf, GetValue('Sound', 'Port', '0'));
  Val(Buf, Port, Code);
  if Code = 0 then
    Writeln('sound port:   $', Port, ' (', StrLen(Buf), ' digits)');
  FreeAll;
end.
