{ Free Pascal side of the layout acceptance test (tests/layout/README.md): writes parts.dat,
  four records in Turbo Pascal's layout, byte by byte, and expected.txt, what a TP program
  reading them field by field prints. Free Pascal's -Mtp keeps its own layout (real is a
  double, records may be aligned), so the record here is a packed one of explicit pieces:
  smallint and longint for TP's integer and longint, bytes for the enumeration and the set,
  and the 6-byte reals encoded by Encode below, written here without reference to roopc's
  C++ encoder: exact double arithmetic, the fraction rounded to nearest, ties to even. }
program MkData;

type
  TReal6 = array[0..5] of byte;
  TPart = packed record
    Id: smallint;
    Name: string[10];
    Weight: TReal6;
    InStock: boolean;
    Count: longint;
    Tint: byte;
    Sizes: array[0..1] of byte;
    Codes: array[1..3] of word;
    Ch: char;
    Kind: byte;
    Rest: array[0..5] of byte;
  end;

var
  F: file of TPart;
  T: text;
  P: TPart;
  Values: array[1..12] of double;
  RF: file of TReal6;
  R6: TReal6;
  i: integer;

procedure Encode(x: double; var b: TReal6);
var
  Neg: boolean;
  e, k: integer;
  Frac, Rest: double;
  Bits: int64;
begin
  for k := 0 to 5 do b[k] := 0;
  if x = 0 then Exit;
  Neg := x < 0;
  if Neg then x := -x;
  e := 0;
  while x >= 2 do begin x := x / 2; Inc(e); end;
  while x < 1 do begin x := x * 2; Dec(e); end;
  Frac := (x - 1) * 549755813888.0; { 2^39: exact, x has 53 bits }
  Bits := Trunc(Frac);
  Rest := Frac - Bits;
  if (Rest > 0.5) or ((Rest = 0.5) and Odd(Bits)) then Inc(Bits);
  if Bits = 549755813888 then begin Bits := 0; Inc(e); end;
  if e + 129 < 1 then Exit; { underflow: 0 }
  b[0] := e + 129;
  for k := 1 to 5 do
  begin
    b[k] := Bits and $FF;
    Bits := Bits shr 8;
  end;
  if Neg then b[5] := b[5] or $80;
end;

procedure Part(Id: integer; const Name: string; Weight: double; InStock: boolean;
  Count: longint; Tint: byte; Sizes: word; C1, C2, C3: word; Ch: char; Kind: byte);
begin
  FillChar(P, SizeOf(P), 0);
  P.Id := Id;
  P.Name := Name;
  Encode(Weight, P.Weight);
  P.InStock := InStock;
  P.Count := Count;
  P.Tint := Tint;
  P.Sizes[0] := Sizes and $FF;
  P.Sizes[1] := Sizes shr 8;
  P.Codes[1] := C1; P.Codes[2] := C2; P.Codes[3] := C3;
  P.Ch := Ch;
  P.Kind := Kind;
end;

begin
  if SizeOf(TPart) <> 41 then
  begin
    Writeln('TPart is ', SizeOf(TPart), ' bytes, TP''s is 41');
    Halt(1);
  end;
  Assign(F, 'parts.dat');
  Rewrite(F);
  Assign(T, 'expected.txt');
  Rewrite(T);
  { variant 0: Radius, a real }
  Part(1, 'bolt', 0.1, true, 70000, 2, $8001, 1, 65535, 300, 'A', 0);
  Encode(12.5, TReal6(P.Rest));
  Write(F, P);
  Writeln(T, '1 bolt 0.100 TRUE 70000 2 [0 15] 1 65535 300 A kind 0 radius 12.500');
  { variant 1: W and H, two integers }
  Part(-2, 'nut M6', -123.456, false, -1, 0, 0, 7, 8, 9, 'z', 1);
  P.Rest[0] := $FE; P.Rest[1] := $FF; { W = -2 }
  P.Rest[2] := $10; P.Rest[3] := $27; { H = 10000 }
  Write(F, P);
  Writeln(T, '-2 nut M6 -123.456 FALSE -1 0 [] 7 8 9 z kind 1 w -2 h 10000');
  { variant 2: six raw bytes (the bytes of the real 1.0) }
  Part(32767, 'washer 10mm', Pi, true, 2147483647, 3, $00F0, 0, 0, 0, '#', 2);
  Encode(1.0, TReal6(P.Rest));
  Write(F, P);
  Writeln(T, '32767 washer 10m 3.142 TRUE 2147483647 3 [4 5 6 7] 0 0 0 # kind 2 raw 129 0 0 0 0 0');
  { extremes of the 6-byte real, kept in the Radius variant }
  Part(-32768, '', 1e38, false, 0, 1, $FFFF, 1, 2, 3, ' ', 0);
  Encode(2.9387358771e-39, TReal6(P.Rest));
  Write(F, P);
  Writeln(T, '-32768  100000000.000 FALSE 0 1 [0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15] 1 2 3   kind 0 radius*1e39 2.939');
  Close(F);
  Close(T);
  { the encoder's values, one 6-byte real each, for the reader to compare with its own }
  Values[1] := 1.0; Values[2] := -1.0; Values[3] := 0.5; Values[4] := 0.1;
  Values[5] := Pi; Values[6] := 1e38; Values[7] := 2.9387358771e-39; Values[8] := -123.456;
  Values[9] := 1 / 3; Values[10] := 65535.0; Values[11] := 1e-30; Values[12] := 12345.678;
  Assign(RF, 'reals.dat');
  Rewrite(RF);
  for i := 1 to 12 do
  begin
    Encode(Values[i], R6);
    Write(RF, R6);
  end;
  Close(RF);
end.
