{ fpc: same }
{$V-}
{ WRAP.PAS - re-wraps the paragraphs of a text to a given width, with a
  hanging indent for lines that start with "- ".  Lines are read straight
  into a string[80] buffer; the word routines work on "var string"
  parameters and are handed string[80], string[40] and plain string
  variables alike (relaxed var-string checking, the V- switch above). }
program Wrap;

const
  Width = 36;

var
  Buf: string[80];
  Word1: string[40];
  Out, Rest: string;
  Indent: integer;

procedure NextWord(var Line: string; var W: string);   { takes the first word off Line }
var P: integer;
begin
  while (Length(Line) > 0) and (Line[1] = ' ') do Delete(Line, 1, 1);
  P := Pos(' ', Line);
  if P = 0 then P := Length(Line) + 1;
  W := Copy(Line, 1, P - 1);
  Delete(Line, 1, P - 1);
end;

procedure Flush(var Line: string);
begin
  if Line <> '' then Writeln(Line);
  Line := '';
end;

procedure Place(var W: string);
begin
  if Length(Out) + 1 + Length(W) > Width then
  begin
    Flush(Out);
    Out[0] := Chr(Indent);
    FillChar(Out[1], Indent, ' ');
  end;
  if (Out <> '') and (Out[Length(Out)] <> ' ') then Out := Out + ' ';
  Out := Out + W;
end;

begin
  Out := ''; Indent := 0;
  while not Eof do
  begin
    Readln(Buf);
    if Buf = '' then
    begin
      Flush(Out);
      Writeln;
      Indent := 0;
      Continue;
    end;
    if Copy(Buf, 1, 2) = '- ' then
    begin
      Flush(Out);
      Indent := 2;
    end;
    repeat
      NextWord(Buf, Word1);
      if Word1 <> '' then Place(Word1);
    until Buf = '';
  end;
  Flush(Out);
  Rest := 'tail  words';
  NextWord(Rest, Word1);
  Writeln('[', Word1, '][', Rest, ']');
end.
