{ Turbo Pascal side of the layout acceptance test (tests/layout/README.md), built by roopc:
  reads parts.dat, written by Free Pascal in TP's layout, as a `file of TPart` field by field
  and prints the fields; writes every record back (copy.dat) and builds the same records
  from their values (rebuilt.dat), both of which must equal parts.dat byte for byte; reads
  the file again as an untyped file with Seek, FilePos, FileSize and BlockRead; and writes the
  12 reals of reals.dat from their values (myreals.dat) with its own 6-byte encoder. }
program ReadData;

type
  Color = (Red, Green, Blue, Yellow);
  TPart = record
    Id: integer;
    Name: string[10];
    Weight: real;
    InStock: boolean;
    Count: longint;
    Tint: Color;
    Sizes: set of 0..15;
    Codes: array[1..3] of word;
    Ch: char;
    case Kind: byte of
      0: (Radius: real);
      1: (W, H: integer);
      2: (Raw: array[0..5] of byte);
  end;

var
  F, Copy, Rebuilt: file of TPart;
  U: file;
  P: TPart;
  RF: file of real;
  Values: array[1..12] of real;
  i, Got: integer;

procedure Show(var P: TPart);
var
  k: integer;
  First: boolean;
begin
  Write(P.Id, ' ', P.Name, ' ');
  if Abs(P.Weight) > 1e30 then Write(P.Weight / 1e30 : 0 : 3) else Write(P.Weight : 0 : 3);
  Write(' ', P.InStock, ' ', P.Count, ' ', Ord(P.Tint), ' [');
  First := true;
  for k := 0 to 15 do
    if k in P.Sizes then
    begin
      if not First then Write(' ');
      Write(k);
      First := false;
    end;
  Write('] ', P.Codes[1], ' ', P.Codes[2], ' ', P.Codes[3], ' ', P.Ch, ' kind ', P.Kind);
  case P.Kind of
    0: if P.Radius < 1e-30 then Writeln(' radius*1e39 ', P.Radius * 1e39 : 0 : 3)
       else Writeln(' radius ', P.Radius : 0 : 3);
    1: Writeln(' w ', P.W, ' h ', P.H);
    2: Writeln(' raw ', P.Raw[0], ' ', P.Raw[1], ' ', P.Raw[2], ' ', P.Raw[3], ' ', P.Raw[4],
         ' ', P.Raw[5]);
  end;
end;

procedure Make(Id: integer; const Name: string; Weight: real; InStock: boolean;
  Count: longint; Tint: Color; Kind: byte);
begin
  FillChar(P, SizeOf(P), 0);
  P.Id := Id;
  P.Name := Name;
  P.Weight := Weight;
  P.InStock := InStock;
  P.Count := Count;
  P.Tint := Tint;
  P.Kind := Kind;
end;

begin
  Writeln('SizeOf(TPart) = ', SizeOf(TPart));
  Assign(F, 'parts.dat');
  Reset(F);
  Assign(Copy, 'copy.dat');
  Rewrite(Copy);
  Writeln('records: ', FileSize(F));
  while not Eof(F) do
  begin
    Read(F, P);
    Show(P);
    Write(Copy, P);
  end;
  Close(F);
  Close(Copy);

  { the same records from their values }
  Assign(Rebuilt, 'rebuilt.dat');
  Rewrite(Rebuilt);
  Make(1, 'bolt', 0.1, true, 70000, Blue, 0);
  P.Sizes := [0, 15];
  P.Codes[1] := 1; P.Codes[2] := 65535; P.Codes[3] := 300;
  P.Ch := 'A';
  P.Radius := 12.5;
  Write(Rebuilt, P);
  Make(-2, 'nut M6', -123.456, false, -1, Red, 1);
  P.Sizes := [];
  P.Codes[1] := 7; P.Codes[2] := 8; P.Codes[3] := 9;
  P.Ch := 'z';
  P.W := -2;
  P.H := 10000;
  Write(Rebuilt, P);
  Make(32767, 'washer 10mm', Pi, true, MaxLongint, Yellow, 2);
  P.Sizes := [4..7];
  P.Ch := '#';
  P.Raw[0] := 129;
  Write(Rebuilt, P);
  Make(-32768, '', 1e38, false, 0, Green, 0);
  P.Sizes := [0..15];
  P.Codes[1] := 1; P.Codes[2] := 2; P.Codes[3] := 3;
  P.Ch := ' ';
  P.Radius := 2.9387358771e-39;
  Write(Rebuilt, P);
  Close(Rebuilt);

  { untyped: records of SizeOf(TPart) bytes }
  Assign(U, 'parts.dat');
  Reset(U, SizeOf(TPart));
  Writeln('untyped: ', FileSize(U), ' records');
  Seek(U, 2);
  BlockRead(U, P, 1, Got);
  Writeln('record 3 by BlockRead (', Got, '): ', P.Id, ' ', P.Name, ', now at ', FilePos(U));
  Seek(U, 0);
  BlockRead(U, P, 1);
  Writeln('record 1: ', P.Id, ' ', P.Name, ' ', P.Weight:0:3);
  Close(U);

  { the reals, encoded by roopc's runtime }
  Values[1] := 1.0; Values[2] := -1.0; Values[3] := 0.5; Values[4] := 0.1;
  Values[5] := Pi; Values[6] := 1e38; Values[7] := 2.9387358771e-39; Values[8] := -123.456;
  Values[9] := 1 / 3; Values[10] := 65535.0; Values[11] := 1e-30; Values[12] := 12345.678;
  Assign(RF, 'myreals.dat');
  Rewrite(RF);
  for i := 1 to 12 do
    Write(RF, Values[i]);
  Close(RF);
end.
