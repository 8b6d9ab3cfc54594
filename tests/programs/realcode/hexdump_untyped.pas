{ fpc: same }
{ HEXDUMP.PAS - the debugging aid every TP programmer kept in a unit:
  Dump(X, Size) shows the bytes of any variable (an untyped parameter) in
  hex and as characters, 16 a line; here it looks at a record, at a string
  and at a block on the heap (Dump(P^, N)).  The hex digits are put into
  the function results one by one. }
program HexDump;

type
  TBytes = array[0..65519] of byte;
  Header = record
    Magic: array[1..4] of char;
    Count: longint;
    Version: word;
    Title: string[11];
  end;

var
  H: Header;
  S: string[20];
  P: Pointer;
  I: integer;

function HexB(B: byte): string;
const D: array[0..15] of char = '0123456789abcdef';
begin
  HexB[0] := #2;
  HexB[1] := D[B shr 4];
  HexB[2] := D[B and 15];
end;

function HexW(W: word): string;
begin
  HexW := HexB(Hi(W)) + HexB(Lo(W));
end;

procedure Dump(var X; Size: word);
var Line, Col: word; B: byte; Chars: string[16];
begin
  Line := 0;
  while Line < Size do
  begin
    Write(HexW(Line), ': ');
    Chars := '';
    for Col := Line to Line + 15 do
      if Col < Size then
      begin
        B := TBytes(X)[Col];
        Write(HexB(B), ' ');
        if (B >= 32) and (B < 127) then Chars := Chars + Chr(B) else Chars := Chars + '.';
      end
      else Write('   ');
    Writeln(' ', Chars);
    Line := Line + 16;
  end;
end;

begin
  FillChar(H, SizeOf(H), 0);
  H.Magic := 'CLUB';
  H.Version := $0107;
  H.Count := 70000;
  H.Title := 'Members 91';
  Writeln('header, first 14 bytes:');
  Dump(H, 14);
  S := 'Hello, world';
  Writeln('string[20]:');
  Dump(S, Length(S) + 1);
  GetMem(P, 40);
  for I := 0 to 39 do TBytes(P^)[I] := 200 + I;
  Move(S[1], TBytes(P^)[8], 5);
  Writeln('heap block:');
  Dump(P^, 40);
  FreeMem(P, 40);
end.
