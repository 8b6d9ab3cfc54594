{ fpc: differs - Free Pascal's real is an 8-byte double; Turbo Pascal's is the 6-byte real whose bytes this program shows }
{ The bytes of Turbo Pascal's data: a variant record overlaying a real with six bytes, Move
  between a real and a byte array, a record filled byte by byte, integers seen as bytes
  through a variable typecast, and an array of records whose elements follow each other
  without padding. }
program Overlay;

type
  Bytes6 = array[0..5] of byte;
  RealBytes = record
    case integer of
      0: (R: real);
      1: (B: Bytes6);
  end;
  TwoBytes = array[0..1] of byte;
  Entry = record
    Flag: char;
    Value: integer;
    Amount: real;
  end;
  Table = array[1..3] of Entry;
  TableBytes = array[1..27] of byte;

var
  U: RealBytes;
  Raw: Bytes6;
  X: real;
  I: integer;
  W: word;
  L: longint;
  T: Table;
  TB: TableBytes;

const
  Hex: array[0..15] of char = '0123456789ABCDEF';

procedure Dump(const B: Bytes6);
var
  K: integer;
begin
  for K := 0 to 5 do
  begin
    Write(Hex[B[K] shr 4], Hex[B[K] and 15]);
    if K < 5 then Write(' ');
  end;
  Writeln;
end;

procedure Show(V: real);
begin
  U.R := V;
  Write(V:12:6, ' = ');
  Dump(U.B);
end;

begin
  Show(1.0);
  Show(-1.0);
  Show(0.5);
  Show(2.0);
  Show(0.1);
  Show(Pi);
  Show(-123.456);
  Show(65535.0);
  { the other way: bytes make a real }
  U.B[0] := $84; U.B[1] := 0; U.B[2] := 0; U.B[3] := 0; U.B[4] := 0; U.B[5] := $20;
  Writeln('84 00 00 00 00 20 = ', U.R:0:3);
  { Move between types }
  X := 3.5;
  Move(X, Raw, SizeOf(X));
  Write('Move(3.5) = ');
  Dump(Raw);
  Raw[5] := Raw[5] or $80;
  Move(Raw, X, 6);
  Writeln('with the sign bit set: ', X:0:2);
  { integers are little-endian words }
  I := -2;
  W := $1234;
  L := $12345678;
  Writeln('integer -2: ', TwoBytes(I)[0], ' ', TwoBytes(I)[1], '; word $1234: ',
    TwoBytes(W)[0], ' ', TwoBytes(W)[1], '; SizeOf(longint) ', SizeOf(L));
  { an array of 9-byte records: element 2 starts at byte 10 }
  FillChar(T, SizeOf(T), 0);
  T[2].Flag := 'A';
  T[2].Value := 258;
  T[2].Amount := 1.0;
  Writeln('SizeOf(Table) = ', SizeOf(Table));
  Move(T, TB, SizeOf(T));
  for I := 9 to 19 do
    Write(TB[I], ' ');
  Writeln;
end.
