{ fpc: same }
program objunit_newstr;
{ The Objects unit's routines: NewStr (nil for ''), DisposeStr (nil is fine), LongMul and
  LongDiv (16-bit operands, 32-bit product and dividend), and its typecast records and
  general arrays (WordRec, LongRec, TByteArray, TCharSet). }
uses Objects;

var
  P, Q: PString;
  L: Longint;
  W: Word;
  B: PByteArray;
  Vowels: TCharSet;
  S: String;
  I, N: Integer;

begin
  P := NewStr('Objects');
  Q := NewStr('');
  Writeln(P^, ' ', Length(P^), ' ', Q = nil);
  P^ := P^ + ' unit';
  Writeln(P^);
  DisposeStr(P);
  DisposeStr(Q);
  DisposeStr(nil);
  Writeln(LongMul(300, 300), ' ', LongMul(-32768, 2), ' ', LongMul(-7, 9));
  Writeln(LongDiv(100000, 7), ' ', LongDiv(-100000, 7), ' ', LongDiv(65534, 2));
  W := $1234;
  Writeln(WordRec(W).Lo, ' ', WordRec(W).Hi);
  L := $00050006;
  Writeln(LongRec(L).Lo, ' ', LongRec(L).Hi);
  GetMem(B, 16);
  for I := 0 to 15 do
    B^[I] := I * I;
  Writeln(B^[3], ' ', B^[15]);
  FreeMem(B, 16);
  Vowels := ['a', 'e', 'i', 'o', 'u'];
  S := 'turbo vision';
  N := 0;
  for I := 1 to Length(S) do
    if S[I] in Vowels then
      Inc(N);
  Writeln(N, ' vowels');
end.
