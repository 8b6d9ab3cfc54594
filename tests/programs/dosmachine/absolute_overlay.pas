{ fpc: same }
{ `absolute` over another variable: the same bytes under a second type, as TP programmers
  split longints into words and bytes, read a string's length byte, and walked an untyped
  parameter's bytes. The overlay is the variable's storage itself (no copy): a write through
  either name shows through the other. Only types whose bytes are the same in any layout
  appear here (longint, word, byte, a string and its length). }
program AbsoluteOverlay;

type
  TBytes = array[0..3] of Byte;
  TWords = array[0..1] of Word;

var
  L: Longint;
  Words: TWords absolute L;
  Bytes: TBytes absolute L;
  S: string;
  Len: Byte absolute S;

function Checksum(var Buf; Count: Word): Word;
var
  Data: array[0..65519] of Byte absolute Buf;
  I, Sum: Word;
begin
  Sum := 0;
  for I := 0 to Count - 1 do
    Sum := Sum + Data[I];
  Checksum := Sum;
end;

procedure Split(N: Longint);
var
  Half: TWords absolute N; { over a value parameter }
begin
  Writeln('parameter halves: ', Half[0], ' ', Half[1]);
  Half[1] := 0;
  Writeln('the parameter itself changed: ', N);
end;

procedure Counter;
var
  Total: Longint;
  Low: Word absolute Total; { over a local }
begin
  Total := 65535;
  Inc(Low);
  Writeln('low word wrapped, total now ', Total);
end;

begin
  L := $12345678;
  Writeln('words: ', Words[0], ' ', Words[1]);
  Writeln('bytes: ', Bytes[0], ' ', Bytes[1], ' ', Bytes[2], ' ', Bytes[3]);
  Words[1] := 0;
  Writeln('after Words[1] := 0, L = ', L);
  Bytes[0] := 0;
  Writeln('after Bytes[0] := 0, L = ', L);
  S := 'Turbo Pascal';
  Writeln('length byte: ', Len, ' = Length: ', Length(S));
  Len := 5;
  Writeln('shortened through the length byte: "', S, '"');
  Writeln('checksum of "', S, '": ', Checksum(S[1], Length(S)));
  L := 100000;
  Writeln('checksum of 100000''s bytes: ', Checksum(L, 4));
  Split($00020003);
  Counter;
end.
