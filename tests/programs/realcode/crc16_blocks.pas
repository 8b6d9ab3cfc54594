{ fpc: same }
{ CRC16.PAS - the CRC-16/CCITT of blocks of data, table driven, as used by
  the XMODEM-CRC transfer in the club's terminal program.  The data sits in
  a heap block reached through an untyped pointer; the routine takes any
  variable (an untyped const parameter) and walks it as an array of bytes. }
program Crc16;

type
  TBytes = array[0..65519] of byte;

var
  Table: array[0..255] of word;
  Block: Pointer;
  Msg: string;
  Rec: record
    Id: word;
    Name: string[9];
    Flags: byte;
  end;
  I: integer;

procedure MakeTable;
var I, J: integer; C: word;
begin
  for I := 0 to 255 do
  begin
    C := word(I) shl 8;
    for J := 1 to 8 do
      if C and $8000 <> 0 then C := (C shl 1) xor $1021
      else C := C shl 1;
    Table[I] := C;
  end;
end;

function Crc(const Data; Count: word): word;
var C: word; K: word;
begin
  C := $FFFF;
  for K := 0 to Count - 1 do
    C := (C shl 8) xor Table[(C shr 8) xor TBytes(Data)[K]];
  Crc := C;
end;

function Hex(W: word): string;
const D: array[0..15] of char = '0123456789ABCDEF';
begin
  Hex := D[W shr 12] + D[(W shr 8) and 15] + D[(W shr 4) and 15] + D[W and 15];
end;

begin
  MakeTable;
  Writeln('table[1]=', Hex(Table[1]), ' table[255]=', Hex(Table[255]));
  Msg := '123456789';
  Writeln('"', Msg, '": ', Hex(Crc(Msg[1], Length(Msg))));
  GetMem(Block, 128);
  for I := 0 to 127 do TBytes(Block^)[I] := I * 3 mod 256;
  Writeln('block of 128: ', Hex(Crc(Block^, 128)));
  FillChar(Block^, 128, $1A);          { padded with ^Z, as XMODEM pads }
  Move(Msg[1], Block^, Length(Msg));
  Writeln('padded block: ', Hex(Crc(Block^, 128)));
  FillChar(Rec, SizeOf(Rec), 0);
  Rec.Id := 513; Rec.Name := 'MEMBERS'; Rec.Flags := 7;
  Writeln('record: ', Hex(Crc(Rec.Name, Length(Rec.Name) + 1)), ' ', Hex(Crc(Rec.Id, 2)));
  FreeMem(Block, 128);
end.
