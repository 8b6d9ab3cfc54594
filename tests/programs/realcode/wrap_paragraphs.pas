{ fpc: same }
{ WRAP - reformats text read from standard input into paragraphs of a given width, left
  aligned or justified, using null-terminated buffers: lines are read with Readln into a
  zero-based array, words are found by scanning with PChars, the output line is built with
  StrLCat. A blank line ends a paragraph. }
program Wrap;

uses Strings;

const
  Width = 36;

type
  TBuf = array[0..255] of Char;

var
  Para: array[0..4095] of Char;
  Line: TBuf;
  Paragraphs: Integer;

procedure Justify(Out: PChar; Target: Integer);
var
  Gaps, Each, More, Gap, I, Len: Integer;
  Tmp: TBuf;
  P, Q: PChar;
begin
  Len := StrLen(Out);
  Gaps := 0;
  for I := 0 to Len - 1 do
    if Out[I] = ' ' then
      Inc(Gaps);
  if (Gaps = 0) or (Len >= Target) then
    Exit;
  { every gap gets Each more blanks, the first More gaps one further }
  Each := (Target - Len) div Gaps;
  More := (Target - Len) mod Gaps;
  Gap := 0;
  P := Out;
  Q := Tmp;
  while P^ <> #0 do
  begin
    Q^ := P^;
    Inc(Q);
    if P^ = ' ' then
    begin
      Inc(Gap);
      for I := 1 to Each + Ord(Gap <= More) do
      begin
        Q^ := ' ';
        Inc(Q);
      end;
    end;
    Inc(P);
  end;
  Q^ := #0;
  StrCopy(Out, Tmp);
end;

procedure Flush(Justified: Boolean);
var
  P, WordStart: PChar;
  Out: TBuf;
  WordBuf: TBuf;
  Len: Word;
begin
  if Para[0] = #0 then
    Exit;
  Inc(Paragraphs);
  Out[0] := #0;
  P := Para;
  while P^ <> #0 do
  begin
    while P^ = ' ' do
      Inc(P);
    if P^ = #0 then
      Break;
    WordStart := P;
    while (P^ <> ' ') and (P^ <> #0) do
      Inc(P);
    Len := P - WordStart;
    StrLCopy(WordBuf, WordStart, Len);
    if (Out[0] <> #0) and (StrLen(Out) + 1 + Len > Width) then
    begin
      if Justified then
        Justify(Out, Width);
      Writeln('|', Out, '|');
      Out[0] := #0;
    end;
    if Out[0] <> #0 then
      StrLCat(Out, ' ', SizeOf(Out) - 1);
    StrLCat(Out, WordBuf, SizeOf(Out) - 1);
  end;
  if Out[0] <> #0 then
    Writeln('|', Out, '|');
  Writeln;
  Para[0] := #0;
end;

var
  Justified: Boolean;

begin
  Paragraphs := 0;
  Para[0] := #0;
  Justified := False;
  while not Eof do
  begin
    Readln(Line);
    if StrComp(Line, '.justify') = 0 then
    begin
      Flush(Justified);
      Justified := True;
    end
    else if Line[0] = #0 then
      Flush(Justified)
    else
    begin
      if Para[0] <> #0 then
        StrCat(Para, ' ');
      StrCat(Para, Line);
    end;
  end;
  Flush(Justified);
  Writeln(Paragraphs, ' paragraphs');
end.
