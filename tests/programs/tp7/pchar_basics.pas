{ fpc: same }
{ PChar under TP 7's extended syntax ($X+, the default): string constants and zero-based
  character arrays as character pointers, pointer arithmetic, indexing, Inc/Dec, comparisons,
  nil, and Write/Writeln of null-terminated strings. }
program PCharBasics;

type
  TName = array[0..15] of Char;
  PInfo = ^TInfo;
  TInfo = record
    Tag: PChar;
    Len: Word;
  end;

var
  Buf: array[0..31] of Char;
  Name: TName;
  P, Q, R: PChar;
  I, N: Integer;
  W: Word;
  Info: TInfo;

{ a routine taking a PChar: strings constants and arrays are passed for it }
function CountChars(S: PChar; C: Char): Integer;
var
  K: Integer;
begin
  K := 0;
  while S^ <> #0 do
  begin
    if S^ = C then
      Inc(K);
    Inc(S);
  end;
  CountChars := K;
end;

{ the length of a null-terminated string, the TP 7 way: pointer difference }
function Len(S: PChar): Word;
var
  E: PChar;
begin
  E := S;
  while E^ <> #0 do
    Inc(E);
  Len := E - S;
end;

procedure Show(const Title: string; S: PChar);
begin
  Writeln(Title, ': [', S, '] (', Len(S), ')');
end;

begin
  P := 'Turbo Pascal';
  Show('literal', P);
  Writeln('P[0] = ', P[0], ', P[6] = ', P[6], ', (P + 6)^ = ', (P + 6)^);
  Writeln('a''s in "banana": ', CountChars('banana', 'a'));

  Buf := 'null-terminated';
  Show('array', Buf);
  P := Buf;
  Q := P + 5;
  Show('P + 5', Q);
  Writeln('Q - P = ', Q - P);
  R := Q - 5;
  Writeln('Q - 5 = P: ', R = P, ', Q > P: ', Q > P, ', P <= Q: ', P <= Q);
  Q[0] := '_';
  Show('after Q[0] := ''_''', Buf);

  { walk to the end and back }
  P := Buf;
  N := 0;
  while P^ <> #0 do
  begin
    Inc(P);
    Inc(N);
  end;
  Writeln('walked ', N, ' characters');
  Dec(P, 10);
  Show('Dec(P, 10)', P);
  Inc(P, 3);
  Show('Inc(P, 3)', P);

  { building a string in a buffer character by character }
  for I := 0 to 9 do
    Buf[I] := Chr(Ord('0') + I);
  Buf[10] := #0;
  Writeln('digits: ', Buf, ' and with width: [', Buf:14, ']');

  { a typed constant style initialisation by assignment: the rest is #0 }
  Name := 'Borland';
  Writeln('Name[7] = #', Ord(Name[7]), ', Name[15] = #', Ord(Name[15]));
  P := Name;
  Writeln('P^ = ', P^, ', StrLen by hand: ', Len(P));

  { nil }
  P := nil;
  Writeln('nil: [', P, '] ', P = nil);

  { a record with a PChar field pointing at a constant }
  Info.Tag := 'record field';
  Info.Len := Len(Info.Tag);
  Writeln(Info.Tag, ' ', Info.Len);

  { a word-sized difference }
  P := Buf;
  W := (P + 30) - P;
  Writeln('W = ', W);
end.
